/* What every app shares: the common options (--aircraft, --set, --format,
 * -o), loading the model, and output as an aligned table, CSV or JSON,
 * written atomically. */
#ifndef JETPACK_APPS_CLI_H
#define JETPACK_APPS_CLI_H

#include <stdio.h>
#include <string.h>
#include <sys/types.h>

#include "jetpack/jetpack.h"


enum cli_format { FMT_TABLE, FMT_CSV, FMT_JSON };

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

/* strtod for a decimal number only (no hex, inf or nan; a subnormal is a
 * number, an overflow is not); 0 on success, *end after the number. */
int cli_strtod(const char *s, char **end, double *v);

/* Parses exactly n comma-separated numbers, or dies naming the option. */
void cli_numbers(const struct cli *c, const char *opt, const char *s, double *out, int n);

/* strlen(seps) + 1 numbers separated by the characters of seps in turn
 * ("1,2,3:4:5" with ",,::"), each read whole: 0, or -1 if s is not that. */
int cli_parse_seq(const char *s, const char *seps, double *v);

/* One number in [lo, hi] (its unit named in the message), or dies naming
 * the option and the value. */
double cli_number_in(const struct cli *c, const char *opt, const char *s, double lo, double hi,
                     const char *unit);
/* Dies naming the option, its value s and the range unless lo <= v <= hi. */
void cli_check_range(const struct cli *c, const char *opt, const char *s, double v, double lo,
                     double hi, const char *unit);

/* Parses A:B:STEP (or a single value A) into a list; returns the count.
 * STEP may be negative to go down; it is an error if it is 0, has the
 * wrong sign or is below the values' resolution.  The values are the
 * decimals as written (A + k STEP computed exactly for decimal input: 0 is
 * 0, 24 is 24).  Dies for a bad range.  *out is malloc'ed. */
int cli_range(const struct cli *c, const char *opt, const char *s, double **out);

/* A:B:STEP, or a list v1,v2,...; as cli_range. */
int cli_list(const struct cli *c, const char *opt, const char *s, double **out);

/* The same without dying: the count, or -1 with the reason in err (then
 * *out is NULL).  For the fuzzers and for callers that go on. */
int cli_parse_range(const char *s, double **out, char *err, size_t errlen);
int cli_parse_list(const char *s, double **out, char *err, size_t errlen);

/* Comma-separated decimal numbers of one line (stdin points): the count
 * (values past cap are counted, not stored), or -1 with the 1-based field
 * that is not a number in *bad_field. */
int cli_parse_fields(const char *s, double *v, int cap, int *bad_field);

/* A table of numbers and strings, printed in one of the three formats. */
struct table;
struct table *table_new(int ncol, const char *const *names, const int *is_text);
void table_free(struct table *t);
/* Adds a row; values[i] is used for number columns, texts[i] for text ones.
 * A NaN number is a blank cell: "-" in a table, NaN in CSV (pandas and
 * Octave's dlmread read it as NaN; an empty field would read as 0 in
 * Octave), null in JSON. */
void table_row(struct table *t, const double *values, const char *const *texts);
int table_rows(const struct table *t);
void table_print(const struct table *t, enum cli_format f, FILE *out);

/* A table written row by row as it is made (bounded memory), CSV or JSON
 * (a table format streams as CSV); numbers as in table_print.
 *
 * stream_async hands the rows' text to a writer thread: stream_row then
 * copies the row into a block of rows, and the thread formats and writes
 * the blocks in order while the caller computes the next rows (on a
 * second core, the history's numbers cost no time of the run's).  The
 * bytes are the same as without it.  The rows in flight are bounded (a
 * few blocks); stream_end writes the rest and joins the thread.  Without
 * a thread (pthread_create fails) the stream stays synchronous. */
struct stream_async;
struct stream {
    FILE *fp;
    enum cli_format format;
    int ncol;
    const char *const *names;
    long nrow;
    struct stream_async *async;
};
void stream_begin(struct stream *st, FILE *fp, enum cli_format f, int ncol,
                  const char *const *names);
