/* The rules of the apps' data inputs, in one place: jp-fit's trim
 * and flight data, jp-sim's command files and jp-eval's points on stdin
 * are read a line at a time by df_next, in bounded memory and time.
 *
 * A line is at most DF_LINE_MAX bytes, its end of line ("\n" or "\r\n")
 * not counted; a longer one, or one holding a NUL byte, is an error naming
 * the input and the line, found after at most DF_LINE_MAX + 2 bytes of it
 * (so /dev/zero or an endless line fails at once, not when memory runs
 * out); at most DF_LINES_MAX lines.  A UTF-8 byte-order mark at the start
 * of the first line is dropped, as the aircraft reader drops it.
 *
 * A CSV data file (df_csv_*: jp-fit's trims and flights) is read through
 * those lines, each line's fields split by libcsv (Debian's libcsv-dev)
 * in its strict mode: a field in quotes may hold commas and doubled
 * quotes ('"a,""b"""' is the field 'a,"b"'); a quote elsewhere in a field,
 * or one not closed on its line, is an error at file:line (a quoted field
 * does not span lines: the line is the unit of the rules above).  Fields
 * are kept as written: no space trimmed, a lone '\r' inside a line a
 * character of its field.  Empty lines and lines starting with '#' are
 * skipped; the first other line is the header, its names each once; every
 * later line has as many fields as the header.
 *
 * jp-sim's command files (simcmd.c) keep their own field rules on these
 * lines (names and numbers trimmed of spaces, no quotes): doc/architecture.md. */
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

struct df_csv {
    struct df_reader rd; /* rd.line: the current line as read (not cut) */
    int cap;             /* the most fields a line may have */
    int nf;              /* the current line's fields */
    char **f;            /* f[0..nf), each NUL-terminated */
    int nhead;           /* the header's fields (0 before it is read) */
    char **head;         /* the header's names, kept to the end */
    /* private: libcsv's parser and the fields' storage */
    void *parser;
    char *buf, *headbuf;
    size_t used;
    int over;
};

/* Opens path (named so in messages: it must outlive t) for reading as CSV,
 * at most cap fields a line: 0, or -1 with "OPT PATH: why" in err (opt the
 * option that names the file, e.g. "--trim-data"); after 0, t is closed
 * with df_csv_close. */
int df_csv_open(struct df_csv *t, const char *path, const char *opt, int cap, char *err,
                size_t errlen);

/* The next line's fields in t->f, t->nf (t->rd.lineno its line): 2 for the
 * header (t->head, t->nhead set), 1 for a row; 0 at the end; -1 with
 * "NAME:LINE: ..." in err: the line rules (df_next), a quote out of place,
 * "more than CAP fields (expected at most CAP columns)", "columns I and J
 * are both named 'X' (expected each column once)" (the header), "N fields,
 * the header has M" (a row). */
int df_csv_next(struct df_csv *t, char *err, size_t errlen);

/* The same on an open stream fp, named name in messages (out of memory:
 * "NAME: out of memory"); df_csv_close closes fp. */
int df_csv_init(struct df_csv *t, FILE *fp, const char *name, int cap, char *err, size_t errlen);

/* Closes the file and frees t. */
void df_csv_close(struct df_csv *t);

/* The number text, of column col in t's current line: 0 with *v finite
 * and within [lo, hi]; -1 with "NAME:LINE: COL is 'TEXT': expected a
 * number" and what after it (not a number; what "" or more words), or
 * "...: expected a number from LO to HI" (beyond them, or overflowing). */
int df_number(const struct df_csv *t, const char *col, const char *text, double lo, double hi,
              const char *what, double *v, char *err, size_t errlen);

#endif
