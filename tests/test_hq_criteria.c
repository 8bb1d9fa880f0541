/* Handling-quality criteria from a file (hq_criteria.h) on synthetic
 * boundaries (no boundary of a standard ships with the toolkit):
 *  - boundary lines y = f(x) and x = f(y): a point inside a Level's side,
 *    outside, on an edge, on a vertex, exactly at a line's end, beyond its
 *    ends (beyond = none: no Level; beyond = extend: the end value held);
 *    the on-boundary rule both ways; a NaN metric gives no Level;
 *  - regions (polygons): inside, outside, on an edge, on a vertex, on a
 *    slanted edge at a decimal point, the Level 2 region around the Level 1
 *    region;
 *  - thresholds of one metric;
 *  - the loader's errors, each with its file and line: missing source,
 *    unknown metric, a line with one point, NaN, non-monotonic points,
 *    unknown key, duplicate key and criterion, crossing boundaries, a
 *    region that crosses itself, a NUL byte, a BOM and CRLF accepted. */
#include <string.h>

#include "check.h"

static struct jp_hq_criteria *load(const char *text, char *err, size_t n)
{
    return jp_hq_criteria_load_string(text, "t.ini", err, n);
}

/* the loader refuses text with a message holding want (and "t.ini:LINE:"
 * when line > 0) */
static void refuses(const char *text, int line, const char *want)
{
    char err[4096];
    struct jp_hq_criteria *c = load(text, err, sizeof err);
    char at[32];
    snprintf(at, sizeof at, "t.ini:%d: ", line);
    CHECK(c == NULL && strstr(err, want) && (line <= 0 || strstr(err, at)),
          "expected an error at line %d holding \"%s\", got %s: %s", line, want,
          c ? "criteria" : "an error", err);
    jp_hq_criteria_free(c);
}

#define HEAD "[c]\nsource = synthetic, test only\nx = pitch_bw_radps\ny = pitch_tau_p_s\n"

