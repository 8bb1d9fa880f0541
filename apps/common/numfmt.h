/* Numbers for the apps' files, as printf writes them, without printf's
 * multiple-precision conversion where exact 128-bit integer arithmetic
 * does (|v| from about 1e-5 to 1e38; printf itself elsewhere).
 *
 * numfmt_g is printf's "%.*g" of a finite double (round half to even on
 * the exact binary value, as glibc); numfmt_exact is the shortest of
 * "%.15g", "%.16g" and "%.17g" that reads back (strtod) as the same
 * double.  Both write the same bytes as those printf and strtod calls:
 * tests/test_numfmt.c compares them over millions of doubles.
 */
#ifndef JP_NUMFMT_H
#define JP_NUMFMT_H

#define NUMFMT_MAX 32 /* buffer size for either (with the terminating NUL) */

/* v finite, 1 <= prec <= 17; returns the length written to buf */
int numfmt_g(char *buf, double v, int prec);

/* printf's "%.{dec}f" of v, 0 <= dec <= 17 (by printf itself beyond 19
 * digits or without 128-bit integers); -1, nothing written, where v is not
 * finite or the text would not fit in NUMFMT_MAX bytes: the caller's
 * printf then */
int numfmt_f(char *buf, double v, int dec);

/* v finite; "0" for either zero, an integer below 1e15 as its digits
 * (what %.15g writes for it); returns the length */
int numfmt_exact(char *buf, double v);

#endif
