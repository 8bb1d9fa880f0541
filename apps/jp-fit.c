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
#include "datafile.h"
#include "plot.h"
#include "trimcli.h"
#include "args.h"
#include "outfile.h"
#include "tables.h"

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
    "each estimate with its standard error and status, the correlations,\n"
    "residual statistics per column (RMS, bias, Theil's inequality coefficient,\n"
    "the noise it was weighted by), chi^2 with its p-value, and warnings.\n"
    "\n"
    "The standard error is the Cramer-Rao bound at the estimate (1 sigma; +-1.96\n"
    "of it is a 95 % interval) and holds only if each column's noise is white,\n"
    "Gaussian and of the size it is weighted by, the model is right, and the\n"
    "status is 'identified'.  Without --sigma each column's noise is estimated\n"
    "from its own residuals (at least 3 degrees of freedom each, else refused):\n"
    "model error is then taken for noise.  With --sigma, chi^2 is tested: a\n"
    "p-value below 0.001 warns that the noise is understated or the model wrong\n"
    "(the standard errors do not hold), above 0.999 that it is overstated.\n"
    "Status not_identifiable: the parameter has no effect on any fitted column\n"
    "(standard error Inf); combination: the data cannot separate it from others\n"
    "(the warning names them); at_lower_bound/at_upper_bound: the optimum lies\n"
    "beyond the bound and it is held there (no standard error).  doc/outputs.md\n"
    "says more, and how to choose --controller and --method for a flight.\n"
    "\n";
static const char usage_options[] =
    "  --free NAME[=LO:HI]  a free parameter by its aircraft-file name, in the\n"
    "                      file's units (repeatable, each once, at most 8; not a\n"
    "                      switch), optionally bounded (LO < HI: an optimum inside\n"
    "                      is found as if unbounded); it starts from the aircraft\n"
    "                      file's value (moved just inside its bounds)\n"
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
    "                      give it for every column used or for none (then each\n"
    "                      column's noise is estimated from its own residuals); both\n"
    "                      data sets together make one fit, each weighted by its noise\n"
    "  --plot PREFIX       also write the measured columns with the model at the\n"
    "                      start and at the estimate, and the residuals (fitted -\n"
    "                      measured): PREFIX-trims.csv and PREFIX-flight.csv, drawn\n"
    "                      by gnuplot as PREFIX-trims.png/.svg, PREFIX-flight.png/.svg\n"
    "                      (PREFIX a path and the names' start, e.g. out/fit, not\n"
    "                      ending in /); each figure is written whole or not at all,\n"
    "                      and one not written (gnuplot missing or failing, a full\n"
    "                      disk) makes the exit status 2, the CSV files kept\n"
    "  -o FILE             also write the fitted aircraft file: the input with the\n"
    "                      --set overrides and the estimates in place (the digits\n"
    "                      that read back exactly), each estimate with a comment\n"
    "                      giving its standard error, status and data; checked by\n"
    "                      reading it back before it is written\n"
    "\n"
    "%s"
    "\n"
    "Example:\n"
    "  jp-trim --set duct.position.z=0.3 --set vane.pitch.area=0.07 --format csv -o measured.csv\n"
    "  jp-fit --free duct.position.z --free vane.pitch.area --trim-data measured.csv \\\n"
    "         --sigma eta_deg=0.5 --sigma airspeed_mps=0.3 --sigma throttle=0.005 -o fitted.ini\n";

/* splits a CSV line into fields (quotes honoured), in place; returns the
 * count, which is cap + 1 where there are more (f[] holds cap of them) */
