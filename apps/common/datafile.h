/* The line rules of the apps' data inputs, in one place: jp-fit's trim
 * and flight data, jp-sim's command files and jp-eval's points on stdin
 * are read a line at a time by df_next, in bounded memory and time.
 *
 * A line is at most DF_LINE_MAX bytes, its end of line ("\n" or "\r\n")
 * not counted; a longer one, or one holding a NUL byte, is an error naming
 * the input and the line, found after at most DF_LINE_MAX + 2 bytes of it
 * (so /dev/zero or an endless line fails at once, not when memory runs
 * out); at most DF_LINES_MAX lines.  A UTF-8 byte-order mark at the start of the first line is
 * dropped, as the aircraft reader drops it. */
#ifndef JETPACK_APPS_DATAFILE_H
#define JETPACK_APPS_DATAFILE_H

#include <stddef.h>
#include <stdio.h>

/* 64 KiB: a jp-sim history of the widest layout (the quad's, 38 columns)
 * has lines of under 600 bytes, a header of under 400 */
#define DF_LINE_MAX 65536
/* and at most DF_LINES_MAX lines (5.6 hours of a history at 100 Hz):
 * an endless stream of valid rows fails there, not when memory runs out */
#define DF_LINES_MAX 2000000

struct df_reader {
    FILE *fp;
    const char *name; /* for messages: the path, or "stdin" */
    long lineno;      /* the line df_next returned last (1-based) */
    char *line;       /* that line, NUL-terminated, without its end of line */
    size_t len;       /* its length in bytes */
};

/* Starts reading fp (named name in messages: it must outlive r); 0, or
 * -1 with the reason in err (out of memory). */
int df_init(struct df_reader *r, FILE *fp, const char *name, char *err, size_t errlen);

/* The next line in r->line: 1; 0 at the end of the input; -1 with one line
 * in err, "NAME:LINE: ..." (a NUL byte, a line longer than DF_LINE_MAX, a
 * line beyond DF_LINES_MAX, a read error). */
int df_next(struct df_reader *r, char *err, size_t errlen);

void df_free(struct df_reader *r);

#endif
