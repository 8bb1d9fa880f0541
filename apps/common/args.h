/* Numbers, ranges and lists of the options: decimal numbers only, each
 * read whole, with the errors that name the option and the value. */
#ifndef JETPACK_APPS_ARGS_H
#define JETPACK_APPS_ARGS_H

#include <stddef.h>

struct cli;

/* strtod for a decimal number only (no hex, inf or nan; a subnormal is a
 * number, an overflow is not); 0 on success, *end after the number. */
int cli_strtod(const char *s, char **end, double *v);

/* Parses exactly n comma-separated numbers, or dies naming the option. */
void cli_numbers(const struct cli *c, const char *opt, const char *s, double *out, int n);

/* strlen(seps) + 1 numbers separated by the characters of seps in turn
 * ("1,2,3:4:5" with ",,::"), each read whole: 0, or -1 if s is not that. */
int cli_parse_seq(const char *s, const char *seps, double *v);

/* One number in [lo, hi] (its unit named in the message), or dies naming
 * the option and the value. */
double cli_number_in(const struct cli *c, const char *opt, const char *s, double lo, double hi,
                     const char *unit);
/* Dies naming the option, its value s and the range unless lo <= v <= hi. */
void cli_check_range(const struct cli *c, const char *opt, const char *s, double v, double lo,
                     double hi, const char *unit);

/* Parses A:B:STEP (or a single value A) into a list; returns the count.
 * STEP may be negative to go down; it is an error if it is 0, has the
 * wrong sign or is below the values' resolution.  The values are the
 * decimals as written (A + k STEP computed exactly for decimal input: 0 is
 * 0, 24 is 24).  Dies for a bad range.  *out is malloc'ed. */
int cli_range(const struct cli *c, const char *opt, const char *s, double **out);

/* A:B:STEP, or a list v1,v2,...; as cli_range. */
int cli_list(const struct cli *c, const char *opt, const char *s, double **out);

/* The same without dying: the count, or -1 with the reason in err (then
 * *out is NULL).  For the fuzzers and for callers that go on. */
int cli_parse_range(const char *s, double **out, char *err, size_t errlen);
int cli_parse_list(const char *s, double **out, char *err, size_t errlen);

/* Comma-separated decimal numbers of one line (stdin points): the count
 * (values past cap are counted, not stored), or -1 with the 1-based field
 * that is not a number in *bad_field. */
int cli_parse_fields(const char *s, double *v, int cap, int *bad_field);

#endif
