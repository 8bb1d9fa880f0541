/* Handling-quality criteria from a file; see hq_criteria.h and
 * doc/hq-criteria.md.  The file is read by this module's own line reader
 * (INI-like: [NAME] sections, key = value lines, whole-line comments), not
 * by inih: a source may hold ';' and '#', and a value may be long. */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "jetpack/hq_criteria.h"
#include "../model/loader.h"

static const char *const metric_names[JP_HQ_NMETRICS] = {
    "max_real_1ps",
    "pitch_bw_radps", "pitch_bw_phase_radps", "pitch_bw_gain_radps", "pitch_w180_radps",
    "pitch_tau_p_s",
    "roll_bw_radps", "roll_bw_phase_radps", "roll_bw_gain_radps", "roll_w180_radps",
    "roll_tau_p_s",
    "yaw_bw_radps", "yaw_bw_phase_radps", "yaw_bw_gain_radps", "yaw_w180_radps", "yaw_tau_p_s",
    "heave_gain", "heave_T_s", "heave_tau_s", "heave_r2",
    "midterm_wn_radps", "midterm_damping", "oscillatory_modes"};

const char *jp_hq_metric_name(int metric)
{
    return metric >= 0 && metric < JP_HQ_NMETRICS ? metric_names[metric] : NULL;
}

int jp_hq_metric_find(const char *name)
{
    for (int k = 0; k < JP_HQ_NMETRICS; k++)
        if (!strcmp(name, metric_names[k]))
            return k;
    return -1;
}

void jp_hq_metrics(const struct jp_hq_point *p, const struct jp_hq_midterm *mt,
                   double v[JP_HQ_NMETRICS])
{
    for (int k = 0; k < JP_HQ_NMETRICS; k++)
        v[k] = NAN;
    if (p) {
        v[JP_HQM_MAX_REAL] = p->max_real;
        const struct jp_hq_bandwidth *b[3] = {&p->pitch, &p->roll, &p->yaw};
        for (int q = 0; q < 3; q++) {
            v[JP_HQM_PITCH_BW + 5 * q] = b[q]->w_bw;
            v[JP_HQM_PITCH_BW_PHASE + 5 * q] = b[q]->w_bw_phase;
            v[JP_HQM_PITCH_BW_GAIN + 5 * q] = b[q]->w_bw_gain;
            v[JP_HQM_PITCH_W180 + 5 * q] = b[q]->w180;
            v[JP_HQM_PITCH_TAU_P + 5 * q] = b[q]->tau_p;
        }
        if (p->heave_ok) {
            v[JP_HQM_HEAVE_GAIN] = p->heave.K;
            v[JP_HQM_HEAVE_T] = p->heave.T;
            v[JP_HQM_HEAVE_TAU] = p->heave.tau;
            v[JP_HQM_HEAVE_R2] = p->heave.r2;
        }
    }
    if (mt) {
        v[JP_HQM_MIDTERM_WN] = mt->wn;
        v[JP_HQM_MIDTERM_DAMPING] = mt->damping;
        v[JP_HQM_OSCILLATORY_MODES] = mt->n_oscillatory;
    }
}

/* ---- geometry ----------------------------------------------------------- */

enum { WORSE = -1, ON = 0, BETTER = 1, UNDEFINED = 2 };

/* +1 where a greater dependent value is better */
static int side_sign(int better)
{
    return better == JP_HQC_ABOVE || better == JP_HQC_RIGHT || better == JP_HQC_GREATER ? 1 : -1;
}

/* a polyline's dependent value at u: w = f(u); UNDEFINED outside its
 * domain unless extended */
static int line_value(const struct jp_hqc_boundary *b, int by_y, int extend, double u, double *f)
{
    const double *U = by_y ? b->y : b->x, *W = by_y ? b->x : b->y;
    const int n = b->n;
    if (u < U[0] || u > U[n - 1]) {
        if (!extend)
            return UNDEFINED;
        *f = u < U[0] ? W[0] : W[n - 1];
        return 0;
    }
    int i = 0;
    while (i + 2 < n && u > U[i + 1])
        i++;
    if (u == U[i])
        *f = W[i];
    else if (u == U[i + 1])
        *f = W[i + 1];
    else
        *f = W[i] + (u - U[i]) / (U[i + 1] - U[i]) * (W[i + 1] - W[i]);
    return 0;
}

