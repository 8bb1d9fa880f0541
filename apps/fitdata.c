/* jp-fit's data: the columns of the aircraft's trims and flights, and
 * the reading of them; see fitdata.h. */
#include "fitdata.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "datafile.h"
#include "trimcli.h"
#include "cli.h"
#include "args.h"

void fit_columns(const struct jp_model *m, struct fit_columns *dc)
{
    for (int q = 0; q < JP_FIT_NCOL; q++)
        jp_fit_column_label(m, q, dc->trim[q], sizeof dc->trim[q]);
    for (int q = 0; q < JP_FF_NCOL; q++)
        jp_fit_flight_column_label(m, q, dc->flight[q], sizeof dc->flight[q]);
    dc->nx = jp_model_nx(m);
    dc->nu = jp_model_nu(m);
    dc->nstate = dc->nx + dc->nu;
    size_t used = 0;
    for (int q = 0; q < dc->nstate; q++) {
        const int ctl = q >= dc->nx, i = ctl ? q - dc->nx : q;
        dc->state[q].control = ctl;
        dc->state[q].index = i;
        dc->state[q].required = ctl || (i != JP_XG && i != JP_YG);
        if (ctl) {
            jp_model_control_column(m, i, dc->state[q].name, sizeof dc->state[q].name);
            dc->state[q].to_si = jp_model_layout(m)->control[i].is_angle ? M_PI / 180 : 1;
        } else {
            trimcli_state_column(m, i, dc->state[q].name, sizeof dc->state[q].name,
                                 &dc->state[q].to_si);
        }
        if (q >= JP_NRIGID && used < sizeof dc->state_list)
            used += (size_t)snprintf(dc->state_list + used, sizeof dc->state_list - used,
                                     "%s%s", q > JP_NRIGID ? ", " : "", dc->state[q].name);
    }
    int text[32];
    dc->n_trim_known = trimcli_columns(m, 1, dc->trim_known, text);
}


/* The number of cell text in column col of the data's line: finite, within
 * [lo, hi], or dies naming the file, the line, the column and the value. */
static double data_cell(const struct cli *c, const struct df_csv *t, const char *col,
                        const char *text, double lo, double hi, const char *what)
{
    double v;
    char err[1024];
    if (df_number(t, col, text, lo, hi, what, &v, err, sizeof err) != 0)
        cli_die(c, "%s", err);
    return v;
}

static void *grow(const struct cli *c, void *p, size_t n)
{
    void *q = realloc(p, n);
    if (!q)
        cli_die(c, "out of memory for the data");
    return q;
}

/* a row's text and its line, to find repeated rows */
struct rowtext {
    char *text;
    long line;
};

static int rowtext_cmp(const void *a, const void *b)
{
    const struct rowtext *x = a, *y = b;
    const int d = strcmp(x->text, y->text);
    return d ? d : (x->line > y->line) - (x->line < y->line);
}

