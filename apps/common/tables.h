/* Output as an aligned table, CSV or JSON: tables, the line buffer, and
 * the writers of numbers (shortest round trip, %.17g, %g by numfmt) and
 * strings (JSON, Octave) that every output goes through. */
#ifndef JETPACK_APPS_TABLES_H
#define JETPACK_APPS_TABLES_H

#include <stdio.h>
#include <string.h>

enum cli_format { FMT_TABLE, FMT_CSV, FMT_JSON };

/* A table of numbers and strings, printed in one of the three formats. */
struct table;
struct table *table_new(int ncol, const char *const *names, const int *is_text);
void table_free(struct table *t);
/* Adds a row; values[i] is used for number columns, texts[i] for text ones.
 * A NaN number is a blank cell: "-" in a table, NaN in CSV (pandas and
 * Octave's dlmread read it as NaN; an empty field would read as 0 in
 * Octave), null in JSON. */
void table_row(struct table *t, const double *values, const char *const *texts);
int table_rows(const struct table *t);
void table_print(const struct table *t, enum cli_format f, FILE *out);

/* A table streamed row by row, in the bytes table_print writes (t gives
 * the columns): CSV (its header line with header), JSON ("[\n" with
 * header; rows_before rows already written before this run's, for the
 * commas), or the aligned table, whose rows wait in a temporary file (the
 * widths need all of them) until tstream_close.  tstream_close with
 * finish writes the end (JSON's bracket, the aligned table) and frees. */
struct tstream;
struct tstream *tstream_open(const struct table *t, enum cli_format f, FILE *out, int header,
                             long rows_before);
void tstream_row(struct tstream *s, const double *values, const char *const *texts);
long tstream_rows(const struct tstream *s);
void tstream_close(struct tstream *s, int finish);

/* A number for CSV: the shortest form that reads back exactly, NaN, Inf. */
void cli_csv_number(FILE *out, double v);
/* A finite number as printf's "%.17g" of v + 0.0 writes it (17 digits,
 * the .m and JSON matrices' form), by numfmt: the same bytes, faster. */
void cli_number17(FILE *out, double v);
/* printf's "%.{prec}g" of v, 1 <= prec <= 17, the same bytes (numfmt.h),
 * without printf's conversion for most finite numbers */
void cli_g(FILE *out, double v, int prec);

/* Writes s as a JSON string, quoted and escaped. */
void cli_json_string(FILE *out, const char *s);
/* A JSON number: the shortest form that reads back exactly; null for NaN
 * or an infinity (JSON has neither). */
void cli_json_number(FILE *out, double v);

/* Text gathered 4 KB at a time and written to out in one call: a file of
 * thousands of small pieces (a table's cells, a matrix's numbers) costs
 * a stdio call each otherwise, more than their digits.  Everything put
 * reaches out at lb_flush, in order; write nothing to out directly in
 * between.  The lb_ writers put the same text as the cli_ ones above. */
struct lbuf {
    FILE *out;
    size_t n;
    char b[4096];
};
void lb_init(struct lbuf *l, FILE *out);
void lb_put_slow(struct lbuf *l, const char *s, size_t len); /* flushes first */
/* inline: most pieces are a few bytes, often of a constant length */
static inline void lb_put(struct lbuf *l, const char *s, size_t len)
{
    if (l->n + len <= sizeof l->b) {
        memcpy(l->b + l->n, s, len);
        l->n += len;
    } else {
        lb_put_slow(l, s, len);
    }
}
static inline void lb_str(struct lbuf *l, const char *s) { lb_put(l, s, strlen(s)); }
void lb_printf(struct lbuf *l, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
void lb_csv_number(struct lbuf *l, double v);
void lb_number17(struct lbuf *l, double v);
void lb_g(struct lbuf *l, double v, int prec);
/* s as a JSON string: quoted, a quote, a backslash and every control byte
 * (and DEL) escaped, valid UTF-8 as it is, and each byte that is no UTF-8
 * character \ufffd (the replacement character): always valid JSON */
void lb_json_string(struct lbuf *l, const char *s);
/* s as Octave/MATLAB text: in a % comment (quoted 0) or a single-quoted
 * string (quoted 1: a quote doubled); a control byte (a CR would end the
 * comment and start code) or a byte of no UTF-8 character written as
 * U+FFFD in UTF-8 */
void lb_octave_text(struct lbuf *l, const char *s, int quoted);
/* a JSON object's key, quoted and escaped, with its separators: ", \"key\": "
 * (no comma before the first) */
void lb_json_key(struct lbuf *l, int not_first, const char *key);
void lb_flush(struct lbuf *l);

/* For the streamed tables (stream.c): a JSON number as cli_json_number
 * puts it, and a CSV number as cli_csv_number writes it into b (NUMFMT_MAX
 * bytes), its length. */
void lb_json_number(struct lbuf *l, double v);
int cli_csv_cell(char *b, double v);

#endif
