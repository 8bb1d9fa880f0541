/* jp-lin: trims across the speed envelope (or attitudes, or one general
 * operating point), linearises, and prints the modes and the stability and
 * control derivatives; -o DIR writes A, B, C, D per point. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "ctlopt.h"
#include "hqcli.h"
#include "linfiles.h"
#include "linmodes.h"
#include "trimcli.h"
#include "cli.h"
#include "args.h"
#include "tables.h"
#include "outfile.h"

#define DEG (M_PI / 180.0)

static const char usage[] =
    "Usage: jp-lin [OPTIONS]\n"
    "\n"
    "Trims the jetpack at each operating point, linearises it by central finite\n"
    "differences (A = df/dx, B = df/du, 4-point stencil, error estimate per entry)\n"
    "and prints for each point the modes of the 9-state rigid body (u v w p q r phi\n"
    "theta Pe) and, across the points, the stability and control derivatives.\n"
    "A mode's name comes from its root and dominant states at that point alone\n"
    "(unique at the point; the same whatever other points are asked): 'kind' is\n"
    "oscillation (complex pair), subsidence (stable real root), divergence\n"
    "(unstable real root) or neutral (zero root).  'track' is an integer that\n"
    "follows one mode from point to point by eigenvector matching through\n"
    "intermediate points (--track-step); it is the same mode where it is equal.\n"
    "\n"
    "%s"
    "  (default: --speed 0:28:2)\n"
    "\n"
    "Linearisation:\n"
    "  --model rigid|long|lat  the reduced model for the modes (default rigid: 9\n"
    "                      states; long: u w q theta Pe; lat: v p r phi)\n"
    "  --stencil 2|4       finite-difference stencil (default 4)\n"
    "  --outputs LIST      outputs for C and D, comma-separated: state names or\n"
    "                      airspeed, altitude, climb_rate, thrust, nz\n"
    "  --duct-local-velocity  use the airspeed at each duct (omega x l), which adds\n"
    "                      the rate damping the paper's CG formulation lacks\n"
    "  --track-step S      largest step between tracking points (m/s or deg,\n"
    "                      default 0.1; 0 = only the given points; else 1e-4 to 1000)\n"
    "  --closed-loop rate|attitude|FILE  linearise the aircraft with its controller\n"
    "                      ([controller] gains, trim feed-forward): the modes of\n"
    "                      the closed loop; B is then over the commands (roll,\n"
    "                      pitch, yaw rate, climb rate); the derivative table\n"
    "                      stays the open loop's (the aircraft's own).\n"
    "%s"
    "                      linearised with its gains and trims at the trim's\n"
    "                      airspeed, its integral states closed-loop states\n"
    "                      int_NAME\n"
    "  --hq                handling-quality metrics per point instead of the modes\n"
    "                      (ADS-33E-PRF 3.3.2.1 definitions, 200 frequencies\n"
    "                      0.01-100 rad/s).  With --closed-loop: pitch and roll\n"
    "                      attitude to their commands, heading to the yaw-rate\n"
    "                      command: bandwidth (attitude command: the phase\n"
    "                      bandwidth; rate command: the lesser of phase and gain\n"
    "                      bandwidth), phase and gain bandwidth, w180, phase delay;\n"
    "                      the climb rate's 5 s step response to the climb-rate\n"
    "                      command fitted as K e^(-tau s)/(T s + 1).  Without it\n"
    "                      (open loop, controller none): the heave fit of the climb\n"
    "                      rate's response to a throttle step; the attitude columns\n"
    "                      are NaN (no attitude command).  Both: the least stable\n"
    "                      root and the least damped oscillatory mode (mid-term:\n"
    "                      name, wn, damping; every mode is in modes.csv).  No\n"
    "                      Level verdicts: no sourced boundary is built in.\n"
    "                      With -o DIR also hq.csv, hq.json and, for a closed loop,\n"
    "                      per point NAME_bode.csv/.json/.png/.svg (magnitude and\n"
    "                      phase of each response and of the climb rate to its\n"
    "                      command; the plots drawn by gnuplot when it is installed,\n"
    "                      each written whole or not at all: a plot not written\n"
    "                      makes the exit status 2, and a new DIR does not appear)\n"
    "                      (its style: lin-bode.gp; restyled by a copy in $JETPACK_PLOT_PATH)\n"
    "%s";
static const char usage_more[] =
    "  --print modes|derivatives|both  what goes to stdout (default both as tables;\n"
    "                      with --format csv or json one table, the modes by default)\n"
    "  --scale             in the -o files, Pe in kW instead of W (A, B, C, D and the\n"
    "                      trim scaled; scale_x gives SI per unit of each state), so\n"
    "                      that ctrb and lqr are well conditioned\n"
    "  -o DIR              also write, per point, A, B, C, D as CSV (NAME_A.csv, ...),\n"
    "                      a JSON file (NAME.json: airspeed_mps, pitch_down_deg,\n"
    "                      states, inputs, A, B, C, D, errors, the trim, the modes)\n"
    "                      and an Octave/MATLAB file (NAME.m); plus modes.csv,\n"
    "                      derivatives.csv and their JSON.  A new DIR appears\n"
    "                      whole, or not at all on an error or when SIGINT, SIGTERM\n"
    "                      or SIGHUP stops the run (written in DIR.tmp.* beside it,\n"
    "                      then renamed); jp-lin-files.txt lists its files, and a\n"
    "                      later run into DIR removes those of them it does not\n"
    "                      write (other points), never a file jp-lin did not make\n"
    "\n"
    "%s"
    "\n"
    "Units: eigenvalues in 1/s (rad/s), frequencies rad/s, times s; derivatives\n"
    "as their unit column says (L, N are the primed ones when Ixz != 0).\n"
    "\n"
    "Examples:\n"
    "  jp-lin                               # modes and derivatives, 0..28 m/s\n"
    "  jp-lin --speed 10 -o lin10           # one point, matrices to lin10/\n"
    "  jp-lin --duct-local-velocity --print derivatives --format csv\n";

struct app {
    struct cli c;
    struct trimcli t;
    enum jp_reduced which;
    enum jp_stencil stencil;
    const char *outputs[JP_LIN_MAXY];
    char outbuf[512];
    int ny;
    int local_velocity;
    double track_step;
    int print_modes, print_derivs, print_given;
    int scale;
    int closed; /* 0 or the controller mode */
    struct ctlopt ctl; /* --closed-loop's controller (a file's, read with the model) */
    int hq;     /* --hq: the handling-quality table */
    struct hqcli hqc; /* --hq-criteria FILE: its Level columns */
    const char *dir;
};

