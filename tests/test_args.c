/* apps/common/args.c, as args.h promises: decimal numbers only (no hex,
 * inf, nan; a subnormal is one, an overflow is not), n comma-separated
 * numbers, A:B:STEP ranges with the values as written, lists, the fields
 * of a line, and each error message of the functions that die (status 2,
 * "PROG: OPT 'VALUE': why", one line), run in a forked child. */
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "childrun.h"

#include "args.h"
#include "cli.h"

static struct cli c; /* prog "jp-test", nothing else used */

/* stmt dies with status 2 and exactly the line want on stderr */
#define DIES(want, stmt)                                                              \
    do {                                                                              \
        struct child ch_;                                                             \
        IN_CHILD(&ch_, stmt);                                                         \
        CHECK(child_code(&ch_) == 2 && !strcmp(ch_.err, "jp-test: " want "\n"),       \
              "%s: status %d, stderr '%s', expected 'jp-test: %s'", #stmt,             \
              child_code(&ch_), ch_.err, want);                                       \
    } while (0)

static void test_strtod(void)
{
    static const struct { const char *s; int rc; double v; size_t used; } cases[] = {
        {"1.5", 0, 1.5, 3},       {"  -2e3x", 0, -2000, 6}, {"+.25", 0, 0.25, 4},
        {"7.", 0, 7, 2},          {"1e", 0, 1, 1},           {"4.9e-324", 0, 4.9e-324, 8},
        {"1e-310", 0, 1e-310, 6},
        {"0x10", -1, 0, 0},       {"-0X1p3", -1, 0, 0},      {"inf", -1, 0, 0},
        {"nan", -1, 0, 0},        {"", -1, 0, 0},            {".", -1, 0, 0},
        {"-", -1, 0, 0},          {"e5", -1, 0, 0},
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        double v = -99;
        char *end;
        const int rc = cli_strtod(cases[k].s, &end, &v);
        CHECK(rc == cases[k].rc, "cli_strtod('%s') = %d, expected %d", cases[k].s, rc,
              cases[k].rc);
        if (rc == 0)
            CHECK(v == cases[k].v && (size_t)(end - cases[k].s) == cases[k].used,
                  "cli_strtod('%s'): %.17g after %td bytes, expected %.17g after %zu",
                  cases[k].s, v, end - cases[k].s, cases[k].v, cases[k].used);
        else
            CHECK(end == cases[k].s, "cli_strtod('%s') failed with end moved", cases[k].s);
    }
    /* an overflow is no number, an underflow to a subnormal is one */
    double v;
    char *end;
    CHECK(cli_strtod("1e400", &end, &v) == -1, "1e400 taken: %g", v);
    CHECK(cli_strtod("-1e309", &end, &v) == -1, "-1e309 taken: %g", v);
    CHECK(cli_strtod("1e-320", &end, &v) == 0 && v > 0 && v < DBL_MIN, "1e-320: %g", v);
}

static void test_numbers(void)
{
    double v[3] = {0};
    cli_numbers(&c, "--x", "1, 2.5,-3e1", v, 3);
    CHECK(v[0] == 1 && v[1] == 2.5 && v[2] == -30, "1, 2.5,-3e1: %g %g %g", v[0], v[1], v[2]);
    cli_numbers(&c, "--x", "0.1 ", v, 1);
    CHECK(v[0] == 0.1, "'0.1 ': %g", v[0]);
    DIES("--x 'abc': not a number (expected a decimal number)", cli_numbers(&c, "--x", "abc", v, 1));
    DIES("--x 'inf': not a number (expected a decimal number)", cli_numbers(&c, "--x", "inf", v, 1));
    DIES("--x '1e999': not a number (expected a decimal number)",
         cli_numbers(&c, "--x", "1e999", v, 1));
    DIES("--x '': not a number (expected a decimal number)", cli_numbers(&c, "--x", "", v, 1));
    DIES("--x '1,x,3': value 2 is not a number (expected 3 comma-separated decimal numbers)",
         cli_numbers(&c, "--x", "1,x,3", v, 3));
    DIES("--x '1,2': expected 3 comma-separated numbers, got 2", cli_numbers(&c, "--x", "1,2", v, 3));
    DIES("--x '1;2;3': expected 3 comma-separated numbers, got 1",
         cli_numbers(&c, "--x", "1;2;3", v, 3));
    DIES("--x '1,2': expected one decimal number, got more", cli_numbers(&c, "--x", "1,2", v, 1));
    DIES("--x '1x': expected one decimal number, got more", cli_numbers(&c, "--x", "1x", v, 1));
    DIES("--x '1,2,3': expected 2 comma-separated numbers, got more",
         cli_numbers(&c, "--x", "1,2,3", v, 2));
}

