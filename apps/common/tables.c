/* Tables, line buffers and the number and string writers; see tables.h. */
#include "tables.h"
#include "numfmt.h"
#include "writeerr.h"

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

/* tables ---------------------------------------------------------------- */

struct table {
    int ncol, nrow, cap;
    char **names;
    int *is_text;
    double *num;   /* nrow x ncol */
    char **text;   /* nrow x ncol, NULL for number cells */
};

struct table *table_new(int ncol, const char *const *names, const int *is_text)
{
    struct table *t = calloc(1, sizeof *t);
    t->ncol = ncol;
    t->names = calloc((size_t)ncol, sizeof(char *));
    t->is_text = calloc((size_t)ncol, sizeof(int));
    for (int i = 0; i < ncol; i++) {
        t->names[i] = strdup(names[i]);
        t->is_text[i] = is_text ? is_text[i] : 0;
    }
    return t;
}

void table_free(struct table *t)
{
    if (!t)
        return;
    for (int i = 0; i < t->ncol; i++)
        free(t->names[i]);
    for (long i = 0; i < (long)t->nrow * t->ncol; i++)
        free(t->text[i]);
    free(t->names);
    free(t->is_text);
    free(t->num);
    free(t->text);
    free(t);
}

void table_row(struct table *t, const double *values, const char *const *texts)
{
    if (t->nrow == t->cap) {
        t->cap = t->cap ? 2 * t->cap : 64;
        t->num = realloc(t->num, sizeof(double) * (size_t)t->cap * (size_t)t->ncol);
        t->text = realloc(t->text, sizeof(char *) * (size_t)t->cap * (size_t)t->ncol);
        if (!t->num || !t->text) {
            fprintf(stderr, "out of memory\n");
            exit(2);
        }
    }
    const long base = (long)t->nrow * t->ncol;
    for (int i = 0; i < t->ncol; i++) {
        t->num[base + i] = values ? values[i] : 0.0;
        t->text[base + i] = t->is_text[i] && texts && texts[i] ? strdup(texts[i]) : NULL;
    }
    t->nrow++;
}

int table_rows(const struct table *t) { return t->nrow; }

void cli_json_string(FILE *out, const char *s)
{
    struct lbuf l;
    lb_init(&l, out);
    lb_json_string(&l, s);
    lb_flush(&l);
}


void cli_json_number(FILE *out, double v)
{
    struct lbuf l;
    lb_init(&l, out);
    lb_json_number(&l, v);
    lb_flush(&l);
}

void lb_init(struct lbuf *l, FILE *out)
{
    l->out = out;
    l->n = 0;
}

/* n bytes of b to out, a failure's errno recorded for out */
static void lb_write(FILE *out, const char *b, size_t n)
{
    if (n && fwrite(b, 1, n, out) != n)
        cli_note_write_error(out, errno);
}

void lb_put_slow(struct lbuf *l, const char *s, size_t len)
{
    lb_write(l->out, l->b, l->n);
    l->n = 0;
    if (len > sizeof l->b) {
        lb_write(l->out, s, len);
        return;
    }
    memcpy(l->b, s, len);
    l->n = len;
}

void lb_flush(struct lbuf *l)
{
    lb_write(l->out, l->b, l->n);
    l->n = 0;
}


/* The length of the valid UTF-8 sequence at s (1 to 4 bytes: no overlong
 * form, no surrogate, nothing above U+10FFFF), 0 if it is not one. */
static int utf8_len(const unsigned char *s)
{
    const unsigned c = s[0];
    if (c < 0x80)
        return 1;
    int n;
    unsigned lo = 0x80, hi = 0xBF; /* the second byte's range */
    if (c >= 0xC2 && c <= 0xDF)
        n = 2;
    else if (c >= 0xE0 && c <= 0xEF) {
        n = 3;
        lo = c == 0xE0 ? 0xA0 : 0x80;
        hi = c == 0xED ? 0x9F : 0xBF;
    } else if (c >= 0xF0 && c <= 0xF4) {
        n = 4;
        lo = c == 0xF0 ? 0x90 : 0x80;
        hi = c == 0xF4 ? 0x8F : 0xBF;
    } else {
        return 0;
    }
    if (s[1] < lo || s[1] > hi)
        return 0;
    for (int k = 2; k < n; k++)
        if (s[k] < 0x80 || s[k] > 0xBF)
            return 0;
    return n;
}

