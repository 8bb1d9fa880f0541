/* printf's %g digits by exact integer arithmetic (numfmt.h).
 *
 * A finite double is |v| = m 2^e (m < 2^53).  Its P significant digits
 * are R = round(|v| 10^k), k = P - 1 - x10, x10 the decimal exponent:
 * |v| 10^k = m 2^(e+k) 5^k = Num / Den, the powers with a positive
 * exponent in Num, the others in Den, both below 2^126 (or Num, for the
 * smallest numbers to about 1e-38, in three 64-bit limbs; beyond, printf
 * does it), so R and the remainder are exact, and the rounding is half to
 * even as glibc's.  R reads back as |v| exactly when it is inside |v|'s
 * rounding interval (half an ulp each side, a quarter below a power of
 * two; the boundary itself when m is even, strtod rounding half to even):
 * 2 |R - |v| 10^k| Den (4 below a power of two) against
 * 2^e 10^k Den = 2^max(e+k,0) 5^max(k,0), in integers.  The shortest
 * form scales |v| once, at 17 digits (scale_at), and rounds its 16 and 15
 * digits from that quotient and remainder (round_at).
 */
#include "numfmt.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const uint64_t P10[20] = {
    1ULL, 10ULL, 100ULL, 1000ULL, 10000ULL, 100000ULL, 1000000ULL, 10000000ULL,
    100000000ULL, 1000000000ULL, 10000000000ULL, 100000000000ULL, 1000000000000ULL,
    10000000000000ULL, 100000000000000ULL, 1000000000000000ULL, 10000000000000000ULL,
    100000000000000000ULL, 1000000000000000000ULL, 10000000000000000000ULL};

struct digits {
    uint64_t R;    /* P digits: 10^(P-1) <= R < 10^P */
    int x10;       /* decimal exponent of R's first digit */
    int reads_back;
};

#ifdef __SIZEOF_INT128__ /* GCC and clang on 64-bit machines */
__extension__ typedef unsigned __int128 u128;

/* 5^k, 0 <= k <= 55 (below 2^128) */
static u128 pow5(int k)
{
    u128 p = 1;
    int j = k;
    for (; j >= 8; j -= 8)
        p *= 390625; /* 5^8 */
    static const unsigned p5[8] = {1, 5, 25, 125, 625, 3125, 15625, 78125};
    return p * p5[j];
}

/* |v| 10^k for |v| = m 2^e exactly, as q + r / den (q = floor, 0 <= r <
 * den), with rhs = 2^e 10^k den (twice half an ulp at that scale); -1
 * outside the exact range.  |v| 10^k = m 2^(e+k) 5^k: the powers with a
 * positive exponent go into Num, the others into Den. */
static int split(uint64_t m, int e, int k, u128 *q, u128 *r, u128 *den, u128 *rhs)
{
    const int a2 = e + k, b5 = k;
    if (a2 > 72 || a2 < -126 || b5 > 55 || b5 < -54)
        return -1;
    const int n2 = a2 >= 0 ? a2 : -a2, n5 = b5 >= 0 ? b5 : -b5;
    /* bits of 5^n5: at most n5 log2(5) + 1; of m: 53 */
    const int bits5 = n5 * 2322 / 1000 + 1;
    const u128 p5 = pow5(n5);
    if (a2 >= 0 && b5 >= 0) { /* an integer */
        if (53 + n2 + bits5 > 126)
            return -1;
        *q = ((u128)m << n2) * p5;
        *r = 0;
        *den = 1;
        *rhs = p5 << n2;
    } else if (a2 >= 0) {
        if (53 + n2 > 126 || bits5 > 126)
            return -1;
        const u128 num = (u128)m << n2;
        *den = p5;
        *q = num / p5;
        *r = num % p5;
        *rhs = (u128)1 << n2;
    } else if (b5 >= 0) { /* m 5^n5 / 2^n2: a shift */
        if (n2 > 126)
            return -1;
        *den = (u128)1 << n2;
        *rhs = p5;
        if (53 + bits5 <= 126) {
            const u128 num = m * p5;
            *q = num >> n2;
            *r = num & (*den - 1);
        } else {
            /* the product in three 64-bit limbs (the smallest numbers, to
             * about 1e-38) */
            if (n2 < 64)
                return -1;
            const u128 A = (u128)m * (uint64_t)p5, B = (u128)m * (uint64_t)(p5 >> 64);
            const u128 mid = (A >> 64) + (uint64_t)B;
            const uint64_t n0 = (uint64_t)A, n1 = (uint64_t)mid;
            const uint64_t top = (uint64_t)((B >> 64) + (mid >> 64));
            const int t = n2 - 64; /* 0..62 */
            *q = (((u128)top << 64) | n1) >> t;
            *r = ((u128)(n1 & ((1ULL << t) - 1)) << 64) | n0;
        }
    } else {
        if (n2 + bits5 > 126)
            return -1;
        *den = ((u128)1 << n2) * p5;
        *q = m / *den;
        *r = m % *den;
        *rhs = 1;
    }
    return 0;
}