/* the boundary's scale for the on-boundary tolerance: its largest
 * dependent value in magnitude (0: exact comparison) */
static double dep_scale(const struct jp_hqc_boundary *b, int by_y)
{
    double s = 0.0;
    for (int i = 0; i < b->n; i++)
        s = fmax(s, fabs(by_y ? b->x[i] : b->y[i]));
    return s;
}

/* which side of a polyline or threshold the point is on */
static int line_side(const struct jp_hq_criterion *c, const struct jp_hqc_boundary *b, double x,
                     double y)
{
    double u, w, f;
    int by_y = 0;
    if (c->form == JP_HQC_THRESHOLD) {
        u = w = x;
        f = b->x[0];
    } else {
        by_y = c->better == JP_HQC_LEFT || c->better == JP_HQC_RIGHT;
        u = by_y ? y : x;
        w = by_y ? x : y;
        if (line_value(b, by_y, c->extend, u, &f) == UNDEFINED)
            return UNDEFINED;
    }
    const double tol = 1e-12 * (c->form == JP_HQC_THRESHOLD ? fabs(f) : dep_scale(b, by_y));
    if (fabs(w - f) <= tol)
        return ON;
    return side_sign(c->better) * (w - f) > 0 ? BETTER : WORSE;
}

/* inside (BETTER), on an edge or vertex (ON) or outside (WORSE) a simple
 * polygon; in coordinates scaled to its bounding box, where the
 * on-boundary tolerance is 1e-12 */
static int polygon_side(const struct jp_hqc_boundary *b, double x, double y)
{
    double x0 = b->x[0], x1 = b->x[0], y0 = b->y[0], y1 = b->y[0];
    for (int i = 1; i < b->n; i++) {
        x0 = fmin(x0, b->x[i]);
        x1 = fmax(x1, b->x[i]);
        y0 = fmin(y0, b->y[i]);
        y1 = fmax(y1, b->y[i]);
    }
    const double sx = x1 - x0, sy = y1 - y0; /* > 0: the area is not zero */
    const double px = (x - x0) / sx, py = (y - y0) / sy;
    int inside = 0;
    for (int i = 0, j = b->n - 1; i < b->n; j = i++) {
        const double ax = (b->x[j] - x0) / sx, ay = (b->y[j] - y0) / sy;
        const double bx = (b->x[i] - x0) / sx, by = (b->y[i] - y0) / sy;
        if ((x == b->x[i] && y == b->y[i]) || (x == b->x[j] && y == b->y[j]))
            return ON; /* a vertex, exactly */
        const double ex = bx - ax, ey = by - ay, l2 = ex * ex + ey * ey;
        double t = ((px - ax) * ex + (py - ay) * ey) / l2;
        t = t < 0.0 ? 0.0 : t > 1.0 ? 1.0 : t;
        const double dx = px - (ax + t * ex), dy = py - (ay + t * ey);
        if (sqrt(dx * dx + dy * dy) <= 1e-12)
            return ON;
        if ((ay > py) != (by > py) && px < ax + (py - ay) / (by - ay) * ex)
            inside = !inside;
    }
    return inside ? BETTER : WORSE;
}

int jp_hq_level_at(const struct jp_hq_criterion *c, double x, double y)
{
    if (isnan(x) || (c->form != JP_HQC_THRESHOLD && isnan(y)))
        return 0;
    for (int k = 0; k < 2; k++) {
        const int s = c->form == JP_HQC_POLYGON ? polygon_side(&c->b[k], x, y)
                                                : line_side(c, &c->b[k], x, y);
        if (s == UNDEFINED)
            return 0;
        if (s == BETTER || (s == ON && c->on_boundary_better))
            return k + 1;
    }
    return 3;
}

int jp_hq_level(const struct jp_hq_criterion *c, const double metrics[JP_HQ_NMETRICS])
{
    return jp_hq_level_at(c, metrics[c->x], c->y >= 0 ? metrics[c->y] : NAN);
}

/* ---- the file ----------------------------------------------------------- */

#define MAX_FILE (1 << 20)
#define MAX_COORD 1e12

