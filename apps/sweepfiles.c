/* jp-sweep's files; see sweepfiles.h. */
#include "sweepfiles.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "plot.h"
#include "args.h"
#include "outfile.h"

#define DEG (M_PI / 180.0)

/* The pitch control's words for the plots: "Pitch-vane deflection eta
 * [deg]" when its mixer column drives vanes only, "Pitch control dpitch
 * [-]" otherwise; its upper limit is the margin's reference. */
void sweep_pitch_words(struct sweep_app *a, const struct jp_model *m, int c)
{
    const struct jp_layout *l = jp_model_layout(m);
    const struct jp_control_def *d = &l->control[c];
    snprintf(a->pitch, sizeof a->pitch, "%s", d->name);
    a->pitch_angle = d->is_angle;
    a->pitch_scale = d->is_angle ? DEG : 1.0;
    a->pitch_max = d->hi / a->pitch_scale;
    snprintf(a->pitch_unit, sizeof a->pitch_unit, "%s", d->is_angle ? "deg" : "-");
    int vanes, engines;
    jp_layout_control_drives(l, c, &vanes, &engines);
    a->pitch_vanes = vanes > 0 && engines == 0;
    snprintf(a->pitch_label, sizeof a->pitch_label, "%s %s [%s]",
             a->pitch_vanes ? "Pitch-vane deflection" : "Pitch control", d->name, a->pitch_unit);
}

static char *unit_suffix(const char *name)
{
    const char *u = jp_params_unit(name);
    static const char *const map[][2] = {
        {"m", "m"}, {"m^2", "m2"}, {"kg", "kg"}, {"kg m^2", "kgm2"}, {"W", "W"}, {"s", "s"},
        {"deg", "deg"}, {"rad/s", "radps"}, {"m/s", "mps"}, {"N/m", "Npm"}, {"N s/m", "Nspm"},
        {"kg/m^3", "kgpm3"}, {"m/s^2", "mps2"}, {"s/m", "spm"}, {"1/s", "1ps"}, {"deg/s", "degps"}};
    char buf[160];
    const char *suf = "";
    for (size_t i = 0; u && i < sizeof map / sizeof map[0]; i++)
        if (!strcmp(u, map[i][0]))
            suf = map[i][1];
    snprintf(buf, sizeof buf, "%s%s%s", name, suf[0] ? "_" : "", suf);
    return strdup(buf);
}

/* summary columns */
int sweep_summary_columns(const struct sweep_app *a, char **names, int *is_text)
{
    int n = 0;
#define COL(s, t) (names[n] = strdup(s), is_text[n++] = (t))
    COL("design", 0);
    for (int k = 0; k < a->n_axes; k++) {
        names[n] = unit_suffix(a->names[k]);
        is_text[n++] = 0;
    }
    COL("status", 1);
    COL("n_trimmed", 0);
    COL("hover_throttle", 0);
    /* the pitch control's columns by its name (eta_... for the jetpack),
     * in deg for an angle */
    char cb[JP_NAME_LEN + 48];
    const char *du = a->pitch_angle ? "_deg" : "";
    snprintf(cb, sizeof cb, "%s_max_abs%s", a->pitch, du);
    COL(cb, 0);
    snprintf(cb, sizeof cb, "%s_max_at_pitch_down_deg", a->pitch);
    COL(cb, 0);
    snprintf(cb, sizeof cb, "%s_zero_cross_pitch_down_deg", a->pitch);
    COL(cb, 0);
    COL("max_trimmable_pitch_down_deg", 0);
    snprintf(cb, sizeof cb, "control_margin%s", du);
    COL(cb, 0);
    COL("airspeed_at_max_trimmable_mps", 0);
    char buf[96];
    for (int k = 0; k < a->n_modes_at; k++) {
        snprintf(buf, sizeof buf, "max_real_%gmps_1ps", a->modes_at[k]);
        COL(buf, 0);
        snprintf(buf, sizeof buf, "unstable_modes_%gmps", a->modes_at[k]);
        COL(buf, 1);
        snprintf(buf, sizeof buf, "t_double_%gmps_s", a->modes_at[k]);
        COL(buf, 0);
        if (a->hq) {
            static const char *const hqc[] = {"cl_max_real_%gmps_1ps", "pitch_bw_%gmps_radps",
                                              "roll_bw_%gmps_radps", "pitch_tau_p_%gmps_s",
                                              "heave_T_%gmps_s", "heave_tau_%gmps_s"};
            for (int q = 0; q < 6; q++) {
                snprintf(buf, sizeof buf, hqc[q], a->modes_at[k]);
                COL(buf, 0);
            }
            /* jp-lin --hq's mid-term columns, named as these */
            static const char *const mtc[] = {"midterm_mode_%gmps", "midterm_wn_%gmps_radps",
                                              "midterm_damping_%gmps", "oscillatory_modes_%gmps"};
            for (int q = 0; q < 4; q++) {
                snprintf(buf, sizeof buf, mtc[q], a->modes_at[k]);
                COL(buf, q == 0);
            }
            for (int q = 0; q < hqcli_n(&a->hqc); q++) {
                snprintf(buf, sizeof buf, "%s_%gmps", a->hqc.level[q], a->modes_at[k]);
                COL(buf, 0);
            }
        }
    }
    for (int q = 0; q < hqcli_n(&a->hqc); q++)
        COL(a->hqc.source[q], 1);
    COL("reason", 1);
#undef COL
    return n;
}

