/* jp-fit: identifies aircraft parameters from measured level-flight trims
 * and recorded flights (identify.h: output error, open or closed loop, or
 * equation error) and writes the estimates, their standard errors and
 * correlations, residual statistics, with -o the fitted aircraft file and
 * with --plot the measured columns against the model. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "trimcli.h"

enum method { M_OE, M_EE, M_EE_OE };

/* The data's column names for the aircraft, as jp-trim and jp-sim write
 * them: the controls commanding pitch and climb by their names (eta_deg
 * and throttle for the jetpack, dpitch and throttle for the quad), every
 * state and control of a history (equation error, open-loop replay). */
#define NSTATECOLS (JP_MAX_NX + JP_MAX_NU)
static struct {
    char trim[JP_FIT_NCOL][JP_NAME_LEN + 16];
    char flight[JP_FF_NCOL][JP_NAME_LEN + 16];
    int nx, nu, nstate;
    struct {
        char name[JP_NAME_LEN + 16];
        int control, index, required;
        double to_si;
    } state[NSTATECOLS];
    char state_list[512]; /* "Pe_W, xi_deg, eta_deg, zeta_deg, throttle" for messages */
    const char *trim_known[32]; /* every column jp-trim writes */
    int n_trim_known;
} datacol;

static void column_names(const struct jp_model *m)
{
    for (int q = 0; q < JP_FIT_NCOL; q++)
        jp_fit_column_label(m, q, datacol.trim[q], sizeof datacol.trim[q]);
    for (int q = 0; q < JP_FF_NCOL; q++)
        jp_fit_flight_column_label(m, q, datacol.flight[q], sizeof datacol.flight[q]);
    datacol.nx = jp_model_nx(m);
    datacol.nu = jp_model_nu(m);
    datacol.nstate = datacol.nx + datacol.nu;
    size_t used = 0;
    for (int q = 0; q < datacol.nstate; q++) {
        const int ctl = q >= datacol.nx, i = ctl ? q - datacol.nx : q;
        datacol.state[q].control = ctl;
        datacol.state[q].index = i;
        datacol.state[q].required = ctl || (i != JP_XG && i != JP_YG);
        if (ctl) {
            jp_model_control_column(m, i, datacol.state[q].name, sizeof datacol.state[q].name);
            datacol.state[q].to_si = jp_model_layout(m)->control[i].is_angle ? M_PI / 180 : 1;
        } else {
            trimcli_state_column(m, i, datacol.state[q].name, sizeof datacol.state[q].name,
                                 &datacol.state[q].to_si);
        }
        if (q >= JP_NRIGID && used < sizeof datacol.state_list)
            used += (size_t)snprintf(datacol.state_list + used, sizeof datacol.state_list - used,
                                     "%s%s", q > JP_NRIGID ? ", " : "", datacol.state[q].name);
    }
    int text[32];
    datacol.n_trim_known = trimcli_columns(m, 1, datacol.trim_known, text);
}

static const char usage[] =
    "Usage: jp-fit --free NAME[=LO:HI] ... --trim-data FILE [OPTIONS]\n"
    "       jp-fit --free NAME[=LO:HI] ... --flight-data FILE [--trim-data FILE] [OPTIONS]\n"
    "\n"
    "Fits free aircraft parameters to measured level-flight trims, a recorded\n"
    "flight or both by weighted least squares (GSL's trust-region Levenberg-\n"
    "Marquardt): the model trims at each row's operating point, or flies the\n"
    "recorded commands, and is compared with the measured columns.  Prints\n"
    "each estimate with its standard error (the Cramer-Rao bound; with the\n"
    "residual variance where a column's noise is estimated), the correlations,\n"
    "residual statistics per column (RMS, bias, Theil's inequality coefficient)\n"
    "and a warning for a combination the data cannot identify.\n"
    "\n"
    "  --free NAME[=LO:HI]  a free parameter by its aircraft-file name, in the\n"
    "                      file's units (repeatable, at most 8), optionally bounded;\n"
    "                      it starts from the aircraft file's value\n"
    "  --trim-data FILE    CSV with a header: the operating point of each row\n"
    "                      (pitch_down_deg, or airspeed_mps with --operating-point)\n"
    "                      and any of eta_deg, airspeed_mps, throttle, pitch_down_deg\n"
    "                      (other columns are ignored: jp-trim's CSV is such a file;\n"
    "                      for another layout its controls' columns as jp-trim\n"
    "                      names them: dpitch, throttle for the quad)\n"
    "  --operating-point COL  the column the rows are given at: pitch_down_deg\n"
    "                      (default; the model trims level flight at that attitude,\n"
    "                      Figure 12) or airspeed_mps (it trims at that airspeed and\n"
    "                      pitch_down_deg becomes a measured column)\n"
    "  --flight-data FILE  a recorded flight (fitted as --method says): CSV with\n"
    "                      time_s (from 0, uniform steps), the recorded controls\n"
    "                      (xi_deg, eta_deg, zeta_deg, throttle) or, with --controller,\n"
    "                      commands (roll_deg, pitch_deg, yaw_rate_degps,\n"
    "                      climb_rate_mps, or the cmd_ names of a jp-sim history),\n"
    "                      and any of theta_deg, q_radps, u_mps,\n"
    "                      w_mps, eta_deg, altitude_m (jp-sim's history is such a file);\n"
    "                      the model flies it (--controller) and is compared sample\n"
    "                      by sample (another layout: its states and controls as\n"
    "                      jp-sim's history names them, Pe_m_fr_W, dpitch ...)\n"
    "  --controller none|rate|attitude  none (default): the model replays the\n"
    "                      recorded controls xi_deg, eta_deg, zeta_deg, throttle open\n"
    "                      loop from the recorded initial state (every state column\n"
    "                      of a jp-sim history needed; eta_deg is then an input, not\n"
    "                      an output; an unstable aircraft diverges open loop over a\n"
    "                      long record); rate or attitude: the model flies the\n"
    "                      recorded commands through that controller from the trim\n"
    "                      at the first pitch command (rate takes roll_rate_degps,\n"
    "                      pitch_rate_degps)\n"
    ;