static void lines_y_of_x(void)
{
    char err[4096];
    /* Level 1 below level12 (lower phase delay), a kinked line */
    struct jp_hq_criteria *cs = load(HEAD "better = below\n"
                                          "level12 = 1,0.30 2,0.20 4,0.15\n"
                                          "level23 = 1,0.40 4,0.30\n", err, sizeof err);
    CHECK(cs && cs->n == 1, "load: %s", err);
    if (!cs)
        return;
    const struct jp_hq_criterion *c = &cs->c[0];
    CHECK(c->form == JP_HQC_POLYLINE && c->x == JP_HQM_PITCH_BW && c->y == JP_HQM_PITCH_TAU_P
          && !c->extend && !c->on_boundary_better, "parsed");
    CHECK(jp_hq_level_at(c, 3.0, 0.10) == 1, "inside Level 1");
    CHECK(jp_hq_level_at(c, 3.0, 0.25) == 2, "between the lines: Level 2");
    CHECK(jp_hq_level_at(c, 3.0, 0.50) == 3, "above both: Level 3");
    /* on an edge: 1.5 -> 0.25 on the first segment (0.3 + 0.5 * -0.1,
     * not exact in binary: the tolerance) */
    CHECK(jp_hq_level_at(c, 1.5, 0.25) == 2, "on an edge: the worse Level by default");
    CHECK(jp_hq_level_at(c, 2.0, 0.20) == 2, "on a vertex: the worse Level");
    CHECK(jp_hq_level_at(c, 2.0, 0.20 - 1e-9) == 1, "just below the vertex: Level 1");
    CHECK(jp_hq_level_at(c, 4.0, 0.15) == 2, "at the line's end: on it");
    CHECK(jp_hq_level_at(c, 1.0, 0.10) == 1, "at the line's first x, below");
    CHECK(jp_hq_level_at(c, 4.0, 0.30) == 3, "on level23's end: Level 3 by default");
    CHECK(jp_hq_level_at(c, 5.0, 0.10) == 0, "beyond the end: no Level (beyond = none)");
    CHECK(jp_hq_level_at(c, 0.5, 0.10) == 0, "before the start: no Level");
    CHECK(jp_hq_level_at(c, NAN, 0.10) == 0 && jp_hq_level_at(c, 3.0, NAN) == 0, "NaN: no Level");
    double m[JP_HQ_NMETRICS];
    jp_hq_metrics(NULL, NULL, m);
    m[JP_HQM_PITCH_BW] = 3.0;
    m[JP_HQM_PITCH_TAU_P] = 0.25;
    CHECK(jp_hq_level(c, m) == 2, "by the metrics");
    jp_hq_criteria_free(cs);

    /* on a slanted edge where the interpolation is not exact in binary:
     * 1,0.3 - 3,0.1 gives 0.26999999999999996 at x = 1.3 (the tolerance,
     * 1e-12 of the line's largest y, puts 0.27 on it) */
    cs = load(HEAD "better = below\nlevel12 = 1,0.3 3,0.1\nlevel23 = 1,0.5 3,0.3\n", err,
              sizeof err);
    CHECK(cs != NULL, "load: %s", err);
    if (!cs)
        return;
    CHECK(jp_hq_level_at(&cs->c[0], 1.3, 0.27) == 2 && jp_hq_level_at(&cs->c[0], 2.7, 0.13) == 2
          && jp_hq_level_at(&cs->c[0], 1.3, 0.2699) == 1, "on a slanted edge, decimal points");
    cs->c[0].on_boundary_better = 1;
    CHECK(jp_hq_level_at(&cs->c[0], 1.3, 0.27) == 1 && jp_hq_level_at(&cs->c[0], 1.7, 0.23) == 1,
          "the same, better");
    jp_hq_criteria_free(cs);

    /* the same with on_boundary = better and beyond = extend */
    cs = load(HEAD "better = below\nbeyond = extend\non_boundary = better\n"
                   "level12 = 1,0.30 2,0.20 4,0.15\nlevel23 = 1,0.40 4,0.30\n", err, sizeof err);
    CHECK(cs != NULL, "load: %s", err);
    if (!cs)
        return;
    c = &cs->c[0];
    CHECK(jp_hq_level_at(c, 1.5, 0.25) == 1, "on an edge: the better Level when the file says");
    CHECK(jp_hq_level_at(c, 2.0, 0.20) == 1, "on a vertex: the better Level");
    CHECK(jp_hq_level_at(c, 4.0, 0.30) == 2, "on level23's end: Level 2");
    CHECK(jp_hq_level_at(c, 9.0, 0.15) == 1, "beyond the end on the extension: better");
    CHECK(jp_hq_level_at(c, 9.0, 0.16) == 2, "beyond the end above the extension: Level 2");
    CHECK(jp_hq_level_at(c, 0.1, 0.35) == 2, "before the start, between the extensions");
    CHECK(jp_hq_level_at(c, 0.1, 0.45) == 3, "before the start, above both");
    CHECK(jp_hq_level_at(c, INFINITY, 0.1) == 1, "an infinite x lies beyond every point");
    jp_hq_criteria_free(cs);
}

static void lines_x_of_y(void)
{
    char err[4096];
    /* a bandwidth boundary: Level 1 right of x = 2 (tau up to 0.1), the
     * line leaning right above; Level 2 right of x = 1 */
    struct jp_hq_criteria *cs = load(HEAD "better = right\nbeyond = extend\n"
                                          "level12 = 2,0 2,0.1 4,0.2\n"
                                          "level23 = 1,0 1,0.2\n", err, sizeof err);
    CHECK(cs != NULL, "load: %s", err);
    if (!cs)
        return;
    const struct jp_hq_criterion *c = &cs->c[0];
    CHECK(jp_hq_level_at(c, 3.0, 0.05) == 1, "right of the vertical part");
    CHECK(jp_hq_level_at(c, 1.5, 0.05) == 2, "between");
    CHECK(jp_hq_level_at(c, 0.5, 0.05) == 3, "left of both");
    CHECK(jp_hq_level_at(c, 2.0, 0.05) == 2, "on the vertical edge: worse");
    CHECK(jp_hq_level_at(c, 3.0, 0.15) == 2, "on the slanted edge (x = 3 at y = 0.15): worse");
    CHECK(jp_hq_level_at(c, 3.0, 0.14) == 1, "right of the slanted edge");
    CHECK(jp_hq_level_at(c, 4.0, 0.5) == 2, "above the end: the line held vertical at x = 4");
    CHECK(jp_hq_level_at(c, 4.1, 0.5) == 1, "above the end, right of it");
    CHECK(jp_hq_level_at(c, 3.0, -1.0) == 1, "below the start: x = 2 held");
    jp_hq_criteria_free(cs);
}