void sweep_summary_row(const struct sweep_app *a, const struct jp_sweep_point *p, double *v,
                       const char **tx)
{
    int n = 0;
    v[n++] = p->design;
    for (int k = 0; k < a->n_axes; k++)
        v[n++] = p->value[k];
    tx[n++] = p->valid ? "ok" : "invalid";
    v[n++] = p->n_trimmed;
    v[n++] = p->hover_throttle;
    const double cs = a->pitch_angle ? DEG : 1.0; /* the pitch control in the file's units */
    v[n++] = p->eta_max_abs / cs;
    /* the attitudes of trim-set points as given (exact), when by attitude */
    v[n++] = a->t.have_pitch && p->eta_max_index >= 0 && !isnan(p->eta_max_at)
        ? a->t.values[p->eta_max_index] : p->eta_max_at / DEG;
    v[n++] = p->eta_zero_cross / DEG;
    v[n++] = a->t.have_pitch && p->max_trimmable_index >= 0 && !isnan(p->max_trimmable)
        ? a->t.values[p->max_trimmable_index] : p->max_trimmable / DEG;
    v[n++] = p->margin / cs;
    /* a level trim at a grid airspeed flies it exactly: the value as given
     * (|V0b| differs by a rounding: 27.999999999999996 for 28) */
    v[n++] = a->t.have_speed && !a->t.general && p->max_trimmable_index >= 0
            && !isnan(p->airspeed_at_max)
        ? a->t.values[p->max_trimmable_index] : p->airspeed_at_max;
    for (int k = 0; k < a->n_modes_at; k++) {
        v[n++] = p->max_real[k];
        tx[n++] = p->unstable[k];
        v[n++] = p->t_double[k];
        if (a->hq) {
            const int ok = p->hq_ok[k];
            const struct jp_hq_point *h = &p->hq[k];
            v[n++] = ok ? h->max_real : NAN;
            v[n++] = ok ? h->pitch.w_bw : NAN;
            v[n++] = ok ? h->roll.w_bw : NAN;
            v[n++] = ok ? h->pitch.tau_p : NAN;
            v[n++] = ok && h->heave_ok ? h->heave.T : NAN;
            v[n++] = ok && h->heave_ok ? h->heave.tau : NAN;
            const struct jp_hq_midterm mt = {p->midterm_mode[k], p->midterm_wn[k],
                                             p->midterm_damping[k], p->n_oscillatory[k]};
            tx[n++] = ok ? p->midterm_mode[k] : "";
            v[n++] = ok ? mt.wn : NAN;
            v[n++] = ok ? mt.damping : NAN;
            v[n++] = ok ? mt.n_oscillatory : NAN;
            n += hqcli_levels(&a->hqc, ok ? h : NULL, ok ? &mt : NULL, v + n);
        }
    }
    n += hqcli_sources(&a->hqc, tx + n);
    tx[n++] = p->reason;
}

/* A parameter's name in words with its unit: "duct position z [m]". */
static void label_of(const char *name, char *out, size_t n)
{
    const char *unit = jp_params_unit(name);
    size_t k = 0;
    for (const char *p = name; *p && k + 1 < n; p++)
        out[k++] = *p == '.' || *p == '_' ? ' ' : *p;
    out[k] = '\0';
    if (unit && unit[0] && strcmp(unit, "-"))
        snprintf(out + k, n - k, " [%s]", unit);
}

