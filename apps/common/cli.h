/* What every app shares: the common options (--aircraft, --set, --format,
 * -o), loading the model, the error exit, and the paths of output files.
 * The rest is included where it is used: args.h (numbers, ranges),
 * tables.h and stream.h (the writers), outfile.h (output files). */
#ifndef JETPACK_APPS_CLI_H
#define JETPACK_APPS_CLI_H

#include <stddef.h>

#include "jetpack/jetpack.h"

#include "tables.h" /* enum cli_format */

struct cli {
    const char *prog;
    const char *aircraft;          /* NAME or PATH, default "p11" */
    const char **sets;             /* the --set overrides, in order (malloc'ed) */
    int nsets, sets_cap;
    enum cli_format format;
    const char *output;            /* -o FILE, or NULL for stdout */
    char aircraft_path[1024];
};

/* The help text of the common options, with the aircraft directories this
 * program searches and the exit-status rule. */
const char *cli_common_help_text(void);
/* The same with the app's own -o entry (o_help, whole lines; cli_o_stdout
 * is the default: the output to FILE instead of stdout) and the options
 * besides --set that take parameter names (name_opts, e.g. " and --param",
 * with verb_s "" for the plural verb, "s" for --set alone). */
extern const char cli_o_stdout[];
const char *cli_common_help_text_for(const char *o_help, const char *name_opts, const char *verb_s);

/* Initialises c with the defaults. */
void cli_init(struct cli *c, const char *prog);

/* If argv[*i] is a common option, consumes it (and its value), advancing
 * *i, and returns 1; returns 0 if it is not one; exits with status 2 and a
 * message for a bad value. */
int cli_common(struct cli *c, int argc, char **argv, int *i);

/* Loads the aircraft with the overrides and builds the model, or prints
 * every problem to stderr and exits with status 2. */
struct jp_model *cli_model(struct cli *c);

/* Prints "prog: message" to stderr and exits with status 2. */
void cli_die(const struct cli *c, const char *fmt, ...)
#ifdef __GNUC__
    __attribute__((format(printf, 2, 3), noreturn))
#endif
    ;

/* The value of an option, or dies naming the option. */
const char *cli_value(const struct cli *c, int argc, char **argv, int *i);

/* The program's name for the messages that have no struct cli (at exit,
 * in the stop signal's handler): cli_init sets it. */
extern const char *cli_exit_prog;

/* a, b and c joined into out, cut to its n bytes: what snprintf(out, n,
 * "%s%s%s", a, b, c) writes and returns, without printf's conversion
 * (which here is slow: cli.c's numbers paragraph); for names and paths
 * built thousands of times a run */
int cli_join(char *out, size_t n, const char *a, const char *b, const char *c);

/* A file's path a, b, c (a directory, "/", a name; or a prefix and its
 * suffixes) into out (n bytes); a path that does not fit exits with the
 * error (status 2), never a file written under a cut name.  Returns out. */
const char *cli_path(const struct cli *c, char *out, size_t n, const char *a, const char *b,
                     const char *d);

/* Names with units of the 13 state derivatives, e.g. "u_dot_mps2". */
extern const char *const cli_xdot_names[JP_NX];

#endif