void lb_json_string(struct lbuf *l, const char *s)
{
    lb_put(l, "\"", 1);
    for (;;) {
        /* a run that needs no escape at once (a JSON table's keys, once a
         * row): printable ASCII but the quote and the backslash */
        const char *p = s;
        while (*p && *p != '"' && *p != '\\' && (unsigned char)*p >= 0x20
               && (unsigned char)*p < 0x7f)
            p++;
        lb_put(l, s, (size_t)(p - s));
        if (!*p)
            break;
        const unsigned char c = (unsigned char)*p;
        int len = 1;
        char e[8];
        if (c == '"' || c == '\\') {
            e[0] = '\\';
            e[1] = (char)c;
            lb_put(l, e, 2);
        } else if (c < 0x20 || c == 0x7f) { /* a control byte, escaped */
            lb_put(l, e, (size_t)snprintf(e, sizeof e, "\\u%04x", (unsigned)c));
        } else if ((len = utf8_len((const unsigned char *)p)) > 0) {
            lb_put(l, p, (size_t)len); /* UTF-8 as it is */
        } else { /* a byte of no UTF-8 character: the replacement character */
            lb_put(l, "\\ufffd", 6);
            len = 1;
        }
        s = p + len;
    }
    lb_put(l, "\"", 1);
}

void lb_octave_text(struct lbuf *l, const char *s, int quoted)
{
    for (;;) {
        const char *p = s;
        while (*p && !(quoted && *p == '\'') && (unsigned char)*p >= 0x20
               && (unsigned char)*p < 0x7f)
            p++;
        lb_put(l, s, (size_t)(p - s));
        if (!*p)
            break;
        const unsigned char c = (unsigned char)*p;
        int len = 1;
        if (c == '\'')
            lb_put(l, "''", 2); /* doubled in a single-quoted string */
        else if (c >= 0x80 && (len = utf8_len((const unsigned char *)p)) > 0)
            lb_put(l, p, (size_t)len);
        else { /* a control byte (a CR would end a comment), no UTF-8: U+FFFD */
            lb_put(l, "\xef\xbf\xbd", 3);
            len = 1;
        }
        s = p + len;
    }
}

static void lb_spaces(struct lbuf *l, int k)
{
    static const char sp[32] = "                                ";
    for (; k > 0; k -= 32)
        lb_put(l, sp, (size_t)(k < 32 ? k : 32));
}

/* s as a CSV field: quoted, its quotes doubled, where it holds a comma, a
 * quote or a line break */
static void csv_text(struct lbuf *l, const char *s)
{
    if (strpbrk(s, ",\"\n")) {
        lb_put(l, "\"", 1);
        for (const char *q; (q = strchr(s, '"')) != NULL; s = q + 1) {
            lb_put(l, s, (size_t)(q - s + 1)); /* through the quote */
            lb_put(l, "\"", 1);                /* doubled */
        }
        lb_str(l, s);
        lb_put(l, "\"", 1);
    } else {
        lb_str(l, s);
    }
}

/* cli_number17's and cli_g's text into b (NUMFMT_MAX bytes), its length */
static int number17_text(char *b, double v)
{
    if (v == 0.0) {
        b[0] = '0';
        b[1] = '\0';
        return 1;
    }
    return numfmt_g(b, v, 17);
}

static int g_text(char *b, double v, int prec)
{
    if (isfinite(v))
        return numfmt_g(b, v, prec);
    return snprintf(b, NUMFMT_MAX, "%.*g", prec, v); /* inf, -inf, nan, -nan */
}