/* summary-curve.dat's column col (2-7) of design point p, as written */
static double summary_value(const struct sweep_app *a, const struct sweep_plot_pt *p, int col)
{
    switch (col) {
    case 2: return p->eta_max_abs / a->pitch_scale;
    case 3: return p->margin / a->pitch_scale;
    case 4: return p->eta_zero_cross / DEG;
    case 5: return p->max_trimmable / DEG;
    case 6: return p->hover_throttle;
    default: return p->airspeed_at_max;
    }
}

/* A number of the plots' data files, printf's %.10g (a space before all
 * but the first of a line) */
static void dat(FILE *fp, int first, double v)
{
    if (!first)
        fputc(' ', fp);
    cli_g(fp, v, 10);
}

/* Data files for gnuplot beside the CSV: reading the full trims.csv once
 * per curve is slow for big sweeps, so the curves to draw get their own
 * blocks (one gnuplot index each): every design point's trim curve (with
 * its parameter values), and the summary per design point.  trim-curves.dat
 * and margin-grid.dat are written as the points come (design order);
 * summary-curve.dat, by the second parameter, at the end from the points'
 * records. */
void sweep_plot_begin(const struct sweep_app *a, struct sweep_plot *P)
{
    memset(P, 0, sizeof *P);
    P->pd_lo = P->pc_lo = P->sp_lo = INFINITY;
    P->pd_hi = P->pc_hi = P->sp_hi = -INFINITY;
    const char *du = a->pitch_angle ? "_deg" : ""; /* as the CSV's columns */
    /* the swept parameters' columns named as summary.csv names them */
    P->c1 = unit_suffix(a->names[0]);
    P->c2 = a->n_axes == 2 ? unit_suffix(a->names[1]) : NULL;
    if (!P->c1 || (a->n_axes == 2 && !P->c2))
        cli_die(&a->c, "out of memory");
    cli_path(&a->c, P->path_tc, sizeof P->path_tc, a->dir, "/trim-curves.dat", "");
    FILE *fp = out_open_path(&P->tc, &a->c, P->path_tc);
    out_unlock(&P->tc); /* the sweep's threads write it (one at a time) */
    fprintf(fp, "# pitch_down_deg %s%s airspeed_mps %s%s%s, one block per design point\n",
            a->pitch, du, P->c1, P->c2 ? " " : "", P->c2 ? P->c2 : "");
    if (a->n_axes == 2) {
        cli_path(&a->c, P->path_mg, sizeof P->path_mg, a->dir, "/margin-grid.dat", "");
        fp = out_open_path(&P->mg, &a->c, P->path_mg);
        out_unlock(&P->mg);
        fprintf(fp, "# %s %s control_margin%s %s_max_abs%s, blank lines between rows of %s\n",
                P->c1, P->c2, du, a->pitch, du, P->c1);
    }
}