/* q + r / den rounded half to even (glibc's rule) to R, and its distance
 * to q + r / den times den; whether R is below it */
static void round_half_even(uint64_t q, u128 r, u128 den, uint64_t *R, u128 *dist, int *below)
{
    const u128 twice = r << 1; /* r < den < 2^127 */
    const int up = twice > den || (twice == den && (q & 1));
    *R = q + (uint64_t)up;
    *dist = up ? den - r : r;
    *below = !up;
}

/* whether R, at dist (times Den) from |v| 10^k on the side below says,
 * reads back as v: c dist < rhs (c = 2, 4 below a power of two), or
 * equal with m even (strtod rounding half to even) */
static int reads_back(uint64_t m, u128 dist, u128 rhs, int below)
{
    const int c = below && m == (1ULL << 52) ? 4 : 2;
    const u128 lhs = dist * (u128)c;
    return lhs < rhs || (lhs == rhs && (m & 1) == 0);
}

/* |v| 10^k at P digits, truncated: q + r / den with 10^(P-1) <= q < 10^P
 * (split's, with k = P - 1 - x10).  Its P, P - 1 and P - 2 digits are
 * all rounded from it: |v| 10^(k-j) = (q + r / den) / 10^j, so
 * q div 10^j + ((q mod 10^j) den + r) / (10^j den), and the read-back
 * bound 2^e 10^(k-j) (10^j den) is the same rhs.  The shortest form
 * scales once, at 17 digits, for its 17, 16 and 15. */
struct scale {
    uint64_t m, q;
    u128 r, den, rhs;
    int x10, P;
};

static inline int scale_at(double v, int P, struct scale *s)
{
    uint64_t bits;
    memcpy(&bits, &v, sizeof bits);
    const int E = (int)((bits >> 52) & 0x7ff);
    if (E == 0 || E == 0x7ff) /* zero, subnormal, inf, nan */
        return -1;
    s->m = (bits & ((1ULL << 52) - 1)) | (1ULL << 52);
    s->P = P;
    const int e = E - 1075;
    /* 2^(e+52) <= |v| < 2^(e+53): x10 is floor((e+52) log10 2) or one
     * more; floor(x log10 2) for |x| < 1650, or one short */
    int x10 = ((e + 52) * 78913) >> 18;
    for (int tries = 0; tries < 3; tries++) {
        u128 q;
        if (split(s->m, e, P - 1 - x10, &q, &s->r, &s->den, &s->rhs) != 0)
            return -1;
        if (q >= (u128)P10[P]) {
            x10++;
        } else if (q < (u128)P10[P - 1]) {
            x10--;
        } else {
            s->q = (uint64_t)q;
            s->x10 = x10;
            return 0;
        }
    }
    return -1;
}

/* The P = s->P - j (j = 0, 1, 2) significant digits of |v| from its
 * scaling, and whether they read back as v; -1 where 10^j den would not
 * stay below 2^121 (100 den and 4 times a distance below 2^128) */
static inline int round_at(const struct scale *s, int P, struct digits *d)
{
    static const unsigned D10[3] = {1, 10, 100};
    const unsigned D = D10[s->P - P];
    if (D > 1 && (s->den >> 119) != 0)
        return -1;
    uint64_t R;
    u128 dist;
    int below;
    round_half_even(s->q / D, (u128)(s->q % D) * s->den + s->r, s->den * D, &R, &dist, &below);
    d->x10 = s->x10;
    if (R == P10[P]) { /* rounded up to the next decade: the same number */
        R = P10[P - 1];
        d->x10++;
    }
    d->R = R;
    d->reads_back = reads_back(s->m, dist, s->rhs, below);
    return 0;
}

/* round(|v| 10^dec), 0 <= dec <= 17; -1 where printf is to do it (|v|
 * from about 1e17, or beyond the exact range) */