struct rd {
    const char *file;
    char *err;
    size_t errlen, used;
    int nerr;
};

__attribute__((format(printf, 3, 4))) static void report(struct rd *R, int line, const char *fmt, ...)
{
    R->nerr++;
    if (!R->err || R->errlen == 0 || R->used + 1 >= R->errlen)
        return;
    char msg[1200];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    int w = line > 0 ? snprintf(R->err + R->used, R->errlen - R->used, "%s%s:%d: %s",
                                R->used ? "\n" : "", R->file, line, msg)
                     : snprintf(R->err + R->used, R->errlen - R->used, "%s%s: %s",
                                R->used ? "\n" : "", R->file, msg);
    if (w > 0)
        R->used = R->used + (size_t)w < R->errlen ? R->used + (size_t)w : R->errlen - 1;
}

static const char *const keys[] = {"source", "response_type", "task", "x", "y", "better",
                                   "beyond", "on_boundary", "level12", "level23",
                                   "level1_region", "level2_region"};
enum { K_SOURCE, K_RTYPE, K_TASK, K_X, K_Y, K_BETTER, K_BEYOND, K_ONB, K_L12, K_L23, K_R1, K_R2,
       NKEYS };

/* one criterion's lines as read */
struct sect {
    char name[JP_HQC_NAME_LEN];
    int line;
    char *val[NKEYS];
    int vline[NKEYS];
};

static char *trim(char *s)
{
    while (*s == ' ' || *s == '\t')
        s++;
    size_t n = strlen(s);
    while (n > 0 && (s[n - 1] == ' ' || s[n - 1] == '\t'))
        s[--n] = '\0';
    return s;
}

/* a coordinate: a decimal number (jp_loader_decimal's: no hex, inf or
 * nan), |v| <= 1e12; -1 not a number, -2 out of range (an overflow too) */
static int coord(const char *t, size_t len, double *v)
{
    char buf[64];
    if (len == 0 || len >= sizeof buf)
        return -1;
    memcpy(buf, t, len);
    buf[len] = '\0';
    const int st = jp_loader_decimal(buf, v);
    return st != 0 ? st : fabs(*v) <= MAX_COORD ? 0 : -2;
}

/* "x,y x,y ..." (pairs) or one number (want_pairs 0) into b; 0 or -1
 * (reported) */
static int parse_points(struct rd *R, int line, const char *key, const char *v, int want_pairs,
                        struct jp_hqc_boundary *b)
{
    b->n = 0;
    b->line = line;
    const char *s = v;
    for (;;) {
        while (*s == ' ' || *s == '\t')
            s++;
        if (!*s)
            break;
        const char *e = s;
        while (*e && *e != ' ' && *e != '\t')
            e++;
        const size_t len = (size_t)(e - s);
        const char *comma = memchr(s, ',', len);
        double x, y = 0.0;
        int st;
        if (want_pairs) {
            if (!comma) {
                report(R, line, "%s: point %d \"%.*s\": expected x,y (two numbers joined by a "
                       "comma, no space; points separated by spaces)", key, b->n + 1,
                       (int)(len > 60 ? 60 : len), s);
                return -1;
            }
            st = coord(s, (size_t)(comma - s), &x);
            if (st == 0)
                st = coord(comma + 1, (size_t)(e - comma - 1), &y);
        } else {
            st = coord(s, len, &x);
            if (st == 0 && b->n == 1) {
                report(R, line, "%s: expected one number (a threshold: this criterion has no y)",
                       key);
                return -1;
            }
        }
        if (st != 0) {
            char tok[64];
            snprintf(tok, sizeof tok, "%.*s", (int)(len > 60 ? 60 : len), s);
            int nan = 0;
            for (char *p = tok; *p; p++)
                *p = (char)tolower((unsigned char)*p);
            nan = strstr(tok, "nan") || strstr(tok, "inf");
            report(R, line, "%s: %s %d \"%.*s\": %s", key, want_pairs ? "point" : "value",
                   b->n + 1, (int)(len > 60 ? 60 : len), s,
                   nan ? "NaN and infinities are not coordinates (expected decimal numbers)"
                   : st == -2 ? "out of range (expected |value| <= 1e12)"
                              : "expected decimal numbers");
            return -1;
        }
        if (b->n == JP_HQC_MAXPTS) {
            report(R, line, "%s: more than %d points", key, JP_HQC_MAXPTS);
            return -1;
        }
        b->x[b->n] = x;
        b->y[b->n] = y;
        b->n++;
        s = e;
    }
    if (b->n == 0) {
        report(R, line, "%s: empty (expected %s)", key,
               want_pairs ? "points x,y separated by spaces" : "a number");
        return -1;
    }
    return 0;
}