void sweep_plot_point(const struct sweep_app *a, struct sweep_plot *P, const struct jp_sweep_point *p,
                      int n_trim)
{
    FILE *fp = P->tc.fp;
    fprintf(fp, "# design %d\n", p->design);
    int got = 0;
    for (int k = 0; k < n_trim; k++) {
        const struct jp_trim_result *r = &p->trims[k].r;
        if (r->status != JP_TRIM_CONVERGED)
            continue;
        dat(fp, 1, -r->x[JP_THETA] / DEG);
        dat(fp, 0, r->value[JP_TV_ETA] / a->pitch_scale);
        dat(fp, 0, p->trims[k].e.airspeed);
        dat(fp, 0, p->value[0]);
        if (a->n_axes == 2)
            dat(fp, 0, p->value[1]);
        fputc('\n', fp);
        got++;
        /* the trims' extent: the ranges of a trim-curve panel with no trim in it */
        P->pd_lo = fmin(P->pd_lo, -r->x[JP_THETA] / DEG);
        P->pd_hi = fmax(P->pd_hi, -r->x[JP_THETA] / DEG);
        P->pc_lo = fmin(P->pc_lo, r->value[JP_TV_ETA] / a->pitch_scale);
        P->pc_hi = fmax(P->pc_hi, r->value[JP_TV_ETA] / a->pitch_scale);
        P->sp_lo = fmin(P->sp_lo, p->trims[k].e.airspeed);
        P->sp_hi = fmax(P->sp_hi, p->trims[k].e.airspeed);
    }
    P->most = got > P->most ? got : P->most;
    if (!got) /* an empty block would end the index count: a point off the plot */
        fputs("NaN NaN NaN NaN NaN\n", fp);
    fputs("\n\n", fp);
    if (P->n == P->cap) {
        P->cap = P->cap ? 2 * P->cap : 1024;
        P->pts = realloc(P->pts, sizeof *P->pts * (size_t)P->cap);
        if (!P->pts)
            cli_die(&a->c, "out of memory for the plots' %d design points", P->n);
    }
    struct sweep_plot_pt *q = &P->pts[P->n];
    q->value[0] = p->value[0];
    q->value[1] = a->n_axes == 2 ? p->value[1] : 0.0;
    q->eta_max_abs = p->eta_max_abs;
    q->margin = p->margin;
    q->eta_zero_cross = p->eta_zero_cross;
    q->max_trimmable = p->max_trimmable;
    q->hover_throttle = p->hover_throttle;
    q->airspeed_at_max = p->airspeed_at_max;
    q->any_trim = got > 0;
    if (a->n_axes == 2) {
        fp = P->mg.fp;
        if (P->n > 0 && p->value[0] != P->pts[P->n - 1].value[0])
            fputc('\n', fp);
        dat(fp, 1, p->value[0]);
        dat(fp, 0, p->value[1]);
        dat(fp, 0, p->margin / a->pitch_scale);
        dat(fp, 0, summary_value(a, q, 2));
        fputc('\n', fp);
    }
    P->n++;
}

static void write_plot_data(const struct sweep_app *a, struct sweep_plot *P)
{
    if (out_commit(&P->tc, &a->c))
        exit(2);
    if (a->n_axes == 2 && out_commit(&P->mg, &a->c))
        exit(2);
    const struct sweep_plot_pt *pts = P->pts;
    const int n = P->n;
    const char *du = a->pitch_angle ? "_deg" : "";
    const char *c1 = P->c1, *c2 = P->c2;
    char path[1200];
    struct out o;
    cli_path(&a->c, path, sizeof path, a->dir, "/summary-curve.dat", "");
    FILE *fp = out_open_path(&o, &a->c, path);
    fprintf(fp, "# %s %s_max_abs%s control_margin%s %s_zero_cross_pitch_down_deg "
            "max_trimmable_pitch_down_deg hover_throttle airspeed_at_max_trimmable_mps%s%s%s%s\n",
            c1, a->pitch, du, du, a->pitch, c2 ? " " : "", c2 ? c2 : "",
            c2 ? "; one block per " : "", c2 ? c2 : "");
    /* one block per value of the second parameter (in the order met), its
     * design points in the order of the first */
    for (int j = 0; j < (a->n_axes == 2 ? n : 1); j++) {
        int first = 1;
        for (int q = 0; q < j && a->n_axes == 2; q++)
            first &= pts[q].value[1] != pts[j].value[1];
        if (!first)
            continue;
        for (int i = 0; i < n; i++) {
            const struct sweep_plot_pt *p = &pts[i];
            if (a->n_axes == 2 && p->value[1] != pts[j].value[1])
                continue;
            dat(fp, 1, p->value[0]);
            for (int col = 2; col <= 7; col++)
                dat(fp, 0, summary_value(a, p, col));
            if (a->n_axes == 2)
                dat(fp, 0, p->value[1]);
            fputc('\n', fp);
        }
        fputs("\n\n", fp);
    }
    if (out_commit(&o, &a->c))
        exit(2);
}

/* A variable of the figures' script: a string (plot_string), or a number
 * as the script before the style files wrote it (%.10g, a non-finite one
 * as NaN) */
static void gv_s(FILE *gp, const char *name, const char *v)
{
    fprintf(gp, "%s = ", name);
    plot_string(gp, v);
    fputc('\n', gp);
}

static void gv_n(FILE *gp, const char *name, double v)
{
    if (isfinite(v))
        fprintf(gp, "%s = %.10g\n", name, v);
    else
        fprintf(gp, "%s = NaN\n", name);
}

