/* The data files' reader (apps/common/datafile.h) against what its header
 * promises: the line rules (CRLF, a byte-order mark, an endless line, a NUL
 * byte, the line limit, the line count limit, empty input) and the CSV of
 * df_csv_* through libcsv (the header and its names once, quoted fields
 * with commas and doubled quotes, fields kept as written, a quote out of
 * place, the field count, comment and empty lines), and df_number's
 * numbers and ranges.  Every input is in memory (fmemopen) or /dev/zero. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "datafile.h"

static int fails;

#define CHECK(cond, ...)                                  \
    do {                                                  \
        if (!(cond)) {                                    \
            fprintf(stderr, "FAIL %s:%d: ", __FILE__, __LINE__); \
            fprintf(stderr, __VA_ARGS__);                 \
            fputc('\n', stderr);                          \
            fails++;                                      \
        }                                                 \
    } while (0)

/* a CSV reader on text (len bytes) */
static FILE *mem(const char *text, size_t len)
{
    FILE *fp = fmemopen((void *)text, len, "r");
    if (!fp) {
        perror("fmemopen");
        exit(1);
    }
    return fp;
}

/* reads text as CSV; returns the first error (or "") and the rows' fields
 * joined as "a|b;c|d;" into out (the header first) */
static void run(const char *text, size_t len, int cap, char *out, size_t n, char *err, size_t en)
{
    struct df_csv t;
    err[0] = '\0';
    out[0] = '\0';
    if (df_csv_init(&t, mem(text, len), "d.csv", cap, err, en) != 0)
        return;
    int got;
    size_t used = 0;
    while ((got = df_csv_next(&t, err, en)) > 0) {
        for (int k = 0; k < t.nf && used < n; k++)
            used += (size_t)snprintf(out + used, n - used, "%s%s", k ? "|" : "", t.f[k]);
        if (used < n)
            used += (size_t)snprintf(out + used, n - used, "%s", got == 2 ? ";H;" : ";");
    }
    if (got == 0)
        err[0] = '\0';
    df_csv_close(&t);
}

static void expect(const char *what, const char *text, int cap, const char *rows, const char *err)
{
    char out[4096], e[512];
    run(text, strlen(text), cap, out, sizeof out, e, sizeof e);
    CHECK(!strcmp(out, rows), "%s: fields '%s', expected '%s'", what, out, rows);
    CHECK(!strcmp(e, err), "%s: error '%s', expected '%s'", what, e, err);
}