/* orientation of c against a->b: +1, -1, 0 */
static int orient(double ax, double ay, double bx, double by, double cx, double cy)
{
    const double d = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
    return d > 0 ? 1 : d < 0 ? -1 : 0;
}

static int on_seg(double ax, double ay, double bx, double by, double cx, double cy)
{
    return fmin(ax, bx) <= cx && cx <= fmax(ax, bx) && fmin(ay, by) <= cy && cy <= fmax(ay, by);
}

static int segs_meet(const double *X, const double *Y, int i, int j, int n)
{
    const int i2 = (i + 1) % n, j2 = (j + 1) % n;
    const int o1 = orient(X[i], Y[i], X[i2], Y[i2], X[j], Y[j]);
    const int o2 = orient(X[i], Y[i], X[i2], Y[i2], X[j2], Y[j2]);
    const int o3 = orient(X[j], Y[j], X[j2], Y[j2], X[i], Y[i]);
    const int o4 = orient(X[j], Y[j], X[j2], Y[j2], X[i2], Y[i2]);
    if (o1 != o2 && o3 != o4 && o1 && o2 && o3 && o4)
        return 1;
    return (!o1 && on_seg(X[i], Y[i], X[i2], Y[i2], X[j], Y[j]))
        || (!o2 && on_seg(X[i], Y[i], X[i2], Y[i2], X[j2], Y[j2]))
        || (!o3 && on_seg(X[j], Y[j], X[j2], Y[j2], X[i], Y[i]))
        || (!o4 && on_seg(X[j], Y[j], X[j2], Y[j2], X[i2], Y[i2]));
}

/* a region: at least 3 points (a closing repeat of the first dropped), no
 * repeated point, not crossing itself, area not zero */
static int check_polygon(struct rd *R, const char *key, struct jp_hqc_boundary *b)
{
    if (b->n > 3 && b->x[0] == b->x[b->n - 1] && b->y[0] == b->y[b->n - 1])
        b->n--;
    if (b->n < 3) {
        report(R, b->line, "%s: %d point%s (a region needs at least 3)", key, b->n,
               b->n == 1 ? "" : "s");
        return -1;
    }
    for (int i = 0; i < b->n; i++)
        for (int j = i + 1; j < b->n; j++)
            if (b->x[i] == b->x[j] && b->y[i] == b->y[j]) {
                report(R, b->line, "%s: point %d (%g,%g) repeats point %d (a region's points "
                       "are its vertices, each once)", key, j + 1, b->x[j], b->y[j], i + 1);
                return -1;
            }
    const int n = b->n;
    for (int i = 0; i < n; i++)
        for (int j = i + 1; j < n; j++) {
            const int adjacent = j == i + 1 || (i == 0 && j == n - 1);
            if (adjacent) {
                /* adjacent edges meet at their shared vertex only: not
                 * folding back along each other */
                const int s = j == i + 1 ? j : i; /* the shared vertex */
                const int p = (s + n - 1) % n, q = (s + 1) % n;
                if (!orient(b->x[p], b->y[p], b->x[s], b->y[s], b->x[q], b->y[q])
                    && (b->x[p] - b->x[s]) * (b->x[q] - b->x[s])
                               + (b->y[p] - b->y[s]) * (b->y[q] - b->y[s]) > 0) {
                    report(R, b->line, "%s: the edges at point %d fold back along each other",
                           key, s + 1);
                    return -1;
                }
                continue;
            }
            if (segs_meet(b->x, b->y, i, j, n)) {
                report(R, b->line, "%s: edge %d-%d meets edge %d-%d (a region is a simple "
                       "polygon: its edges do not cross or touch)", key, i + 1, (i + 1) % n + 1,
                       j + 1, (j + 1) % n + 1);
                return -1;
            }
        }
    double area = 0.0;
    for (int i = 0, j = b->n - 1; i < b->n; j = i++)
        area += (b->x[j] - b->x[i]) * (b->y[j] + b->y[i]);
    if (!(fabs(area) > 0.0)) {
        report(R, b->line, "%s: the region has no area (its points lie on a line)", key);
        return -1;
    }
    return 0;
}

