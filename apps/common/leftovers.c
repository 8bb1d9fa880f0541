/* The removal of unfinished outputs at exit and on a stop signal, and the
 * records it reads; see leftovers.h.  Everything the signal handler
 * (remove_leftovers) touches is in this file. */
#include "leftovers.h"
#include "cli.h"
#include "outfile.h"

#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <signal.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <time.h>
#include <unistd.h>

/* What an unfinished run leaves behind: the temporaries of the files it
 * has open (out_open's, until out_commit renames or out_abort removes
 * them) and the staged directory (cli_stage_dir, until cli_stage_commit
 * puts it in place).  Both are removed at exit, and on a signal that
 * would end the process (SIGINT, SIGTERM, SIGHUP, SIGPIPE; one the
 * parent has set to be ignored stays ignored), which then ends it as
 * the signal would have.  The handler only uses async-signal-safe calls
 * (unlink, getdents64, unlinkat, rmdir, write) on names and a directory
 * descriptor kept ready in static storage; a slot's first byte is set
 * last and cleared first, so that the handler never reads half a name. */
#define LIVE_MAX 16
static struct {
    char tmp[4200];
    char target[4096];
    const char *opt; /* the option named in the message: "-o", "--plot" */
} live[LIVE_MAX];
/* a child writing some of the temporaries (gnuplot), 0: none */
static volatile pid_t live_child;
/* The outputs the run will write and has not finished (cli_pending):
 * named on a stop signal, each once (one whose temporary is in live says
 * so with it); in use while target[0] is set, published as live's are */
#define PENDING_MAX 4
static struct {
    char target[4096];
    char note[200]; /* after the signal's name, or "" */
} pending[PENDING_MAX];
/* the staged directory, a descriptor of it, and its target */
char cli_staged_dir[4200], cli_staged_target[4096];
int cli_staged_fd = -1;

/* Removes every entry of the directory fd (a flat directory: this run's
 * files), async-signal-safe on Linux (the getdents64 system call; the
 * entries are read again until a pass finds none, as removing entries
 * while reading may skip some). */
static void clear_dir(int fd)
{
#if defined(__linux__) && defined(SYS_getdents64)
    for (int pass = 0; pass < 64; pass++) {
        if (lseek(fd, 0, SEEK_SET) != 0)
            return;
        int found = 0;
        _Alignas(8) char buf[8192];
        long n;
        while ((n = syscall(SYS_getdents64, fd, buf, sizeof buf)) > 0)
            for (long off = 0; off < n;) {
                /* struct linux_dirent64: ino (8), off (8), reclen (2), type (1), name */
                unsigned short reclen;
                memcpy(&reclen, buf + off + 16, sizeof reclen);
                const char *name = buf + off + 19;
                if (strcmp(name, ".") && strcmp(name, "..") && unlinkat(fd, name, 0) == 0)
                    found = 1;
                off += reclen;
            }
        if (!found)
            return;
    }
#else
    /* elsewhere at exit only (opendir allocates: not in a signal handler) */
    DIR *d = fdopendir(dup(fd));
    if (!d)
        return;
    for (struct dirent *e; (e = readdir(d));)
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, ".."))
            unlinkat(fd, e->d_name, 0);
    closedir(d);
#endif
}

/* s appended to b (n bytes, NUL-terminated) at *at; async-signal-safe */
void cli_put(char *b, size_t n, size_t *at, const char *s)
{
    while (*s && *at + 1 < n)
        b[(*at)++] = *s++;
    b[*at] = '\0';
}

/* "PROG: OPT TARGET: not written (WHY)\n" on stderr (OPT: -o, --plot);
 * async-signal-safe */
static void not_written(const char *opt, const char *target, const char *why)
{
    char b[4400];
    size_t at = 0;
    cli_put(b, sizeof b, &at, cli_exit_prog);
    cli_put(b, sizeof b, &at, ": ");
    cli_put(b, sizeof b, &at, opt);
    cli_put(b, sizeof b, &at, " ");
    cli_put(b, sizeof b, &at, target);
    cli_put(b, sizeof b, &at, ": not written (");
    cli_put(b, sizeof b, &at, why);
    cli_put(b, sizeof b, &at, ")\n");
    if (write(STDERR_FILENO, b, at) < 0)
        return; /* nothing more to say */
}

/* The staged directory and its files removed, and its target named
 * with why (n bytes, len of them used); async-signal-safe. */
void cli_unstage(char *why, size_t n, size_t len)
{
    clear_dir(cli_staged_fd);
    rmdir(cli_staged_dir);
    cli_staged_dir[0] = '\0';
    cli_put(why, n, &len, "; the files written so far are removed with the staging directory");
    not_written("-o", cli_staged_target, why);
}

/* The leftovers removed, each target named with why (sig: the signal
 * that stops the run, or 0 at exit). */
