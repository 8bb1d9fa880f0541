/* Numbers, ranges and lists of the options; see args.h. */
#include "args.h"
#include "cli.h"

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

int cli_strtod(const char *s, char **end, double *v)
{
    /* a decimal number only: [+-]digits[.digits][e[+-]digits] (no hex, no
     * inf or nan, which strtod would take) */
    const char *p = s;
    while (*p == ' ' || *p == '\t')
        p++;
    const char *q = p;
    if (*q == '+' || *q == '-')
        q++;
    int digits = 0;
    while (*q >= '0' && *q <= '9') {
        q++;
        digits++;
    }
    if (*q == '.') {
        q++;
        while (*q >= '0' && *q <= '9') {
            q++;
            digits++;
        }
    }
    if (!digits || (q[0] == '0' && (q[1] == 'x' || q[1] == 'X'))) {
        *end = (char *)s;
        return -1;
    }
    if (p[0] == '0' && (p[1] == 'x' || p[1] == 'X')) {
        *end = (char *)s;
        return -1;
    }
    errno = 0;
    char *e;
    *v = strtod(p, &e);
    if (e == p || ((p[0] == '0' || p[1] == '0') && (strchr(p, 'x') || strchr(p, 'X')) && e > q)) {
        *end = (char *)s;
        return -1;
    }
    *end = e;
    /* an overflow is no number; an underflow to a subnormal is one */
    if (!isfinite(*v) || (errno == ERANGE && fabs(*v) > 1.0))
        return -1;
    return 0;
}

void cli_numbers(const struct cli *c, const char *opt, const char *s, double *out, int n)
{
    const char *p = s;
    for (int k = 0; k < n; k++) {
        char *e;
        if (cli_strtod(p, &e, &out[k]) != 0) {
            if (n == 1)
                cli_die(c, "%s '%s': not a number (expected a decimal number)", opt, s);
            cli_die(c, "%s '%s': value %d is not a number (expected %d comma-separated decimal "
                       "numbers)", opt, s, k + 1, n);
        }
        while (*e == ' ')
            e++;
        if (k < n - 1) {
            if (*e != ',')
                cli_die(c, "%s '%s': expected %d comma-separated numbers, got %d", opt, s, n, k + 1);
            p = e + 1;
        } else if (*e != '\0') {
            if (n == 1)
                cli_die(c, "%s '%s': expected one decimal number, got more", opt, s);
            cli_die(c, "%s '%s': expected %d comma-separated numbers, got more", opt, s, n);
        }
    }
}

int cli_parse_seq(const char *s, const char *seps, double *v)
{
    const size_t n = strlen(seps) + 1;
    const char *p = s;
    for (size_t k = 0; k < n; k++) {
        char *e;
        if (cli_strtod(p, &e, &v[k]) != 0)
            return -1;
        while (*e == ' ')
            e++;
        if (*e != (k + 1 < n ? seps[k] : '\0'))
            return -1;
        p = e + 1;
    }
    return 0;
}

double cli_number_in(const struct cli *c, const char *opt, const char *s, double lo, double hi,
                     const char *unit)
{
    double v;
    cli_numbers(c, opt, s, &v, 1);
    cli_check_range(c, opt, s, v, lo, hi, unit);
    return v;
}

void cli_check_range(const struct cli *c, const char *opt, const char *s, double v, double lo,
                     double hi, const char *unit)
{
    if (!(v >= lo && v <= hi))
        cli_die(c, "%s '%s': %g is out of range (expected %g to %g%s%s)", opt, s, v, lo, hi,
                unit[0] ? " " : "", unit);
}

/* The decimal literal s[0, len) as M 10^E with an integer M below 2^53
 * (the whole text: a number longer than any buffer is read to its end);
 * 0 on success. */
static int decimal(const char *s, size_t len, long long *M, int *E)
{
    long long m = 0;
    int e = 0, sign = 1, nd = 0;
    const char *p = s, *end = s + len;
    while (p < end && *p == ' ')
        p++;
    if (p < end && (*p == '+' || *p == '-'))
        sign = *p++ == '-' ? -1 : 1;
    int seen_point = 0;
    for (; p < end; p++) {
        if (*p >= '0' && *p <= '9') {
            if (m > 900719925474099LL) /* 2^53 / 10 */
                return -1;
            m = m * 10 + (*p - '0');
            nd++;
            if (seen_point)
                e--;
        } else if (*p == '.' && !seen_point) {
            seen_point = 1;
        } else {
            break;
        }
    }
    if (!nd)
        return -1;
    if (p < end && (*p == 'e' || *p == 'E')) {
        p++;
        int esign = 1;
        if (p < end && (*p == '+' || *p == '-'))
            esign = *p++ == '-' ? -1 : 1;
        long x = 0;
        int ed = 0;
        for (; p < end && *p >= '0' && *p <= '9'; p++, ed++)
            if ((x = x * 10 + (*p - '0')) > 100000)
                return -1;
        if (!ed || x > 300)
            return -1;
        e += (int)(esign * x);
    }
    while (p < end && *p == ' ')
        p++;
    if (p != end)
        return -1;
    *M = sign * m;
    *E = e;
    return 0;
}

static const double pow10_exact[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10,
                                     1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19,
                                     1e20, 1e21, 1e22};

/* Rescales M 10^E to the exponent E0 <= E; 0 if it stays below 2^53. */
static int rescale(long long *M, int E, int E0)
{
    for (int k = E; k > E0; k--) {
        if (*M > 900719925474099LL || *M < -900719925474099LL)
            return -1;
        *M *= 10;
    }
    return 0;
}