static int fixed(double v, int dec, uint64_t *R)
{
    uint64_t bits;
    memcpy(&bits, &v, sizeof bits);
    const int E = (int)((bits >> 52) & 0x7ff);
    if (E == 0x7ff)
        return -1;
    if (E == 0 || fabs(v) < 1e-19) { /* zero, subnormal, below half the last digit */
        *R = 0;
        return 0;
    }
    const uint64_t m = (bits & ((1ULL << 52) - 1)) | (1ULL << 52);
    u128 q, r, den, rhs, dist;
    int below;
    if (split(m, E - 1075, dec, &q, &r, &den, &rhs) != 0 || q >= (u128)P10[19])
        return -1;
    round_half_even((uint64_t)q, r, den, R, &dist, &below);
    return 0;
}

#else /* no 128-bit integers: printf does every number */
struct scale {
    int unused;
};

static inline int scale_at(double v, int P, struct scale *s)
{
    (void)v;
    (void)P;
    (void)s;
    return -1;
}

static inline int round_at(const struct scale *s, int P, struct digits *d)
{
    (void)s;
    (void)P;
    (void)d;
    return -1;
}

static int fixed(double v, int dec, uint64_t *R)
{
    (void)v;
    (void)dec;
    (void)R;
    return -1;
}
#endif

/* The P significant digits of |v|, and whether they read back as v;
 * -1 where printf is to do it */
static int decimal(double v, int P, struct digits *d)
{
    struct scale s;
    return scale_at(v, P, &s) == 0 ? round_at(&s, P, d) : -1;
}

static const char pairs[201] = "00010203040506070809101112131415161718192021222324"
                               "25262728293031323334353637383940414243444546474849"
                               "50515253545556575859606162636465666768697071727374"
                               "75767778798081828384858687888990919293949596979899";

/* v < 10^8 as exactly 8 digits (32-bit arithmetic: cheaper divisions) */
static void put8(char *p, uint32_t v)
{
    const uint32_t hi = v / 10000, lo = v % 10000;
    memcpy(p, pairs + 2 * (hi / 100), 2);
    memcpy(p + 2, pairs + 2 * (hi % 100), 2);
    memcpy(p + 4, pairs + 2 * (lo / 100), 2);
    memcpy(p + 6, pairs + 2 * (lo % 100), 2);
}

/* The decimal digits of v into out, most significant first, with leading
 * zeros to at least min (<= 20) of them; their count */
static int utoa_min(uint64_t v, int min, char *out)
{
    int n = min > 1 ? min : 1;
    while (n < 20 && v >= P10[n])
        n++;
    char *p = out + n; /* filled from the right, 8 digits at a time */
    for (; p - out > 8; v /= 100000000) {
        p -= 8;
        put8(p, (uint32_t)(v % 100000000));
    }
    uint32_t w = (uint32_t)v; /* at most 8 digits left */
    for (; w >= 100; w /= 100) {
        p -= 2;
        memcpy(p, pairs + 2 * (w % 100), 2);
    }
    if (w >= 10) {
        p -= 2;
        memcpy(p, pairs + 2 * w, 2);
    } else {
        *--p = (char)('0' + w);
    }
    while (p > out)
        *--p = '0';
    return n;
}

/* %.{P}g of the digits of d (sign: v's) */
static int format_g(char *buf, int negative, const struct digits *d, int P)
{
    char dig[20];
    utoa_min(d->R, P, dig); /* P digits: 10^(P-1) <= R < 10^P */
    int nd = P;
    while (nd > 1 && dig[nd - 1] == '0')
        nd--;
    char *p = buf;
    if (negative)
        *p++ = '-';
    const int x = d->x10;
    if (x < -4 || x >= P) {
        *p++ = dig[0];
        if (nd > 1) {
            *p++ = '.';
            memcpy(p, dig + 1, (size_t)(nd - 1));
            p += nd - 1;
        }
        *p++ = 'e';
        *p++ = x < 0 ? '-' : '+';
        int ax = x < 0 ? -x : x;
        if (ax >= 100) {
            *p++ = (char)('0' + ax / 100);
            ax %= 100;
        }
        *p++ = (char)('0' + ax / 10);
        *p++ = (char)('0' + ax % 10);
    } else if (x >= 0) {
        memcpy(p, dig, (size_t)(x + 1));
        p += x + 1;
        if (nd > x + 1) {
            *p++ = '.';
            memcpy(p, dig + x + 1, (size_t)(nd - x - 1));
            p += nd - x - 1;
        }
    } else {
        *p++ = '0';
        *p++ = '.';
        for (int i = 0; i < -x - 1; i++)
            *p++ = '0';
        memcpy(p, dig, (size_t)nd);
        p += nd;
    }
    *p = '\0';
    return (int)(p - buf);
}