void cli_number17(FILE *out, double v)
{
    char b[NUMFMT_MAX];
    fwrite(b, 1, (size_t)number17_text(b, v), out);
}

void cli_g(FILE *out, double v, int prec)
{
    char b[NUMFMT_MAX];
    fwrite(b, 1, (size_t)g_text(b, v, prec), out);
}

void lb_number17(struct lbuf *l, double v)
{
    char b[NUMFMT_MAX];
    lb_put(l, b, (size_t)number17_text(b, v));
}

void lb_g(struct lbuf *l, double v, int prec)
{
    char b[NUMFMT_MAX];
    lb_put(l, b, (size_t)g_text(b, v, prec));
}

/* A CSV number into b (NUMFMT_MAX bytes), its length: the shortest exact
 * form, Inf or -Inf (a period of a real root), NaN (a blank: NaN for
 * pandas and Octave alike) */
int cli_csv_cell(char *b, double v)
{
    if (isfinite(v))
        return numfmt_exact(b, v);
    const char *s = isinf(v) ? (v > 0 ? "Inf" : "-Inf") : "NaN";
    const size_t n = strlen(s);
    memcpy(b, s, n + 1);
    return (int)n;
}

void cli_csv_number(FILE *out, double v)
{
    char b[NUMFMT_MAX];
    fwrite(b, 1, (size_t)cli_csv_cell(b, v), out);
}

void lb_csv_number(struct lbuf *l, double v)
{
    char b[NUMFMT_MAX];
    lb_put(l, b, (size_t)cli_csv_cell(b, v));
}

void lb_printf(struct lbuf *l, const char *fmt, ...)
{
    char t[1024];
    va_list ap;
    va_start(ap, fmt);
    const int n = vsnprintf(t, sizeof t, fmt, ap);
    va_end(ap);
    if (n < 0)
        return;
    if ((size_t)n < sizeof t) {
        lb_put(l, t, (size_t)n);
        return;
    }
    lb_flush(l); /* longer than the buffer here: printf's own */
    va_start(ap, fmt);
    vfprintf(l->out, fmt, ap);
    va_end(ap);
}

/* A JSON number: the shortest exact form, null for NaN or an infinity */
void lb_json_number(struct lbuf *l, double v)
{
    if (isfinite(v)) {
        char b[NUMFMT_MAX];
        lb_put(l, b, (size_t)numfmt_exact(b, v));
    } else {
        lb_put(l, "null", 4);
    }
}

void lb_json_key(struct lbuf *l, int not_first, const char *key)
{
    if (not_first)
        lb_put(l, ", ", 2);
    lb_json_string(l, key);
    lb_put(l, ": ", 2);
}

/* A number for the aligned table: 6 significant digits, "-" for a blank. */
static int fmt_cell(char *cell, size_t n, double v)
{
    if (isinf(v))
        return snprintf(cell, n, v > 0 ? "inf" : "-inf");
    if (!isfinite(v))
        return snprintf(cell, n, "-");
    if (n >= NUMFMT_MAX)
        return numfmt_g(cell, v + 0.0, 6);
    return snprintf(cell, n, "%.6g", v + 0.0);
}

/* A cell: two spaces before all but the first (col 0), s right-aligned in
 * w columns, left-aligned in -w (printf's "%*s") */
static void padded(struct lbuf *l, int col, int w, const char *s)
{
    if (col)
        lb_put(l, "  ", 2);
    const int len = (int)strlen(s), pad = (w < 0 ? -w : w) - len;
    if (w > 0)
        lb_spaces(l, pad);
    lb_put(l, s, (size_t)len);
    if (w < 0)
        lb_spaces(l, pad);
}