/* a range the style sets (NAME = 1, NAME_lo, NAME_hi) or not (NAME = 0) */
static void gv_range(FILE *gp, const char *name, int on, double lo, double hi)
{
    char b[64];
    fprintf(gp, "%s = %d\n", name, on);
    snprintf(b, sizeof b, "%s_lo", name);
    gv_n(gp, b, on ? lo : NAN);
    snprintf(b, sizeof b, "%s_hi", name);
    gv_n(gp, b, on ? hi : NAN);
}

/* A summary panel's axes (sweep-maps.gp draws the columns that have a
 * number, cols[] those of the panel, y2[] whether on the y2 axis): the y2
 * axis drawn when a curve is on it; an axis whose curves are flat gets a
 * range around them, one with no curve [0:1] (gnuplot would stop at
 * "all points undefined"). */
static void summary_axes(FILE *gp, const struct sweep_app *a, const struct sweep_plot_pt *pts,
                         int n, int panel, const int *cols, const int *y2, int nc)
{
    double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
    int on_y2 = 0;
    for (int k = 0; k < nc; k++)
        for (int i = 0; i < n; i++) {
            const double v = summary_value(a, &pts[i], cols[k]);
            if (isfinite(v)) {
                on_y2 |= y2[k];
                lo[y2[k]] = fmin(lo[y2[k]], v);
                hi[y2[k]] = fmax(hi[y2[k]], v);
            }
        }
    char b[32];
    snprintf(b, sizeof b, "sum%d_y2", panel);
    fprintf(gp, "%s = %d\n", b, on_y2);
    for (int y = 0; y < 2; y++) {
        double r0 = 0.0, r1 = 1.0;
        int on = y == 0 || on_y2;
        if (isfinite(lo[y]) && !(hi[y] - lo[y] > 1e-3)) {
            const double d = fmax(0.01, 0.01 * fabs(lo[y]));
            r0 = lo[y] - d;
            r1 = hi[y] + d;
        } else if (isfinite(lo[y])) {
            on = 0;
        }
        snprintf(b, sizeof b, "sum%d_%s", panel, y ? "y2r" : "yr");
        gv_range(gp, b, on, r0, r1);
    }
}

/* The variables of the figures' style, apps/plots/sweep-maps.gp (the
 * script's words and the numbers taken from the data: ranges, the panels'
 * values, the contour label's place), into gp; and where it draws: run
 * NULL, plots.gp's DIR/NAME.png and .svg (dir the one -o names, or set by
 * the user); else the app's own run, dir where the files are, the
 * outputs gnuplot writes to their temporaries, kept in run. */
