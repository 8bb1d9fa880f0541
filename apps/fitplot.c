/* jp-fit's --plot: the data and the model, and their figures; see
 * fitplot.h. */
#include "fitplot.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "plot.h"
#include "cli.h"
#include "outfile.h"
#include "tables.h"

/* A column's name in words with its unit, for an axis label: the columns
 * jp-trim and jp-sim write by their meaning ("pitch attitude theta [deg]"),
 * any other (another layout's controls) as its name with the unit its
 * suffix gives ("dpitch [-]"). */
static void col_words(const char *col, char *out, size_t n)
{
    static const char *const known[][2] = {
        {"theta_deg", "pitch attitude theta [deg]"},   {"phi_deg", "roll attitude phi [deg]"},
        {"psi_deg", "heading psi [deg]"},              {"q_radps", "pitch rate q [rad/s]"},
        {"p_radps", "roll rate p [rad/s]"},            {"r_radps", "yaw rate r [rad/s]"},
        {"u_mps", "body velocity u [m/s]"},            {"v_mps", "body velocity v [m/s]"},
        {"w_mps", "body velocity w [m/s]"},            {"eta_deg", "pitch-vane deflection eta [deg]"},
        {"xi_deg", "roll-vane deflection xi [deg]"},   {"zeta_deg", "yaw-vane deflection zeta [deg]"},
        {"altitude_m", "altitude [m]"},                {"airspeed_mps", "airspeed [m/s]"},
        {"throttle", "throttle [-]"},                  {"pitch_down_deg", "pitch-down attitude [deg]"},
        {"time_s", "time [s]"}};
    for (size_t i = 0; i < sizeof known / sizeof known[0]; i++)
        if (!strcmp(col, known[i][0])) {
            snprintf(out, n, "%s", known[i][1]);
            return;
        }
    static const char *const unit[][2] = {{"_deg", "deg"}, {"_radps", "rad/s"}, {"_mps2", "m/s^2"},
                                          {"_mps", "m/s"}, {"_m", "m"}, {"_s", "s"}, {"_kW", "kW"},
                                          {"_W", "W"}, {"_N", "N"}};
    const size_t lc = strlen(col);
    for (size_t i = 0; i < sizeof unit / sizeof unit[0]; i++) {
        const size_t ls = strlen(unit[i][0]);
        if (lc > ls && !strcmp(col + lc - ls, unit[i][0])) {
            snprintf(out, n, "%.*s [%s]", (int)(lc - ls), col, unit[i][1]);
            return;
        }
    }
    snprintf(out, n, "%s [-]", col);
}

/* the unit of col's label ("deg" of "... [deg]"), for the residual's axis */
static void col_unit(const char *col, char *out, size_t n)
{
    char w[200];
    col_words(col, w, sizeof w);
    const char *b = strrchr(w, '[');
    snprintf(out, n, "%s", b ? b : "[-]");
}

/* --plot PREFIX: one set of measured columns against the operating point
 * or time, with the model at the start and at the estimate, as
 * PREFIX-SET.csv and, drawn by gnuplot, PREFIX-SET.png and .svg (left:
 * measured, start and fitted; right: the residuals, fitted - measured). */
struct series {
    const char *name;
    const double *meas, *start, *fit; /* start may be NULL: it did not trim or fly */
};