void table_print(const struct table *t, enum cli_format f, FILE *out)
{
    const int nc = t->ncol;
    if (f == FMT_CSV) {
        struct lbuf l;
        lb_init(&l, out);
        for (int i = 0; i < nc; i++) {
            if (i)
                lb_put(&l, ",", 1);
            lb_str(&l, t->names[i]);
        }
        lb_put(&l, "\n", 1);
        for (int r = 0; r < t->nrow; r++) {
            for (int i = 0; i < nc; i++) {
                const long k = (long)r * nc + i;
                if (i)
                    lb_put(&l, ",", 1);
                if (t->is_text[i]) {
                    csv_text(&l, t->text[k] ? t->text[k] : "");
                } else {
                    char b[NUMFMT_MAX];
                    lb_put(&l, b, (size_t)cli_csv_cell(b, t->num[k]));
                }
            }
            lb_put(&l, "\n", 1);
        }
        lb_flush(&l);
    } else if (f == FMT_JSON) {
        struct lbuf l;
        lb_init(&l, out);
        lb_str(&l, "[\n");
        for (int r = 0; r < t->nrow; r++) {
            lb_str(&l, "  {");
            for (int i = 0; i < nc; i++) {
                const long k = (long)r * nc + i;
                lb_json_key(&l, i, t->names[i]);
                if (t->is_text[i])
                    lb_json_string(&l, t->text[k] ? t->text[k] : "");
                else
                    lb_json_number(&l, t->num[k]);
            }
            lb_str(&l, r + 1 < t->nrow ? "},\n" : "}\n");
        }
        lb_str(&l, "]\n");
        lb_flush(&l);
    } else {
        /* aligned: numbers %.6g, each column as wide as its widest cell */
        int *w = calloc((size_t)nc, sizeof(int));
        char cell[64];
        for (int i = 0; i < nc; i++)
            w[i] = (int)strlen(t->names[i]);
        for (int r = 0; r < t->nrow; r++)
            for (int i = 0; i < nc; i++) {
                const long k = (long)r * nc + i;
                int l;
                if (t->is_text[i])
                    l = (int)strlen(t->text[k] ? t->text[k] : "");
                else
                    l = fmt_cell(cell, sizeof cell, t->num[k]);
                if (l > w[i])
                    w[i] = l;
            }
        struct lbuf l;
        lb_init(&l, out);
        for (int i = 0; i < nc; i++)
            padded(&l, i, t->is_text[i] ? -w[i] : w[i], t->names[i]);
        lb_put(&l, "\n", 1);
        for (int r = 0; r < t->nrow; r++) {
            for (int i = 0; i < nc; i++) {
                const long k = (long)r * nc + i;
                if (t->is_text[i]) {
                    padded(&l, i, -w[i], t->text[k] ? t->text[k] : "");
                } else {
                    fmt_cell(cell, sizeof cell, t->num[k]);
                    padded(&l, i, w[i], cell);
                }
            }
            lb_put(&l, "\n", 1);
        }
        lb_flush(&l);
        free(w);
    }
}

/* streamed tables ------------------------------------------------------- */

struct tstream {
    const struct table *t; /* the columns (its rows unused) */
    enum cli_format f;
    FILE *out;
    long rows;             /* rows written (or there before, for JSON's commas) */
    FILE *spool;           /* the aligned table's cells until the end */
    int *w;
};

struct tstream *tstream_open(const struct table *t, enum cli_format f, FILE *out, int header,
                             long rows_before)
{
    struct tstream *s = calloc(1, sizeof *s);
    if (!s)
        return NULL;
    s->t = t;
    s->f = f;
    s->out = out;
    s->rows = rows_before;
    if (f == FMT_TABLE) {
        /* the widths need every row: the cells wait in a file of their
         * own, removed at once (in $TMPDIR, else /tmp) */
        const char *dir = getenv("TMPDIR");
        char path[4200];
        snprintf(path, sizeof path, "%s/jetpack-table.XXXXXX", dir && dir[0] ? dir : "/tmp");
        const int fd = mkstemp(path);
        if (fd >= 0)
            unlink(path);
        s->spool = fd >= 0 ? fdopen(fd, "w+") : NULL;
        s->w = calloc((size_t)t->ncol, sizeof(int));
        if (!s->spool || !s->w) {
            fprintf(stderr, "cannot make a temporary file for the table in %s: %s\n",
                    dir && dir[0] ? dir : "/tmp", strerror(errno));
            exit(2);
        }
        for (int i = 0; i < t->ncol; i++)
            s->w[i] = (int)strlen(t->names[i]);
        return s;
    }
    struct lbuf l;
    lb_init(&l, out);
    if (f == FMT_CSV && header) {
        for (int i = 0; i < t->ncol; i++) {
            if (i)
                lb_put(&l, ",", 1);
            lb_str(&l, t->names[i]);
        }
        lb_put(&l, "\n", 1);
    } else if (f == FMT_JSON && header) {
        lb_str(&l, "[\n");
    }
    lb_flush(&l);
    return s;
}

