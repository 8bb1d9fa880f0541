/* The data files' line reader; see datafile.h. */
#include "datafile.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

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