int numfmt_g(char *buf, double v, int prec)
{
    if (v == 0.0) { /* printf's "0" and "-0" */
        char *p = buf;
        if (signbit(v))
            *p++ = '-';
        *p++ = '0';
        *p = '\0';
        return (int)(p - buf);
    }
    struct digits d;
    if (prec >= 1 && prec <= 17 && decimal(v, prec, &d) == 0)
        return format_g(buf, signbit(v) != 0, &d, prec);
    return snprintf(buf, NUMFMT_MAX, "%.*g", prec, v);
}

int numfmt_f(char *buf, double v, int dec)
{
    uint64_t R;
    if (dec < 0 || dec > 17 || !isfinite(v))
        return -1;
    if (fixed(v, dec, &R) != 0 || R >= P10[19]) {
        /* printf's, where the arithmetic cannot (no 128-bit integers, or
         * 20 digits and more), if its text fits */
        char t[NUMFMT_MAX];
        const int n = snprintf(t, sizeof t, "%.*f", dec, v);
        if (n < 0 || n >= (int)sizeof t)
            return -1;
        memcpy(buf, t, (size_t)n + 1);
        return n;
    }
    char dig[20];
    const int nd = utoa_min(R, dec + 1, dig); /* "0.05", not ".05" */
    char *p = buf;
    if (signbit(v))
        *p++ = '-';
    memcpy(p, dig, (size_t)(nd - dec));
    p += nd - dec;
    if (dec > 0) {
        *p++ = '.';
        memcpy(p, dig + nd - dec, (size_t)dec);
        p += dec;
    }
    *p = '\0';
    return (int)(p - buf);
}

/* an integer's digits, |n| < 1e15 */
static int format_int(char *buf, long long n)
{
    char *p = buf;
    if (n < 0)
        *p++ = '-';
    p += utoa_min(n < 0 ? 0ULL - (unsigned long long)n : (unsigned long long)n, 1, p);
    *p = '\0';
    return (int)(p - buf);
}

/* v's P significant digits and whether they read back: by integer
 * arithmetic (digits, formatted only if written), or printf's text and
 * strtod's reading of it where that cannot */
struct candidate {
    int P, exact;
    struct digits d;
    char text[NUMFMT_MAX];
    int reads_back;
};

static inline void candidate(double v, int P, const struct scale *s, struct candidate *c)
{
    c->P = P;
    c->exact = (s && round_at(s, P, &c->d) == 0) || decimal(v, P, &c->d) == 0;
    if (c->exact) {
        c->reads_back = c->d.reads_back;
    } else {
        snprintf(c->text, sizeof c->text, "%.*g", P, v);
        c->reads_back = strtod(c->text, NULL) == v;
    }
}

static int write_candidate(char *buf, double v, const struct candidate *c)
{
    if (c->exact)
        return format_g(buf, signbit(v) != 0, &c->d, c->P);
    const size_t n = strlen(c->text);
    memcpy(buf, c->text, n + 1);
    return (int)n;
}

int numfmt_exact(char *buf, double v)
{
    if (v == 0.0) {
        buf[0] = '0';
        buf[1] = '\0';
        return 1;
    }
    if (fabs(v) < 1e15 && v == (double)(long long)v)
        return format_int(buf, (long long)v);
    /* Most computed numbers need 17 digits: 16 first, and 15 only if 16
     * reads back, else 17 (which always does).  Where the interval is the
     * same on both sides, 15 digits that read back mean 16 do (the nearest
     * 16 are no farther than the 15 with a 0 appended); below a power of
     * two it is half as wide, and 15 can read back when 16 do not
     * (2^-645: 6.84940421565126e-195), so there 15 are tried too. */
    uint64_t bits;
    memcpy(&bits, &v, sizeof bits);
    const int pow2 = (bits & ((1ULL << 52) - 1)) == 0;
    struct scale at17;
    const struct scale *s = scale_at(v, 17, &at17) == 0 ? &at17 : NULL;
    struct candidate c16, c15, c17;
    candidate(v, 16, s, &c16);
    if (c16.reads_back || pow2) {
        candidate(v, 15, s, &c15);
        if (c15.reads_back)
            return write_candidate(buf, v, &c15);
    }
    if (c16.reads_back)
        return write_candidate(buf, v, &c16);
    candidate(v, 17, s, &c17);
    return write_candidate(buf, v, &c17);
}