static int check_line(struct rd *R, const char *key, const struct jp_hqc_boundary *b, int by_y)
{
    if (b->n < 2) {
        report(R, b->line, "%s: 1 point (a boundary line needs at least 2)", key);
        return -1;
    }
    const double *U = by_y ? b->y : b->x;
    for (int i = 1; i < b->n; i++)
        if (!(U[i] > U[i - 1])) {
            report(R, b->line, "%s: point %d (%g,%g) does not follow point %d (%g,%g): with "
                   "better = %s the line is %s as a function of %s, and %s must increase "
                   "strictly along it (a region, level1_region, takes any shape)", key, i + 1,
                   b->x[i], b->y[i], i, b->x[i - 1], b->y[i - 1],
                   by_y ? "left or right" : "above or below", by_y ? "x" : "y", by_y ? "y" : "x",
                   by_y ? "y" : "x");
            return -1;
        }
    return 0;
}

/* level23 lies on the worse side of level12 (or on it) wherever both are
 * defined: checked at every vertex of both (the difference of the two is
 * linear between them) */
static int check_order(struct rd *R, const struct jp_hq_criterion *c)
{
    const int s = side_sign(c->better);
    if (c->form == JP_HQC_THRESHOLD) {
        if (s * (c->b[0].x[0] - c->b[1].x[0]) < 0) {
            report(R, c->b[1].line, "level23 = %g is better than level12 = %g (better = %s: "
                   "Level 1 is %s level12, Level 3 %s level23)", c->b[1].x[0], c->b[0].x[0],
                   s > 0 ? "greater" : "less", s > 0 ? "above" : "below",
                   s > 0 ? "below" : "above");
            return -1;
        }
        return 0;
    }
    const int by_y = c->better == JP_HQC_LEFT || c->better == JP_HQC_RIGHT;
    const double tol = 1e-12 * fmax(dep_scale(&c->b[0], by_y), dep_scale(&c->b[1], by_y));
    for (int k = 0; k < 2; k++)
        for (int i = 0; i < c->b[k].n; i++) {
            const double u = by_y ? c->b[k].y[i] : c->b[k].x[i];
            double f12, f23;
            if (line_value(&c->b[0], by_y, c->extend, u, &f12) == UNDEFINED
                || line_value(&c->b[1], by_y, c->extend, u, &f23) == UNDEFINED)
                continue;
            if (s * (f12 - f23) < -tol) {
                report(R, c->b[1].line, "level12 and level23 cross: at %s = %g level23 (%g) is "
                       "on the better side (%s) of level12 (%g)", by_y ? "y" : "x", u, f23,
                       c->better == JP_HQC_ABOVE ? "above" : c->better == JP_HQC_BELOW ? "below"
                       : c->better == JP_HQC_LEFT ? "left" : "right", f12);
                return -1;
            }
        }
    return 0;
}

static void metric_list(char *out, size_t n)
{
    size_t u = 0;
    out[0] = '\0';
    for (int k = 0; k < JP_HQ_NMETRICS && u < n; k++)
        u += (size_t)snprintf(out + u, n - u, "%s%s", k ? " " : "", metric_names[k]);
}