static void plot_vars(FILE *gp, struct plot *run, const struct sweep_app *a,
                      const struct sweep_plot *P)
{
    const struct sweep_plot_pt *pts = P->pts;
    const int n = P->n;
    if (!run) {
        fputs("# jp-sweep plots: gnuplot plots.gp (from this directory or with dir set)\n", gp);
        fputs("if (!exists('dir')) dir = ", gp);
        plot_path(gp, a->dir_name);
    } else {
        fputs("dir = ", gp);
        plot_path(gp, a->dir);
    }
    fputc('\n', gp);
    static const char *const fig[] = {"trim_curves", "summary", "margin_contour", "margin_map"};
    /* the zero-margin line: where the margin changes sign */
    double mg_lo = INFINITY, mg_hi = -INFINITY;
    for (int i = 0; i < n; i++)
        if (isfinite(pts[i].margin)) {
            mg_lo = fmin(mg_lo, pts[i].margin);
            mg_hi = fmax(mg_hi, pts[i].margin);
        }
    const int boundary = a->n_axes == 2 && mg_lo < 0.0 && mg_hi >= 0.0;
    for (int f = 0; f < 4; f++) {
        if (f >= 2 && a->n_axes == 1)
            break;
        for (int e = 0; e < (f == 2 ? 1 : 2); e++) {
            const char *ext = f == 2 ? ".dat" : e ? ".svg" : ".png";
            char file[64], target[1200];
            snprintf(file, sizeof file, "%s%s", fig[f], ext);
            for (char *u = file; *u; u++)
                *u = *u == '_' ? '-' : *u;
            fprintf(gp, "out_%s%s%s = ", fig[f], f == 2 ? "" : "_", f == 2 ? "" : ext + 1);
            if (f == 2 && !boundary)
                fputs("''", gp);
            else if (!run)
                fprintf(gp, "dir.'/%s'", file);
            else {
                cli_path(&a->c, target, sizeof target, a->dir, "/", file);
                plot_output(run, target);
            }
            fputc('\n', gp);
        }
    }
    char l1[160], l2[160] = "";
    label_of(a->names[0], l1, sizeof l1);
    if (a->n_axes == 2)
        label_of(a->names[1], l2, sizeof l2);
    double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
    for (int i = 0; i < n; i++)
        for (int k = 0; k < a->n_axes; k++) {
            lo[k] = fmin(lo[k], pts[i].value[k]);
            hi[k] = fmax(hi[k], pts[i].value[k]);
        }
    for (int k = 0; k < a->n_axes; k++)
        if (!(hi[k] > lo[k])) { /* one value: a range around it */
            const double d = fmax(fabs(lo[k]) * 0.05, 1e-3);
            lo[k] -= d;
            hi[k] += d;
        }
    fprintf(gp, "n_params = %d\n", a->n_axes);
    gv_s(gp, "l1", l1);
    gv_s(gp, "l2", l2);
    gv_n(gp, "p1_lo", lo[0]);
    gv_n(gp, "p1_hi", hi[0]);
    gv_n(gp, "p2_lo", a->n_axes == 2 ? lo[1] : NAN);
    gv_n(gp, "p2_hi", a->n_axes == 2 ? hi[1] : NAN);
    gv_s(gp, "ac", jp_model_params(a->model)->name);
    /* the pitch control: its name, unit, words and upper limit (the margin's reference) */
    gv_s(gp, "pn", a->pitch);
    gv_s(gp, "pu", a->pitch_unit);
    gv_s(gp, "pc", a->pitch_label);
    gv_s(gp, "pk", a->pitch_vanes ? "pitch-vane" : "pitch-control");
    gv_n(gp, "pmax", a->pitch_max);
    /* what the trims are: level flight, or a steady climb or turn */
    char kind[96] = "level-flight";
    if (a->t.general && (a->t.climb != 0.0 || a->t.turn_rate != 0.0))
        snprintf(kind, sizeof kind, "steady-flight (climb %g m/s, turn %g deg/s)", a->t.climb,
                 a->t.turn_rate);
    gv_s(gp, "kind", kind);
    const double pd_lo = P->pd_lo, pd_hi = P->pd_hi, pc_lo = P->pc_lo, pc_hi = P->pc_hi,
                 sp_lo = P->sp_lo, sp_hi = P->sp_hi;
    const int most = P->most; /* the most trims of one design point: 1 draws points, not lines */
    const int any_trim = most > 0;
    fprintf(gp, "trim_most = %d\n", most);
    /* an axis over which every trim has one value (a hover point, one
     * attitude) gets a range around it; gnuplot would warn */
    gv_range(gp, "trim_xr", any_trim && !(pd_hi - pd_lo > 1e-6), pd_lo - 1.0, pd_hi + 1.0);
    gv_range(gp, "trim_pr", any_trim && !(pc_hi - pc_lo > 1e-9 * a->pitch_max),
             pc_lo - 0.1 * a->pitch_max, pc_hi + 0.1 * a->pitch_max);
    gv_range(gp, "trim_sr", any_trim && !(sp_hi - sp_lo > 1e-6), sp_lo - 1.0, sp_hi + 1.0);
    gv_n(gp, "empty_x_lo", any_trim ? pd_lo : 0.0);
    gv_n(gp, "empty_x_hi", any_trim && pd_hi > pd_lo ? pd_hi : (any_trim ? pd_lo + 1.0 : 30.0));
    for (int q = 0; q < 6; q++) {
        /* the value of the second parameter nearest to an even spread */
        double best = NAN;
        int some = 0;
        if (a->n_axes == 2) {
            const double want = lo[1] + (hi[1] - lo[1]) * q / 5.0;
            best = pts[0].value[1];
            for (int i = 0; i < n; i++)
                if (fabs(pts[i].value[1] - want) < fabs(best - want))
                    best = pts[i].value[1];
            for (int i = 0; i < n && !some; i++)
                some |= pts[i].value[1] == best && pts[i].any_trim;
        }
        char b[32];
        snprintf(b, sizeof b, "panel_value_%d", q + 1);
        gv_n(gp, b, best);
        fprintf(gp, "panel_trims_%d = %d\n", q + 1, some);
    }
    /* the summary panels: the columns that have a number, the axes */
    int has[8] = {0};
    for (int col = 2; col <= 7; col++) {
        for (int i = 0; i < n && !has[col]; i++)
            has[col] = isfinite(summary_value(a, &pts[i], col));
        fprintf(gp, "has_%d = %d\n", col, has[col]);
    }
    if (a->n_axes == 1) {
        const int y2 = !a->pitch_angle; /* a fraction beside attitudes in deg: two axes */
        summary_axes(gp, a, pts, n, 1, (const int[]){2, 3, 4, 5}, (const int[]){0, 0, y2, y2}, 4);
        summary_axes(gp, a, pts, n, 2, (const int[]){6, 7}, (const int[]){0, 1}, 2);
    } else {
        summary_axes(gp, a, pts, n, 1, (const int[]){3}, (const int[]){0}, 1);
    }
    fprintf(gp, "any_eta = %d\nboundary = %d\n", has[2], boundary);
    /* the contour's label beside it: at the middle value of the second
     * parameter, just right of the lowest design with a margin >= 0 */
    double zl = NAN, ly = NAN;
    if (a->n_axes == 2) {
        double mid = pts[0].value[1];
        const double want = 0.5 * (lo[1] + hi[1]);
        for (int i = 0; i < n; i++)
            if (fabs(pts[i].value[1] - want) < fabs(mid - want))
                mid = pts[i].value[1];
        for (int i = 0; i < n; i++)
            if (pts[i].value[1] == mid && pts[i].margin >= 0.0 && !(pts[i].value[0] >= zl))
                zl = pts[i].value[0];
        /* a middle row on the map's edge (two values of the second
         * parameter) would put the label on the title: then it goes
         * halfway up, beside the mean of the two edge rows' lowest
         * trimmable designs (the contour runs between them) */
        ly = mid;
        if (isfinite(zl) && hi[1] > lo[1] && (mid == lo[1] || mid == hi[1])) {
            const double other = mid == lo[1] ? hi[1] : lo[1];
            double zo = NAN;
            for (int i = 0; i < n; i++)
                if (pts[i].value[1] == other && pts[i].margin >= 0.0 && !(pts[i].value[0] >= zo))
                    zo = pts[i].value[0];
            if (isfinite(zo))
                zl = 0.5 * (zl + zo);
            ly = want;
        }
    }
    const int label = boundary && isfinite(zl);
    fprintf(gp, "zero_label = %d\n", label);
    gv_n(gp, "zero_label_x", label ? zl + 0.02 * (hi[0] - lo[0]) : NAN);
    gv_n(gp, "zero_label_y", label ? ly : NAN);
    gv_n(gp, "margin_knee", -a->pitch_max / 3000.0);
}