static int split_csv(char *s, char **f, int cap)
{
    int n = 0;
    for (;;) {
        if (n == cap)
            return cap + 1;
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

/* The rules of the data files' text (datafile.h: the line's length, NUL
 * bytes, a byte-order mark, CRLF) and of their CSV: at most cap columns,
 * no two of the same name. */
static int data_fields(const struct cli *c, const struct df_reader *rd, char **f, int cap,
                       int header)
{
    const int nf = split_csv(rd->line, f, cap);
    if (nf > cap)
        cli_die(c, "%s:%ld: more than %d fields (expected at most %d columns)", rd->name,
                rd->lineno, cap, cap);
    for (int k = 0; k < nf && header; k++)
        for (int j = k + 1; j < nf; j++)
            if (!strcmp(f[k], f[j]))
                cli_die(c, "%s:%ld: columns %d and %d are both named '%s' (expected each "
                           "column once)", rd->name, rd->lineno, k + 1, j + 1, f[k]);
    return nf;
}

/* A measured value's magnitude at most: beyond any quantity of the model
 * in the data's units (a power of 1e8 W, a position of 1e6 m), so that a
 * cell of 1e300 is an error at its row, not an overflow in the fit. */
#define DATA_MAX 1e9

/* The number of cell text in column col of the data's line: finite, within
 * [lo, hi], or dies naming the file, the line, the column and the value. */
static double data_cell(const struct cli *c, const struct df_reader *rd, const char *col,
                        const char *text, double lo, double hi, const char *what)
{
    char *e;
    double v;
    const int st = cli_strtod(text, &e, &v);
    if (st != 0 && e != text && !*e) /* a decimal number that overflows a double */
        cli_die(c, "%s:%ld: %s is '%s': expected a number from %g to %g", rd->name, rd->lineno,
                col, text, lo, hi);
    if (st != 0 || *e)
        cli_die(c, "%s:%ld: %s is '%s': expected a number%s", rd->name, rd->lineno, col, text,
                what);
    if (!(v >= lo && v <= hi))
        cli_die(c, "%s:%ld: %s is '%s': expected a number from %g to %g", rd->name, rd->lineno,
                col, text, lo, hi);
    return v;
}

struct data {
    int n, cap;
    double *pd, *col[JP_FIT_NCOL]; /* pd: the operating point of each row */
    int has[JP_FIT_NCOL];
};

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

static void read_data(const struct cli *c, const char *path, int by, struct data *D)
{
    FILE *fp = fopen(path, "r");
    if (!fp)
        cli_die(c, "--trim-data %s: %s", path, strerror(errno));
    const int opcol = by == JP_FIT_BY_AIRSPEED ? JP_FIT_AIRSPEED : JP_FIT_PITCH_DOWN;
    const char *opname = datacol.trim[opcol];
    /* the operating point's range: jp-trim's --pitch and --speed */
    const double oplo = by == JP_FIT_BY_AIRSPEED ? 0.0 : -180.0;
    const double ophi = by == JP_FIT_BY_AIRSPEED ? 1000.0 : 180.0;
    struct df_reader rd;
    char err[512];
    if (df_init(&rd, fp, path, err, sizeof err) != 0)
        cli_die(c, "%s", err);
    int idx_op = -1, idx[JP_FIT_NCOL], nhead = 0, got;
    for (int q = 0; q < JP_FIT_NCOL; q++)
        idx[q] = -1;
    memset(D, 0, sizeof *D);
    struct rowtext *rows = NULL;
    while ((got = df_next(&rd, err, sizeof err)) > 0) {
        const long lineno = rd.lineno;
        char *line = rd.line;
        if (!line[0] || line[0] == '#')
            continue;
        if (nhead > 0) {
            /* the row's text before split_csv cuts it */
            if (D->n == D->cap)
                rows = grow(c, rows, sizeof *rows * (size_t)(D->cap ? 2 * D->cap : 64));
            if (!(rows[D->n].text = strdup(line)))
                cli_die(c, "out of memory for the data");
            rows[D->n].line = lineno;
        }
        char *f[64];
        const int nf = data_fields(c, &rd, f, 64, nhead == 0);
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
            D->pd = grow(c, D->pd, sizeof(double) * (size_t)D->cap);
            for (int q = 0; q < JP_FIT_NCOL; q++)
                D->col[q] = grow(c, D->col[q], sizeof(double) * (size_t)D->cap);
        }
        for (int k = -1; k < JP_FIT_NCOL; k++) {
            const int w = k < 0 ? idx_op : idx[k];
            if (w < 0)
                continue;
            const double v = data_cell(c, &rd, k < 0 ? opname : datacol.trim[k], f[w],
                                       k < 0 ? oplo : -DATA_MAX, k < 0 ? ophi : DATA_MAX,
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
    df_free(&rd);
    fclose(fp);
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

struct fdata {
    int n, cap;
    double *t, *cmd[4], *col[JP_FF_NCOL];
    int has_cmd[4], has[JP_FF_NCOL];
    double *xs, *us; /* states and controls (SI), with states: for equation error */
};

/* a flight's command columns, as a jp-sim command file names them: for the
 * attitude controller and for the rate controller */
static const char *const att[4] = {"roll_deg", "pitch_deg", "yaw_rate_degps", "climb_rate_mps"};
static const char *const rate[4] = {"roll_rate_degps", "pitch_rate_degps", "yaw_rate_degps",
                                    "climb_rate_mps"};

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
    const char *const *cn = mode == JP_CTL_ATTITUDE ? att : rate;
    struct df_reader rd;
    char err[512];
    if (df_init(&rd, fp, path, err, sizeof err) != 0)
        cli_die(c, "%s", err);
    int it = -1, ic[4] = {-1, -1, -1, -1}, im[JP_FF_NCOL], nhead = 0, got;
    for (int q = 0; q < JP_FF_NCOL; q++)
        im[q] = -1;
    memset(F, 0, sizeof *F);
    char *f[128];
    const char *fname[128]; /* the header's names, for the messages */
    char *head = NULL;
    while ((got = df_next(&rd, err, sizeof err)) > 0) {
        const long lineno = rd.lineno;
        char *line = rd.line;
        if (!line[0] || line[0] == '#')
            continue;
        const int nf = data_fields(c, &rd, f, 128, nhead == 0);
        if (nhead == 0) {
            /* the names outlive the line (split_csv cut it in place) */
            size_t hl = 0;
            for (int k = 0; k < nf; k++)
                hl += strlen(f[k]) + 1;
            if (!(head = malloc(hl)))
                cli_die(c, "out of memory for the data");
            for (int k = 0, at = 0; k < nf; k++) {
                const size_t l = strlen(f[k]) + 1;
                memcpy(head + at, f[k], l);
                fname[k] = head + at;
                at += (int)l;
            }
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
            F->t = grow(c, F->t, sizeof(double) * (size_t)F->cap);
            for (int a = 0; a < 4; a++)
                F->cmd[a] = grow(c, F->cmd[a], sizeof(double) * (size_t)F->cap);
            for (int q = 0; q < JP_FF_NCOL; q++)
                F->col[q] = grow(c, F->col[q], sizeof(double) * (size_t)F->cap);
            if (states) {
                F->xs = grow(c, F->xs, sizeof(double) * (size_t)datacol.nx * (size_t)F->cap);
                F->us = grow(c, F->us, sizeof(double) * (size_t)datacol.nu * (size_t)F->cap);
            }
        }
        for (int q = 0; q < datacol.nstate && states; q++) {
            const double v = isx[q] < 0 ? 0.0
                : data_cell(c, &rd, datacol.state[q].name, f[isx[q]], -DATA_MAX, DATA_MAX, "");
            double *dst = datacol.state[q].control ? F->us + (size_t)F->n * (size_t)datacol.nu
                                                : F->xs + (size_t)F->n * (size_t)datacol.nx;
            dst[datacol.state[q].index] = v * datacol.state[q].to_si;
        }
        for (int k = -1; k < 4 + JP_FF_NCOL; k++) {
            const int idx = k < 0 ? it : (k < 4 ? ic[k] : im[k - 4]);
            if (idx < 0)
                continue;
            /* a time as a command file's, at most 1e6 s */
            const double lim = k < 0 ? 1e6 : DATA_MAX;
            const double v = data_cell(c, &rd, fname[idx], f[idx], -lim, lim, "");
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
    df_free(&rd);
    free(head);
    fclose(fp);
    if (F->n < 2)
        cli_die(c, "--flight-data %s: fewer than 2 samples", path);
}

/* whether the parameter name is the key of section sec, key key, or one of
 * its components or elements ("duct.position" for "duct.position.z") */
static int names_key(const char *name, const char *sec, const char *key)
{
    const size_t ls = strlen(sec), lk = strlen(key);
    return !strncmp(name, sec, ls) && name[ls] == '.' && !strncmp(name + ls + 1, key, lk)
           && (name[ls + 1 + lk] == '\0' || name[ls + 1 + lk] == '.');
}

/* The parameter names of a key's values: "sec.key" for one value, else
 * "sec.key.x|y|z" for a vector, "sec.key.N" for a list.  Returns 0 if the
 * n values of the line are not parameters by those names. */
static int value_name(const struct jp_params *q, const char *sec, const char *key, int n, int i,
                      char *out, size_t nout)
{
    double v;
    if (n == 1) {
        snprintf(out, nout, "%s.%s", sec, key);
        if (jp_params_get(q, out, &v) == JP_OK)
            return 1;
    }
    if (n == 3) {
        snprintf(out, nout, "%s.%s.%c", sec, key, 'x' + i);
        if (jp_params_get(q, out, &v) == JP_OK)
            return 1;
    }
    snprintf(out, nout, "%s.%s.%d", sec, key, i);
    return jp_params_get(q, out, &v) == JP_OK;
}

/* The fitted aircraft: the input file with every key that a --set or a
 * --free names rewritten from the fitted parameters q (the overrides and
 * the estimates, numbers that read back exactly), each estimate under a
 * comment with its standard error and status.  The text is read back and
 * compared with q parameter by parameter before it is written: a key the
 * file does not hold (or any other difference) is an error, never a file
 * that describes another aircraft. */
static void write_fitted(const struct cli *c, const struct jp_params *q,
                         const struct jp_fit_param *p, int np, const struct jp_fit_result *R,
                         const char *data_path)
{
    FILE *in = fopen(c->aircraft_path, "r");
    if (!in)
        cli_die(c, "-o: reading %s: %s", c->aircraft_path, strerror(errno));
    char *text = NULL;
    size_t ntext = 0;
    FILE *fp = open_memstream(&text, &ntext);
    if (!fp)
        cli_die(c, "-o: out of memory");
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
        char key[128];
        const size_t lk = strcspn(t, " \t=");
        char *eq = strchr(t, '=');
        if (!sec[0] || !eq || *t == ';' || *t == '#' || lk == 0 || lk >= sizeof key) {
            fputs(line, fp);
            continue;
        }
        snprintf(key, sizeof key, "%.*s", (int)lk, t);
        int touched = 0;
        for (int k = 0; k < np; k++)
            touched |= names_key(p[k].name, sec, key);
        for (int k = 0; k < c->nsets; k++) {
            char nm[256];
            snprintf(nm, sizeof nm, "%.*s", (int)strcspn(c->sets[k], "="), c->sets[k]);
            touched |= names_key(nm, sec, key);
        }
        if (!touched) {
            fputs(line, fp);
            continue;
        }
        /* the count of values on the line, and its comment (without the
         * line break) */
        line[strcspn(line, "\r\n")] = '\0';
        const char *comment = strchr(eq, ';');
        int nv = 1;
        for (const char *s = eq + 1; *s && s != comment; s++)
            nv += *s == ',';
        for (int k = 0; k < np; k++)
            if (names_key(p[k].name, sec, key))
                fprintf(fp, "; fitted by jp-fit: %s = %.10g +- %.3g (1 sigma, %s) from %s\n",
                        p[k].name, R->estimate[k], R->std_error[k],
                        jp_fit_param_status_name(R->param_status[k]), data_path);
        fprintf(fp, "%s = ", key);
        for (int i = 0; i < nv; i++) {
            char nm[256];
            double v;
            if (!value_name(q, sec, key, nv, i, nm, sizeof nm) || jp_params_get(q, nm, &v) != JP_OK)
                cli_die(c, "-o: %s: [%s] %s: its %d values are not parameters jp-fit can write",
                        c->aircraft_path, sec, key, nv);
            fputs(i ? ", " : "", fp);
            cli_csv_number(fp, v);
        }
        fprintf(fp, "%s%s\n", comment ? " " : "", comment ? comment : "");
    }
    free(line);
    fclose(in);
    if (fclose(fp) != 0)
        cli_die(c, "-o: out of memory");
    /* read back: the same aircraft, every parameter */
    FILE *back = fmemopen(text, ntext, "r");
    struct jp_params r;
    char err[512];
    if (!back || jp_aircraft_load_stream(back, c->output, NULL, 0, &r, err, sizeof err) != JP_OK)
        cli_die(c, "-o: the fitted aircraft file would not load: %s", back ? err : "out of memory");
    fclose(back);
    const char *names[2048];
    static char nbuf[65536];
    const int nn = jp_params_names(q, names, 2048, nbuf, sizeof nbuf);
    for (int i = 0; i < nn && i < 2048; i++) {
        double a, b;
        if (jp_params_get(q, names[i], &a) != JP_OK || jp_params_get(&r, names[i], &b) != JP_OK
            || !(a == b || (isnan(a) && isnan(b))))
            cli_die(c, "-o: the fitted aircraft file would give %s = %.17g instead of %.17g (a "
                       "key the file %s does not hold cannot be written): not written",
                    names[i], b, a, c->aircraft_path);
    }
    struct out o;
    FILE *of = out_open(&o, c);
    fwrite(text, 1, ntext, of);
    free(text);
    if (out_commit(&o, c))
        exit(2);
}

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
    struct plot P;
    plot_begin(&P, c, "--plot");
    FILE *pp = P.fp;
    /* the key in the panel's top margin, clear of the data */
    fputs("set datafile separator ','\nset grid\nset key tmargin horizontal left font ',9'\n", pp);
    const int flight = !strcmp(set, "flight");
    for (int f = 0; f < 2; f++) {
        cli_path(c, img[f], sizeof img[f], stem, f ? ".svg" : ".png", "");
        fprintf(pp, "set terminal %s size 1100,%d font 'Sans,10'\nset termoption noenhanced\n"
                    "set output ", f ? "svg" : "pngcairo", 80 + 240 * ns);
        plot_output(&P, img[f]);
        char title[600];
        snprintf(title, sizeof title, "Fit of %s to %s: measured, the model at the start and at the "
                 "estimate (left), the residuals (right)\n", aircraft, /* \n: room for the keys */
                 flight ? "a recorded flight" : "measured trims");
        fprintf(pp, "\nset multiplot layout %d,2 title ", ns);
        plot_string(pp, title);
        fputc('\n', pp);
        char xw[200];
        col_words(xcol, xw, sizeof xw);
        for (int k = 0; k < ns; k++) {
            char yw[200], yu[64];
            col_words(S[k].name, yw, sizeof yw);
            col_unit(S[k].name, yu, sizeof yu);
            fputs("set xlabel ", pp);
            plot_string(pp, k + 1 == ns ? xw : "");
            fputs("\nset ylabel ", pp);
            plot_string(pp, yw);
            fputs("\nplot ", pp);
            char col[160];
            snprintf(col, sizeof col, "measured_%s", S[k].name);
            plot_path(pp, csv);
            fputs(" using ", pp);
            plot_string(pp, xcol);
            fputc(':', pp);
            plot_string(pp, col);
            fprintf(pp, " with points pt 7 ps %s lc rgb '#444444' title 'measured'",
                    flight ? "0.3" : "0.7");
            if (S[k].start) {
                snprintf(col, sizeof col, "start_%s", S[k].name);
                fputs(", '' using ", pp);
                plot_string(pp, xcol);
                fputc(':', pp);
                plot_string(pp, col);
                fputs(" with lines lw 2 dt 2 lc rgb '#c0392b' title 'start'", pp);
            }
            snprintf(col, sizeof col, "fitted_%s", S[k].name);
            fputs(", '' using ", pp);
            plot_string(pp, xcol);
            fputc(':', pp);
            plot_string(pp, col);
            fputs(" with lines lw 2 lc rgb '#1f4e9c' title 'fitted'\nset ylabel ", pp);
            snprintf(col, sizeof col, "residual %s", yu);
            plot_string(pp, col);
            snprintf(col, sizeof col, "residual_%s", S[k].name);
            fputs("\nplot 0 with lines lc rgb '#888888' notitle, ", pp);
            plot_path(pp, csv);
            fputs(" using ", pp);
            plot_string(pp, xcol);
            fputc(':', pp);
            plot_string(pp, col);
            fprintf(pp, " with %s lc rgb '#1f4e9c' title 'fitted - measured'\n",
                    flight ? "lines" : "points pt 7 ps 0.7");
        }
        fputs("unset multiplot\nunset output\n", pp);
    }
    return plot_run(&P) == 0 ? 0 : -1;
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
            fputs(usage_options, stdout);
            printf(usage_more, cli_common_help_text_for(
                "  -o, --output FILE      the fitted aircraft file above (the estimates still go\n"
                "                         to stdout; FILE written atomically: nothing\n"
                "                         half-written on an error or when SIGINT, SIGTERM or\n"
                "                         SIGHUP stops the run)\n", " and --free", ""));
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
            if (plot[strlen(plot) - 1] == '/')
                cli_die(&c, "--plot %s: PREFIX begins the files' names (PREFIX-trims.csv, .png, "
                            ".svg) and ends in '/', which would name them -trims.csv in that "
                            "directory: give a name after it, e.g. %sfit", plot, plot);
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
            if ((ecol >= 0 && esigma[ecol] > 0) || (col >= 0 && sigma[col] > 0)
                || (fcol >= 0 && fsigma[fcol] > 0))
                cli_die(&c, "--sigma %s: that column's noise is given twice", v);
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
        const char *unit = jp_params_unit(fp[k].name);
        if (unit && !unit[0])
            cli_die(&c, "--free %s: a switch (0 or 1), not a number that can be fitted (set it "
                        "with --set)", fp[k].name);
        for (int j = 0; j < k; j++)
            if (!strcmp(fp[j].name, fp[k].name))
                cli_die(&c, "--free %s: given twice (each parameter is free once; a bound goes "
                            "with its one --free NAME=LO:HI)", fp[k].name);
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
        if (mode != JP_CTL_NONE && method != M_EE) {
            /* the controller flies the recorded commands: a flight without
             * any would fly none (the commands it lacks are 0) */
            const char *const *cn = mode == JP_CTL_ATTITUDE ? att : rate;
            char lacking[200] = "";
            size_t used = 0;
            for (int a = 0; a < 4; a++)
                if (!F.has_cmd[a] && used < sizeof lacking)
                    used += (size_t)snprintf(lacking + used, sizeof lacking - used, "%s%s",
                                             used ? ", " : "", cn[a]);
            if (used && !(F.has_cmd[0] || F.has_cmd[1] || F.has_cmd[2] || F.has_cmd[3]))
                cli_die(&c, "--flight-data %s: no command column for --controller %s: expected "
                            "any of %s, %s, %s, %s (or their cmd_ names, as jp-sim's history "
                            "has them); a recorded flight without its commands is fitted open "
                            "loop (--controller none, the default)", flight_path,
                        jp_ctl_mode_name(mode), cn[0], cn[1], cn[2], cn[3]);
            if (used)
                fprintf(stderr, "%s: note: --flight-data %s has no %s: %s 0 throughout\n", c.prog,
                        flight_path, lacking, strchr(lacking, ',') ? "each taken as" : "taken as");
        }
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
        cli_die(&c, "--sigma: give the noise of every measured column, or of none (then each "
                    "column's noise is estimated from its own residuals); --columns chooses the "
                    "columns");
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
            exit(R.status == JP_FIT_EINVAL ? 2 : 1); /* (exit: the data stay reachable, no leak) */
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
        exit(R.status == JP_FIT_EINVAL ? 2 : 1); /* (exit: the data stay reachable, no leak) */
    }
    static const char *const cols[] = {"parameter", "unit", "start", "estimate", "std_error",
                                       "status"};
    static const int text[] = {1, 1, 0, 0, 0, 1};
    struct table *t = table_new(6, cols, text);
    for (int k = 0; k < np; k++) {
        double v0;
        jp_params_get(base, fp[k].name, &v0);
        const double v[6] = {0, 0, v0, R.estimate[k], R.std_error[k], 0};
        const char *tx[6] = {fp[k].name, jp_params_unit(fp[k].name), NULL, NULL, NULL,
                             jp_fit_param_status_name(R.param_status[k])};
        table_row(t, v, tx);
    }
    static const char *const rcols[] = {"column", "rows", "rms", "bias", "theil_u", "sigma",
                                        "sigma_from", "sigma_dof"};
    static const int rtext[] = {1, 0, 0, 0, 0, 0, 1, 0};
    struct table *tr = table_new(8, rcols, rtext);
    for (int q = 0; q < JP_FIT_NALL; q++) {
        if (!R.n_used[q])
            continue;
        const int isf = q >= JP_FIT_NCOL && q < JP_FIT_NCOL + JP_FF_NCOL;
        const int ise = q >= JP_FIT_NCOL + JP_FF_NCOL;
        const double v[8] = {0, R.n_used[q], R.rms[q], R.bias[q], R.theil[q], R.sigma[q], 0,
                             R.sigma_dof[q]};
        char name[48];
        snprintf(name, sizeof name, "%s:%s", ise ? "ee" : (isf ? "flight" : "trim"),
                 ise ? jp_fit_ee_column_name(q - JP_FIT_NCOL - JP_FF_NCOL)
                     : (isf ? datacol.flight[q - JP_FIT_NCOL] : datacol.trim[q]));
        const char *tx[8] = {name, NULL, NULL, NULL, NULL, NULL,
                             R.sigma_estimated[q] ? "estimated" : "given"};
        table_row(tr, v, tx);
    }
    if (c.format == FMT_TABLE) {
        static const char *const mname[] = {"", " (equation error)",
                                            " (output error from the equation-error start)"};
        char pv[96] = "noise estimated from the residuals: not tested";
        if (R.gof != JP_FIT_GOF_UNTESTED)
            snprintf(pv, sizeof pv, "p = %.3g: %s", R.p_value, jp_fit_gof_name(R.gof));
        printf("== %s: %d free parameters from %d trims%s%s and %d flight samples%s%s%s (%s; "
               "chi^2 %.4g, %d degrees of freedom, %s)\n", base->name, np, D.n,
               data_path ? " of " : "", data_path ? data_path : "", F.n,
               flight_path ? " of " : "", flight_path ? flight_path : "",
               flight_path ? mname[method] : "", R.reason, R.chi2, R.dof, pv);
        table_print(t, FMT_TABLE, stdout);
        printf("\n== correlations\n");
        for (int a = 0; a < np; a++) {
            printf("%-28s", fp[a].name);
            for (int b = 0; b < np; b++) {
                if (isfinite(R.correlation[a][b]))
                    printf(" %7.3f", R.correlation[a][b]);
                else
                    printf(" %7s", "-");
            }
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
            for (int b = 0; b < np; b++) {
                fputs(b ? ", " : "", stdout);
                cli_json_number(stdout, R.correlation[a][b]);
            }
            fputc(']', stdout);
        }
        fputs("],\n\"residuals\":\n", stdout);
        table_print(tr, FMT_JSON, stdout);
        fputs(",\"chi2\": ", stdout);
        cli_json_number(stdout, R.chi2);
        printf(", \"dof\": %d, \"p_value\": ", R.dof);
        cli_json_number(stdout, R.p_value);
        fputs(", \"goodness_of_fit\": ", stdout);
        cli_json_string(stdout, jp_fit_gof_name(R.gof));
        printf(", \"iterations\": %d, \"rejected_steps\": %d, \"unidentifiable\": %s, "
               "\"warning\": ", R.iterations, R.rejected, R.unidentifiable ? "true" : "false");
        cli_json_string(stdout, R.warning);
        fputs(", \"warnings\": [", stdout);
        for (int k = 0; k < R.nwarnings; k++) {
            fputs(k ? ", " : "", stdout);
            cli_json_string(stdout, R.warnings[k]);
        }
        fputs("]}\n", stdout);
    } else {
        table_print(t, c.format, stdout); /* CSV: one table a stream, the estimates */
    }
    for (int k = 0; k < R.nwarnings; k++)
        fprintf(stderr, "%s: warning: %s\n", c.prog, R.warnings[k]);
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
        /* a comment line of the file: no control byte of a name may end it */
        for (char *q = src; *q; q++)
            if ((unsigned char)*q < 0x20 || *q == 0x7f)
                *q = '?';
        struct jp_params fitted = *base;
        for (int k = 0; k < np; k++) {
            char err[256];
            if (jp_params_set(&fitted, fp[k].name, R.estimate[k], err, sizeof err) != JP_OK)
                cli_die(&c, "-o: %s", err);
        }
        write_fitted(&c, &fitted, fp, np, &R, src);
    }
    int plot_failed = 0;
    if (plot && plot_fit(&c, base, plot, fp, np, R.estimate, data_path ? &d : NULL,
                         flight_path ? &fd : NULL) != 0) {
        fprintf(stderr, "%s: --plot %s: the plot data %s-*.csv are written, not every figure\n",
                c.prog, plot, plot);
        plot_failed = 1;
    }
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
    return plot_failed ? 2 : 0; /* a figure asked for and not made */
}
