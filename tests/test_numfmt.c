/* numfmt (apps/common/numfmt.c) against printf and strtod, its reference: the
 * same bytes as "%.*g" for every precision 1..17 and "%.*f" for 0..17
 * decimals, and as the shortest of
 * %.15g, %.16g, %.17g that strtod reads back, over random bit patterns
 * (every exponent: the exact range, and printf beyond it), random
 * mantissas at every exponent of the exact range, decimal fractions,
 * ties of the rounding (few-bit binary fractions), powers of two (whose
 * rounding interval is narrower below) and of ten with their neighbours,
 * and integers. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "numfmt.h"

/* built a second time with -U__SIZEOF_INT128__ -DSHARE=10 (tests/meson.build):
 * numfmt as on a machine without 128-bit integers, printf doing every
 * number, on a tenth of the random cases (printf is slower) */
#ifndef SHARE
#define SHARE 1
#endif

static int fails, checks;

static uint64_t rng = 0x9e3779b97f4a7c15ULL;
static uint64_t next(void)
{ /* splitmix64 */
    uint64_t z = (rng += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

static double from_bits(uint64_t b)
{
    double v;
    memcpy(&v, &b, sizeof v);
    return v;
}

/* the reference: 15, 16, 17 digits in turn, the first that reads back */
static void ref_exact(char *buf, double v)
{
    if (v == 0.0) {
        strcpy(buf, "0");
        return;
    }
    if (fabs(v) < 1e15 && v == (double)(long long)v) {
        snprintf(buf, 40, "%lld", (long long)v);
        return;
    }
    for (int p = 15; p <= 17; p++) {
        snprintf(buf, 40, "%.*g", p, v);
        if (strtod(buf, NULL) == v)
            return;
    }
}

static void check_exact(double v)
{
    if (!isfinite(v))
        return;
    char a[NUMFMT_MAX], b[40];
    const int n = numfmt_exact(a, v);
    ref_exact(b, v);
    checks++;
    if (strcmp(a, b) != 0 || n != (int)strlen(a)) {
        if (fails++ < 20)
            printf("FAIL exact(%a): \"%s\" (length %d), printf/strtod \"%s\"\n", v, a, n, b);
    } else if (strtod(a, NULL) != v) {
        if (fails++ < 20)
            printf("FAIL exact(%a): \"%s\" does not read back\n", v, a);
    }
}

static void check_g(double v, int p)
{
    if (!isfinite(v))
        return;
    char a[NUMFMT_MAX], b[40];
    const int n = numfmt_g(a, v, p);
    snprintf(b, sizeof b, "%.*g", p, v);
    checks++;
    if (strcmp(a, b) != 0 || n != (int)strlen(b)) {
        if (fails++ < 20)
            printf("FAIL %%.%dg of %a: \"%s\" (length %d), printf \"%s\"\n", p, v, a, n, b);
    }
}

static void check_f(double v, int dec)
{
    if (!isfinite(v))
        return;
    char a[NUMFMT_MAX], b[400];
    const int n = numfmt_f(a, v, dec);
    checks++;
    const int len = snprintf(b, sizeof b, "%.*f", dec, v);
    if (n < 0) { /* the caller's printf then: only where the text does not fit */
        if (len < NUMFMT_MAX && fails++ < 20)
            printf("FAIL %%.%df of %a: numfmt_f declined \"%s\"\n", dec, v, b);
        return;
    }
    if (strcmp(a, b) != 0 || n != (int)strlen(b)) {
        if (fails++ < 20)
            printf("FAIL %%.%df of %a: \"%s\" (length %d), printf \"%s\"\n", dec, v, a, n, b);
    }
}

static void check(double v, int all_precisions)
{
    check_exact(v);
    check_exact(-v);
    if (all_precisions)
        for (int p = 1; p <= 17; p++)
            check_g(v, p);
    else
        check_g(v, 1 + (int)(next() % 17));
    check_g(-v, 17);
    if (all_precisions)
        for (int d = 0; d <= 17; d++)
            check_f(v, d);
    else
        check_f(v, (int)(next() % 18));
    check_f(-v, 2);
}

int main(void)
{
    /* random bit patterns: every exponent */
    for (int i = 0; i < 400000 / SHARE; i++)
        check(from_bits(next() & ~(1ULL << 63)), i < 20000);
    /* random mantissas at each binary exponent from 2^-140 to 2^140 (the exact
     * range, three-limb products below about 1e-15, and beyond) */
    for (int e = -140; e <= 140; e++)
        for (int i = 0; i < 3000 / SHARE; i++)
            check(ldexp(1.0 + (double)(next() >> 12) / 4503599627370496.0, e), i < 60);
    /* decimal fractions: n 10^-j */
    for (int i = 0; i < 300000 / SHARE; i++) {
        const double n = (double)(next() % 100000000000000000ULL);
        const int j = (int)(next() % 40);
        check(n / pow(10.0, j), i < 10000);
        check((double)(next() % 100000) * pow(10.0, -(int)(next() % 12)), i < 10000);
    }
    /* ties of the rounding: few-bit binary fractions, n 2^-j */
    for (int i = 0; i < 200000 / SHARE; i++) {
        const double n = (double)(next() % 100000);
        check(ldexp(n, -(int)(next() % 40)), i < 20000);
    }
    /* powers of two and their neighbours (a narrower interval below) */
    for (int e = -1074; e <= 1023; e++) {
        double v = ldexp(1.0, e);
        check(v, e > -40 && e < 140);
        check(nextafter(v, 0.0), e > -40 && e < 140);
        check(nextafter(v, INFINITY), e > -40 && e < 140);
    }
    /* powers of ten and their neighbours */
    for (int j = -30; j <= 40; j++) {
        double v = pow(10.0, j);
        for (int s = 0; s < 8; s++) {
            check(v, 1);
            v = nextafter(v, INFINITY);
        }
        v = pow(10.0, j);
        for (int s = 0; s < 8; s++) {
            v = nextafter(v, 0.0);
            check(v, 1);
        }
        /* just below and above the decade after rounding: 9.99..95e j */
        check(9.9999999999999995 * pow(10.0, j), 1);
        check(9.99999999999999995 * pow(10.0, j), 1);
        check(0.99999999999999994 * pow(10.0, j), 1);
    }
    /* integers, small and at 1e15 (the integer form's end) and 2^53 */
    for (long long n = -1000; n <= 1000; n++)
        check((double)n, n > -50 && n < 50);
    const double big[] = {999999999999999.0, 1e15, 1e15 + 1, 9007199254740992.0,
                          9007199254740993.0, 1e16, 1.5e17, 123456789012345678.0, 1e22, 1e23};
    for (size_t i = 0; i < sizeof big / sizeof *big; i++) {
        check(big[i], 1);
        check(big[i] + 0.5, 1);
        check(nextafter(big[i], 0.0), 1);
    }
    /* the smallest and largest */
    check(5e-324, 1);
    check(2.2250738585072014e-308, 1);
    check(1.7976931348623157e308, 1);
    /* zeros */
    char a[NUMFMT_MAX];
    numfmt_exact(a, -0.0);
    checks++;
    if (strcmp(a, "0") != 0 && fails++ < 20)
        printf("FAIL exact(-0): \"%s\"\n", a);
    check_g(0.0, 17);
    check_g(-0.0, 17);
    check_g(0.0, 1);
    for (int d = 0; d <= 17; d++) {
        check_f(0.0, d);
        check_f(-0.0, d);
        check_f(-1e-300, d);
        check_f(0.005, d);    /* a tie in decimal, not in binary */
        check_f(0.125, d);    /* ties in binary: half to even */
        check_f(0.375, d);
        check_f(2.5, d);
        check_f(999.9999999, d);
    }

    printf("%d of %d checks failed\n", fails, checks);
    return fails != 0;
}
