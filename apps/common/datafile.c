/* The data files' line reader and CSV reader; see datafile.h. */
#include "datafile.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include <csv.h>

#include "args.h"

int df_init(struct df_reader *r, FILE *fp, const char *name, char *err, size_t errlen)
{
    memset(r, 0, sizeof *r);
    r->fp = fp;
    r->name = name;
    /* the line, a '\r' before its '\n', and the terminating NUL */
    r->line = malloc(DF_LINE_MAX + 2);
    if (!r->line) {
        snprintf(err, errlen, "%s: out of memory", name);
        return -1;
    }
    r->line[0] = '\0';
    return 0;
}

int df_next(struct df_reader *r, char *err, size_t errlen)
{
    FILE *fp = r->fp;
    char *b = r->line;
    size_t n = 0;
    int ch = EOF, got = 0;
    if (r->lineno >= DF_LINES_MAX && (ch = getc(fp)) != EOF) {
        snprintf(err, errlen, "%s:%ld: more than %d lines (the most a data file may have)",
                 r->name, r->lineno + 1, DF_LINES_MAX);
        return -1;
    }
    if (ch != EOF)
        ungetc(ch, fp);
    flockfile(fp);
    while ((ch = getc_unlocked(fp)) != EOF) {
        got = 1;
        if (ch == '\n')
            break;
        if (ch == '\0') {
            funlockfile(fp);
            snprintf(err, errlen, "%s:%ld: the line contains a NUL byte (expected text)", r->name,
                     r->lineno + 1);
            return -1;
        }
        /* DF_LINE_MAX bytes, and a '\r' that may end them */
        if (n > DF_LINE_MAX || (n == DF_LINE_MAX && ch != '\r')) {
            funlockfile(fp);
            snprintf(err, errlen, "%s:%ld: the line is longer than %d bytes (expected at most %d)",
                     r->name, r->lineno + 1, DF_LINE_MAX, DF_LINE_MAX);
            return -1;
        }
        b[n++] = (char)ch;
    }
    const int failed = ch == EOF && ferror(fp);
    const int e = errno;
    funlockfile(fp);
    if (failed) {
        snprintf(err, errlen, "%s:%ld: read error: %s", r->name, r->lineno + 1, strerror(e));
        return -1;
    }
    if (!got)
        return 0;
    r->lineno++;
    if (n > 0 && b[n - 1] == '\r')
        n--;
    b[n] = '\0';
    if (r->lineno == 1 && n >= 3 && (unsigned char)b[0] == 0xEF && (unsigned char)b[1] == 0xBB
        && (unsigned char)b[2] == 0xBF) {
        memmove(b, b + 3, n - 2); /* a UTF-8 byte-order mark */
        n -= 3;
    }
    r->len = n;
    return 1;
}

void df_free(struct df_reader *r)
{
    free(r->line);
    r->line = NULL;
}

/* CSV ------------------------------------------------------------------ */

/* no space is trimmed, and no character ends a row: the line is the row */
static int csv_none(unsigned char ch)
{
    (void)ch;
    return 0;
}

static void csv_field(void *s, size_t len, void *data)
{
    struct df_csv *t = data;
    if (t->nf == t->cap) {
        t->over = 1;
        return;
    }
    char *w = t->buf + t->used;
    if (len)
        memcpy(w, s, len);
    w[len] = '\0';
    t->used += len + 1;
    t->f[t->nf++] = w;
}

int df_csv_init(struct df_csv *t, FILE *fp, const char *name, int cap, char *err, size_t errlen)
{
    memset(t, 0, sizeof *t);
    struct csv_parser *p = malloc(sizeof *p);
    t->cap = cap;
    t->f = malloc(sizeof *t->f * (size_t)(cap > 0 ? cap : 1));
    t->buf = malloc(DF_LINE_MAX + 2); /* a line's fields and their NULs */
    if (!p || !t->f || !t->buf || csv_init(p, CSV_STRICT | CSV_STRICT_FINI) != 0
        || df_init(&t->rd, fp, name, err, errlen) != 0) {
        snprintf(err, errlen, "%s: out of memory", name);
        free(p);
        free(t->f);
        free(t->buf);
        df_free(&t->rd);
        memset(t, 0, sizeof *t);
        return -1;
    }
    csv_set_space_func(p, csv_none);
    csv_set_term_func(p, csv_none);
    t->parser = p;
    return 0;
}