static const char usage_more[] =
    "  --commands linear|hold  between samples the recorded commands (or controls)\n"
    "                      are linear\n"
    "                      (default: a smooth command sampled) or each holds until\n"
    "                      the next sample (a digital command; a step at a sample\n"
    "                      time, as jp-sim's steps are): replayed otherwise, a step's\n"
    "                      edge moves by up to one sample and biases the estimates\n"
    "  --method M          how a flight is fitted: output-error (default: the model\n"
    "                      flies the recorded commands), equation-error (fast, no\n"
    "                      simulation: the model's body accelerations at every\n"
    "                      recorded state and control against the states' central\n"
    "                      differences; needs every state and control, as jp-sim's\n"
    "                      history has them; equations ee:u_dot_mps2, ee:w_dot_mps2,\n"
    "                      ee:q_dot_radps2 unless --columns names others of u_dot_mps2\n"
    "                      ... r_dot_radps2; biased by noise on the states) or\n"
    "                      equation-error+output-error (output error started from the\n"
    "                      equation-error estimate)\n"
    "  --columns LIST      only these measured columns (COL, trim:COL, flight:COL,\n"
    "                      ee:EQUATION; default: every measured column the data have)\n"
    "  --sigma COL=VALUE   the measurement noise of a column, in its unit (repeatable;\n"
    "                      trim:COL or flight:COL where a name is in both sets);\n"
    "                      give it for every column used or for none (then one noise\n"
    "                      scale is estimated from the residuals); both data sets\n"
    "                      together make one fit, each weighted by its noise\n"
    "  --plot PREFIX       also write the measured columns with the model at the\n"
    "                      start and at the estimate, and the residuals (fitted -\n"
    "                      measured): PREFIX-trims.csv and PREFIX-flight.csv, drawn\n"
    "                      by gnuplot as PREFIX-trims.png/.svg, PREFIX-flight.png/.svg\n"
    "  -o FILE             also write the fitted aircraft file: the input with the\n"
    "                      fitted values replaced, each with a comment giving its\n"
    "                      standard error and the data it came from\n"
    "\n"
    "%s"
    "\n"
    "Example:\n"
    "  jp-trim --format csv -o measured.csv\n"
    "  jp-fit --free duct.position.z --free vane.pitch.area --trim-data measured.csv \\\n"
    "         --sigma eta_deg=0.5 --sigma airspeed_mps=0.3 -o fitted.ini\n";

/* splits a CSV line into fields (quotes honoured), in place; returns the count */
static int split_csv(char *s, char **f, int cap)
{
    int n = 0;
    while (n < cap) {
        if (*s == '"') {
            char *w = ++s;
            f[n++] = w;
            for (;;) {
                if (*s == '\0')
                    break;
                if (*s == '"' && s[1] == '"') {
                    *w++ = '"';
                    s += 2;
                } else if (*s == '"') {
                    s++;
                    break;
                } else {
                    *w++ = *s++;
                }
            }
            *w = '\0';
            while (*s && *s != ',')
                s++;
        } else {
            f[n++] = s;
            while (*s && *s != ',')
                s++;
        }
        if (*s != ',')
            break;
        *s++ = '\0';
    }
    return n;
}

struct data {
    int n, cap;
    double *pd, *col[JP_FIT_NCOL]; /* pd: the operating point of each row */
    int has[JP_FIT_NCOL];
};

