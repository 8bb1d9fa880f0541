/* Handling-quality criteria from a file: Level boundaries over the
 * metrics of hq.h, each with its source (doc/hq-criteria.md describes the
 * file).  No boundary ships with the toolkit: a criterion is what its file
 * says, and its file must say where it comes from.
 *
 * A criterion is one of
 *   - two boundary polylines (level12, level23) over a metric pair (x, y):
 *     better = above/below: y as a function of x (x strictly increasing
 *     along the line), the better Level above/below it; better = left/
 *     right: x as a function of y (y strictly increasing), the better
 *     Level left/right of it.  Between points the line is straight; beyond
 *     its ends (x outside [x_first, x_last] for above/below) no Level
 *     (beyond = none, the default) or the end value held (beyond =
 *     extend: the line continued horizontally for above/below, vertically
 *     for left/right);
 *   - two polygons over (x, y): the Level 1 region, the Level 2 region
 *     (which may include the Level 1 region); outside both, Level 3;
 *   - two thresholds over one metric x (no y): better = greater or less.
 * Levels are decided in order: Level 1 where the point is on the better
 * side of level12 (inside the Level 1 region), else Level 2 where it is on
 * the better side of level23 (inside the Level 2 region), else Level 3.  A
 * point on a boundary (within 1e-12 of it, relative to the boundary's
 * extent) gets the better Level with on_boundary = better, the worse with
 * on_boundary = worse (the default).  A metric that is NaN gives no Level. */
#ifndef JETPACK_HQ_CRITERIA_H
#define JETPACK_HQ_CRITERIA_H

#include <stddef.h>

#include "jetpack/export.h"
#include "jetpack/hq.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The metrics a criterion can name: the numeric columns of jp-lin --hq,
 * by the same names and in the same units (jp-sweep --hq prints some of
 * them per speed, as NAME with _<V>mps before the unit). */
enum jp_hq_metric {
    JP_HQM_MAX_REAL,                                                /* max_real_1ps */
    JP_HQM_PITCH_BW, JP_HQM_PITCH_BW_PHASE, JP_HQM_PITCH_BW_GAIN, JP_HQM_PITCH_W180,
    JP_HQM_PITCH_TAU_P,
    JP_HQM_ROLL_BW, JP_HQM_ROLL_BW_PHASE, JP_HQM_ROLL_BW_GAIN, JP_HQM_ROLL_W180, JP_HQM_ROLL_TAU_P,
    JP_HQM_YAW_BW, JP_HQM_YAW_BW_PHASE, JP_HQM_YAW_BW_GAIN, JP_HQM_YAW_W180, JP_HQM_YAW_TAU_P,
    JP_HQM_HEAVE_GAIN, JP_HQM_HEAVE_T, JP_HQM_HEAVE_TAU, JP_HQM_HEAVE_R2,
    JP_HQM_MIDTERM_WN, JP_HQM_MIDTERM_DAMPING, JP_HQM_OSCILLATORY_MODES,
    JP_HQ_NMETRICS
};

/* A metric's name ("pitch_bw_radps"), NULL out of range; its index by
 * name, or -1. */
JP_API const char *jp_hq_metric_name(int metric);
JP_API int jp_hq_metric_find(const char *name);

/* Every metric of a point as jp-lin --hq prints it (the heave fit's NaN
 * where it failed); p NULL: all NaN; mt NULL: the mid-term ones NaN. */
JP_API void jp_hq_metrics(const struct jp_hq_point *p, const struct jp_hq_midterm *mt,
                          double v[JP_HQ_NMETRICS]);

#define JP_HQC_MAX 16      /* criteria in a file */
#define JP_HQC_MAXPTS 64   /* points of a boundary */
#define JP_HQC_NAME_LEN 48 /* a criterion's name: letters, digits, _ (at most 47) */
#define JP_HQC_TEXT_LEN 1024

enum jp_hqc_form { JP_HQC_POLYLINE, JP_HQC_POLYGON, JP_HQC_THRESHOLD };
enum jp_hqc_side { JP_HQC_NONE, JP_HQC_ABOVE, JP_HQC_BELOW, JP_HQC_LEFT, JP_HQC_RIGHT,
                   JP_HQC_GREATER, JP_HQC_LESS };

struct jp_hqc_boundary {
    int n;                          /* points (a threshold: 1, its value in x[0]) */
    double x[JP_HQC_MAXPTS], y[JP_HQC_MAXPTS];
    int line;                       /* its line in the file */
};

struct jp_hq_criterion {
    char name[JP_HQC_NAME_LEN];
    char source[JP_HQC_TEXT_LEN];   /* document, paragraph, figure: never empty */
    char response_type[JP_HQC_TEXT_LEN], task[JP_HQC_TEXT_LEN]; /* text, may be empty */
    int x, y;                       /* enum jp_hq_metric; y -1 for a threshold */
    int form;                       /* enum jp_hqc_form */
    int better;                     /* enum jp_hqc_side (NONE for polygons) */
    int extend;                     /* polylines: 1 beyond = extend, 0 beyond = none */
    int on_boundary_better;         /* 1: a point on a boundary gets the better Level */
    struct jp_hqc_boundary b[2];    /* level12 and level23, or the Level 1 and 2 regions */
    int line;                       /* the line of its [NAME] */
};

struct jp_hq_criteria {
    int n;
    struct jp_hq_criterion c[JP_HQC_MAX];
};

/* Reads a criteria file (path; or text, named name in messages).  Returns
 * the criteria (free with jp_hq_criteria_free), or NULL with every error
 * in err as "FILE:LINE: what" lines. */
JP_API struct jp_hq_criteria *jp_hq_criteria_load(const char *path, char *err, size_t errlen);
JP_API struct jp_hq_criteria *jp_hq_criteria_load_string(const char *text, const char *name,
                                                         char *err, size_t errlen);
JP_API void jp_hq_criteria_free(struct jp_hq_criteria *c);

/* The Level of the point (x, y) (y ignored for a threshold): 1, 2 or 3, or
 * 0 for none (x or y NaN, or outside a polyline's domain). */
JP_API int jp_hq_level_at(const struct jp_hq_criterion *c, double x, double y);
/* The same for a point's metrics (jp_hq_metrics). */
JP_API int jp_hq_level(const struct jp_hq_criterion *c, const double metrics[JP_HQ_NMETRICS]);

#ifdef __cplusplus
}
#endif

#endif