void tstream_row(struct tstream *s, const double *values, const char *const *texts)
{
    const struct table *t = s->t;
    const int nc = t->ncol;
    if (s->f == FMT_TABLE) {
        char cell[64];
        for (int i = 0; i < nc; i++) {
            const char *c = cell;
            int len;
            if (t->is_text[i]) {
                c = texts && texts[i] ? texts[i] : "";
                len = (int)strlen(c);
            } else {
                len = fmt_cell(cell, sizeof cell, values[i]);
            }
            if (len > s->w[i])
                s->w[i] = len;
            fwrite(c, 1, (size_t)len + 1, s->spool);
        }
        s->rows++;
        return;
    }
    struct lbuf l;
    lb_init(&l, s->out);
    if (s->f == FMT_CSV) {
        for (int i = 0; i < nc; i++) {
            if (i)
                lb_put(&l, ",", 1);
            if (t->is_text[i]) {
                csv_text(&l, texts && texts[i] ? texts[i] : "");
            } else {
                char b[NUMFMT_MAX];
                lb_put(&l, b, (size_t)cli_csv_cell(b, values[i]));
            }
        }
        lb_put(&l, "\n", 1);
    } else {
        /* table_print's rows: "  {...}" with ",\n" before all but the first */
        lb_str(&l, s->rows ? ",\n  {" : "  {");
        for (int i = 0; i < nc; i++) {
            lb_json_key(&l, i, t->names[i]);
            if (t->is_text[i])
                lb_json_string(&l, texts && texts[i] ? texts[i] : "");
            else
                lb_json_number(&l, values[i]);
        }
        lb_str(&l, "}");
    }
    lb_flush(&l);
    s->rows++;
}

long tstream_rows(const struct tstream *s) { return s->rows; }

void tstream_close(struct tstream *s, int finish)
{
    if (!s)
        return;
    const struct table *t = s->t;
    if (finish && s->f == FMT_JSON) {
        struct lbuf l;
        lb_init(&l, s->out);
        lb_str(&l, s->rows ? "\n]\n" : "]\n");
        lb_flush(&l);
    } else if (finish && s->f == FMT_TABLE) {
        struct lbuf l;
        lb_init(&l, s->out);
        for (int i = 0; i < t->ncol; i++)
            padded(&l, i, t->is_text[i] ? -s->w[i] : s->w[i], t->names[i]);
        lb_put(&l, "\n", 1);
        if (fflush(s->spool) != 0 || fseek(s->spool, 0, SEEK_SET) != 0) {
            fprintf(stderr, "the table's temporary file: %s\n", strerror(errno));
            exit(2);
        }
        char *cell = NULL;
        size_t cap = 0;
        for (long r = 0; r < s->rows; r++) {
            for (int i = 0; i < t->ncol; i++) {
                if (getdelim(&cell, &cap, '\0', s->spool) < 0) {
                    fprintf(stderr, "the table's temporary file: %s\n",
                            ferror(s->spool) ? strerror(errno) : "cut short");
                    exit(2);
                }
                padded(&l, i, t->is_text[i] ? -s->w[i] : s->w[i], cell);
            }
            lb_put(&l, "\n", 1);
        }
        lb_flush(&l);
        free(cell);
    }
    if (s->spool)
        fclose(s->spool);
    free(s->w);
    free(s);
}