void stream_async(struct stream *st);
void stream_row(struct stream *st, const double *v);
/* whether a write has failed so far (asynchronously: as far as the
 * writer has come) */
int stream_failed(const struct stream *st);
void stream_end(struct stream *st);

/* Output to -o PATH.  A missing or regular file (or one a symbolic link
 * points to, the link staying a link) is written under a temporary name
 * beside it and renamed into place by out_commit (a new file gets mode
 * 0666 less the umask, a replaced one keeps its mode); out_abort removes
 * the temporary.  A character device, FIFO or socket is opened and
 * written in place.  A directory is an error. */
struct out {
    FILE *fp;
    char tmp[4200];
    char real[4096];     /* the target after following symbolic links */
    int direct;          /* a device, FIFO or socket: written in place */
    const char *target;
    char *buf;           /* fp's buffer (owned; NULL: stdio's own) */
    int locked;          /* fp's lock held by the thread that opened it */
    int staged;          /* a file of a staged directory: written under its name */
    int live;            /* the slot of tmp among those removed at exit or on a
                            stop signal (-1: none) */
    const char *opt;     /* the option messages name: "-o", or "--plot" ... */
};
FILE *out_open(struct out *o, const struct cli *c);
/* The same for a named file (the target path must outlive o).  A file of
 * the staging directory (cli_stage_dir) is written under its own name
 * instead, with no temporary to rename (one of the same name, this run's
 * own, is replaced); one that fails is removed. */
FILE *out_open_path(struct out *o, const struct cli *c, const char *path);
/* The same, its messages naming the option opt (a string constant, e.g.
 * "--plot") instead of -o. */
FILE *out_open_as(struct out *o, const struct cli *c, const char *path, const char *opt);
/* For a file another program writes (gnuplot's images): the file opened
 * (its temporary, or its own name in a staging directory) is closed
 * again, empty, for that program to write under out_name(o); out_commit
 * then puts it in place (out_abort removes it, as does a stop signal or
 * an exit before). */
void out_detach(struct out *o);
const char *out_name(const struct out *o);
/* Releases the lock out_open takes on the file for its thread (a regular
 * file's stdio calls then only count it), before another thread writes
 * the file (stream_async); out_commit and out_abort work either way. */
void out_unlock(struct out *o);
int out_commit(struct out *o, const struct cli *c);
void out_abort(struct out *o);

/* pid (0: none) the child that writes some of the open outputs'
 * temporaries (gnuplot, out_detach): a stop signal or an exit before the
 * outputs are committed kills it (SIGKILL) and reaps it before their
 * temporaries are removed, so that it cannot make one again. */
void cli_live_child(const struct cli *c, pid_t pid);

/* Creates the directory DIR if it is missing (not its parents), or dies
 * naming it. */
void cli_mkdir(const struct cli *c, const char *dir);

/* A directory written whole: where DIR is missing, a staging directory
 * beside it (DIR.tmp.XXXXXX, made as mkdir would make DIR) takes the
 * files (out_open_path), and cli_stage_commit renames it to DIR once all
 * are written, so that DIR appears complete or not at all; any exit
 * before that (an error, cli_die) removes the staging directory and its
 * files.  Returns the staging directory's path, or NULL if DIR is there
 * (cli_mkdir's checks: its files are then replaced one by one). */
const char *cli_stage_dir(const struct cli *c, const char *dir);
/* target (-o FILE; NULL or "-", stdout, is none) as an output this run
 * will write: a stop signal (SIGINT, SIGTERM, SIGHUP) before it is written
 * says "-o TARGET: not written (stopped by SIG...NOTE)" (NOTE may be NULL),
 * also where no temporary of it exists yet (the points are being
 * computed) or it is written in place (a device, a FIFO, a DIR that is
 * there: cli_stage_dir registers that one).  out_commit and out_abort of
 * target, or cli_stage_commit of the DIR, end it. */