void fit_read_trims(const struct cli *c, const struct fit_columns *dc, const char *path, int by,
                    struct fit_trims *D)
{
    const int opcol = by == JP_FIT_BY_AIRSPEED ? JP_FIT_AIRSPEED : JP_FIT_PITCH_DOWN;
    const char *opname = dc->trim[opcol];
    /* the operating point's range: jp-trim's --pitch and --speed */
    const double oplo = by == JP_FIT_BY_AIRSPEED ? 0.0 : -180.0;
    const double ophi = by == JP_FIT_BY_AIRSPEED ? 1000.0 : 180.0;
    struct df_csv t;
    char err[1024];
    if (df_csv_open(&t, path, "--trim-data", 64, err, sizeof err) != 0)
        cli_die(c, "%s", err);
    int idx_op = -1, idx[JP_FIT_NCOL], got;
    for (int q = 0; q < JP_FIT_NCOL; q++)
        idx[q] = -1;
    memset(D, 0, sizeof *D);
    struct rowtext *rows = NULL;
    while ((got = df_csv_next(&t, err, sizeof err)) > 0) {
        const long lineno = t.rd.lineno;
        char **f = t.f;
        const int nf = t.nf;
        if (got == 1) {
            /* the row's text, to find it repeated */
            if (D->n == D->cap)
                rows = grow(c, rows, sizeof *rows * (size_t)(D->cap ? 2 * D->cap : 64));
            if (!(rows[D->n].text = strdup(t.rd.line)))
                cli_die(c, "out of memory for the data");
            rows[D->n].line = lineno;
        } else {
            for (int k = 0; k < nf; k++) {
                if (!strcmp(f[k], opname))
                    idx_op = k;
                for (int q = 0; q < JP_FIT_NCOL; q++)
                    if (q != opcol && !strcmp(f[k], dc->trim[q]))
                        idx[q] = k;
                /* a measured quantity in another unit (eta_rad, throttle_pct):
                 * a column jp-trim does not write that starts as one does */
                int known = 0;
                for (int q = 0; q < dc->n_trim_known; q++)
                    known |= !strcmp(f[k], dc->trim_known[q]);
                for (int q = 0; q < JP_FIT_NCOL && !known; q++) {
                    char stem[JP_NAME_LEN + 16];
                    const char *u = strrchr(dc->trim[q], '_');
                    const int unit = u && (!strcmp(u, "_deg") || !strcmp(u, "_mps"));
                    snprintf(stem, sizeof stem, "%.*s_", unit ? (int)(u - dc->trim[q])
                                                               : (int)strlen(dc->trim[q]),
                             dc->trim[q]);
                    if (!strncmp(f[k], stem, strlen(stem)))
                        cli_die(c, "%s:%ld: column '%s': expected %s (the unit jp-trim writes)",
                                path, lineno, f[k], dc->trim[q]);
                }
            }
            if (idx_op < 0)
                cli_die(c, "%s:%ld: no %s column (the operating point of each row, "
                           "--operating-point)", path, lineno, opname);
            int any = 0;
            for (int q = 0; q < JP_FIT_NCOL; q++)
                any |= (D->has[q] = idx[q] >= 0);
            if (!any)
                cli_die(c, "%s:%ld: no measured column: expected any of %s, %s, %s, %s other "
                           "than the operating point %s", path, lineno, dc->trim[0],
                        dc->trim[1], dc->trim[2], dc->trim[3], opname);
            continue;
        }
        if (D->n == D->cap) {
            D->cap = D->cap ? 2 * D->cap : 64;
            D->pd = grow(c, D->pd, sizeof(double) * (size_t)D->cap);
            for (int q = 0; q < JP_FIT_NCOL; q++)
                D->col[q] = grow(c, D->col[q], sizeof(double) * (size_t)D->cap);
        }
        for (int k = -1; k < JP_FIT_NCOL; k++) {
            const int w = k < 0 ? idx_op : idx[k];
            if (w < 0)
                continue;
            const double v = data_cell(c, &t, k < 0 ? opname : dc->trim[k], f[w],
                                       k < 0 ? oplo : -FIT_DATA_MAX, k < 0 ? ophi : FIT_DATA_MAX,
                                       " (a row without a trim cannot be fitted: leave it out)");
            if (k < 0)
                D->pd[D->n] = v;
            else
                D->col[k][D->n] = v;
        }
        D->n++;
    }
    if (got < 0)
        cli_die(c, "%s", err);
    df_csv_close(&t);
    if (D->n == 0)
        cli_die(c, "--trim-data %s: no rows", path);
    /* a row given twice is a copy error, and would count one measurement
     * twice (its standard errors falsely small) */
    qsort(rows, (size_t)D->n, sizeof *rows, rowtext_cmp);
    for (int i = 1; i < D->n; i++)
        if (!strcmp(rows[i].text, rows[i - 1].text))
            cli_die(c, "%s:%ld: the same row as line %ld (a repeated row counts one measurement "
                       "twice: leave it out)", path, rows[i].line, rows[i - 1].line);
    for (int i = 0; i < D->n; i++)
        free(rows[i].text);
    free(rows);
}

const char *const fit_att_cmd[4] = {"roll_deg", "pitch_deg", "yaw_rate_degps", "climb_rate_mps"};
const char *const fit_rate_cmd[4] = {"roll_rate_degps", "pitch_rate_degps", "yaw_rate_degps",
                                    "climb_rate_mps"};

