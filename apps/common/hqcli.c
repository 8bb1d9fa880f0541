/* --hq-criteria FILE: see hqcli.h. */
#include <math.h>
#include <stdlib.h>

#include "hqcli.h"

const char hqcli_help[] =
    "  --hq-criteria FILE  with --hq: Level verdicts by the criteria of FILE\n"
    "                      (doc/hq-criteria.md; none ships with the toolkit): a\n"
    "                      level_NAME column per criterion (1, 2, 3, or NaN where\n"
    "                      a metric is missing or outside the criterion's domain)\n"
    "                      and source_NAME, the document, paragraph and figure\n"
    "                      its boundaries come from\n";

int hqcli_option(struct hqcli *h, const struct cli *c, int argc, char **argv, int *i)
{
    const char *s = argv[*i];
    if (strcmp(s, "--hq-criteria"))
        return 0;
    h->path = cli_value(c, argc, argv, i);
    return 1;
}

void hqcli_load(struct hqcli *h, const struct cli *c, int hq, const char *needs)
{
    if (!h->path)
        return;
    if (!hq)
        cli_die(c, "--hq-criteria %s needs %s: the Levels are of the handling-quality metrics",
                h->path, needs);
    char err[4096];
    h->crit = jp_hq_criteria_load(h->path, err, sizeof err);
    if (!h->crit)
        cli_die(c, "--hq-criteria: %s", err);
    for (int k = 0; k < h->crit->n; k++) {
        cli_join(h->level[k], sizeof h->level[k], "level_", h->crit->c[k].name, "");
        cli_join(h->source[k], sizeof h->source[k], "source_", h->crit->c[k].name, "");
    }
}

int hqcli_n(const struct hqcli *h)
{
    return h->crit ? h->crit->n : 0;
}

int hqcli_columns(const struct hqcli *h, int n0, const char *const *names0, const int *text0,
                  const char **names, int *text)
{
    const int n = hqcli_n(h);
    for (int k = 0; k < n0; k++) {
        names[k] = names0[k];
        text[k] = text0[k];
    }
    for (int k = 0; k < n; k++) {
        names[n0 + k] = h->level[k];
        text[n0 + k] = 0;
        names[n0 + n + k] = h->source[k];
        text[n0 + n + k] = 1;
    }
    return n0 + 2 * n;
}

int hqcli_levels(const struct hqcli *h, const struct jp_hq_point *p,
                 const struct jp_hq_midterm *mt, double *v)
{
    const int n = hqcli_n(h);
    double m[JP_HQ_NMETRICS];
    jp_hq_metrics(p, mt, m);
    for (int k = 0; k < n; k++) {
        const int l = jp_hq_level(&h->crit->c[k], m);
        v[k] = l ? l : NAN;
    }
    return n;
}

int hqcli_sources(const struct hqcli *h, const char **tx)
{
    const int n = hqcli_n(h);
    for (int k = 0; k < n; k++)
        tx[k] = h->crit->c[k].source;
    return n;
}

int hqcli_row(const struct hqcli *h, const struct jp_hq_point *p, const struct jp_hq_midterm *mt,
              double *v, const char **tx)
{
    const int n = hqcli_levels(h, p, mt, v);
    hqcli_sources(h, tx + n);
    return 2 * n;
}

void hqcli_free(struct hqcli *h)
{
    jp_hq_criteria_free(h->crit);
    h->crit = NULL;
}