static void read_data(const struct cli *c, const char *path, int by, struct data *D)
{
    FILE *fp = fopen(path, "r");
    if (!fp)
        cli_die(c, "--trim-data %s: %s", path, strerror(errno));
    const int opcol = by == JP_FIT_BY_AIRSPEED ? JP_FIT_AIRSPEED : JP_FIT_PITCH_DOWN;
    const char *opname = datacol.trim[opcol];
    char *line = NULL;
    size_t cap = 0;
    long lineno = 0;
    int idx_op = -1, idx[JP_FIT_NCOL], nhead = 0;
    for (int q = 0; q < JP_FIT_NCOL; q++)
        idx[q] = -1;
    memset(D, 0, sizeof *D);
    while (getline(&line, &cap, fp) > 0) {
        lineno++;
        line[strcspn(line, "\r\n")] = '\0';
        if (!line[0] || line[0] == '#')
            continue;
        char *f[64];
        const int nf = split_csv(line, f, 64);
        if (nhead == 0) {
            nhead = nf;
            for (int k = 0; k < nf; k++) {
                if (!strcmp(f[k], opname))
                    idx_op = k;
                for (int q = 0; q < JP_FIT_NCOL; q++)
                    if (q != opcol && !strcmp(f[k], datacol.trim[q]))
                        idx[q] = k;
                /* a measured quantity in another unit (eta_rad, throttle_pct):
                 * a column jp-trim does not write that starts as one does */
                int known = 0;
                for (int q = 0; q < datacol.n_trim_known; q++)
                    known |= !strcmp(f[k], datacol.trim_known[q]);
                for (int q = 0; q < JP_FIT_NCOL && !known; q++) {
                    char stem[JP_NAME_LEN + 16];
                    const char *u = strrchr(datacol.trim[q], '_');
                    const int unit = u && (!strcmp(u, "_deg") || !strcmp(u, "_mps"));
                    snprintf(stem, sizeof stem, "%.*s_", unit ? (int)(u - datacol.trim[q])
                                                               : (int)strlen(datacol.trim[q]),
                             datacol.trim[q]);
                    if (!strncmp(f[k], stem, strlen(stem)))
                        cli_die(c, "%s:%ld: column '%s': expected %s (the unit jp-trim writes)",
                                path, lineno, f[k], datacol.trim[q]);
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
                           "than the operating point %s", path, lineno, datacol.trim[0],
                        datacol.trim[1], datacol.trim[2], datacol.trim[3], opname);
            continue;
        }
        if (nf != nhead)
            cli_die(c, "%s:%ld: %d fields, the header has %d", path, lineno, nf, nhead);
        if (D->n == D->cap) {
            D->cap = D->cap ? 2 * D->cap : 64;
            D->pd = realloc(D->pd, sizeof(double) * (size_t)D->cap);
            for (int q = 0; q < JP_FIT_NCOL; q++)
                D->col[q] = realloc(D->col[q], sizeof(double) * (size_t)D->cap);
        }
        for (int k = -1; k < JP_FIT_NCOL; k++) {
            const int w = k < 0 ? idx_op : idx[k];
            if (w < 0)
                continue;
            char *e;
            double v;
            if (cli_strtod(f[w], &e, &v) != 0 || *e)
                cli_die(c, "%s:%ld: %s is '%s': expected a number (a row without a trim cannot "
                           "be fitted: leave it out)", path, lineno,
                        k < 0 ? opname : datacol.trim[k], f[w]);
            if (k < 0)
                D->pd[D->n] = v;
            else
                D->col[k][D->n] = v;
        }
        D->n++;
    }
    free(line);
    fclose(fp);
    if (D->n == 0)
        cli_die(c, "--trim-data %s: no rows", path);
}

struct fdata {
    int n, cap;
    double *t, *cmd[4], *col[JP_FF_NCOL];
    int has_cmd[4], has[JP_FF_NCOL];
    double *xs, *us; /* states and controls (SI), with states: for equation error */
};

/* A recorded flight: jp-sim's history is one (time_s, the cmd_ columns,
 * theta_deg, q_radps, u_mps, w_mps, the pitch control eta_deg, altitude_m;
 * every state and control, datacol.state, for equation error). */
static void read_flight(const struct cli *c, const char *path, int mode, int states,
                        struct fdata *F)
{
    int isx[NSTATECOLS];
    for (int q = 0; q < datacol.nstate; q++)
        isx[q] = -1;
    FILE *fp = fopen(path, "r");
    if (!fp)
        cli_die(c, "--flight-data %s: %s", path, strerror(errno));
    static const char *const att[4] = {"roll_deg", "pitch_deg", "yaw_rate_degps", "climb_rate_mps"};
    static const char *const rate[4] = {"roll_rate_degps", "pitch_rate_degps", "yaw_rate_degps",
                                        "climb_rate_mps"};
    const char *const *cn = mode == JP_CTL_ATTITUDE ? att : rate;
    char *line = NULL;
    size_t cap = 0;
    long lineno = 0;
    int it = -1, ic[4] = {-1, -1, -1, -1}, im[JP_FF_NCOL], nhead = 0;
    for (int q = 0; q < JP_FF_NCOL; q++)
        im[q] = -1;
    memset(F, 0, sizeof *F);
    while (getline(&line, &cap, fp) > 0) {
        lineno++;
        line[strcspn(line, "\r\n")] = '\0';
        if (!line[0] || line[0] == '#')
            continue;
        char *f[128];
        const int nf = split_csv(line, f, 128);
        if (nhead == 0) {
            nhead = nf;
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
                    if (!strcmp(f[k], datacol.flight[q]))
                        im[q] = k;
            }
            /* a known quantity in another unit (theta_rad, pitch_rad, time_ms) */
            for (int k = 0; k < nf; k++) {
                const char *h = !strncmp(f[k], "cmd_", 4) ? f[k] + 4 : f[k];
                const char *known[16 + JP_FF_NCOL + NSTATECOLS];
                int nk = 0;
                known[nk++] = "time_s";
                for (int a = 0; a < 4; a++) {
                    known[nk++] = att[a];
                    known[nk++] = rate[a];
                }
                for (int q = 0; q < JP_FF_NCOL; q++)
                    known[nk++] = datacol.flight[q];
                for (int q = 0; q < datacol.nstate; q++)
                    known[nk++] = datacol.state[q].name;
                int is_known = !strcmp(f[k], "t_s");
                for (int q = 0; q < nk; q++)
                    is_known |= !strcmp(h, known[q]);
                const char *us = strrchr(h, '_');
                for (int q = 0; q < nk && !is_known && us; q++) {
                    const char *uk = strrchr(known[q], '_');
                    if (uk - known[q] == us - h && !strncmp(h, known[q], (size_t)(us - h)))
                        cli_die(c, "%s:%ld: column '%s': expected %s%s (the unit jp-sim writes)",
                                path, lineno, f[k], h != f[k] ? "cmd_" : "", known[q]);
                }
            }
            if (it < 0)
                cli_die(c, "%s:%ld: no time_s column", path, lineno);
            int any = 0;
            for (int q = 0; q < JP_FF_NCOL; q++)
                any |= (F->has[q] = im[q] >= 0);
            if (!any)
                cli_die(c, "%s:%ld: no measured column: expected any of theta_deg, q_radps, u_mps, "
                           "w_mps, %s, altitude_m", path, lineno, datacol.flight[JP_FF_ETA]);
            for (int a = 0; a < 4; a++)
                F->has_cmd[a] = ic[a] >= 0;
            for (int q = 0; q < datacol.nstate && states; q++) {
                for (int k = 0; k < nf; k++)
                    if (!strcmp(f[k], datacol.state[q].name))
                        isx[q] = k;
                if (isx[q] < 0 && datacol.state[q].required)
                    cli_die(c, "%s:%ld: no %s column: equation error and the open-loop replay "
                               "need every state and control as jp-sim's history has them "
                               "(u_mps ... zg_m, %s)", path, lineno, datacol.state[q].name,
                            datacol.state_list);
            }
            continue;
        }
        if (nf != nhead)
            cli_die(c, "%s:%ld: %d fields, the header has %d", path, lineno, nf, nhead);
        if (F->n == F->cap) {
            F->cap = F->cap ? 2 * F->cap : 1024;
            F->t = realloc(F->t, sizeof(double) * (size_t)F->cap);
            for (int a = 0; a < 4; a++)
                F->cmd[a] = realloc(F->cmd[a], sizeof(double) * (size_t)F->cap);
            for (int q = 0; q < JP_FF_NCOL; q++)
                F->col[q] = realloc(F->col[q], sizeof(double) * (size_t)F->cap);
            if (states) {
                F->xs = realloc(F->xs, sizeof(double) * (size_t)datacol.nx * (size_t)F->cap);
                F->us = realloc(F->us, sizeof(double) * (size_t)datacol.nu * (size_t)F->cap);
            }
        }
        for (int q = 0; q < datacol.nstate && states; q++) {
            double v = 0.0;
            char *e;
            if (isx[q] >= 0 && (cli_strtod(f[isx[q]], &e, &v) != 0 || *e))
                cli_die(c, "%s:%ld: %s is '%s': expected a number", path, lineno,
                        datacol.state[q].name, f[isx[q]]);
            double *dst = datacol.state[q].control ? F->us + (size_t)F->n * (size_t)datacol.nu
                                                : F->xs + (size_t)F->n * (size_t)datacol.nx;
            dst[datacol.state[q].index] = v * datacol.state[q].to_si;
        }
        for (int k = -1; k < 4 + JP_FF_NCOL; k++) {
            const int idx = k < 0 ? it : (k < 4 ? ic[k] : im[k - 4]);
            if (idx < 0)
                continue;
            char *e;
            double v;
            if (cli_strtod(f[idx], &e, &v) != 0 || *e)
                cli_die(c, "%s:%ld: field %d is '%s': expected a number", path, lineno, idx + 1,
                        f[idx]);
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
    free(line);
    fclose(fp);
    if (F->n < 2)
        cli_die(c, "--flight-data %s: fewer than 2 samples", path);
}

/* the input aircraft file with the fitted values replaced */
static void write_fitted(const struct cli *c, const struct jp_fit_param *p, int np,
                         const struct jp_fit_result *R, const char *data_path)
{
    FILE *in = fopen(c->aircraft_path, "r");
    if (!in)
        cli_die(c, "%s: %s", c->aircraft_path, strerror(errno));
    struct out o;
    FILE *fp = out_open(&o, c);
    char *line = NULL, sec[128] = "";
    size_t cap = 0;
    while (getline(&line, &cap, in) > 0) {
        char *t = line;
        while (*t == ' ' || *t == '\t')
            t++;
        if (*t == '[') {
            snprintf(sec, sizeof sec, "%.*s", (int)strcspn(t + 1, "]"), t + 1);
            fputs(line, fp);
            continue;
        }
        int done = 0;
        for (int k = 0; k < np && !done; k++) {
            /* name = section.key or section.key.x|y|z */
            char key[96];
            const size_t ls = strlen(sec);
            if (strncmp(p[k].name, sec, ls) || p[k].name[ls] != '.')
                continue;
            snprintf(key, sizeof key, "%s", p[k].name + ls + 1);
            int comp = -1;
            const size_t kl = strlen(key);
            if (kl > 2 && key[kl - 2] == '.' && strchr("xyz", key[kl - 1])) {
                comp = key[kl - 1] - 'x';
                key[kl - 2] = '\0';
            }
            const size_t l = strlen(key);
            if (strncmp(t, key, l) || (t[l] != ' ' && t[l] != '=' && t[l] != '\t'))
                continue;
            char *eq = strchr(t, '=');
            if (!eq)
                continue;
            double v[3] = {0, 0, 0};
            char *q = eq + 1;
            int nv = 0;
            for (; nv < 3; nv++) {
                char *e;
                if (cli_strtod(q, &e, &v[nv]) != 0)
                    break;
                q = e;
                while (*q == ' ')
                    q++;
                if (*q != ',') {
                    nv++;
                    break;
                }
                q++;
            }
            if (comp >= 0 && comp < nv)
                v[comp] = R->estimate[k];
            else
                v[0] = R->estimate[k];
            /* the note on a comment line of its own (a comment may be of any
             * length, a value line may not) */
            fprintf(fp, "; fitted by jp-fit: %s = %.6g +- %.2g (1 sigma) from %s\n", p[k].name,
                    R->estimate[k], R->std_error[k], data_path);
            fprintf(fp, "%s = ", key);
            const int n = comp >= 0 ? nv : 1;
            for (int i = 0; i < n; i++)
                fprintf(fp, "%s%.10g", i ? ", " : "", v[i]);
            fputc('\n', fp);
            done = 1;
        }
        if (!done)
            fputs(line, fp);
    }
    free(line);
    fclose(in);
    if (out_commit(&o, c))
        exit(2);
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
    char stem[4200], csv[4200], img[4200];
    cli_path(c, stem, sizeof stem, prefix, "-", set);
    cli_path(c, csv, sizeof csv, stem, ".csv", "");
    struct out o;
    FILE *fp = out_open_path(&o, c, csv);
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
    FILE *pp = popen("gnuplot", "w");
    if (!pp)
        return -1;
    fputs("set datafile separator ','\nset grid\nset key top left font ',9' box opaque\n", pp);
    const int flight = !strcmp(set, "flight");
    for (int f = 0; f < 2; f++) {
        cli_path(c, img, sizeof img, stem, f ? ".svg" : ".png", "");
        fprintf(pp, "set terminal %s size 1100,%d font 'Sans,10'\nset termoption noenhanced\n"
                    "set output ", f ? "svg" : "pngcairo", 80 + 240 * ns);
        cli_gp_string(pp, img);
        char title[4400];
        snprintf(title, sizeof title, "jp-fit: %s, %s data (%s)", aircraft, flight ? "flight" : "trim", csv);
        fprintf(pp, "\nset multiplot layout %d,2 title ", ns);
        cli_gp_string(pp, title);
        fputc('\n', pp);
        for (int k = 0; k < ns; k++) {
            fputs("set xlabel ", pp);
            cli_gp_string(pp, k + 1 == ns ? xcol : "");
            fputs("\nset ylabel ", pp);
            cli_gp_string(pp, S[k].name);
            fputs("\nplot ", pp);
            char col[160];
            snprintf(col, sizeof col, "measured_%s", S[k].name);
            cli_gp_string(pp, csv);
            fputs(" using ", pp);
            cli_gp_string(pp, xcol);
            fputc(':', pp);
            cli_gp_string(pp, col);
            fprintf(pp, " with points pt 7 ps %s lc rgb '#444444' title 'measured'",
                    flight ? "0.3" : "0.7");
            if (S[k].start) {
                snprintf(col, sizeof col, "start_%s", S[k].name);
                fputs(", '' using ", pp);
                cli_gp_string(pp, xcol);
                fputc(':', pp);
                cli_gp_string(pp, col);
                fputs(" with lines lw 2 dt 2 lc rgb '#c0392b' title 'start'", pp);
            }
            snprintf(col, sizeof col, "fitted_%s", S[k].name);
            fputs(", '' using ", pp);
            cli_gp_string(pp, xcol);
            fputc(':', pp);
            cli_gp_string(pp, col);
            fputs(" with lines lw 2 lc rgb '#1f4e9c' title 'fitted'\nset ylabel ", pp);
            snprintf(col, sizeof col, "residual %s", S[k].name);
            cli_gp_string(pp, col);
            snprintf(col, sizeof col, "residual_%s", S[k].name);
            fputs("\nplot 0 with lines lc rgb '#888888' notitle, ", pp);
            cli_gp_string(pp, csv);
            fputs(" using ", pp);
            cli_gp_string(pp, xcol);
            fputc(':', pp);
            cli_gp_string(pp, col);
            fprintf(pp, " with %s lc rgb '#1f4e9c' title 'fitted - measured'\n",
                    flight ? "lines" : "points pt 7 ps 0.7");
        }
        fputs("unset multiplot\nunset output\n", pp);
    }
    return pclose(pp) == 0 ? 0 : -1;
}

/* The model at the start and at the estimate for every measured column, and
 * the plots.  Returns 0, or -1 if gnuplot failed (the CSV files are written). */
static int plot_fit(const struct cli *c, const struct jp_params *base, const char *prefix,
                    const struct jp_fit_param *fp, int np, const double *est,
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
            S[ns].name = set ? datacol.flight[q] : datacol.trim[q];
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

int main(int argc, char **argv)
{
    struct cli c;
    cli_init(&c, argv[0]);
    struct jp_fit_param fp[JP_FIT_MAXP];
    int np = 0;
    const char *data_path = NULL, *flight_path = NULL;
    double sigma[JP_FIT_NCOL] = {0, 0, 0, 0}, fsigma[JP_FF_NCOL] = {0, 0, 0, 0, 0, 0};
    int mode = JP_CTL_NONE, by = JP_FIT_BY_PITCH_DOWN, method = M_OE, hold = 0;
    double esigma[JP_EE_NEQ] = {0, 0, 0, 0, 0, 0};
    const char *columns = NULL, *plot = NULL;
    const char *sigmas[64]; /* --sigma's, read once the aircraft names the columns */
    int nsig = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (cli_common(&c, argc, argv, &i))
            continue;
        if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
            fputs(usage, stdout);
            printf(usage_more, cli_common_help_text());
            return 0;
        } else if (!strcmp(a, "--free")) {
            const char *v = cli_value(&c, argc, argv, &i);
            if (np >= JP_FIT_MAXP)
                cli_die(&c, "--free: at most %d free parameters", JP_FIT_MAXP);
            memset(&fp[np], 0, sizeof fp[np]);
            const char *eq = strchr(v, '=');
            snprintf(fp[np].name, sizeof fp[np].name, "%.*s", (int)(eq ? eq - v : (long)strlen(v)), v);
            if (eq) {
                char *e;
                if (cli_strtod(eq + 1, &e, &fp[np].lo) != 0 || *e != ':'
                    || cli_strtod(e + 1, &e, &fp[np].hi) != 0 || *e || !(fp[np].hi > fp[np].lo))
                    cli_die(&c, "--free %s: expected NAME=LO:HI with LO < HI", v);
                fp[np].bounded = 1;
            }
            np++;
        } else if (!strcmp(a, "--trim-data")) {
            data_path = cli_value(&c, argc, argv, &i);
        } else if (!strcmp(a, "--method")) {
            const char *v = cli_value(&c, argc, argv, &i);
            if (!strcmp(v, "output-error"))
                method = M_OE;
            else if (!strcmp(v, "equation-error"))
                method = M_EE;
            else if (!strcmp(v, "equation-error+output-error"))
                method = M_EE_OE;
            else
                cli_die(&c, "--method %s: expected output-error, equation-error or "
                            "equation-error+output-error", v);
        } else if (!strcmp(a, "--operating-point")) {
            const char *v = cli_value(&c, argc, argv, &i);
            if (!strcmp(v, "pitch_down_deg"))
                by = JP_FIT_BY_PITCH_DOWN;
            else if (!strcmp(v, "airspeed_mps"))
                by = JP_FIT_BY_AIRSPEED;
            else
                cli_die(&c, "--operating-point %s: expected pitch_down_deg or airspeed_mps", v);
        } else if (!strcmp(a, "--plot")) {
            plot = cli_value(&c, argc, argv, &i);
            if (!plot[0])
                cli_die(&c, "--plot: expected a PREFIX for PREFIX-trims.csv, .png, .svg");
        } else if (!strcmp(a, "--columns")) {
            columns = cli_value(&c, argc, argv, &i);
        } else if (!strcmp(a, "--flight-data")) {
            flight_path = cli_value(&c, argc, argv, &i);
        } else if (!strcmp(a, "--commands")) {
            const char *v = cli_value(&c, argc, argv, &i);
            if (!strcmp(v, "linear"))
                hold = 0;
            else if (!strcmp(v, "hold"))
                hold = 1;
            else
                cli_die(&c, "--commands %s: expected linear or hold", v);
        } else if (!strcmp(a, "--controller")) {
            const char *v = cli_value(&c, argc, argv, &i);
            mode = jp_ctl_mode_parse(v);
            if (mode < 0)
                cli_die(&c, "--controller %s: expected none, rate or attitude", v);
        } else if (!strcmp(a, "--sigma")) {
            if (nsig == (int)(sizeof sigmas / sizeof sigmas[0]))
                cli_die(&c, "--sigma: at most %d", nsig);
            sigmas[nsig++] = cli_value(&c, argc, argv, &i);
        } else {
            cli_die(&c, "unknown option '%s' (see --help)", a);
        }
    }
    if (np == 0)
        cli_die(&c, "give at least one --free NAME (see --help)");
    if (!data_path && !flight_path)
        cli_die(&c, "give --trim-data FILE, --flight-data FILE or both (see --help)");
    if (method != M_OE && !flight_path)
        cli_die(&c, "--method %s needs --flight-data FILE", method == M_EE ? "equation-error"
                                                                       : "equation-error+output-error");
    /* the equations of equation error: the longitudinal ones unless --columns says */
    int use_e[JP_EE_NEQ] = {0};
    if (method != M_OE)
        use_e[JP_EE_UDOT] = use_e[JP_EE_WDOT] = use_e[JP_EE_QDOT] = 1;
    cli_pending(&c, c.output, NULL); /* a stop before it is written names it */
    struct jp_model *m = cli_model(&c);
    {
        char why[256];
        int ctl[4];
        if (!jp_model_axis_controls(m, ctl, why, sizeof why))
            cli_die(&c, "cannot identify this aircraft: %s", why);
    }
    column_names(m);
    for (int s = 0; s < nsig; s++) {
        const char *v = sigmas[s];
        const char *eq = strchr(v, '=');
            /* COL, or trim:COL / flight:COL where a name is in both sets */
            const char *nm = v;
            int which = 0; /* 1 trim, 2 flight, 3 equation error, 0 any */
            if (!strncmp(v, "trim:", 5)) {
                which = 1;
                nm = v + 5;
            } else if (!strncmp(v, "flight:", 7)) {
                which = 2;
                nm = v + 7;
            } else if (!strncmp(v, "ee:", 3)) {
                which = 3;
                nm = v + 3;
            }
            int col = -1, fcol = -1, ecol = -1;
            const size_t l = eq ? (size_t)(eq - nm) : 0;
            for (int q = 0; q < JP_FIT_NCOL && eq && (which == 0 || which == 1); q++)
                if (strlen(datacol.trim[q]) == l && !strncmp(nm, datacol.trim[q], l))
                    col = q;
            for (int q = 0; q < JP_EE_NEQ && eq && (which == 0 || which == 3); q++)
                if (strlen(jp_fit_ee_column_name(q)) == l && !strncmp(nm, jp_fit_ee_column_name(q), l))
                    ecol = q;
            for (int q = 0; q < JP_FF_NCOL && eq && (which == 0 || which == 2); q++)
                if (strlen(datacol.flight[q]) == l && !strncmp(nm, datacol.flight[q], l))
                    fcol = q;
            char *e;
            double sv;
            if ((col < 0 && fcol < 0 && ecol < 0) || cli_strtod(eq + 1, &e, &sv) != 0 || *e
                || !(sv > 0))
                cli_die(&c, "--sigma %s: expected COL=VALUE with COL a measured column (%s, "
                            "%s, %s, %s; theta_deg, q_radps, u_mps, w_mps, %s, "
                            "altitude_m; u_dot_mps2 ... r_dot_radps2) and VALUE > 0", v,
                        datacol.trim[0], datacol.trim[1], datacol.trim[2], datacol.trim[3],
                        datacol.flight[JP_FF_ETA]);
            if (ecol >= 0)
                esigma[ecol] = sv;
            if (col >= 0)
                sigma[col] = sv;
            if (fcol >= 0)
                fsigma[fcol] = sv;
    }
    const struct jp_params *base = jp_model_params(m);
    for (int k = 0; k < np; k++) {
        double v;
        if (jp_params_get(base, fp[k].name, &v) != JP_OK) {
            char near[256];
            jp_params_suggest(base, fp[k].name, near, sizeof near);
            cli_die(&c, "--free %s: unknown parameter; closest valid names: %s", fp[k].name, near);
        }
    }
    struct data D;
    memset(&D, 0, sizeof D);
    struct fdata F;
    memset(&F, 0, sizeof F);
    if (data_path)
        read_data(&c, data_path, by, &D);
    if (flight_path) {
        read_flight(&c, flight_path, mode, method != M_OE || mode == JP_CTL_NONE, &F);
        if (mode == JP_CTL_NONE) /* an input of the replay, not an output */
            F.has[JP_FF_ETA] = 0;
    }

    /* --columns: only these measured columns (trim:COL, flight:COL or COL) */
    if (columns) {
        int keep_t[JP_FIT_NCOL] = {0}, keep_f[JP_FF_NCOL] = {0}, keep_e[JP_EE_NEQ] = {0}, any_e = 0;
        char buf[512];
        snprintf(buf, sizeof buf, "%s", columns);
        char *save = NULL;
        for (char *tok = strtok_r(buf, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
            const int which = !strncmp(tok, "trim:", 5) ? 1
                              : (!strncmp(tok, "flight:", 7) ? 2 : (!strncmp(tok, "ee:", 3) ? 3 : 0));
            const char *nm = which == 1 ? tok + 5 : (which == 2 ? tok + 7 : (which == 3 ? tok + 3 : tok));
            int found = 0;
            for (int q = 0; q < JP_EE_NEQ && method != M_OE && (which == 0 || which == 3); q++)
                if (!strcmp(nm, jp_fit_ee_column_name(q)))
                    found = keep_e[q] = any_e = 1;
            for (int q = 0; q < JP_FIT_NCOL && (which == 0 || which == 1); q++)
                if (!strcmp(nm, datacol.trim[q]) && D.has[q])
                    found = keep_t[q] = 1;
            for (int q = 0; q < JP_FF_NCOL && (which == 0 || which == 2); q++)
                if (!strcmp(nm, datacol.flight[q]) && F.has[q])
                    found = keep_f[q] = 1;
            if (!found && mode == JP_CTL_NONE && !strcmp(nm, datacol.flight[JP_FF_ETA]))
                cli_die(&c, "--columns: %s is a recorded control, the input of the open-loop "
                            "replay (--controller none), not an output", nm);
            if (!found)
                cli_die(&c, "--columns: '%s' is not a measured column of the data", tok);
        }
        for (int q = 0; q < JP_FIT_NCOL; q++)
            D.has[q] &= keep_t[q];
        for (int q = 0; q < JP_FF_NCOL; q++)
            F.has[q] &= keep_f[q];
        if (any_e)
            memcpy(use_e, keep_e, sizeof use_e);
    }
    /* equation error fits the flight's states, not its measured columns */
    const int oe = method != M_EE;
    /* a noise for every column or for none: mixing given and estimated
     * noises would scale the given ones by the estimate */
    int given = 0, missing = 0, given_e = 0, missing_e = 0; /* the fit's columns, the equations */
    for (int q = 0; q < JP_FIT_NCOL; q++)
        if (D.has[q])
            sigma[q] > 0 ? given++ : missing++;
    for (int q = 0; q < JP_FF_NCOL; q++)
        if (F.has[q] && oe)
            fsigma[q] > 0 ? given++ : missing++;
    for (int q = 0; q < JP_EE_NEQ; q++)
        if (use_e[q])
            esigma[q] > 0 ? given_e++ : missing_e++;
    /* equation error then output error are two fits, each with its own
     * noises; otherwise the equations are in the one fit */
    const int mixed = method == M_EE_OE ? (given && missing) || (given_e && missing_e)
                                         : (given + given_e) && (missing + missing_e);
    if (mixed)
        cli_die(&c, "--sigma: give the noise of every measured column, or of none (then one noise "
                    "scale is estimated from the residuals); --columns chooses the columns");
    int nres = 0;
    for (int q = 0; q < JP_FIT_NCOL; q++)
        nres += D.has[q] ? D.n : 0;
    for (int q = 0; q < JP_FF_NCOL; q++)
        nres += F.has[q] && oe ? F.n : 0;
    for (int q = 0; q < JP_EE_NEQ && !oe; q++)
        nres += use_e[q] ? F.n - 2 : 0;
    if (nres <= np)
        cli_die(&c, "%s: %d measurements for %d free parameters: expected more data than "
                    "parameters", data_path ? data_path : flight_path, nres, np);
    struct jp_trim_data d;
    memset(&d, 0, sizeof d);
    d.n = D.n;
    d.op = D.pd;
    d.by = by;
    for (int q = 0; q < JP_FIT_NCOL; q++) {
        d.meas[q] = D.has[q] ? D.col[q] : NULL;
        d.sigma[q] = sigma[q];
    }
    struct jp_flight_data fd;
    memset(&fd, 0, sizeof fd);
    double *ctl[JP_MAX_NU] = {NULL};
    if (flight_path) {
        fd.n = F.n;
        fd.dt = F.t[1] - F.t[0];
        fd.mode = mode;
        fd.hold = hold;
        if (mode == JP_CTL_NONE) {
            for (int a = 0; a < datacol.nu; a++) {
                if (!(ctl[a] = malloc(sizeof(double) * (size_t)F.n)))
                    cli_die(&c, "out of memory");
                for (int k = 0; k < F.n; k++)
                    ctl[a][k] = F.us[(size_t)k * (size_t)datacol.nu + a];
                fd.ctl[a] = ctl[a];
            }
            fd.x0 = F.xs;
        }
        for (int a = 0; a < 4; a++)
            fd.cmd[a] = F.has_cmd[a] ? F.cmd[a] : NULL;
        for (int q = 0; q < JP_FF_NCOL; q++) {
            fd.meas[q] = F.has[q] ? F.col[q] : NULL;
            fd.sigma[q] = fsigma[q];
        }
    }
    struct jp_state_data es;
    memset(&es, 0, sizeof es);
    if (method != M_OE) {
        es.n = F.n;
        es.dt = F.t[1] - F.t[0];
        es.x = F.xs;
        es.u = F.us;
        memcpy(es.use, use_e, sizeof es.use);
        memcpy(es.sigma, esigma, sizeof es.sigma);
    }
    struct jp_fit_result R;
    struct jp_params start = *base;
    if (method == M_EE_OE) {
        /* the fast start: equation error alone, then output error from it */
        jp_fit_all(base, fp, np, NULL, NULL, &es, &R);
        if (R.status != JP_FIT_OK) {
            fprintf(stderr, "%s: the equation-error start failed: %s\n", c.prog, R.reason);
            return R.status == JP_FIT_EINVAL ? 2 : 1;
        }
        fprintf(stderr, "%s: equation-error start (%d iterations):", c.prog, R.iterations);
        for (int k = 0; k < np; k++) {
            char err[256];
            fprintf(stderr, " %s %.6g", fp[k].name, R.estimate[k]);
            if (jp_params_set(&start, fp[k].name, R.estimate[k], err, sizeof err) != JP_OK)
                cli_die(&c, "the equation-error start: %s", err);
        }
        fputc('\n', stderr);
    }
    jp_fit_all(&start, fp, np, data_path ? &d : NULL, flight_path && oe ? &fd : NULL,
               oe ? NULL : &es, &R);
    if (R.status != JP_FIT_OK) {
        fprintf(stderr, "%s: the fit failed: %s\n", c.prog, R.reason);
        return R.status == JP_FIT_EINVAL ? 2 : 1;
    }
    static const char *const cols[] = {"parameter", "unit", "start", "estimate", "std_error"};
    static const int text[] = {1, 1, 0, 0, 0};
    struct table *t = table_new(5, cols, text);
    for (int k = 0; k < np; k++) {
        double v0;
        jp_params_get(base, fp[k].name, &v0);
        const double v[5] = {0, 0, v0, R.estimate[k], R.std_error[k]};
        const char *tx[5] = {fp[k].name, jp_params_unit(fp[k].name)};
        table_row(t, v, tx);
    }
    static const char *const rcols[] = {"column", "rows", "rms", "bias", "theil_u", "sigma"};
    static const int rtext[] = {1, 0, 0, 0, 0, 0};
    struct table *tr = table_new(6, rcols, rtext);
    for (int q = 0; q < JP_FIT_NALL; q++) {
        if (!R.n_used[q])
            continue;
        const int isf = q >= JP_FIT_NCOL && q < JP_FIT_NCOL + JP_FF_NCOL;
        const int ise = q >= JP_FIT_NCOL + JP_FF_NCOL;
        const double sg = ise ? esigma[q - JP_FIT_NCOL - JP_FF_NCOL]
                              : (isf ? fsigma[q - JP_FIT_NCOL] : sigma[q]);
        const double v[6] = {0, R.n_used[q], R.rms[q], R.bias[q], R.theil[q], sg > 0 ? sg : NAN};
        char name[48];
        snprintf(name, sizeof name, "%s:%s", ise ? "ee" : (isf ? "flight" : "trim"),
                 ise ? jp_fit_ee_column_name(q - JP_FIT_NCOL - JP_FF_NCOL)
                     : (isf ? datacol.flight[q - JP_FIT_NCOL] : datacol.trim[q]));
        const char *tx[6] = {name};
        table_row(tr, v, tx);
    }
    if (c.format == FMT_TABLE) {
        static const char *const mname[] = {"", " (equation error)",
                                            " (output error from the equation-error start)"};
        printf("== %s: %d free parameters from %d trims%s%s and %d flight samples%s%s%s (%s; "
               "chi^2 %.4g, %d degrees of freedom)\n", base->name, np, D.n,
               data_path ? " of " : "", data_path ? data_path : "", F.n,
               flight_path ? " of " : "", flight_path ? flight_path : "",
               flight_path ? mname[method] : "", R.reason, R.chi2, R.dof);
        table_print(t, FMT_TABLE, stdout);
        printf("\n== correlations\n");
        for (int a = 0; a < np; a++) {
            printf("%-28s", fp[a].name);
            for (int b = 0; b < np; b++)
                printf(" %7.3f", R.correlation[a][b]);
            putchar('\n');
        }
        printf("\n== residuals (model - measurement), per column\n");
        table_print(tr, FMT_TABLE, stdout);
    } else if (c.format == FMT_JSON) {
        /* one object: the estimates, the correlations, the residuals, the fit */
        fputs("{\"estimates\":\n", stdout);
        table_print(t, FMT_JSON, stdout);
        fputs(",\"correlation\": [", stdout);
        for (int a = 0; a < np; a++) {
            fputs(a ? ", [" : "[", stdout);
            for (int b = 0; b < np; b++)
                printf("%s%.17g", b ? ", " : "", R.correlation[a][b]);
            fputc(']', stdout);
        }
        fputs("],\n\"residuals\":\n", stdout);
        table_print(tr, FMT_JSON, stdout);
        printf(",\"chi2\": %.17g, \"dof\": %d, \"iterations\": %d, \"unidentifiable\": %s, "
               "\"warning\": ", R.chi2, R.dof, R.iterations, R.unidentifiable ? "true" : "false");
        cli_json_string(stdout, R.warning);
        fputs("}\n", stdout);
    } else {
        table_print(t, c.format, stdout); /* CSV: one table a stream, the estimates */
    }
    if (R.unidentifiable)
        fprintf(stderr, "%s: warning: %s\n", c.prog, R.warning);
    if (method == M_EE)
        fprintf(stderr, "%s: note: equation error's standard errors take the residuals for white "
                        "noise; the derivatives from central differences and noise on the "
                        "states and controls bias the estimates beyond them: take them as the "
                        "start of an output-error fit (--method equation-error+output-error)\n",
                c.prog);
    if (c.output) {
        char src[2200];
        snprintf(src, sizeof src, "%s%s%s", data_path ? data_path : "",
                 data_path && flight_path ? " and " : "", flight_path ? flight_path : "");
        write_fitted(&c, fp, np, &R, src);
    }
    if (plot && plot_fit(&c, base, plot, fp, np, R.estimate, data_path ? &d : NULL,
                         flight_path ? &fd : NULL) != 0)
        fprintf(stderr, "%s: gnuplot failed or is missing: the plot data %s-*.csv are written, "
                        "no figure\n", c.prog, plot);
    table_free(t);
    table_free(tr);
    free(D.pd);
    for (int q = 0; q < JP_FIT_NCOL; q++)
        free(D.col[q]);
    free(F.t);
    free(F.xs);
    free(F.us);
    for (int a = 0; a < JP_MAX_NU; a++)
        free(ctl[a]);
    for (int a = 0; a < 4; a++)
        free(F.cmd[a]);
    for (int q = 0; q < JP_FF_NCOL; q++)
        free(F.col[q]);
    jp_model_free(m);
    return 0;
}