void cli_pending(const struct cli *c, const char *target, const char *note);
/* The staged directory put in place: 0, or -1 with a message naming DIR
 * (say, a DIR made meanwhile by another, not empty) and the staging
 * directory removed.  For a DIR that was there (cli_stage_dir returned
 * NULL), its end: 0. */
int cli_stage_commit(const struct cli *c);

/* The files of a directory output, for the next run into it: from
 * cli_track_dir(WDIR) on, each file out_commit puts in WDIR (and each name
 * given to cli_track_note, as a file gnuplot draws) is listed;
 * cli_track_finish writes the list to WDIR/MANIFEST and, where the
 * directory was there before the run (existed), first removes the
 * regular files the previous list names that this run did not write:
 * files of an earlier run of the app that no longer belong, never a file
 * it did not make (nor a name with a '/', a link or a directory).  0, or
 * -1 with a message. */
void cli_track_dir(const char *wdir);
void cli_track_note(const char *name);
int cli_track_finish(const struct cli *c, const char *wdir, const char *manifest, int existed);

/* A number for CSV: the shortest form that reads back exactly, NaN, Inf. */
void cli_csv_number(FILE *out, double v);
/* A finite number as printf's "%.17g" of v + 0.0 writes it (17 digits,
 * the .m and JSON matrices' form), by numfmt: the same bytes, faster. */
void cli_number17(FILE *out, double v);
/* printf's "%.{prec}g" of v, 1 <= prec <= 17, the same bytes (numfmt.h),
 * without printf's conversion for most finite numbers */
void cli_g(FILE *out, double v, int prec);

/* Writes s as a JSON string, quoted and escaped. */
void cli_json_string(FILE *out, const char *s);
/* A JSON number: the shortest form that reads back exactly; null for NaN
 * or an infinity (JSON has neither). */
void cli_json_number(FILE *out, double v);

/* Text gathered 4 KB at a time and written to out in one call: a file of
 * thousands of small pieces (a table's cells, a matrix's numbers) costs
 * a stdio call each otherwise, more than their digits.  Everything put
 * reaches out at lb_flush, in order; write nothing to out directly in
 * between.  The lb_ writers put the same text as the cli_ ones above. */
struct lbuf {
    FILE *out;
    size_t n;
    char b[4096];
};
void lb_init(struct lbuf *l, FILE *out);
void lb_put_slow(struct lbuf *l, const char *s, size_t len); /* flushes first */
/* inline: most pieces are a few bytes, often of a constant length */
static inline void lb_put(struct lbuf *l, const char *s, size_t len)
{
    if (l->n + len <= sizeof l->b) {
        memcpy(l->b + l->n, s, len);
        l->n += len;
    } else {
        lb_put_slow(l, s, len);
    }
}
static inline void lb_str(struct lbuf *l, const char *s) { lb_put(l, s, strlen(s)); }
void lb_printf(struct lbuf *l, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
void lb_csv_number(struct lbuf *l, double v);
void lb_number17(struct lbuf *l, double v);
void lb_g(struct lbuf *l, double v, int prec);
/* s as a JSON string: quoted, a quote, a backslash and every control byte
 * (and DEL) escaped, valid UTF-8 as it is, and each byte that is no UTF-8
 * character \ufffd (the replacement character): always valid JSON */
void lb_json_string(struct lbuf *l, const char *s);
/* s as Octave/MATLAB text: in a % comment (quoted 0) or a single-quoted
 * string (quoted 1: a quote doubled); a control byte (a CR would end the
 * comment and start code) or a byte of no UTF-8 character written as
 * U+FFFD in UTF-8 */
void lb_octave_text(struct lbuf *l, const char *s, int quoted);
/* a JSON object's key, quoted and escaped, with its separators: ", \"key\": "
 * (no comma before the first) */
void lb_json_key(struct lbuf *l, int not_first, const char *key);
void lb_flush(struct lbuf *l);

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