int cli_parse_range(const char *s, double **out, char *err, size_t errlen)
{
    double a, b, step;
    char *e;
    *out = NULL;
    if (cli_strtod(s, &e, &a) != 0) {
        snprintf(err, errlen, "not a number (expected A:B:STEP, e.g. 0:30:1, or a single value)");
        return -1;
    }
    while (*e == ' ')
        e++;
    if (*e == '\0') {
        *out = malloc(sizeof(double));
        if (!*out) {
            snprintf(err, errlen, "out of memory");
            return -1;
        }
        (*out)[0] = a;
        return 1;
    }
    const char *p = e + 1, *pa = s, *pb = p, *ps = NULL;
    if (*e != ':' || cli_strtod(p, &e, &b) != 0 || *e != ':'
        || (p = e + 1, ps = p, cli_strtod(p, &e, &step) != 0) || *e != '\0') {
        snprintf(err, errlen, "not a range (expected A:B:STEP with three decimal numbers, e.g. "
                              "0:30:1)");
        return -1;
    }
    if (step == 0.0) {
        snprintf(err, errlen, "the step is 0 (expected A:B:STEP with STEP != 0)");
        return -1;
    }
    if (b != a && (b - a > 0.0) != (step > 0.0)) {
        snprintf(err, errlen, "the step has the wrong sign to go from %g to %g", a, b);
        return -1;
    }
    const double nf = floor((b - a) / step + 1e-9) + 1.0;
    if (!(nf <= 1e6)) {
        snprintf(err, errlen, "more than a million points");
        return -1;
    }
    const int n = (int)nf;
    /* the values as written: with A, B, STEP decimal, A + k STEP in exact
     * integer arithmetic, one rounding at the end (0.4:-0.4:... passes 0
     * exactly, 24 prints as 24); else A + k (B - A) / (n - 1) when STEP
     * divides B - A, or A + k STEP */
    long long MA, MB, MS;
    int EA, EB, ES;
    int exact = decimal(pa, (size_t)(strchr(pa, ':') - pa), &MA, &EA) == 0
        && decimal(pb, (size_t)(strchr(pb, ':') - pb), &MB, &EB) == 0
        && decimal(ps, strlen(ps), &MS, &ES) == 0;
    int E0 = 0;
    if (exact) {
        E0 = EA < EB ? EA : EB;
        E0 = ES < E0 ? ES : E0;
        exact = E0 >= -22 && E0 <= 22 && rescale(&MA, EA, E0) == 0 && rescale(&MB, EB, E0) == 0
            && rescale(&MS, ES, E0) == 0
            && fabs((double)MA) + fabs((double)MS) * (double)n < 9007199254740992.0;
    }
    const double span = (b - a) / step;
    const int divides = fabs(span - nearbyint(span)) <= 1e-9 * fmax(1.0, fabs(span));
    *out = malloc(sizeof(double) * (size_t)n);
    if (!*out) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    for (int k = 0; k < n; k++) {
        double v;
        if (exact) {
            const long long Mk = MA + (long long)k * MS;
            v = E0 < 0 ? (double)Mk / pow10_exact[-E0] : (double)Mk * pow10_exact[E0];
        } else if (divides && n > 1) {
            v = a + (b - a) * k / (n - 1);
        } else {
            v = a + k * step;
        }
        if (!isfinite(v) || (k > 0 && v == (*out)[k - 1])) {
            snprintf(err, errlen, "the step %g is below the resolution of the values near %g (two "
                                  "points would be the same number)", step, v);
            free(*out);
            *out = NULL;
            return -1;
        }
        (*out)[k] = v;
    }
    return n;
}

int cli_range(const struct cli *c, const char *opt, const char *s, double **out)
{
    char err[256];
    const int n = cli_parse_range(s, out, err, sizeof err);
    if (n < 0)
        cli_die(c, "%s '%s': %s", opt, s, err);
    return n;
}

int cli_parse_list(const char *s, double **out, char *err, size_t errlen)
{
    if (strchr(s, ':'))
        return cli_parse_range(s, out, err, errlen);
    int n = 1;
    for (const char *q = s; *q; q++)
        n += *q == ',';
    *out = malloc(sizeof(double) * (size_t)n);
    if (!*out) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    const char *q = s;
    for (int k = 0; k < n; k++) {
        char *e;
        /* a value that is no number is an error, not a blank to skip (it
         * was: "0.1, ,0.2" gave three values, the second never written) */
        const int bad = cli_strtod(q, &e, &(*out)[k]) != 0;
        while (!bad && *e == ' ')
            e++;
        if (bad || (*e != ',' && *e != '\0')) {
            snprintf(err, errlen, "value %d is not a number (expected A:B:STEP or v1,v2,...)",
                     k + 1);
            free(*out);
            *out = NULL;
            return -1;
        }
        q = e + 1;
    }
    return n;
}

int cli_list(const struct cli *c, const char *opt, const char *s, double **out)
{
    char err[256];
    const int n = cli_parse_list(s, out, err, sizeof err);
    if (n < 0)
        cli_die(c, "%s '%s': %s", opt, s, err);
    return n;
}

int cli_parse_fields(const char *s, double *v, int cap, int *bad_field)
{
    int n = 0;
    const char *p = s;
    for (;;) {
        char *e;
        double x;
        if (cli_strtod(p, &e, &x) != 0) {
            *bad_field = n + 1;
            return -1;
        }
        while (*e == ' ' || *e == '\t' || *e == '\r' || *e == '\n')
            e++;
        if (n < cap)
            v[n] = x;
        n++;
        if (*e == '\0')
            return n;
        if (*e != ',') {
            *bad_field = n;
            return -1;
        }
        p = e + 1;
    }
}
