/* jp-fit: identifies aircraft parameters from measured level-flight trims
 * and recorded flights (identify.h: output error, open or closed loop, or
 * equation error) and writes the estimates, their standard errors and
 * correlations, residual statistics, with -o the fitted aircraft file and
 * with --plot the measured columns against the model. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "fitdata.h"
#include "fitfile.h"
#include "fitplot.h"
#include "ctlopt.h"
#include "args.h"
#include "outfile.h"
#include "tables.h"
#include "plot.h"
#include "trimcli.h"
#include "datafile.h"

enum method { M_OE, M_EE, M_EE_OE };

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
    "  --controller none|rate|attitude|FILE  none (default): the model replays the\n"
    "                      recorded controls xi_deg, eta_deg, zeta_deg, throttle open\n"
    "                      loop from the recorded initial state (every state column\n"
    "                      of a jp-sim history needed; eta_deg is then an input, not\n"
    "                      an output; an unstable aircraft diverges open loop over a\n"
    "                      long record); rate or attitude: the model flies the\n"
    "                      recorded commands through that controller from the trim\n"
    "                      at the first pitch command (rate takes roll_rate_degps,\n"
    "                      pitch_rate_degps); FILE: a controller file (state feedback\n"
    "                      with a gain schedule, as jp-design writes it:\n"
    "                      doc/controller-files.md) flies them, read as its command\n"
    "                      mode reads them\n"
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
    "                      disk) makes the exit status 2, the CSV files kept;\n"
    "                      restyle: a copy of fit-*.gp in a $JETPACK_PLOT_PATH dir\n"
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
int main(int argc, char **argv)
{
    struct cli c;
    cli_init(&c, argv[0]);
    static struct fit_columns datacol; /* the aircraft's names of the data's columns */
    struct jp_fit_param fp[JP_FIT_MAXP];
    int np = 0;
    const char *data_path = NULL, *flight_path = NULL;
    double sigma[JP_FIT_NCOL] = {0, 0, 0, 0}, fsigma[JP_FF_NCOL] = {0, 0, 0, 0, 0, 0};
    int mode = JP_CTL_NONE, by = JP_FIT_BY_PITCH_DOWN, method = M_OE, hold = 0;
    struct ctlopt ctlr = {"--controller", 1, JP_CTL_NONE, NULL, NULL};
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
            ctlopt_parse(&ctlr, &c, "--controller", v, 1);
            mode = ctlr.mode;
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
    ctlopt_load(&ctlr, &c, m);
    const int cmode = ctlopt_command_mode(&ctlr); /* how the roll and pitch commands read */
    {
        char why[256];
        int ctl[4];
        if (!jp_model_axis_controls(m, ctl, why, sizeof why))
            cli_die(&c, "cannot identify this aircraft: %s", why);
    }
    fit_columns(m, &datacol);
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
    struct fit_trims D;
    memset(&D, 0, sizeof D);
    struct fit_flight F;
    memset(&F, 0, sizeof F);
    if (data_path)
        fit_read_trims(&c, &datacol, data_path, by, &D);
    if (flight_path) {
        fit_read_flight(&c, &datacol, flight_path, cmode, method != M_OE || mode == JP_CTL_NONE, &F);
        if (mode == JP_CTL_NONE) /* an input of the replay, not an output */
            F.has[JP_FF_ETA] = 0;
        if (mode != JP_CTL_NONE && method != M_EE) {
            /* the controller flies the recorded commands: a flight without
             * any would fly none (the commands it lacks are 0) */
            const char *const *cn = cmode == JP_CTL_ATTITUDE ? fit_att_cmd : fit_rate_cmd;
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
                        ctlopt_name(&ctlr), cn[0], cn[1], cn[2], cn[3]);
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
        fd.statefb = ctlr.fb;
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
    if (c.output)
        fit_write_aircraft(&c, base, fp, np, &R, data_path, flight_path);
    int plot_failed = 0;
    if (plot && fit_plot(&c, &datacol, base, plot, fp, np, R.estimate, data_path ? &d : NULL,
                         flight_path ? &fd : NULL) != 0) {
        fprintf(stderr, "%s: --plot %s: the plot data %s-*.csv are written, not every figure\n",
                c.prog, plot, plot);
        plot_failed = 1;
    }
    table_free(t);
    table_free(tr);
    fit_trims_free(&D);
    fit_flight_free(&F);
    for (int a = 0; a < JP_MAX_NU; a++)
        free(ctl[a]);
    ctlopt_free(&ctlr);
    jp_model_free(m);
    return plot_failed ? 2 : 0; /* a figure asked for and not made */
}