static void regions(void)
{
    char err[4096];
    /* Level 1: the square [2,4]x[0,0.1]; Level 2 the triangle-topped
     * region around it, given closed (its first point repeated) */
    struct jp_hq_criteria *cs = load(HEAD "level1_region = 2,0 4,0 4,0.1 2,0.1\n"
                                          "level2_region = 1,0 5,0 5,0.2 3,0.3 1,0.2 1,0\n",
                                     err, sizeof err);
    CHECK(cs != NULL, "load: %s", err);
    if (!cs)
        return;
    const struct jp_hq_criterion *c = &cs->c[0];
    CHECK(c->form == JP_HQC_POLYGON && c->b[1].n == 5, "the closing point dropped: %d", c->b[1].n);
    CHECK(jp_hq_level_at(c, 3.0, 0.05) == 1, "inside Level 1");
    CHECK(jp_hq_level_at(c, 3.0, 0.2) == 2, "inside Level 2 only");
    CHECK(jp_hq_level_at(c, 6.0, 0.05) == 3, "outside both: Level 3");
    CHECK(jp_hq_level_at(c, 3.0, 0.1) == 2, "on Level 1's edge, inside Level 2: Level 2");
    CHECK(jp_hq_level_at(c, 4.0, 0.1) == 2, "on Level 1's vertex: Level 2");
    CHECK(jp_hq_level_at(c, 3.0, 0.3) == 3, "on Level 2's apex: Level 3");
    /* on the slanted edge 5,0.2 - 3,0.3 at x = 4.2: y = 0.24 (decimal) */
    CHECK(jp_hq_level_at(c, 4.2, 0.24) == 3, "on a slanted edge: Level 3 (worse)");
    CHECK(jp_hq_level_at(c, 4.2, 0.239) == 2, "just inside the slanted edge");
    /* 3.4,0.28 lies on it too, 1.1e-16 off in the scaled coordinates */
    CHECK(jp_hq_level_at(c, 3.4, 0.28) == 3, "on a slanted edge, not exact in binary");
    CHECK(jp_hq_level_at(c, 3.0, 0.0) == 3, "on the shared bottom edge: outside both, worse");
    jp_hq_criteria_free(cs);
    cs = load(HEAD "on_boundary = better\nlevel1_region = 2,0 4,0 4,0.1 2,0.1\n"
                   "level2_region = 1,0 5,0 5,0.2 3,0.3 1,0.2\n", err, sizeof err);
    CHECK(cs != NULL, "load: %s", err);
    if (!cs)
        return;
    c = &cs->c[0];
    CHECK(jp_hq_level_at(c, 3.0, 0.1) == 1, "on Level 1's edge: Level 1 (better)");
    CHECK(jp_hq_level_at(c, 4.0, 0.1) == 1, "on Level 1's vertex: Level 1");
    CHECK(jp_hq_level_at(c, 4.2, 0.24) == 2 && jp_hq_level_at(c, 3.4, 0.28) == 2,
          "on the slanted edge: Level 2 (better)");
    CHECK(jp_hq_level_at(c, 3.0, 0.0) == 1, "on the shared bottom edge: Level 1");
    CHECK(jp_hq_level_at(c, 3.0, NAN) == 0, "NaN: no Level");
    jp_hq_criteria_free(cs);
}