/* A recorded flight: jp-sim's history is one (time_s, the cmd_ columns,
 * theta_deg, q_radps, u_mps, w_mps, the pitch control eta_deg, altitude_m;
 * every state and control, dc->state, for equation error). */
void fit_read_flight(const struct cli *c, const struct fit_columns *dc, const char *path, int mode,
                     int states, struct fit_flight *F)
{
    int isx[FIT_NSTATECOLS];
    for (int q = 0; q < dc->nstate; q++)
        isx[q] = -1;
    const char *const *cn = mode == JP_CTL_ATTITUDE ? fit_att_cmd : fit_rate_cmd;
    struct df_csv t;
    char err[1024];
    if (df_csv_open(&t, path, "--flight-data", 128, err, sizeof err) != 0)
        cli_die(c, "%s", err);
    int it = -1, ic[4] = {-1, -1, -1, -1}, im[JP_FF_NCOL], got;
    for (int q = 0; q < JP_FF_NCOL; q++)
        im[q] = -1;
    memset(F, 0, sizeof *F);
    while ((got = df_csv_next(&t, err, sizeof err)) > 0) {
        const long lineno = t.rd.lineno;
        char **f = t.f;
        const int nf = t.nf;
        if (got == 2) {
            /* a command is named as in a jp-sim command file (pitch_deg) or as
             * in its history (cmd_pitch_deg, preferred when both are there) */
            int from_cmd[4] = {0, 0, 0, 0};
            for (int k = 0; k < nf; k++) {
                const int prefixed = !strncmp(f[k], "cmd_", 4);
                const char *h = prefixed ? f[k] + 4 : f[k];
                if (!strcmp(f[k], "time_s") || !strcmp(f[k], "t_s"))
                    it = k;
                for (int a = 0; a < 4; a++)
                    if (!strcmp(h, cn[a]) && (prefixed || !from_cmd[a])) {
                        ic[a] = k;
                        from_cmd[a] = prefixed;
                    }
                for (int q = 0; q < JP_FF_NCOL; q++)
                    if (!strcmp(f[k], dc->flight[q]))
                        im[q] = k;
            }
            /* a known quantity in another unit (theta_rad, pitch_rad, time_ms) */
            for (int k = 0; k < nf; k++) {
                const char *h = !strncmp(f[k], "cmd_", 4) ? f[k] + 4 : f[k];
                const char *known[16 + JP_FF_NCOL + FIT_NSTATECOLS];
                int nk = 0;
                known[nk++] = "time_s";
                for (int a = 0; a < 4; a++) {
                    known[nk++] = fit_att_cmd[a];
                    known[nk++] = fit_rate_cmd[a];
                }
                for (int q = 0; q < JP_FF_NCOL; q++)
                    known[nk++] = dc->flight[q];
                for (int q = 0; q < dc->nstate; q++)
                    known[nk++] = dc->state[q].name;
                int is_known = !strcmp(f[k], "t_s");
                for (int q = 0; q < nk; q++)
                    is_known |= !strcmp(h, known[q]);
                const char *us = strrchr(h, '_');
                /* the time by either of its names (t_ms, time_ms) */
                if (!is_known && us && h == f[k]
                    && ((us - h == 1 && h[0] == 't') || (us - h == 4 && !strncmp(h, "time", 4))))
                    cli_die(c, "%s:%ld: column '%s': expected time_s or t_s (the unit jp-sim "
                               "writes)", path, lineno, f[k]);
                for (int q = 0; q < nk && !is_known && us; q++) {
                    const char *uk = strrchr(known[q], '_');
                    if (uk - known[q] == us - h && !strncmp(h, known[q], (size_t)(us - h)))
                        cli_die(c, "%s:%ld: column '%s': expected %s%s (the unit jp-sim writes)",
                                path, lineno, f[k], h != f[k] ? "cmd_" : "", known[q]);
                }
            }
            if (it < 0)
                cli_die(c, "%s:%ld: no time_s column (or t_s)", path, lineno);
            int any = 0;
            for (int q = 0; q < JP_FF_NCOL; q++)
                any |= (F->has[q] = im[q] >= 0);
            if (!any)
                cli_die(c, "%s:%ld: no measured column: expected any of theta_deg, q_radps, u_mps, "
                           "w_mps, %s, altitude_m", path, lineno, dc->flight[JP_FF_ETA]);
            for (int a = 0; a < 4; a++)
                F->has_cmd[a] = ic[a] >= 0;
            for (int q = 0; q < dc->nstate && states; q++) {
                for (int k = 0; k < nf; k++)
                    if (!strcmp(f[k], dc->state[q].name))
                        isx[q] = k;
                if (isx[q] < 0 && dc->state[q].required)
                    cli_die(c, "%s:%ld: no %s column: equation error and the open-loop replay "
                               "need every state and control as jp-sim's history has them "
                               "(u_mps ... zg_m, %s)", path, lineno, dc->state[q].name,
                            dc->state_list);
            }
            continue;
        }
        if (F->n == F->cap) {
            F->cap = F->cap ? 2 * F->cap : 1024;
            F->t = grow(c, F->t, sizeof(double) * (size_t)F->cap);
            for (int a = 0; a < 4; a++)
                F->cmd[a] = grow(c, F->cmd[a], sizeof(double) * (size_t)F->cap);
            for (int q = 0; q < JP_FF_NCOL; q++)
                F->col[q] = grow(c, F->col[q], sizeof(double) * (size_t)F->cap);
            if (states) {
                F->xs = grow(c, F->xs, sizeof(double) * (size_t)dc->nx * (size_t)F->cap);
                F->us = grow(c, F->us, sizeof(double) * (size_t)dc->nu * (size_t)F->cap);
            }
        }
        for (int q = 0; q < dc->nstate && states; q++) {
            const double v = isx[q] < 0 ? 0.0
                : data_cell(c, &t, dc->state[q].name, f[isx[q]], -FIT_DATA_MAX, FIT_DATA_MAX, "");
            double *dst = dc->state[q].control ? F->us + (size_t)F->n * (size_t)dc->nu
                                                : F->xs + (size_t)F->n * (size_t)dc->nx;
            dst[dc->state[q].index] = v * dc->state[q].to_si;
        }
        for (int k = -1; k < 4 + JP_FF_NCOL; k++) {
            const int idx = k < 0 ? it : (k < 4 ? ic[k] : im[k - 4]);
            if (idx < 0)
                continue;
            /* a time as a command file's, at most 1e6 s */
            const double lim = k < 0 ? 1e6 : FIT_DATA_MAX;
            const double v = data_cell(c, &t, t.head[idx], f[idx], -lim, lim, "");
            if (k < 0)
                F->t[F->n] = v;
            else if (k < 4)
                F->cmd[k][F->n] = k == 3 ? v : v * M_PI / 180.0;
            else
                F->col[k - 4][F->n] = v;
        }
        if (F->n == 0 && F->t[0] != 0.0)
            cli_die(c, "%s:%ld: the flight starts at t = %g s: expected 0", path, lineno, F->t[0]);
        if (F->n > 0 && !(F->t[F->n] > F->t[F->n - 1]))
            cli_die(c, "%s:%ld: time %g s does not increase (previous row %g s)", path, lineno,
                    F->t[F->n], F->t[F->n - 1]);
        if (F->n > 1) {
            const double dt = F->t[1] - F->t[0];
            if (fabs(F->t[F->n] - F->n * dt) > 1e-6 * dt + 1e-9 * F->t[F->n])
                cli_die(c, "%s:%ld: time %g s is off the uniform step %g s", path, lineno,
                        F->t[F->n], dt);
        }
        F->n++;
    }
    if (got < 0)
        cli_die(c, "%s", err);
    df_csv_close(&t);
    if (F->n < 2)
        cli_die(c, "--flight-data %s: fewer than 2 samples", path);
}

void fit_trims_free(struct fit_trims *D)
{
    free(D->pd);
    for (int q = 0; q < JP_FIT_NCOL; q++)
        free(D->col[q]);
    memset(D, 0, sizeof *D);
}

void fit_flight_free(struct fit_flight *F)
{
    free(F->t);
    free(F->xs);
    free(F->us);
    for (int a = 0; a < 4; a++)
        free(F->cmd[a]);
    for (int q = 0; q < JP_FF_NCOL; q++)
        free(F->col[q]);
    memset(F, 0, sizeof *F);
}