static void remove_leftovers(int sig)
{
    const char *name = sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM"
                     : sig == SIGHUP ? "SIGHUP" : sig == SIGPIPE ? "SIGPIPE" : NULL;
    char why[200];
    size_t at = 0;
    why[0] = '\0';
    if (name) {
        cli_put(why, sizeof why, &at, "stopped by ");
        cli_put(why, sizeof why, &at, name);
    } else {
        cli_put(why, sizeof why, &at, "the run did not finish");
    }
    /* a child that writes temporaries stopped first: it would make them again */
    const pid_t child = live_child;
    if (child > 0) {
        kill(child, SIGKILL);
        while (waitpid(child, NULL, 0) < 0 && errno == EINTR)
            continue;
        live_child = 0;
    }
    /* a temporary that is gone was renamed into place (or not created
     * yet): its file is written, or its pending entry below names it */
    for (int i = 0; i < LIVE_MAX; i++)
        if (live[i].tmp[0]) {
            const int gone = unlink(live[i].tmp) != 0 && errno == ENOENT;
            live[i].tmp[0] = '\0';
            int named = 0; /* by its pending entry, below */
            for (int k = 0; k < PENDING_MAX && name; k++)
                named |= pending[k].target[0] && !strcmp(pending[k].target, live[i].target);
            if (!gone && !named)
                not_written(live[i].opt, live[i].target, why);
        }
    /* an output the signal stops before it is written (its temporary
     * removed above, not begun yet, or written in place) */
    for (int i = 0; i < PENDING_MAX && name; i++) {
        if (!pending[i].target[0])
            continue;
        char w[sizeof why + sizeof pending[i].note];
        size_t n = 0;
        cli_put(w, sizeof w, &n, why);
        cli_put(w, sizeof w, &n, pending[i].note);
        not_written("-o", pending[i].target, w);
        pending[i].target[0] = '\0';
    }
    /* the same for the staged directory: if its name no longer names
     * what cli_staged_fd is, it was put in place, and its files are kept */
    struct stat a, b;
    if (cli_staged_dir[0] && fstat(cli_staged_fd, &a) == 0 && lstat(cli_staged_dir, &b) == 0
        && a.st_dev == b.st_dev && a.st_ino == b.st_ino)
        cli_unstage(why, sizeof why, at);
}

static void at_exit_leftovers(void) { remove_leftovers(0); }

static void on_stop_signal(int sig)
{
    const int e = errno;
    remove_leftovers(sig);
    errno = e;
    raise(sig); /* blocked until this returns; then, reset, the signal's own end */
}

/* the removal at exit and on the stop signals, registered once */
void cli_guard_leftovers(const struct cli *c)
{
    static int done;
    if (done)
        return;
    done = 1;
    if (atexit(at_exit_leftovers) != 0)
        cli_die(c, "cannot register the removal of unfinished outputs at exit");
    static const int sigs[] = {SIGINT, SIGTERM, SIGHUP, SIGPIPE};
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_stop_signal;
    sa.sa_flags = SA_RESETHAND; /* the second of a signal ends the run as it would */
    sigemptyset(&sa.sa_mask);
    for (size_t k = 0; k < sizeof sigs / sizeof sigs[0]; k++)
        sigaddset(&sa.sa_mask, sigs[k]); /* one handler at a time */
    for (size_t k = 0; k < sizeof sigs / sizeof sigs[0]; k++) {
        struct sigaction old;
        if (sigaction(sigs[k], NULL, &old) == 0 && old.sa_handler != SIG_IGN)
            sigaction(sigs[k], &sa, NULL);
    }
}

/* src copied into dst for the handler: its first byte last (NUL-terminated
 * before the handler can see it) */
void cli_publish(char *dst, const char *src)
{
    memcpy(dst + 1, src + 1, strlen(src)); /* with the NUL */
    atomic_signal_fence(memory_order_seq_cst);
    dst[0] = src[0];
}

void cli_pending(const struct cli *c, const char *target, const char *note)
{
    if (!target || !target[0] || !strcmp(target, "-"))
        return;
    /* published before the handler is installed: a signal that finds the
     * handler finds the entry (the other order left a window in which a
     * stop named nothing) */
    for (int i = 0; i < PENDING_MAX; i++)
        if (!pending[i].target[0]) {
            snprintf(pending[i].note, sizeof pending[i].note, "%s", note ? note : "");
            char t[sizeof pending[i].target];
            snprintf(t, sizeof t, "%s", target);
            cli_publish(pending[i].target, t);
            break;
        }
    cli_guard_leftovers(c);
}

/* target's pending entry (cli_pending) dropped: its output is finished */
void cli_pending_drop(const char *target)
{
    if (!target)
        return;
    for (int i = 0; i < PENDING_MAX; i++)
        if (pending[i].target[0] && !strcmp(pending[i].target, target))
            pending[i].target[0] = '\0';
    atomic_signal_fence(memory_order_seq_cst);
}

/* A slot of live for o's temporary, taken before the temporary exists
 * (o->live; its tmp published by cli_live_publish before each attempt to
 * create it), so that a stop signal between the creation and its record
 * cannot leave it behind; until cli_live_drop */
void cli_live_reserve(struct out *o, const struct cli *c)
{
    cli_guard_leftovers(c);
    for (int i = 0; i < LIVE_MAX; i++)
        if (!live[i].tmp[0] && !live[i].target[0]) {
            snprintf(live[i].target, sizeof live[i].target, "%s", o->target);
            live[i].opt = o->opt;
            o->live = i;
            return;
        }
    cli_die(c, "%s %s: more than %d output files open at once", o->opt, o->target, LIVE_MAX);
}

/* the name about to be created, o->tmp, in o's slot (the handler may
 * find it not created yet: nothing to remove then) */
void cli_live_publish(struct out *o)
{
    live[o->live].tmp[0] = '\0';
    atomic_signal_fence(memory_order_seq_cst);
    cli_publish(live[o->live].tmp, o->tmp);
}

void cli_live_drop(struct out *o)
{
    if (o->live >= 0) {
        live[o->live].tmp[0] = '\0';
        atomic_signal_fence(memory_order_seq_cst);
        live[o->live].target[0] = '\0';
    }
    atomic_signal_fence(memory_order_seq_cst);
    o->live = -1;
}

void cli_live_child(const struct cli *c, pid_t pid)
{
    cli_guard_leftovers(c);
    atomic_signal_fence(memory_order_seq_cst);
    live_child = pid;
    atomic_signal_fence(memory_order_seq_cst);
}