static void test_seq(void)
{
    double v[5];
    CHECK(cli_parse_seq("1,2,3:4:5", ",,::", v) == 0 && v[0] == 1 && v[2] == 3 && v[4] == 5,
          "1,2,3:4:5");
    CHECK(cli_parse_seq("1 ,2", ",", v) == 0 && v[1] == 2, "'1 ,2'");
    CHECK(cli_parse_seq("1,2,3", ",", v) == -1, "1,2,3 for two numbers taken");
    CHECK(cli_parse_seq("1:2", ",", v) == -1, "1:2 for 1,2 taken");
    CHECK(cli_parse_seq("1,", ",", v) == -1, "'1,' taken");
    CHECK(cli_parse_seq("1,nan", ",", v) == -1, "1,nan taken");
}

static void test_number_in(void)
{
    CHECK(cli_number_in(&c, "--alt", "100", 0, 1000, "m") == 100, "100 in [0, 1000]");
    CHECK(cli_number_in(&c, "--alt", "0", 0, 1000, "m") == 0, "0 in [0, 1000]");
    CHECK(cli_number_in(&c, "--alt", "1e3", 0, 1000, "m") == 1000, "1e3 in [0, 1000]");
    DIES("--alt '1001': 1001 is out of range (expected 0 to 1000 m)",
         cli_number_in(&c, "--alt", "1001", 0, 1000, "m"));
    DIES("--alt '-1': -1 is out of range (expected 0 to 1)",
         cli_number_in(&c, "--alt", "-1", 0, 1, ""));
    DIES("--alt 'x': not a number (expected a decimal number)",
         cli_number_in(&c, "--alt", "x", 0, 1, "m"));
    cli_check_range(&c, "--v", "5", 5, 0, 10, "m/s");
    DIES("--v 'w': nan is out of range (expected 0 to 10 m/s)",
         cli_check_range(&c, "--v", "w", NAN, 0, 10, "m/s"));
}

/* out[0..n) == the decimals want[0..n) as strtod reads them */
static void expect_values(const char *what, const double *out, int n, const char *const *want,
                          int nwant)
{
    CHECK(n == nwant, "%s: %d values, expected %d", what, n, nwant);
    for (int k = 0; k < n && k < nwant; k++)
        CHECK(out[k] == strtod(want[k], NULL), "%s: value %d %.17g, expected %s", what, k,
              out[k], want[k]);
}

static void test_range(void)
{
    double *v;
    int n = cli_range(&c, "--pitch", "0:30:1", &v);
    CHECK(n == 31 && v[0] == 0 && v[24] == 24 && v[30] == 30, "0:30:1: %d values", n);
    free(v);
    static const char *const tenths[] = {"0.4", "0.3", "0.2", "0.1", "0", "-0.1", "-0.2",
                                         "-0.3", "-0.4"};
    n = cli_range(&c, "--pitch", "0.4:-0.4:-0.1", &v);
    expect_values("0.4:-0.4:-0.1 (the values as written, 0 exactly)", v, n, tenths, 9);
    CHECK(n == 9 && v[4] == 0 && !signbit(v[4]), "0.4:-0.4:-0.1: 0 is %g", n == 9 ? v[4] : -1);
    free(v);
    static const char *const up[] = {"0", "0.1", "0.2", "0.3", "0.4", "0.5", "0.6", "0.7",
                                     "0.8", "0.9", "1"};
    n = cli_range(&c, "--speed", "0:1:0.1", &v);
    expect_values("0:1:0.1", v, n, up, 11);
    free(v);
    /* B not on the grid: the last value below it */
    n = cli_range(&c, "--speed", "0:1:0.3", &v);
    CHECK(n == 4 && v[3] == 0.9, "0:1:0.3: %d values, last %g", n, n ? v[n - 1] : -1);
    free(v);
    n = cli_range(&c, "--speed", "5", &v);
    CHECK(n == 1 && v[0] == 5, "single value 5: %d", n);
    free(v);
    n = cli_range(&c, "--speed", "3:3:1", &v);
    CHECK(n == 1 && v[0] == 3, "3:3:1: %d", n);
    free(v);
    n = cli_range(&c, "--speed", "0:28:0.1", &v);
    CHECK(n == 281 && v[280] == 28 && v[123] == 12.3, "0:28:0.1: %d values", n);
    free(v);

    DIES("--pitch 'abc': not a number (expected A:B:STEP, e.g. 0:30:1, or a single value)",
         cli_range(&c, "--pitch", "abc", &v));
    DIES("--pitch '': not a number (expected A:B:STEP, e.g. 0:30:1, or a single value)",
         cli_range(&c, "--pitch", "", &v));
    DIES("--pitch '0:30': not a range (expected A:B:STEP with three decimal numbers, e.g. 0:30:1)",
         cli_range(&c, "--pitch", "0:30", &v));
    DIES("--pitch '0:30:1:2': not a range (expected A:B:STEP with three decimal numbers, e.g. "
         "0:30:1)", cli_range(&c, "--pitch", "0:30:1:2", &v));
    DIES("--pitch '0,30,1': not a range (expected A:B:STEP with three decimal numbers, e.g. "
         "0:30:1)", cli_range(&c, "--pitch", "0,30,1", &v));
    DIES("--pitch '0:nan:1': not a range (expected A:B:STEP with three decimal numbers, e.g. "
         "0:30:1)", cli_range(&c, "--pitch", "0:nan:1", &v));
    DIES("--pitch '0:30:0': the step is 0 (expected A:B:STEP with STEP != 0)",
         cli_range(&c, "--pitch", "0:30:0", &v));
    DIES("--pitch '0:30:-1': the step has the wrong sign to go from 0 to 30",
         cli_range(&c, "--pitch", "0:30:-1", &v));
    DIES("--pitch '5:1:0.5': the step has the wrong sign to go from 5 to 1",
         cli_range(&c, "--pitch", "5:1:0.5", &v));
    DIES("--pitch '0:1e7:1': more than a million points", cli_range(&c, "--pitch", "0:1e7:1", &v));
    DIES("--pitch '1e16:10000000000000010:0.5': the step 0.5 is below the resolution of the "
         "values near 1e+16 (two points would be the same number)",
         cli_range(&c, "--pitch", "1e16:10000000000000010:0.5", &v));

    /* the same without dying: -1, the reason, *out NULL */
    char err[256];
    v = (double *)&n;
    CHECK(cli_parse_range("0:1:0", &v, err, sizeof err) == -1 && v == NULL
          && !strcmp(err, "the step is 0 (expected A:B:STEP with STEP != 0)"), "0:1:0: '%s'", err);
    v = (double *)&n;
    CHECK(cli_parse_range("1e16:10000000000000010:0.5", &v, err, sizeof err) == -1 && v == NULL,
          "resolution: *out not NULL");
    /* the reason cut to the buffer, still a string */
    CHECK(cli_parse_range("x", &v, err, 8) == -1 && strlen(err) == 7, "cut reason '%s'", err);
}