/* --plot: the data files, plots.gp (kept, for the user to draw again), and
 * the plots drawn by gnuplot, each written whole (plot.h); a plot that is
 * not written is an error: status 2, and a new DIR does not appear. */
void sweep_plot_finish(const struct sweep_app *a, struct sweep_plot *P)
{
    write_plot_data(a, P);
    char path[1200];
    struct out o;
    cli_path(&a->c, path, sizeof path, a->dir, "/plots.gp", "");
    FILE *fp = out_open_path(&o, &a->c, path);
    plot_vars(fp, NULL, a, P);
    plot_style_copy(fp, &a->c, "--plot", "sweep-maps.gp");
    if (out_commit(&o, &a->c))
        exit(2);
    struct plot R;
    plot_begin(&R, &a->c, "--plot");
    plot_vars(R.fp, &R, a, P);
    plot_style(&R, "sweep-maps.gp");
    if (plot_run(&R) != 0) {
        if (a->dir != a->dir_name)
            fprintf(stderr, "%s: --plot: the plots are not drawn: -o %s is not made\n", a->c.prog,
                    a->dir_name);
        else
            fprintf(stderr, "%s: --plot: the plots are not drawn; the data files in %s are "
                            "written\n", a->c.prog, a->dir_name);
        exit(2);
    }
    free(P->pts);
    free(P->c1);
    free(P->c2);
}
