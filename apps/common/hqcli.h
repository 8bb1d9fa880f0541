/* --hq-criteria FILE of jp-lin --hq and jp-sweep --hq: handling-quality
 * criteria from a file (doc/hq-criteria.md) and their output columns: one
 * Level column per criterion (level_NAME; jp-sweep: level_NAME_<V>mps per
 * speed), 1, 2, 3 or NaN for none, and one text column per criterion with
 * its source (source_NAME), so that every CSV, JSON or table row says
 * where its Levels come from. */
#ifndef JETPACK_APPS_HQCLI_H
#define JETPACK_APPS_HQCLI_H

#include "cli.h"

struct hqcli {
    const char *path;            /* --hq-criteria FILE, or NULL */
    struct jp_hq_criteria *crit; /* loaded by hqcli_load; NULL without the option */
    char level[JP_HQC_MAX][JP_HQC_NAME_LEN + 8], source[JP_HQC_MAX][JP_HQC_NAME_LEN + 8];
};

/* the option's lines for --help */
extern const char hqcli_help[];

/* Consumes --hq-criteria FILE at argv[*i]: 1 if it was it. */
int hqcli_option(struct hqcli *h, const struct cli *c, int argc, char **argv, int *i);
/* After the options: with --hq-criteria, refuses it without hq (what
 * needs, e.g. "--hq"), then loads the file or dies with its errors (file
 * and line, status 2). */
void hqcli_load(struct hqcli *h, const struct cli *c, int hq, const char *needs);
/* The number of criteria (0 without the option). */
int hqcli_n(const struct hqcli *h);
/* names0 (n0 columns, is_text text0) with the Level columns then the
 * source columns appended, into names and text; their total count. */
int hqcli_columns(const struct hqcli *h, int n0, const char *const *names0, const int *text0,
                  const char **names, int *text);
/* A row's appended block (after its own n0 columns): the Levels of the
 * point's metrics into v[0 .. n), the sources into tx[n .. 2n); p NULL: no
 * Level.  Returns 2n. */
int hqcli_row(const struct hqcli *h, const struct jp_hq_point *p, const struct jp_hq_midterm *mt,
              double *v, const char **tx);
/* The Levels alone into v[0 .. n) (jp-sweep: per speed); returns n. */
int hqcli_levels(const struct hqcli *h, const struct jp_hq_point *p,
                 const struct jp_hq_midterm *mt, double *v);
/* The sources alone into tx[0 .. n); returns n. */
int hqcli_sources(const struct hqcli *h, const char **tx);
void hqcli_free(struct hqcli *h);

#endif