static void test_list(void)
{
    double *v;
    int n = cli_list(&c, "--param", "0.1, 0.2,1e1", &v);
    CHECK(n == 3 && v[0] == 0.1 && v[1] == 0.2 && v[2] == 10, "0.1, 0.2,1e1: %d", n);
    free(v);
    n = cli_list(&c, "--param", "0:1:0.5", &v);
    CHECK(n == 3 && v[2] == 1, "a list with ':' is a range: %d", n);
    free(v);
    n = cli_list(&c, "--param", "7", &v);
    CHECK(n == 1 && v[0] == 7, "7: %d", n);
    free(v);
    DIES("--param '0.1, ,0.2': value 2 is not a number (expected A:B:STEP or v1,v2,...)",
         cli_list(&c, "--param", "0.1, ,0.2", &v));
    DIES("--param '1,2,': value 3 is not a number (expected A:B:STEP or v1,v2,...)",
         cli_list(&c, "--param", "1,2,", &v));
    DIES("--param '1 2': value 1 is not a number (expected A:B:STEP or v1,v2,...)",
         cli_list(&c, "--param", "1 2", &v));
    DIES("--param '1,inf': value 2 is not a number (expected A:B:STEP or v1,v2,...)",
         cli_list(&c, "--param", "1,inf", &v));
    DIES("--param '1:2:0': the step is 0 (expected A:B:STEP with STEP != 0)",
         cli_list(&c, "--param", "1:2:0", &v));
    char err[256];
    v = (double *)&n;
    CHECK(cli_parse_list("", &v, err, sizeof err) == -1 && v == NULL
          && !strcmp(err, "value 1 is not a number (expected A:B:STEP or v1,v2,...)"),
          "empty list: '%s'", err);
}

static void test_fields(void)
{
    double v[3] = {0};
    int bad = 0;
    CHECK(cli_parse_fields("1, 2,3\r\n", v, 3, &bad) == 3 && v[0] == 1 && v[1] == 2 && v[2] == 3,
          "1, 2,3 CRLF");
    /* past cap: counted, not stored */
    v[2] = -1;
    CHECK(cli_parse_fields("4,5,6,7", v, 2, &bad) == 4 && v[0] == 4 && v[1] == 5 && v[2] == -1,
          "4,5,6,7 with cap 2");
    CHECK(cli_parse_fields("1,x,3", v, 3, &bad) == -1 && bad == 2, "1,x,3: field %d", bad);
    CHECK(cli_parse_fields("", v, 3, &bad) == -1 && bad == 1, "empty: field %d", bad);
    CHECK(cli_parse_fields("1 2", v, 3, &bad) == -1 && bad == 1, "'1 2': field %d", bad);
    CHECK(cli_parse_fields("1,2,", v, 3, &bad) == -1 && bad == 3, "'1,2,': field %d", bad);
    CHECK(cli_parse_fields("1,nan", v, 3, &bad) == -1 && bad == 2, "1,nan: field %d", bad);
}

int main(void)
{
    c.prog = "jp-test";
    test_strtod();
    test_numbers();
    test_seq();
    test_number_in();
    test_range();
    test_list();
    test_fields();
    return check_done("args");
}
