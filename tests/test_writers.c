/* The apps' table and stream writers (apps/common/tables.c, apps/common/stream.c) on a small table of
 * every kind of cell: CSV (a text with a comma and quotes quoted, its
 * quotes doubled; NaN, Inf), JSON (escapes, null for a blank or an
 * infinity) against the texts those formats define, and the aligned
 * table against printf's "%*s" and "%.6g" (its reference). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../apps/common/cli.h"
#include "../apps/common/tables.h"
#include "../apps/common/stream.h"

static int fails;

/* a stream of nrow rows of ncol numbers of many kinds, written with or
 * without the writer thread */
static char *streamed(enum cli_format f, int nrow, int async)
{
    static const char *const names[3] = {"t_s", "a\"b", "y_m"};
    char *buf = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&buf, &len);
    struct stream st;
    stream_begin(&st, fp, f, 3, names);
    if (async)
        stream_async(&st);
    for (int r = 0; r < nrow; r++) {
        const double v[3] = {r * 0.01, r % 7 == 3 ? NAN : 1.0 / (r + 1), -r * 1e-9 + (r % 5) * 1e20};
        stream_row(&st, v);
    }
    stream_end(&st);
    fclose(fp);
    return buf;
}

static char *printed(const struct table *t, enum cli_format f)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&buf, &len);
    table_print(t, f, fp);
    fclose(fp);
    return buf;
}

static void expect(const char *what, const char *got, const char *want)
{
    if (strcmp(got, want) != 0) {
        fails++;
        size_t k = 0;
        while (got[k] && got[k] == want[k])
            k++;
        if (strlen(got) + strlen(want) < 2000) {
            printf("FAIL %s:\n--- got\n%s--- expected\n%s", what, got, want);
        } else { /* the first difference, in context */
            const size_t from = k > 40 ? k - 40 : 0;
            printf("FAIL %s: byte %zu of %zu (expected %zu) differs:\n--- got\n%.80s\n"
                   "--- expected\n%.80s\n", what, k, strlen(got), strlen(want), got + from,
                   want + from);
        }
    } else {
        printf("ok %s\n", what);
    }
}