static int plot_set(const struct cli *c, const char *aircraft, const char *prefix,
                    const char *set, const char *xcol, const double *x, int n, int ns,
                    const struct series *S)
{
    char stem[4200], csv[4200], img[2][4200];
    cli_path(c, stem, sizeof stem, prefix, "-", set);
    cli_path(c, csv, sizeof csv, stem, ".csv", "");
    struct out o;
    FILE *fp = out_open_as(&o, c, csv, "--plot");
    fputs(xcol, fp);
    for (int k = 0; k < ns; k++)
        fprintf(fp, ",measured_%s,start_%s,fitted_%s,residual_%s", S[k].name, S[k].name,
                S[k].name, S[k].name);
    fputc('\n', fp);
    for (int i = 0; i < n; i++) {
        cli_csv_number(fp, x[i]);
        for (int k = 0; k < ns; k++) {
            const double v[4] = {S[k].meas[i], S[k].start ? S[k].start[i] : NAN, S[k].fit[i],
                                 S[k].fit[i] - S[k].meas[i]};
            for (int j = 0; j < 4; j++) {
                fputc(',', fp);
                cli_csv_number(fp, v[j]);
            }
        }
        fputc('\n', fp);
    }
    if (out_commit(&o, c))
        exit(2);
    /* the figure: the style (apps/plots/fit-SET.gp) draws it from these */
    struct plot P;
    plot_begin(&P, c, "--plot");
    for (int f = 0; f < 2; f++) {
        cli_path(c, img[f], sizeof img[f], stem, f ? ".svg" : ".png", "");
        fputs(f ? "svg_file = " : "png_file = ", P.fp);
        plot_output(&P, img[f]);
        fputc('\n', P.fp);
    }
    fputs("data_file = ", P.fp);
    plot_path(P.fp, csv);
    fputc('\n', P.fp);
    char title[600], words[200], name[32];
    snprintf(title, sizeof title, "Fit of %s to %s: measured, the model at the start and at the "
             "estimate (left), the residuals (right)\n", aircraft, /* \n: room for the keys */
             strcmp(set, "flight") ? "measured trims" : "a recorded flight");
    plot_var(&P, "fig_title", title);
    plot_var(&P, "x_column", xcol);
    col_words(xcol, words, sizeof words);
    plot_var(&P, "x_label", words);
    plot_num(&P, "n_series", ns);
    for (int k = 0; k < ns; k++) {
        snprintf(name, sizeof name, "column_%d", k + 1);
        plot_var(&P, name, S[k].name);
        col_words(S[k].name, words, sizeof words);
        snprintf(name, sizeof name, "label_%d", k + 1);
        plot_var(&P, name, words);
        col_unit(S[k].name, words, sizeof words);
        snprintf(name, sizeof name, "unit_%d", k + 1);
        plot_var(&P, name, words);
        snprintf(name, sizeof name, "start_%d", k + 1);
        plot_num(&P, name, S[k].start != NULL);
    }
    snprintf(name, sizeof name, "fit-%s.gp", set);
    plot_style(&P, name);
    return plot_run(&P) == 0 ? 0 : -1;
}

int fit_plot(const struct cli *c, const struct fit_columns *dc, const struct jp_params *base,
             const char *prefix, const struct jp_fit_param *fp, int np, const double *est,
             const struct jp_trim_data *d, const struct jp_flight_data *fd)
{
    double start[JP_FIT_MAXP];
    for (int k = 0; k < np; k++)
        jp_params_get(base, fp[k].name, &start[k]);
    int rc = 0;
    char why[256];
    for (int set = 0; set < 2; set++) {
        const int nc = set ? JP_FF_NCOL : JP_FIT_NCOL;
        const int n = set ? (fd ? fd->n : 0) : (d ? d->n : 0);
        if (n == 0)
            continue;
        double *ps[JP_FIT_NALL] = {0};
        double *pf[JP_FIT_NALL] = {0};
        struct series S[JP_FIT_NALL];
        int ns = 0;
        for (int q = 0; q < nc; q++) {
            const double *m = set ? fd->meas[q] : d->meas[q];
            if (!m)
                continue;
            ps[q] = malloc(sizeof(double) * (size_t)n);
            pf[q] = malloc(sizeof(double) * (size_t)n);
            if (!ps[q] || !pf[q])
                cli_die(c, "--plot: out of memory");
            S[ns].name = set ? dc->flight[q] : dc->trim[q];
            S[ns].meas = m;
            S[ns].start = ps[q];
            S[ns].fit = pf[q];
            ns++;
        }
        if (ns == 0)
            continue;
        const int ok_start = set ? jp_fit_simulate(base, fp, np, start, fd, ps, why, sizeof why)
                                 : jp_fit_predict(base, fp, np, start, d, ps, why, sizeof why);
        if (ok_start != 0) {
            fprintf(stderr, "%s: --plot: the start is left out of the %s plot: %s\n", c->prog,
                    set ? "flight" : "trim", why);
            for (int k = 0; k < ns; k++)
                S[k].start = NULL;
        }
        if ((set ? jp_fit_simulate(base, fp, np, est, fd, pf, why, sizeof why)
                 : jp_fit_predict(base, fp, np, est, d, pf, why, sizeof why)) != 0)
            cli_die(c, "--plot: the fitted model: %s", why);
        double *x = malloc(sizeof(double) * (size_t)n);
        if (!x)
            cli_die(c, "--plot: out of memory");
        for (int i = 0; i < n; i++)
            x[i] = set ? i * fd->dt : d->op[i];
        const char *xcol = set ? "time_s" : (d->by == JP_FIT_BY_AIRSPEED ? "airspeed_mps"
                                                                          : "pitch_down_deg");
        if (plot_set(c, base->name, prefix, set ? "flight" : "trims", xcol, x, n, ns, S) != 0)
            rc = -1;
        free(x);
        for (int q = 0; q < nc; q++) {
            free(ps[q]);
            free(pf[q]);
        }
    }
    return rc;
}