/* a section's keys into its criterion; 0 or -1 (reported) */
static int build(struct rd *R, const struct sect *S, struct jp_hq_criterion *c)
{
    const int e0 = R->nerr;
    memset(c, 0, sizeof *c);
    snprintf(c->name, sizeof c->name, "%s", S->name);
    c->line = S->line;
    c->x = c->y = -1;
    if (!S->val[K_SOURCE] || !S->val[K_SOURCE][0])
        report(R, S->vline[K_SOURCE] ? S->vline[K_SOURCE] : S->line,
               "[%s] source: %s (expected the document, paragraph and figure the boundaries "
               "come from: a criterion without its source is refused)", S->name,
               S->val[K_SOURCE] ? "empty" : "missing key");
    const int tk[3] = {K_SOURCE, K_RTYPE, K_TASK};
    char *td[3] = {c->source, c->response_type, c->task};
    for (int q = 0; q < 3; q++)
        if (S->val[tk[q]]) {
            if (strlen(S->val[tk[q]]) >= JP_HQC_TEXT_LEN)
                report(R, S->vline[tk[q]], "%s: %zu characters (at most %d)", keys[tk[q]],
                       strlen(S->val[tk[q]]), JP_HQC_TEXT_LEN - 1);
            else
                snprintf(td[q], JP_HQC_TEXT_LEN, "%s", S->val[tk[q]]);
        }
    char ml[1024];
    for (int q = 0; q < 2; q++) {
        const int key = q ? K_Y : K_X;
        if (!S->val[key]) {
            if (!q)
                report(R, S->line, "[%s] x: missing key (expected a metric: x and y name the "
                       "criterion's metric pair; x alone makes thresholds)", S->name);
            continue;
        }
        const int m = jp_hq_metric_find(S->val[key]);
        if (m < 0) {
            metric_list(ml, sizeof ml);
            report(R, S->vline[key], "%s = %s: unknown metric (expected one of %s)", keys[key],
                   S->val[key], ml);
        }
        *(q ? &c->y : &c->x) = m;
    }
    if (c->x >= 0 && c->x == c->y)
        report(R, S->vline[K_Y], "y = %s: the same metric as x", S->val[K_Y]);
    const int lines = S->val[K_L12] || S->val[K_L23], regions = S->val[K_R1] || S->val[K_R2];
    const int oned = !S->val[K_Y];
    if (lines && regions) {
        report(R, S->vline[S->val[K_R1] ? K_R1 : K_R2], "[%s]: both boundary lines (level12, "
               "level23) and regions (level1_region, level2_region): give one kind", S->name);
        return -1;
    }
    if (!lines && !regions) {
        report(R, S->line, "[%s]: no boundaries (expected level12 and level23, or "
               "level1_region and level2_region)", S->name);
        return -1;
    }
    if (regions && oned) {
        report(R, S->vline[S->val[K_R1] ? K_R1 : K_R2], "%s: a region needs a metric pair "
               "(give y; a single metric takes thresholds level12, level23)",
               S->val[K_R1] ? "level1_region" : "level2_region");
        return -1;
    }
    c->form = regions ? JP_HQC_POLYGON : oned ? JP_HQC_THRESHOLD : JP_HQC_POLYLINE;
    const int bk[2] = {regions ? K_R1 : K_L12, regions ? K_R2 : K_L23};
    for (int k = 0; k < 2; k++)
        if (!S->val[bk[k]])
            report(R, S->line, "[%s] %s: missing key (a criterion gives both the Level 1/2 "
                   "and the Level 2/3 boundary)", S->name, keys[bk[k]]);
    /* better */
    c->better = JP_HQC_NONE;
    if (S->val[K_BETTER]) {
        static const char *const sides[] = {"", "above", "below", "left", "right", "greater",
                                            "less"};
        for (int q = 1; q <= JP_HQC_LESS; q++)
            if (!strcmp(S->val[K_BETTER], sides[q]))
                c->better = q;
        const int ok = c->form == JP_HQC_POLYLINE ? c->better >= JP_HQC_ABOVE
                                                        && c->better <= JP_HQC_RIGHT
                     : c->form == JP_HQC_THRESHOLD ? c->better >= JP_HQC_GREATER : 0;
        if (!ok)
            report(R, S->vline[K_BETTER], "better = %s: expected %s", S->val[K_BETTER],
                   c->form == JP_HQC_POLYLINE ? "above, below, left or right (the side of "
                                                "the boundary lines where the better Level lies)"
                   : c->form == JP_HQC_THRESHOLD ? "greater or less (thresholds of one metric)"
                                                 : "no better key: a region says where its "
                                                   "Level is");
    } else if (c->form != JP_HQC_POLYGON) {
        report(R, S->line, "[%s] better: missing key (expected %s)", S->name,
               c->form == JP_HQC_POLYLINE ? "above, below, left or right: the side of the "
                                            "boundary lines where the better Level lies"
                                          : "greater or less");
    }
    if (S->val[K_BEYOND]) {
        if (c->form != JP_HQC_POLYLINE)
            report(R, S->vline[K_BEYOND], "beyond: only boundary lines have ends (this "
                   "criterion has %s)", c->form == JP_HQC_POLYGON ? "regions" : "thresholds");
        else if (!strcmp(S->val[K_BEYOND], "extend"))
            c->extend = 1;
        else if (strcmp(S->val[K_BEYOND], "none"))
            report(R, S->vline[K_BEYOND], "beyond = %s: expected none (no Level beyond a "
                   "line's ends, the default) or extend (its end values held)", S->val[K_BEYOND]);
    }
    if (S->val[K_ONB]) {
        if (!strcmp(S->val[K_ONB], "better"))
            c->on_boundary_better = 1;
        else if (strcmp(S->val[K_ONB], "worse"))
            report(R, S->vline[K_ONB], "on_boundary = %s: expected better or worse (the Level "
                   "of a point on a boundary; default worse)", S->val[K_ONB]);
    }
    if (R->nerr > e0)
        return -1;
    const int by_y = c->better == JP_HQC_LEFT || c->better == JP_HQC_RIGHT;
    for (int k = 0; k < 2; k++) {
        if (parse_points(R, S->vline[bk[k]], keys[bk[k]], S->val[bk[k]],
                         c->form != JP_HQC_THRESHOLD, &c->b[k]) != 0)
            continue;
        if (c->form == JP_HQC_POLYGON)
            check_polygon(R, keys[bk[k]], &c->b[k]);
        else if (c->form == JP_HQC_POLYLINE)
            check_line(R, keys[bk[k]], &c->b[k], by_y);
    }
    if (R->nerr > e0)
        return -1;
    if (c->form != JP_HQC_POLYGON)
        check_order(R, c);
    return R->nerr > e0 ? -1 : 0;
}