static void thresholds(void)
{
    char err[4096];
    struct jp_hq_criteria *cs = load("[damping]\nsource = synthetic\nx = midterm_damping\n"
                                     "better = greater\nlevel12 = 0.35\nlevel23 = 0.15\n"
                                     "[real]\nsource = synthetic\nx = max_real_1ps\n"
                                     "better = less\non_boundary = better\nlevel12 = 0\n"
                                     "level23 = 0.1\n", err, sizeof err);
    CHECK(cs && cs->n == 2, "load: %s", err);
    if (!cs)
        return;
    const struct jp_hq_criterion *d = &cs->c[0], *r = &cs->c[1];
    CHECK(d->form == JP_HQC_THRESHOLD && d->y == -1, "a threshold");
    CHECK(jp_hq_level_at(d, 0.5, NAN) == 1 && jp_hq_level_at(d, 0.2, NAN) == 2
          && jp_hq_level_at(d, 0.1, NAN) == 3, "damping levels");
    CHECK(jp_hq_level_at(d, 0.35, NAN) == 2 && jp_hq_level_at(d, 0.15, NAN) == 3, "on: worse");
    CHECK(jp_hq_level_at(r, 0.0, NAN) == 1 && jp_hq_level_at(r, 0.1, NAN) == 2
          && jp_hq_level_at(r, 0.2, NAN) == 3 && jp_hq_level_at(r, -1, NAN) == 1, "real part");
    CHECK(jp_hq_level_at(d, NAN, NAN) == 0, "NaN");
    /* by the metrics of a point: its mid-term */
    struct jp_hq_midterm mt = {"m", 2.0, 0.2, 1};
    double m[JP_HQ_NMETRICS];
    jp_hq_metrics(NULL, &mt, m);
    CHECK(jp_hq_level(d, m) == 2 && jp_hq_level(r, m) == 0, "from the metrics");
    jp_hq_criteria_free(cs);
}

static void errors(void)
{
    refuses("[c]\nx = pitch_bw_radps\nbetter = greater\nlevel12 = 2\nlevel23 = 1\n", 1,
            "source: missing key");
    refuses("[c]\nsource =\nx = pitch_bw_radps\nbetter = greater\nlevel12 = 2\nlevel23 = 1\n", 2,
            "source: empty");
    refuses("[c]\nsource = s\nx = pitch_bandwidth\nbetter = greater\nlevel12 = 2\nlevel23 = 1\n",
            3, "x = pitch_bandwidth: unknown metric (expected one of max_real_1ps");
    refuses(HEAD "better = below\nlevel12 = 1,0.3\nlevel23 = 1,0.4 2,0.5\n", 6,
            "level12: 1 point (a boundary line needs at least 2)");
    refuses(HEAD "better = below\nlevel12 = 1,0.3 2,nan\nlevel23 = 1,0.4 2,0.5\n", 6,
            "NaN and infinities are not coordinates");
    refuses(HEAD "better = below\nlevel12 = 1,0.3 2,0.2\nlevel23 = 1,0.4 3,0.5 2,0.6\n", 7,
            "level23: point 3 (2,0.6) does not follow point 2 (3,0.5)");
    refuses(HEAD "better = right\nlevel12 = 2,0 2,0.1 2,0.1\nlevel23 = 1,0 1,0.2\n", 6,
            "y must increase strictly");
    refuses(HEAD "better = below\ncolour = red\nlevel12 = 1,0.3 2,0.2\nlevel23 = 1,0.4 2,0.5\n",
            6, "colour: unknown key");
    refuses(HEAD "better = below\nlevel12 = 1,0.3 2,0.2\nlevel12 = 1,0.3 2,0.1\n"
                 "level23 = 1,0.4 2,0.5\n", 7, "level12: a duplicate key (the first at line 6)");
    refuses(HEAD "better = below\nlevel12 = 1,0.3 2,0.2\nlevel23 = 1,0.4 2,0.5\n"
                 "[c]\nsource = s\n", 8, "[c]: a duplicate criterion (the first at line 1)");
    refuses(HEAD "better = below\nlevel12 = 1,0.3 2,0.2\nlevel23 = 1,0.25 2,0.1\n", 7,
            "level12 and level23 cross");
    refuses(HEAD "level1_region = 0,0 1,1 1,0 0,1\nlevel2_region = 0,0 2,0 2,2\n", 5,
            "meets edge");
    refuses(HEAD "level1_region = 0,0 1,1 2,2\nlevel2_region = 0,0 2,0 2,2\n", 5, "fold back");
    refuses(HEAD "better = below\nlevel12 = 1,0.3 2,0.2\n", 1, "level23: missing key");
    refuses(HEAD "better = sideways\nlevel12 = 1,0.3 2,0.2\nlevel23 = 1,0.4 2,0.5\n", 5,
            "better = sideways: expected above, below, left or right");
    refuses(HEAD "better = below\nlevel12 = 1;0.3 2,0.2\nlevel23 = 1,0.4 2,0.5\n", 6,
            "expected x,y");
    refuses(HEAD "better = below\nlevel12 = 1,1e300 2,0.2\nlevel23 = 1,0.4 2,0.5\n", 6,
            "out of range");
    refuses("[bad name]\nsource = s\n", 1, "a criterion's name is 1 to 47 letters");
    refuses("source = s\n", 1, "source: key before any [NAME] section");
    refuses("", 0, "no criteria");
    refuses("; only a comment\n", 0, "no criteria");
    refuses("[c]\nsource = s\nx = midterm_damping\nbetter = greater\nlevel12 = 0.1\n"
            "level23 = 0.3\n", 6, "level23 = 0.3 is better than level12 = 0.1");
    refuses("[c]\nsource = s\nx = midterm_damping\nbetter = above\nlevel12 = 0.3\n"
            "level23 = 0.1\n", 4, "better = above: expected greater or less");
    refuses("[c]\nsource = s\nx\n", 3, "expected \"key = value\"");
    /* every error of a file, not only the first */
    char err[4096];
    struct jp_hq_criteria *c = load("[a]\nx = nope\n[b]\nsource = s\nx = also_nope\n", err,
                                    sizeof err);
    CHECK(!c && strstr(err, "t.ini:1: [a] source: missing key") && strstr(err, "t.ini:5: x = also_nope"),
          "all errors: %s", err);
    /* a BOM and CRLF line ends are read */
    c = load("\xEF\xBB\xBF[c]\r\nsource = s; with ; and # kept\r\nx = midterm_damping\r\n"
             "better = greater\r\nlevel12 = 0.3\r\nlevel23 = 0.1\r\n", err, sizeof err);
    CHECK(c && !strcmp(c->c[0].source, "s; with ; and # kept") && c->c[0].b[0].x[0] == 0.3,
          "BOM, CRLF: %s", err);
    jp_hq_criteria_free(c);
    /* the file's own errors: missing, a directory */
    c = jp_hq_criteria_load("/nonexistent/criteria.ini", err, sizeof err);
    CHECK(!c && strstr(err, "/nonexistent/criteria.ini: cannot open"), "missing file: %s", err);
    c = jp_hq_criteria_load("/", err, sizeof err);
    CHECK(!c && strstr(err, "is a directory"), "directory: %s", err);
    /* a NUL byte: lin_app.sh (a file in its own temporary directory) */
}

