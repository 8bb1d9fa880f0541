/* What an unfinished run leaves behind, for its removal at exit and on a
 * stop signal (SIGINT, SIGTERM, SIGHUP, SIGPIPE): the temporaries of the
 * open outputs, the pending outputs named in the message, the staged
 * directory and the child writing some temporaries (gnuplot).  The
 * handler (leftovers.c) uses only async-signal-safe calls on these
 * records; the functions here write them in the order that keeps a
 * record whole whenever the handler may read it.  Internal to
 * outfile.c, which is what the apps call (outfile.h). */
#ifndef JETPACK_APPS_LEFTOVERS_H
#define JETPACK_APPS_LEFTOVERS_H

#include <stddef.h>

struct cli;
struct out;

/* the staged directory (cli_stage_dir; "" none), its target and a
 * descriptor of it (-1: none) */
extern char cli_staged_dir[4200], cli_staged_target[4096];
extern int cli_staged_fd;

/* the removal at exit and on the stop signals, registered once */
void cli_guard_leftovers(const struct cli *c);
/* src copied into dst for the handler: its first byte last */
void cli_publish(char *dst, const char *src);
/* target's pending entry (cli_pending) dropped: its output is finished */
void cli_pending_drop(const char *target);
/* s appended to b (n bytes, NUL-terminated) at *at, cut to fit;
 * async-signal-safe */
void cli_put(char *b, size_t n, size_t *at, const char *s);
/* the staged directory and its files removed, and its target named as
 * not written with why (n bytes, len of them used); async-signal-safe */
void cli_unstage(char *why, size_t n, size_t len);
/* a record of o's temporary, taken before it exists (o->live), or dies;
 * o->tmp published into it before each attempt to create it; dropped */
void cli_live_reserve(struct out *o, const struct cli *c);
void cli_live_publish(struct out *o);
void cli_live_drop(struct out *o);

#endif