/* parses the text (len bytes) */
static struct jp_hq_criteria *parse(struct rd *R, char *text, size_t len)
{
    struct sect *S = calloc(JP_HQC_MAX + 1, sizeof *S);
    struct jp_hq_criteria *out = calloc(1, sizeof *out);
    if (!S || !out) {
        free(S);
        free(out);
        report(R, 0, "out of memory reading the file");
        return NULL;
    }
    int ns = 0, too_many = 0, refused = 0; /* refused: the current section's keys go nowhere */
    int line = 0;
    char *p = text, *end = text + len;
    while (p < end) {
        char *nl = memchr(p, '\n', (size_t)(end - p));
        char *le = nl ? nl : end;
        line++;
        if (memchr(p, '\0', (size_t)(le - p))) {
            report(R, line, "the line contains a NUL byte (expected text)");
            break;
        }
        *le = '\0';
        if (le > p && le[-1] == '\r')
            le[-1] = '\0';
        char *s = p;
        if (line == 1 && (unsigned char)s[0] == 0xEF && (unsigned char)s[1] == 0xBB
            && (unsigned char)s[2] == 0xBF)
            s += 3;
        p = le + 1;
        s = trim(s);
        if (!*s || *s == ';' || *s == '#')
            continue;
        if (*s == '[') {
            char *e = strchr(s, ']');
            if (!e) {
                report(R, line, "\"%.40s\": expected [NAME]", s);
                continue;
            }
            *e = '\0';
            char *after = trim(e + 1);
            if (*after && *after != ';' && *after != '#')
                report(R, line, "text after the section header's ']': \"%.40s\" (expected "
                       "nothing or a comment)", after);
            char *name = trim(s + 1);
            int okname = *name != '\0' && strlen(name) < JP_HQC_NAME_LEN;
            for (char *q = name; *q && okname; q++)
                okname = isalnum((unsigned char)*q) || *q == '_';
            if (!okname) {
                report(R, line, "[%.60s]: a criterion's name is 1 to %d letters, digits or _ "
                       "(it names the output's level_NAME column)", name, JP_HQC_NAME_LEN - 1);
                refused = 1;
                continue;
            }
            refused = 0;
            int dup = -1;
            for (int k = 0; k < ns; k++)
                if (!strcmp(S[k].name, name))
                    dup = k;
            if (dup >= 0) {
                report(R, line, "[%s]: a duplicate criterion (the first at line %d)", name,
                       S[dup].line);
                refused = 1;
                continue;
            }
            if (ns == JP_HQC_MAX) {
                if (!too_many)
                    report(R, line, "more than %d criteria", JP_HQC_MAX);
                too_many = 1;
                refused = 1;
                continue;
            }
            snprintf(S[ns].name, sizeof S[ns].name, "%s", name);
            S[ns].line = line;
            ns++;
            continue;
        }
        char *eq = strchr(s, '=');
        if (!eq) {
            report(R, line, "\"%.40s\": expected \"key = value\", \"[NAME]\" or a comment", s);
            continue;
        }
        *eq = '\0';
        char *key = trim(s), *val = trim(eq + 1);
        if (refused)
            continue; /* its section is refused */
        if (ns == 0) {
            report(R, line, "%s: key before any [NAME] section", key);
            continue;
        }
        int k = 0;
        while (k < NKEYS && strcmp(keys[k], key))
            k++;
        if (k == NKEYS) {
            report(R, line, "[%s] %.60s: unknown key (expected source, response_type, task, x, "
                   "y, better, beyond, on_boundary, level12, level23, level1_region, "
                   "level2_region)", S[ns - 1].name, key);
            continue;
        }
        struct sect *c = &S[ns - 1];
        if (c->val[k]) {
            report(R, line, "[%s] %s: a duplicate key (the first at line %d)", c->name, key,
                   c->vline[k]);
            continue;
        }
        c->val[k] = val;
        c->vline[k] = line;
    }
    if (ns == 0 && R->nerr == 0)
        report(R, 0, "no criteria (expected [NAME] sections; doc/hq-criteria.md)");
    for (int k = 0; k < ns; k++)
        build(R, &S[k], &out->c[k]);
    out->n = ns;
    free(S);
    if (R->nerr) {
        free(out);
        return NULL;
    }
    return out;
}