static void metric_names(void)
{
    CHECK(jp_hq_metric_find("pitch_bw_radps") == JP_HQM_PITCH_BW
          && jp_hq_metric_find("oscillatory_modes") == JP_HQM_OSCILLATORY_MODES
          && jp_hq_metric_find("midterm_mode") == -1 && jp_hq_metric_name(JP_HQ_NMETRICS) == NULL,
          "metric names");
    /* every metric's value from a point: as jp-lin prints them */
    struct jp_hq_point p;
    memset(&p, 0, sizeof p);
    p.max_real = -0.5;
    p.roll.tau_p = 0.07;
    p.yaw.w_bw_gain = 3.5;
    p.heave.T = 0.8;
    p.heave_ok = 0;
    double m[JP_HQ_NMETRICS];
    jp_hq_metrics(&p, NULL, m);
    CHECK(m[JP_HQM_MAX_REAL] == -0.5 && m[JP_HQM_ROLL_TAU_P] == 0.07 && m[JP_HQM_YAW_BW_GAIN] == 3.5
          && isnan(m[JP_HQM_HEAVE_T]) && isnan(m[JP_HQM_MIDTERM_DAMPING]), "values");
    p.heave_ok = 1;
    jp_hq_metrics(&p, NULL, m);
    CHECK(m[JP_HQM_HEAVE_T] == 0.8, "the heave fit where it succeeded");
}

int main(void)
{
    lines_y_of_x();
    lines_x_of_y();
    regions();
    thresholds();
    errors();
    metric_names();
    return check_done("test_hq_criteria");
}