int main(void)
{
    const char *names[3] = {"x_m", "note", "y"};
    const int is_text[3] = {0, 1, 0};
    const double x[3] = {0.1, -2.5, 1e-20}, y[3] = {NAN, INFINITY, 3.0};
    const char *notes[3] = {"a \"b\", c", "plain", ""};
    struct table *t = table_new(3, names, is_text);
    for (int r = 0; r < 3; r++) {
        const double v[3] = {x[r], 0.0, y[r]};
        const char *tx[3] = {NULL, notes[r], NULL};
        table_row(t, v, tx);
    }

    char *csv = printed(t, FMT_CSV);
    expect("CSV", csv,
           "x_m,note,y\n"
           "0.1,\"a \"\"b\"\", c\",NaN\n"
           "-2.5,plain,Inf\n"
           "1e-20,,3\n");
    char *json = printed(t, FMT_JSON);
    expect("JSON", json,
           "[\n"
           "  {\"x_m\": 0.1, \"note\": \"a \\\"b\\\", c\", \"y\": null},\n"
           "  {\"x_m\": -2.5, \"note\": \"plain\", \"y\": null},\n"
           "  {\"x_m\": 1e-20, \"note\": \"\", \"y\": 3}\n"
           "]\n");

    /* aligned: each column as wide as its widest cell, numbers right and
     * texts left, two spaces between, a blank "-" and an infinity "inf" */
    const char *ycell[3] = {"-", "inf", "3"};
    char want[1024], cell[64];
    int w[3] = {3, 4, 1};
    for (int r = 0; r < 3; r++) {
        snprintf(cell, sizeof cell, "%.6g", x[r]);
        if ((int)strlen(cell) > w[0])
            w[0] = (int)strlen(cell);
        if ((int)strlen(notes[r]) > w[1])
            w[1] = (int)strlen(notes[r]);
        if ((int)strlen(ycell[r]) > w[2])
            w[2] = (int)strlen(ycell[r]);
    }
    size_t n = (size_t)snprintf(want, sizeof want, "%*s  %-*s  %*s\n", w[0], "x_m", w[1], "note",
                                w[2], "y");
    for (int r = 0; r < 3; r++) {
        snprintf(cell, sizeof cell, "%.6g", x[r]);
        n += (size_t)snprintf(want + n, sizeof want - n, "%*s  %-*s  %*s\n", w[0], cell, w[1],
                              notes[r], w[2], ycell[r]);
    }
    char *aligned = printed(t, FMT_TABLE);
    expect("aligned table", aligned, want);

    /* a stream: the same numbers row by row */
    char *sbuf = NULL;
    size_t slen = 0;
    FILE *fp = open_memstream(&sbuf, &slen);
    const char *snames[2] = {"x_m", "y"};
    struct stream st;
    stream_begin(&st, fp, FMT_CSV, 2, snames);
    for (int r = 0; r < 3; r++) {
        const double v[2] = {x[r], y[r]};
        stream_row(&st, v);
    }
    stream_end(&st);
    fclose(fp);
    expect("CSV stream", sbuf, "x_m,y\n0.1,NaN\n-2.5,Inf\n1e-20,3\n");

    /* the writer thread writes the same bytes as the caller itself, for
     * every number of rows about its blocks (128 rows, 4 of them) */
    static const int nrows[] = {0, 1, 127, 128, 129, 511, 512, 513, 640, 3000};
    for (int fi = 0; fi < 2; fi++)
        for (size_t k = 0; k < sizeof nrows / sizeof nrows[0]; k++) {
            const enum cli_format f = fi ? FMT_JSON : FMT_CSV;
            char *a = streamed(f, nrows[k], 1), *b = streamed(f, nrows[k], 0), what[80];
            snprintf(what, sizeof what, "%s stream of %d rows, writer thread", fi ? "JSON" : "CSV",
                     nrows[k]);
            expect(what, a, b);
            free(a);
            free(b);
        }
    {
        /* a write error reaches the caller: a 64-byte unbuffered file
         * fails in its first block, and once the fifth block has been
         * handed over the writer has finished at least one */
        for (int async = 0; async < 2; async++) {
            char small[64];
            FILE *fp = fmemopen(small, sizeof small, "w");
            setvbuf(fp, NULL, _IONBF, 0);
            const char *nm[1] = {"x"};
            struct stream s1;
            stream_begin(&s1, fp, FMT_CSV, 1, nm);
            if (async)
                stream_async(&s1);
            int failed_at = -1;
            for (int r = 0; r < 5 * 128 && failed_at < 0; r++) {
                const double v[1] = {r + 0.5};
                stream_row(&s1, v);
                if (stream_failed(&s1))
                    failed_at = r;
            }
            stream_end(&s1);
            const int err = ferror(fp) != 0;
            fclose(fp);
            char what[80], got[80];
            snprintf(what, sizeof what, "a write error, %s", async ? "writer thread" : "no thread");
            snprintf(got, sizeof got, "%s\n", failed_at >= 0 && err ? "reported" : "not reported");
            expect(what, got, "reported\n");
        }
    }

    /* the gathered writer (struct lbuf) against the FILE writers and
     * printf: numbers of every kind, a JSON string with each escape, and
     * pieces that cross its 4 KB buffer and one longer than it, in order */
    char *lbt = NULL, *ref = NULL;
    size_t lbn = 0, refn = 0;
    FILE *lf = open_memstream(&lbt, &lbn), *rf = open_memstream(&ref, &refn);
    struct lbuf lb;
    lb_init(&lb, lf);
    const double nums[8] = {0.0, -0.0, 0.1, -2.5e-300, 1.0 / 3.0, INFINITY, -INFINITY, NAN};
    char big[5000];
    memset(big, 'x', sizeof big - 1);
    big[sizeof big - 1] = '\0';
    for (int rep = 0; rep < 300; rep++) {
        for (int k = 0; k < 8; k++) {
            lb_g(&lb, nums[k], 1 + (rep + k) % 17);
            fprintf(rf, "%.*g", 1 + (rep + k) % 17, nums[k]);
            lb_put(&lb, " ", 1);
            fputc(' ', rf);
            lb_csv_number(&lb, nums[k]);
            cli_csv_number(rf, nums[k]);
            lb_str(&lb, ";");
            fputs(";", rf);
            if (isfinite(nums[k])) {
                lb_number17(&lb, nums[k]);
                fprintf(rf, "%.17g", nums[k] + 0.0);
            }
            lb_printf(&lb, "<%d>", rep);
            fprintf(rf, "<%d>", rep);
        }
        lb_json_string(&lb, "q\"b\\s\ttab\x01");
        fputs("\"q\\\"b\\\\s\\u0009tab\\u0001\"", rf);
        if (rep % 100 == 7) {
            lb_str(&lb, big); /* longer than the buffer: written through */
            fputs(big, rf);
            lb_printf(&lb, "[%.1500s|%d]", big, rep); /* longer than lb_printf's own */
            fprintf(rf, "[%.1500s|%d]", big, rep);
        }
    }
    lb_flush(&lb);
    fclose(lf);
    fclose(rf);
    expect("gathered writer (lbuf) vs FILE writers and printf", lbt, ref);
    free(lbt);
    free(ref);

    /* cli_join: what snprintf's "%s%s%s" writes and returns, at every
     * size of the output from none to room to spare */
    const char *pa[4] = {"", "state", "_dot", "a longer piece/of a path"};
    int join_bad = 0;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            for (int k = 0; k < 4; k++)
                for (size_t n = 0; n <= 60; n++) {
                    char got[64], want[64];
                    memset(got, '#', sizeof got);
                    memset(want, '#', sizeof want);
                    const int rg = cli_join(got, n, pa[i], pa[j], pa[k]);
                    const int rw = snprintf(want, n, "%s%s%s", pa[i], pa[j], pa[k]);
                    join_bad += rg != rw || memcmp(got, want, sizeof got) != 0;
                }
    expect("cli_join against snprintf", join_bad ? "differs\n" : "same\n", "same\n");

    free(csv);
    free(json);
    free(aligned);
    free(sbuf);
    table_free(t);
    printf("%d failed\n", fails);
    return fails != 0;
}