int main(void)
{
    /* the header and rows; CRLF; a byte-order mark; comments and empty lines */
    expect("plain", "a,b\n1,2\n3,4\n", 8, "a|b;H;1|2;3|4;", "");
    expect("CRLF", "a,b\r\n1,2\r\n", 8, "a|b;H;1|2;", "");
    expect("BOM", "\xEF\xBB\xBF" "a,b\n1,2\n", 8, "a|b;H;1|2;", "");
    expect("BOM only at the start", "a,b\n\xEF\xBB\xBF" "1,2\n", 8, "a|b;H;\xEF\xBB\xBF" "1|2;", "");
    expect("comments", "# made by hand\n\na,b\n\n# a note\n1,2\n", 8, "a|b;H;1|2;", "");
    expect("no final newline", "a,b\n1,2", 8, "a|b;H;1|2;", "");
    expect("empty", "", 8, "", "");
    expect("header only", "a,b\n", 8, "a|b;H;", "");
    /* quoted fields: commas and doubled quotes inside; fields as written */
    expect("quoted", "\"a,b\",\"c\"\"d\"\n\"1\",2\n", 8, "a,b|c\"d;H;1|2;", "");
    expect("empty fields", "a,b,c\n,,\n\"\",x,\n", 8, "a|b|c;H;||;|x|;", "");
    expect("spaces kept", "a , b\n 1,2 \n", 8, "a | b;H; 1|2 ;", "");
    expect("a lone CR inside", "a,b\n1\r2,3\n", 8, "a|b;H;1\r2|3;", "");
    expect("quote inside a field", "a,b\nx\"y,2\n", 8, "a|b;H;",
           "d.csv:2: field 1: a quote out of place (expected a field in quotes, \"...\", a "
           "quote inside doubled, or one without quotes)");
    expect("text after a closing quote", "a,b\n1,\"2\"x\n", 8, "a|b;H;",
           "d.csv:2: field 2: a quote out of place (expected a field in quotes, \"...\", a "
           "quote inside doubled, or one without quotes)");
    expect("a quote not closed", "a,b\n1,\"2\n3\"\n", 8, "a|b;H;",
           "d.csv:2: field 2: its quote is not closed on the line (expected \"...\", a quote "
           "inside doubled)");
    /* the header's names once, the field counts, cap */
    expect("twin names", "a,b,a\n1,2,3\n", 8, "",
           "d.csv:1: columns 1 and 3 are both named 'a' (expected each column once)");
    expect("twin quoted names", "x,\"a\",a\n", 8, "",
           "d.csv:1: columns 2 and 3 are both named 'a' (expected each column once)");
    expect("a row too short", "a,b\n1,2\n3\n", 8, "a|b;H;1|2;", "d.csv:3: 1 fields, the header has 2");
    expect("a row too long", "a,b\n1,2,3\n", 8, "a|b;H;", "d.csv:2: 3 fields, the header has 2");
    expect("cap fields", "a,b,c\n1,2,3\n", 3, "a|b|c;H;1|2|3;", "");
    expect("over cap", "a,b,c,d\n", 3, "", "d.csv:1: more than 3 fields (expected at most 3 columns)");
    expect("over cap in a row", "a,b\n1,2,3,4\n", 2, "a|b;H;",
           "d.csv:2: more than 2 fields (expected at most 2 columns)");
    /* the line rules through the CSV reader: a NUL byte, a line too long */
    {
        char out[256], e[512];
        static const char nul[] = "a,b\n1,\0" "2\n";
        run(nul, sizeof nul - 1, 8, out, sizeof out, e, sizeof e);
        CHECK(!strcmp(e, "d.csv:2: the line contains a NUL byte (expected text)"), "NUL: '%s'", e);
        const size_t n = DF_LINE_MAX + 10;
        char *big = malloc(n + 8);
        memcpy(big, "a\n", 2);
        memset(big + 2, '7', n);
        run(big, n + 2, 8, out, sizeof out, e, sizeof e);
        CHECK(!strcmp(e, "d.csv:2: the line is longer than 65536 bytes (expected at most 65536)"),
              "long line: '%s'", e);
        /* exactly DF_LINE_MAX bytes, and its CRLF, is a line */
        memset(big + 2, '7', DF_LINE_MAX);
        memcpy(big + 2 + DF_LINE_MAX, "\r\n", 2);
        run(big, DF_LINE_MAX + 4, 8, out, sizeof out, e, sizeof e);
        CHECK(!e[0] && !strncmp(out, "a;H;7777", 8) && strlen(out) == sizeof out - 1,
              "a line of DF_LINE_MAX bytes: error '%s'", e);
        free(big);
    }
    /* an endless line fails at once (a line too long), not when memory runs out */
    {
        FILE *z = fopen("/dev/zero", "r");
        CHECK(z != NULL, "/dev/zero");
        if (z) {
            struct df_csv t;
            char e[512];
            CHECK(df_csv_init(&t, z, "/dev/zero", 8, e, sizeof e) == 0, "init: %s", e);
            CHECK(df_csv_next(&t, e, sizeof e) == -1
                      && !strcmp(e, "/dev/zero:1: the line contains a NUL byte (expected text)"),
                  "/dev/zero: '%s'", e);
            df_csv_close(&t);
        }
        struct df_csv t;
        char e[512];
        CHECK(df_csv_open(&t, "/nonexistent-jetpack-dir/d.csv", "--trim-data", 8, e, sizeof e)
                  == -1 && !strcmp(e, "--trim-data /nonexistent-jetpack-dir/d.csv: No such file "
                                      "or directory"), "open: '%s'", e);
    }
    /* the line count: DF_LINES_MAX lines, not one more */
    {
        char *many = malloc(DF_LINES_MAX + 2);
        memset(many, '\n', DF_LINES_MAX + 1);
        struct df_reader r;
        char e[512];
        FILE *fp = mem(many, DF_LINES_MAX);
        df_init(&r, fp, "n.csv", e, sizeof e);
        int got;
        long lines = 0;
        while ((got = df_next(&r, e, sizeof e)) > 0)
            lines++;
        CHECK(got == 0 && lines == DF_LINES_MAX, "%ld lines, got %d", lines, got);
        df_free(&r);
        fclose(fp);
        fp = mem(many, DF_LINES_MAX + 1);
        df_init(&r, fp, "n.csv", e, sizeof e);
        while ((got = df_next(&r, e, sizeof e)) > 0)
            ;
        CHECK(got == -1 && !strcmp(e, "n.csv:2000001: more than 2000000 lines (the most a data "
                                      "file may have)"), "line limit: '%s'", e);
        df_free(&r);
        fclose(fp);
        free(many);
    }
    /* df_number: numbers, their range, what is said of a text */
    {
        struct df_csv t;
        char e[512];
        static const char text[] = "a\n1\n";
        df_csv_init(&t, mem(text, sizeof text - 1), "d.csv", 8, e, sizeof e);
        df_csv_next(&t, e, sizeof e);
        df_csv_next(&t, e, sizeof e);
        double v = 0;
        CHECK(df_number(&t, "a", "2.5", 0, 10, "", &v, e, sizeof e) == 0 && v == 2.5, "2.5");
        CHECK(df_number(&t, "a", "-1e300", -1e9, 1e9, "", &v, e, sizeof e) == -1
                  && !strcmp(e, "d.csv:2: a is '-1e300': expected a number from -1e+09 to 1e+09"),
              "1e300: '%s'", e);
        CHECK(df_number(&t, "a", "1e999", -1e9, 1e9, " (more)", &v, e, sizeof e) == -1
                  && !strcmp(e, "d.csv:2: a is '1e999': expected a number from -1e+09 to 1e+09"),
              "overflow: '%s'", e);
        CHECK(df_number(&t, "a", "nan", -1, 1, " (leave it out)", &v, e, sizeof e) == -1
                  && !strcmp(e, "d.csv:2: a is 'nan': expected a number (leave it out)"),
              "nan: '%s'", e);
        CHECK(df_number(&t, "a", "", -1, 1, "", &v, e, sizeof e) == -1
                  && !strcmp(e, "d.csv:2: a is '': expected a number"), "empty: '%s'", e);
        CHECK(df_number(&t, "a", "1x", -1, 1, "", &v, e, sizeof e) == -1
                  && !strcmp(e, "d.csv:2: a is '1x': expected a number"), "1x: '%s'", e);
        df_csv_close(&t);
    }
    if (fails)
        fprintf(stderr, "%d checks failed\n", fails);
    else
        printf("datafile: all checks passed\n");
    return fails ? 1 : 0;
}