int df_csv_open(struct df_csv *t, const char *path, const char *opt, int cap, char *err,
                size_t errlen)
{
    memset(t, 0, sizeof *t);
    FILE *fp = fopen(path, "r");
    if (!fp) {
        snprintf(err, errlen, "%s %s: %s", opt, path, strerror(errno));
        return -1;
    }
    if (df_csv_init(t, fp, path, cap, err, errlen) != 0) {
        fclose(fp);
        return -1;
    }
    return 0;
}

int df_csv_next(struct df_csv *t, char *err, size_t errlen)
{
    struct csv_parser *p = t->parser;
    struct df_reader *rd = &t->rd;
    int got;
    while ((got = df_next(rd, err, errlen)) > 0)
        if (rd->line[0] && rd->line[0] != '#')
            break;
    if (got <= 0)
        return got;
    t->nf = 0;
    t->used = 0;
    t->over = 0;
    const int parsed = csv_parse(p, rd->line, rd->len, csv_field, NULL, t) == rd->len;
    const int closed = parsed && csv_fini(p, csv_field, NULL, t) == 0;
    if (!closed) {
        if (parsed) /* at the end of the line, inside quotes */
            snprintf(err, errlen, "%s:%ld: field %d: its quote is not closed on the line "
                     "(expected \"...\", a quote inside doubled)", rd->name, rd->lineno,
                     t->nf + 1);
        else
            snprintf(err, errlen, "%s:%ld: field %d: a quote out of place (expected a field "
                     "in quotes, \"...\", a quote inside doubled, or one without quotes)",
                     rd->name, rd->lineno, t->nf + 1);
        csv_free(p); /* and ready for the next line, whatever state it was left in */
        csv_init(p, CSV_STRICT | CSV_STRICT_FINI);
        csv_set_space_func(p, csv_none);
        csv_set_term_func(p, csv_none);
        return -1;
    }
    if (t->over) {
        snprintf(err, errlen, "%s:%ld: more than %d fields (expected at most %d columns)",
                 rd->name, rd->lineno, t->cap, t->cap);
        return -1;
    }
    if (t->nhead) {
        if (t->nf != t->nhead) {
            snprintf(err, errlen, "%s:%ld: %d fields, the header has %d", rd->name, rd->lineno,
                     t->nf, t->nhead);
            return -1;
        }
        return 1;
    }
    for (int k = 0; k < t->nf; k++)
        for (int j = k + 1; j < t->nf; j++)
            if (!strcmp(t->f[k], t->f[j])) {
                snprintf(err, errlen, "%s:%ld: columns %d and %d are both named '%s' (expected "
                         "each column once)", rd->name, rd->lineno, k + 1, j + 1, t->f[k]);
                return -1;
            }
    /* the names, kept: the next line's fields take the storage */
    t->head = malloc(sizeof *t->head * (size_t)(t->nf ? t->nf : 1));
    t->headbuf = malloc(t->used ? t->used : 1);
    if (!t->head || !t->headbuf) {
        snprintf(err, errlen, "%s:%ld: out of memory", rd->name, rd->lineno);
        return -1;
    }
    memcpy(t->headbuf, t->buf, t->used);
    for (int k = 0; k < t->nf; k++)
        t->head[k] = t->headbuf + (t->f[k] - t->buf);
    t->nhead = t->nf;
    return 2;
}

void df_csv_close(struct df_csv *t)
{
    if (t->parser) {
        csv_free(t->parser);
        free(t->parser);
    }
    if (t->rd.fp)
        fclose(t->rd.fp);
    df_free(&t->rd);
    free(t->f);
    free(t->buf);
    free(t->head);
    free(t->headbuf);
    memset(t, 0, sizeof *t);
}

int df_number(const struct df_csv *t, const char *col, const char *text, double lo, double hi,
              const char *what, double *v, char *err, size_t errlen)
{
    char *e;
    const int st = cli_strtod(text, &e, v);
    if (st != 0 && e != text && !*e) /* a decimal number that overflows a double */
        what = NULL;
    else if (st != 0 || *e) {
        snprintf(err, errlen, "%s:%ld: %s is '%s': expected a number%s", t->rd.name,
                 t->rd.lineno, col, text, what);
        return -1;
    }
    if (what == NULL || !(*v >= lo && *v <= hi)) {
        snprintf(err, errlen, "%s:%ld: %s is '%s': expected a number from %g to %g", t->rd.name,
                 t->rd.lineno, col, text, lo, hi);
        return -1;
    }
    return 0;
}