static void parse(struct app *a, int argc, char **argv)
{
    cli_init(&a->c, argv[0]);
    trimcli_init(&a->t);
    a->which = JP_RED_RIGID9;
    a->stencil = JP_STENCIL_4;
    a->track_step = 0.1;
    a->print_modes = a->print_derivs = 1;
    for (int i = 1; i < argc; i++) {
        const char *s = argv[i];
        if (cli_common(&a->c, argc, argv, &i) || trimcli_option(&a->t, &a->c, argc, argv, &i)
            || hqcli_option(&a->hqc, &a->c, argc, argv, &i))
            continue;
        if (!strcmp(s, "-h") || !strcmp(s, "--help")) {
            printf(usage, trimcli_help, ctlopt_help, hqcli_help);
            printf(usage_more, cli_common_help_text_for(
                "  -o, --output DIR       the directory of per-point files above (the table\n"
                "                         still goes to stdout; DIR created, not its parents,\n"
                "                         and written whole: nothing half-written on an error\n"
                "                         or when SIGINT, SIGTERM or SIGHUP stops the run)\n", "", "s"));
            exit(0);
        } else if (!strcmp(s, "--model")) {
            a->which = trimcli_model(&a->c, cli_value(&a->c, argc, argv, &i));
        } else if (!strcmp(s, "--stencil")) {
            const char *v = cli_value(&a->c, argc, argv, &i);
            if (!strcmp(v, "2"))
                a->stencil = JP_STENCIL_2;
            else if (!strcmp(v, "4"))
                a->stencil = JP_STENCIL_4;
            else
                cli_die(&a->c, "--stencil %s: expected 2 or 4", v);
        } else if (!strcmp(s, "--outputs")) {
            const char *v = cli_value(&a->c, argc, argv, &i);
            snprintf(a->outbuf, sizeof a->outbuf, "%s", v);
            char *save = NULL;
            for (char *tok = strtok_r(a->outbuf, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
                if (!jp_output_valid(tok))
                    cli_die(&a->c, "--outputs: unknown output '%s' (expected a state name: u v w p "
                                   "q r phi theta psi xg yg zg Pe, or airspeed, altitude, "
                                   "climb_rate, thrust, nz)", tok);
                if (a->ny >= JP_LIN_MAXY)
                    cli_die(&a->c, "--outputs: at most %d outputs", JP_LIN_MAXY);
                a->outputs[a->ny++] = tok;
            }
        } else if (!strcmp(s, "--scale")) {
            a->scale = 1;
        } else if (!strcmp(s, "--duct-local-velocity")) {
            a->local_velocity = 1;
        } else if (!strcmp(s, "--track-step")) {
            cli_numbers(&a->c, s, cli_value(&a->c, argc, argv, &i), &a->track_step, 1);
            /* a step of 0 (none) or one that makes a bounded number of points */
            if (!(a->track_step == 0 || (a->track_step >= 1e-4 && a->track_step <= 1e3)))
                cli_die(&a->c, "--track-step %g: expected 0 or a step from 1e-4 to 1000",
                        a->track_step);
        } else if (!strcmp(s, "--closed-loop")) {
            ctlopt_parse(&a->ctl, &a->c, "--closed-loop", cli_value(&a->c, argc, argv, &i), 0);
            a->closed = a->ctl.mode;
        } else if (!strcmp(s, "--hq")) {
            a->hq = 1;
        } else if (!strcmp(s, "--print")) {
            const char *v = cli_value(&a->c, argc, argv, &i);
            a->print_given = 1;
            a->print_modes = !strcmp(v, "modes") || !strcmp(v, "both");
            a->print_derivs = !strcmp(v, "derivatives") || !strcmp(v, "both");
            if (!a->print_modes && !a->print_derivs)
                cli_die(&a->c, "--print %s: expected modes, derivatives or both", v);
        } else {
            cli_die(&a->c, "unknown option '%s' (see --help)", s);
        }
    }
    if (a->hq && a->print_given)
        cli_die(&a->c, "--hq prints the handling-quality table: it cannot go with --print "
                       "(-o DIR writes the modes and derivatives too)");
    /* a CSV or JSON stream holds one table: the modes unless --print says */
    if (a->c.format != FMT_TABLE && a->print_modes && a->print_derivs) {
        if (a->print_given)
            cli_die(&a->c, "--print both: a %s stream holds one table; give --print modes or "
                           "--print derivatives (-o DIR writes both files)",
                    a->c.format == FMT_CSV ? "CSV" : "JSON");
        a->print_derivs = 0;
    }
    /* -o names a directory here; stdout stays the tables' */
    a->dir = a->c.output;
    a->c.output = NULL;
    if (a->hq && a->dir && a->closed) /* the Bode plots' style there before any work */
        linfiles_bode_style(&a->c);
    trimcli_finish(&a->t, &a->c, NULL, "0:28:2");
    hqcli_load(&a->hqc, &a->c, a->hq, "--hq");
}

static const char *const hq_cols[] = {
    "airspeed_mps", "pitch_down_deg", "controller", "max_real_1ps",
    "pitch_bw_radps", "pitch_bw_phase_radps", "pitch_bw_gain_radps", "pitch_w180_radps", "pitch_tau_p_s",
    "roll_bw_radps", "roll_bw_phase_radps", "roll_bw_gain_radps", "roll_w180_radps", "roll_tau_p_s",
    "yaw_bw_radps", "yaw_bw_phase_radps", "yaw_bw_gain_radps", "yaw_w180_radps", "yaw_tau_p_s",
    "heave_gain", "heave_T_s", "heave_tau_s", "heave_r2", "midterm_mode", "midterm_wn_radps",
    "midterm_damping", "oscillatory_modes"};
#define NHQ_COLS 27
static const int hq_text[NHQ_COLS] = {0, 0, 1, [23] = 1};

/* The airspeed and pitch-down of a point: the one given (given, in the
 * user's units) as given, the other as trimmed; join keys with jp-trim and
 * jp-sweep then match exactly. */
static void point_values(const struct app *a, const struct jp_model *m,
                         const struct jp_envelope_point *P, double given, double *V, double *pd)
{
    *V = a->t.have_speed && !a->t.general ? given : linfiles_airspeed(m, &P->trim);
    *pd = a->t.have_pitch ? given : -P->trim.x[JP_THETA] / DEG;
}

int main(int argc, char **argv)
{
    struct app a;
    memset(&a, 0, sizeof a);
    parse(&a, argc, argv);
    struct cli *c = &a.c;
    struct jp_model *m = cli_model(c);
    trimcli_apply(&a.t, c, m);
    ctlopt_load(&a.ctl, c, m);
    char err[512];
    if (a.local_velocity && jp_param_set(m, "duct.local_velocity", 1.0, err, sizeof err))
        cli_die(c, "%s", err);

    struct jp_opspec base;
    trimcli_spec(&a.t, m, 0, &base);
    const int n = a.t.n;
    double *values = malloc(sizeof(double) * (size_t)n);
    struct jp_envelope_point *P = jp_envelope_points_new(n);
    if (!values || !P)
        cli_die(c, "out of memory for %d operating points", n);
    for (int k = 0; k < n; k++)
        values[k] = a.t.have_pitch ? -a.t.values[k] * DEG : a.t.values[k];
    struct jp_envelope_options eo;
    jp_envelope_options_init(&eo);
    eo.max_step = a.t.have_pitch ? a.track_step * DEG : a.track_step;
    eo.which = a.which;
    eo.mode = a.closed;
    eo.statefb = a.ctl.fb;
    eo.stencil = a.stencil;
    eo.outputs = a.outputs;
    eo.ny = a.ny;
    struct linfiles_progress lp = {0};
    if (isatty(STDERR_FILENO) && n > 100) { /* as jp-trim's */
        eo.progress = linfiles_progress;
        eo.progress_ctx = &lp;
    }
    /* a DIR this run creates is written whole, in a staging directory put
     * in place at the end (cli_stage_dir); wdir is where the files go.
     * Made before the points are computed, so that a DIR that cannot be
     * fails at once, not after them. */
    const char *stage = a.dir ? cli_stage_dir(c, a.dir) : NULL;
    const char *wdir = stage ? stage : a.dir;
    if (a.dir)
        cli_track_dir(wdir); /* its files listed, for the next run into it */
    const int nok = jp_envelope_run(m, &base, values, n, &eo, P);
    for (int k = 0; k < n; k++) {
        if (!P[k].ok) {
            fprintf(stderr, "%s: %s %g: no linearisation: %s\n", c->prog,
                    a.t.have_pitch ? "pitch-down" : "speed", a.t.values[k], P[k].reason);
            continue;
        }
        if (a.which != JP_RED_RIGID9 && !a.closed) {
            double rr, ri, cr, ci;
            if (jp_reduced_crossing(&P[k].lin, a.which, &rr, &ri, &cr, &ci) == 1)
                fprintf(stderr, "%s: warning: %s %g: the %s model has a root %.4g%+.4gi that "
                                "the coupled 9-state model does not have (its nearest root is "
                                "%.4g%+.4gi): the reduced model is not valid here\n",
                        c->prog, a.t.have_pitch ? "pitch-down" : "speed", a.t.values[k],
                        a.which == JP_RED_LONG ? "longitudinal" : "lateral", rr, ri, cr, ci);
        }
        if (!P[k].lin.trimmed)
            fprintf(stderr, "%s: warning: %s %g is not trimmed: largest residual %.3g in %s_dot\n",
                    c->prog, a.t.have_pitch ? "pitch-down" : "speed", a.t.values[k],
                    P[k].lin.max_residual, jp_state_name(P[k].lin.max_residual_state));
        if (a.dir) {
            const struct linfiles lf = {c, wdir, a.outputs, a.ny, a.closed, (int)a.stencil,
                                        a.t.have_pitch, a.scale,
                                        a.t.have_speed && !a.t.general, a.t.values[k],
                                        a.ctl.fb, ctlopt_name(&a.ctl)};
            linfiles_write_point(&lf, m, &P[k]);
        }
    }

    /* trims outside the model's validity (their warning: the vortex-ring
     * range of a descent): one line for the run, naming the first */
    int nwarn = 0, kwarn = -1;
    for (int k = 0; k < n; k++)
        if (P[k].ok && P[k].trim.warning[0]) {
            nwarn++;
            if (kwarn < 0)
                kwarn = k;
        }
    if (nwarn)
        fprintf(stderr, "%s: warning: %d of %d points are trims outside the model's validity%s; "
                        "the first, %s %g: %s\n", c->prog, nwarn, n,
                a.dir ? " (each one's V*.json says so in trim.warning)" : "",
                a.t.have_pitch ? "pitch-down" : "speed", a.t.values[kwarn], P[kwarn].trim.warning);

    /* the modal table */
    struct table *tm = linmodes_table();
    for (int k = 0; k < n; k++)
        if (P[k].ok) {
            double V, pd;
            point_values(&a, m, &P[k], a.t.values[k], &V, &pd);
            linmodes_rows(tm, &P[k], V, pd);
        }
    /* the derivative table: rows derivatives, columns points */
    static struct jp_derivative_table dtab; /* the aircraft's derivatives */
    jp_derivative_table(m, &dtab);
    const int nd = dtab.n;
    const struct jp_derivative *D = dtab.d;
    const char **dcols = calloc((size_t)(n + 2), sizeof(char *));
    int *dtext = calloc((size_t)(n + 2), sizeof(int));
    char (*lab)[32] = calloc((size_t)n, sizeof *lab);
    dcols[0] = "derivative";
    dcols[1] = "unit";
    dtext[0] = dtext[1] = 1;
    int nc = 2;
    int *col_of = calloc((size_t)n, sizeof(int));
    /* the derivatives are the aircraft's: in a closed loop, from the open
     * loop at the same trim */
    struct jp_linear *open = a.closed ? calloc((size_t)n, sizeof *open) : NULL;
    for (int k = 0; k < n; k++)
        if (P[k].ok && open
            && jp_linearise(m, P[k].trim.x, P[k].trim.u, a.stencil, NULL, 0, &open[k]) != JP_OK)
            cli_die(c, "speed %g: the open-loop linearisation failed: %s", a.t.values[k],
                    open[k].fail_reason);
    for (int k = 0; k < n; k++) {
        if (!P[k].ok)
            continue;
        if (a.t.have_pitch)
            snprintf(lab[k], sizeof lab[k], "pitch_down_%gdeg", a.t.values[k]);
        else
            snprintf(lab[k], sizeof lab[k], "V_%gmps", a.t.values[k]);
        col_of[k] = nc;
        dcols[nc++] = lab[k];
    }
    struct table *td = table_new(nc, dcols, dtext);
    double *row = calloc((size_t)nc, sizeof(double));
    const char **txa = calloc((size_t)nc, sizeof(char *));
    for (int d = 0; d < nd; d++) {
        txa[0] = D[d].name;
        txa[1] = D[d].unit;
        int nonzero = 0;
        for (int k = 0; k < n; k++)
            if (P[k].ok) {
                double e;
                const double v = jp_derivative_value(m, open ? &open[k] : &P[k].lin, &D[d], &e);
                /* a value within its error bound is 0: A cannot tell it
                 * from zero (as a root's part within its bound, modes.h) */
                row[col_of[k]] = fabs(v) > e ? v : 0.0;
                nonzero |= fabs(v) > e;
            }
        /* the textbook set always; any other where it is not zero within
         * its error bound at some point */
        if (D[d].classic || nonzero)
            table_row(td, row, txa);
    }
    free(txa);
    free(open);

    if (a.dir) {
        char path[1400];
        struct out o;
        struct cli cc = *c;
        static const char *const ext[2] = {"csv", "json"};
        for (int f = 0; f < 2; f++) {
            cli_path(c, path, sizeof path, wdir, "/modes.", ext[f]);
            table_print(tm, f ? FMT_JSON : FMT_CSV, out_open_path(&o, &cc, path));
            if (out_commit(&o, &cc))
                exit(2);
            cli_path(c, path, sizeof path, wdir, "/derivatives.", ext[f]);
            table_print(td, f ? FMT_JSON : FMT_CSV, out_open_path(&o, &cc, path));
            if (out_commit(&o, &cc))
                exit(2);
        }
    }

    /* the handling-quality table */
    struct table *th = NULL;
    if (a.hq) {
        const char *hcols[NHQ_COLS + 2 * JP_HQC_MAX]; /* with --hq-criteria's columns */
        int htext[NHQ_COLS + 2 * JP_HQC_MAX];
        th = table_new(hqcli_columns(&a.hqc, NHQ_COLS, hq_cols, hq_text, hcols, htext), hcols, htext);
        for (int k = 0; k < n; k++) {
            if (!P[k].ok)
                continue;
            struct jp_hq_point h;
            if (jp_hq_point(&P[k].lin, ctlopt_command_mode(&a.ctl), 200, 0.01, 100.0, &h) != 0)
                cli_die(c, "%s %g: the frequency response failed", a.t.have_pitch ? "pitch-down"
                        : "speed", a.t.values[k]);
            const struct jp_hq_bandwidth *b[3] = {&h.pitch, &h.roll, &h.yaw};
            double v[NHQ_COLS + 2 * JP_HQC_MAX] = {0, 0, 0, h.max_real};
            point_values(&a, m, &P[k], a.t.values[k], &v[0], &v[1]); /* as given */
            for (int q = 0; q < 3; q++) {
                v[4 + 5 * q] = b[q]->w_bw;
                v[5 + 5 * q] = b[q]->w_bw_phase;
                v[6 + 5 * q] = b[q]->w_bw_gain;
                v[7 + 5 * q] = b[q]->w180;
                v[8 + 5 * q] = b[q]->tau_p;
            }
            v[19] = h.heave_ok ? h.heave.K : NAN;
            v[20] = h.heave_ok ? h.heave.T : NAN;
            v[21] = h.heave_ok ? h.heave.tau : NAN;
            v[22] = h.heave_ok ? h.heave.r2 : NAN;
            struct jp_hq_midterm mt;
            jp_hq_midterm(&P[k].modes, &mt);
            v[24] = mt.wn;
            v[25] = mt.damping;
            v[26] = mt.n_oscillatory;
            const char *tx[NHQ_COLS + 2 * JP_HQC_MAX] = {NULL, NULL, ctlopt_name(&a.ctl), [23] = mt.mode ? mt.mode : "none"};
            hqcli_row(&a.hqc, &h, &mt, v + NHQ_COLS, tx + NHQ_COLS);
            table_row(th, v, tx);
        }
        if (a.dir) {
            const struct linfiles lf = {c, wdir, a.outputs, a.ny, a.closed, (int)a.stencil,
                                        a.t.have_pitch, a.scale, 0, 0.0, a.ctl.fb,
                                        ctlopt_name(&a.ctl)};
            int gp_failed = 0;
            for (int k = 0; k < n && a.closed && !gp_failed; k++)
                if (P[k].ok) {
                    gp_failed = linfiles_write_bode(&lf, &P[k], 200, 0.01, 100.0) != 0;
                    char label[64], name[80];
                    linfiles_label(&lf, &P[k], label, sizeof label);
                    cli_track_note(cli_path(c, name, sizeof name, label, "_bode.png", ""));
                    cli_track_note(cli_path(c, name, sizeof name, label, "_bode.svg", ""));
                }
            char path[1400];
            struct out o;
            struct cli cc = *c;
            for (int f = 0; f < 2; f++) {
                cli_path(c, path, sizeof path, wdir, "/hq.", f ? "json" : "csv");
                table_print(th, f ? FMT_JSON : FMT_CSV, out_open_path(&o, &cc, path));
                if (out_commit(&o, &cc))
                    exit(2);
            }
            /* a plot not made is an output not made: status 2, and a new DIR
             * is not put in place (its staging directory removed at exit) */
            if (gp_failed) {
                fprintf(stderr, "%s: --hq: a Bode plot is not written%s\n", c->prog,
                        stage ? "" : "; the other files are");
                exit(2);
            }
        }
    }

    /* every file written: DIR in place */
    /* the list of its files, and where DIR was there the files of an
     * earlier run's list that this one does not write removed (points of
     * another grid, an earlier --hq's) */
    if (a.dir && cli_track_finish(c, wdir, "jp-lin-files.txt", stage == NULL) != 0)
        exit(2);
    if (a.dir && cli_stage_commit(c) != 0)
        exit(2);

    FILE *fp = stdout;
    if (th) {
        if (c->format == FMT_TABLE)
            fprintf(fp, "== %s, %s loop, controller %s: handling-quality metrics (ADS-33E-PRF "
                        "definitions; %s%s%s)\n", jp_model_params(m)->name,
                    a.closed ? "closed" : "open", ctlopt_name(&a.ctl),
                    a.hqc.crit ? "Levels by the criteria of " : "no Level verdicts",
                    a.hqc.crit ? a.hqc.path : "", a.hqc.crit ? ", their sources in source_NAME" : "");
        table_print(th, c->format, fp);
    } else if (c->format == FMT_TABLE) {
        if (a.print_modes) {
            for (int k = 0; k < n; k++) {
                if (!P[k].ok)
                    continue;
                char coupling[160] = "";
                double shift, sr, si;
                int cst = -1;
                if (P[k].has_coupling) {
                    shift = P[k].coupling_shift, sr = P[k].coupling_re, si = P[k].coupling_im;
                    cst = 0;
                } else if (!a.closed) {
                    cst = jp_coupling_shift(&P[k].lin, &shift, &sr, &si);
                }
                if (cst == 0) {
                    if (shift > 0.0)
                        snprintf(coupling, sizeof coupling,
                                 " (longitudinal-lateral coupling moves a root by up to %.3g "
                                 "1/s: %.4g%+.4gi)", shift, sr, si);
                    else
                        snprintf(coupling, sizeof coupling,
                                 " (longitudinal-lateral coupling moves no root beyond the "
                                 "roots' error bounds)");
                }
                fprintf(fp, "== %s%s%s: airspeed %.4g m/s, pitch-down %.4g deg, throttle %.4f%s\n",
                        jp_model_params(m)->name, a.closed ? ", closed loop, controller " : "",
                        a.closed ? ctlopt_name(&a.ctl) : "", linfiles_airspeed(m, &P[k].trim),
                        -P[k].trim.x[JP_THETA] / DEG, P[k].trim.value[JP_TV_THR], coupling);
                if (P[k].trim.warning[0])
                    fprintf(fp, "   warning: %s\n", P[k].trim.warning);
                struct table *one = linmodes_table();
                double V, pd;
                point_values(&a, m, &P[k], a.t.values[k], &V, &pd);
                linmodes_rows(one, &P[k], V, pd);
                table_print(one, FMT_TABLE, fp);
                table_free(one);
                fputc('\n', fp);
            }
        }
        if (a.print_derivs) {
            fputs("== stability and control derivatives: the aerodynamic and propulsive forces and "
                  "moments per unit mass or inertia\n"
                  "   (Padfield: Xu = (1/m) dX/du, Lv = (1/Ixx) dL/dv; L, N primed when Ixz != 0). "
                  "The kinematic, gravity and\n"
                  "   inertial terms (U0 in w_dot/q, -g cos theta in u_dot/theta) are in A, not "
                  "here.  A value within its error\n"
                  "   bound (errA, errB of the point) is 0.  Listed: the textbook set and every "
                  "other that exceeds its error bound\n"
                  "   at some point; ", fp);
            linfiles_engine_only_note(m, fp);
            table_print(td, FMT_TABLE, fp);
        }
    } else {
        /* one table a stream */
        table_print(a.print_modes ? tm : td, c->format, fp);
    }
    fflush(fp);
    const int failed = n - nok;
    table_free(tm);
    table_free(td);
    if (th)
        table_free(th);
    free(row);
    free(col_of);
    free(lab);
    free(dtext);
    free(dcols);
    jp_envelope_points_free(P);
    hqcli_free(&a.hqc);
    free(values);
    free(a.t.values);
    ctlopt_free(&a.ctl);
    jp_model_free(m);
    if (failed)
        fprintf(stderr, "%s: %d of %d points could not be linearised\n", c->prog, failed, n);
    return failed && !a.t.keep_going ? 1 : 0;
}