struct jp_hq_criteria *jp_hq_criteria_load_string(const char *text, const char *name, char *err,
                                                  size_t errlen)
{
    struct rd R = {name ? name : "criteria", err, errlen, 0, 0};
    if (err && errlen)
        err[0] = '\0';
    const size_t len = strlen(text);
    char *copy = malloc(len + 1);
    if (!copy) {
        report(&R, 0, "out of memory");
        return NULL;
    }
    memcpy(copy, text, len + 1);
    struct jp_hq_criteria *c = parse(&R, copy, len);
    free(copy);
    return c;
}

struct jp_hq_criteria *jp_hq_criteria_load(const char *path, char *err, size_t errlen)
{
    struct rd R = {path, err, errlen, 0, 0};
    if (err && errlen)
        err[0] = '\0';
    struct stat st;
    if (stat(path, &st) == 0 && S_ISDIR(st.st_mode)) {
        report(&R, 0, "is a directory (expected a criteria file)");
        return NULL;
    }
    FILE *fp = fopen(path, "rb");
    if (!fp) {
        report(&R, 0, "cannot open the criteria file: %s", strerror(errno));
        return NULL;
    }
    /* the whole file, at most 1 MB (a FIFO, /dev/zero: read to the limit) */
    char *buf = malloc(MAX_FILE + 1);
    size_t n = buf ? fread(buf, 1, MAX_FILE + 1, fp) : 0;
    const int rerr = ferror(fp);
    const int e = errno;
    fclose(fp);
    if (!buf) {
        report(&R, 0, "out of memory reading the file");
        return NULL;
    }
    if (rerr) {
        report(&R, 0, "read error: %s", strerror(e));
        free(buf);
        return NULL;
    }
    if (n > MAX_FILE) {
        report(&R, 0, "larger than %d bytes (a criteria file is a few kilobytes)", MAX_FILE);
        free(buf);
        return NULL;
    }
    buf[n] = '\0';
    struct jp_hq_criteria *c = parse(&R, buf, n);
    free(buf);
    return c;
}

void jp_hq_criteria_free(struct jp_hq_criteria *c)
{
    free(c);
}
