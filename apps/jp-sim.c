/* jp-sim: flies the jetpack with the paper's controllers from a trim or
 * from rest on the ground, with pilot commands from a file or built-in
 * shapes, wind and a gust, and writes the time history. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "ctlopt.h"
#include "plot.h"
#include "simcmd.h"
#include "simplot.h"
#include "trimcli.h"
#include "cli.h"
#include "args.h"
#include "tables.h"
#include "stream.h"
#include "outfile.h"

#define DEG (M_PI / 180.0)

static const char usage[] =
    "Usage: jp-sim [OPTIONS]\n"
    "\n"
    "Simulates the jetpack: the model integrated with an adaptive Runge-Kutta-\n"
    "Fehlberg 4(5) method (GSL odeiv2, error control on every state), flown by a\n"
    "controller, output every --output-step.  Starts from a trim (the jp-trim\n"
    "options; default hover) or at rest on the gear (--on-ground).\n"
    "\n"
    "  --controller none|rate|attitude|FILE  (default attitude).  none holds the trim\n"
    "                      controls; rate: vanes on p, q, r errors; attitude:\n"
    "                      roll and pitch attitude (nested, rate target limited\n"
    "                      by controller.rate_limit); yaw rate and climb rate are\n"
    "                      rate-controlled in both.\n"
    "%s"
    "                      its trims are the feed-forward, the commands follow its\n"
    "                      commanded states (roll_deg, pitch_deg for attitudes),\n"
    "                      leaving its airspeeds is said once on stderr\n"
    "  --command FILE      pilot commands, CSV with a header: time_s and any of\n"
    "                      roll_deg, pitch_deg (attitude controller),\n"
    "                      roll_rate_degps, pitch_rate_degps (rate controller),\n"
    "                      yaw_rate_degps, climb_rate_mps; interpolated linearly,\n"
    "                      held beyond the last row; an axis not given holds the\n"
    "                      trim (pitch_deg is theta: nose down is negative)\n"
    "  --step AXIS:AMP:T0          add a step of AMP at T0 s\n"
    "  --doublet AXIS:AMP:T0:WIDTH add +AMP for WIDTH s, then -AMP for WIDTH s\n"
    "  --ramp AXIS:AMP:T0:T1       add a ramp from 0 at T0 to AMP at T1, held after\n"
    "                      AXIS is roll, pitch (deg, or deg/s with the rate\n"
    "                      controller), yaw_rate (deg/s) or climb_rate (m/s)\n"
    "  --gust X,Y,Z:T0:DURATION  a 1-cosine gust of peak X,Y,Z m/s (earth axes)\n"
    "                      added to the wind from T0 for DURATION s\n"
    "  --on-ground         start at rest on the gear, engine off (the controller's\n"
    "                      feed-forward is the hover trim)\n"
    "  --no-schedule       attitude controller: feed forward the start trim only\n"
    "                      (default: the trim controls scheduled on the pitch command)\n"
    "  --duration S        (default 10)   --output-step S  (default 0.01)\n"
    "  --stop-on-touchdown stop at ground contact after flight\n"
    "  --tolerance E       integrator error tolerance, absolute (scaled by each\n"
    "                      state's size) and relative, 1e-14 to 1 (default 1e-7)\n"
    "  -o FILE             the time history as CSV (the 13 states, angles in deg,\n"
    "                      altitude, airspeed, climb rate, the controls, thrust per\n"
    "                      duct, vane forces, the gear's vertical force in all and\n"
    "                      per contact point (gear_N_up_N), the commands)\n"
    "  --plot SIGNALS      with -o: plot these columns against time (gnuplot,\n"
    "                      FILE.png and FILE.svg), e.g. theta_deg,cmd_pitch_deg;\n"
    "                      -o must name a file (gnuplot reads it back; not -, a\n"
    "                      FIFO or a device); each plot is written whole or not at\n"
    "                      all, and one not written (gnuplot missing or failing, a\n"
    "                      full disk) makes the exit status 2, the history kept\n"
    "                      (its style: sim-history.gp; restyled by a copy in $JETPACK_PLOT_PATH)\n"
    "\n"
    "%s"
    "\n"
    "%s"
    "\n"
    "Prints a summary: how the run ended, the final state, steps, evaluations\n"
    "of the model (the integrator's, and a history's samples' own: a sample\n"
    "takes the evaluation of the step that ended there where it has one,\n"
    "normally everywhere but at t = 0), and how much faster than real time it\n"
    "ran.  Exit status 1 if the run diverged or hit an invalid state.\n"
    "\n"
    "Examples:\n"
    "  jp-sim --step pitch:-10:1 --duration 20 -o step.csv --plot theta_deg,cmd_pitch_deg\n"
    "  jp-sim --command studies/fig13/command.csv --duration 60 -o fig13.csv\n"
    "  jp-sim --on-ground --command studies/takeoff/command.csv --duration 60 -o takeoff.csv\n";

struct gust {
    int on;
    double peak[3], t0, dur;
    const double *base;
};

static void wind_at(void *ctx, double t, double w[3])
{
    const struct gust *g = ctx;
    const double f = g->on && t >= g->t0 && t <= g->t0 + g->dur
        ? 0.5 * (1.0 - cos(2.0 * M_PI * (t - g->t0) / g->dur))
        : 0.0;
    for (int k = 0; k < 3; k++)
        w[k] = g->base[k] + f * g->peak[k];
}

static const char *const hist_cols[] = {
    "t_s", "u_mps", "v_mps", "w_mps", "p_radps", "q_radps", "r_radps", "phi_deg", "theta_deg",
    "psi_deg", "xg_m", "yg_m", "zg_m", "Pe_W", "altitude_m", "airspeed_mps", "climb_rate_mps",
    "xi_deg", "eta_deg", "zeta_deg", "throttle", "thrust_rh_N", "thrust_lh_N", "vane_roll_Fy_N",
    "vane_pitch_Fx_N", "vane_yaw_Fx_rh_N", "gear_up_N", "cmd_roll", "cmd_pitch", "cmd_yaw_rate_degps",
    "cmd_climb_rate_mps"};
#define NHIST ((int)(sizeof hist_cols / sizeof hist_cols[0]))

struct outctx {
    const struct jp_model *m;
    struct stream st; /* the history, written as it is integrated */
    int jetpack;      /* the jetpack's columns (hist_cols), else the layout's */
    /* samples outside the model's validity (jp_vortex_ring): how many, the
     * first's time, and the deepest descent's (the least V1) time and
     * message */
    long n_samples, n_vortex;
    double t_vortex, t_deepest, v1_deepest;
    char vortex[256];
};

/* The history columns of an aircraft of another layout: t, the states (an
 * engine power per engine), altitude, airspeed, climb rate, each control
 * by its name, each duct's thrust, each vane's force along its lift
 * direction, the gear's vertical force, the commands, then each contact
 * point. */
#define MAXCOLS (JP_MAX_NX + 8 + JP_MAX_CONTROLS + JP_MAX_DUCTS + JP_MAX_VANES + 5 + JP_MAX_GEAR)
static int layout_columns(const struct jp_model *m, char (*buf)[JP_NAME_LEN + 16],
                          const char **cols)
{
    const struct jp_layout *L = jp_model_layout(m);
    int n = 0;
    cols[n++] = "t_s";
    for (int i = 0; i < jp_model_nx(m); i++) {
        cols[n] = trimcli_state_column(m, i, buf[n], sizeof buf[n], NULL);
        n++;
    }
    cols[n++] = "altitude_m";
    cols[n++] = "airspeed_mps";
    cols[n++] = "climb_rate_mps";
    for (int c = 0; c < L->n_controls; c++) {
        jp_model_control_column(m, c, buf[n], sizeof buf[n]);
        cols[n] = buf[n];
        n++;
    }
    for (int d = 0; d < L->n_ducts; d++) {
        snprintf(buf[n], sizeof buf[n], "thrust_%s_N", L->duct[d].name);
        cols[n] = buf[n];
        n++;
    }
    for (int v = 0; v < L->n_vanes; v++) {
        snprintf(buf[n], sizeof buf[n], "vane_%s_N", L->vane[v].name);
        cols[n] = buf[n];
        n++;
    }
    cols[n++] = "gear_up_N";
    cols[n++] = "cmd_roll";
    cols[n++] = "cmd_pitch";
    cols[n++] = "cmd_yaw_rate_degps";
    cols[n++] = "cmd_climb_rate_mps";
    return n;
}

/* a history row from the sample's state, controls, derivatives and forces
 * (f's, as the run evaluated it there) */
static int output(void *vctx, double t, const double *x, const double u[JP_NU],
                  const struct jp_command *cmd, const double *xd, const struct jp_breakdown *b)
{
    struct outctx *o = vctx;
    o->n_samples++;
    if (jp_vortex_ring(o->m, b, NULL, 0) > 0) {
        double v1 = INFINITY;
        for (int d = 0; d < b->n_ducts; d++)
            v1 = fmin(v1, b->duct[d].flow.V1);
        if (o->n_vortex++ == 0)
            o->t_vortex = t;
        if (o->n_vortex == 1 || v1 < o->v1_deepest) {
            o->v1_deepest = v1;
            o->t_deepest = t;
            jp_vortex_ring(o->m, b, o->vortex, sizeof o->vortex);
        }
    }
    /* each contact point's earth-vertical force (positive up), and their
     * sum; in flight every contact force is zero, and so are these (the
     * writers print either zero as 0), without the attitude's matrix */
    double C[3][3], gear[JP_MAX_GEAR], gear_up = 0.0;
    int contact = 0;
    for (int i = 0; i < b->n_gear; i++)
        contact |= b->gear[i].F[0] != 0.0 || b->gear[i].F[1] != 0.0 || b->gear[i].F[2] != 0.0;
    if (contact)
        jp_dcm(x[JP_PHI], x[JP_THETA], x[JP_PSI], C);
    for (int i = 0; i < b->n_gear; i++) {
        gear[i] = contact ? -(C[0][2] * b->gear[i].F[0] + C[1][2] * b->gear[i].F[1]
                              + C[2][2] * b->gear[i].F[2]) : 0.0;
        gear_up += gear[i];
    }
    if (!o->jetpack) {
        const struct jp_layout *L = jp_model_layout(o->m);
        double v[MAXCOLS];
        int n = 0;
        v[n++] = t;
        for (int i = 0; i < JP_NRIGID; i++)
            v[n++] = i >= JP_PHI && i <= JP_PSI ? x[i] / DEG : x[i];
        for (int e = 0; e < L->n_engines; e++)
            v[n++] = x[JP_PE + e];
        v[n++] = jp_model_params(o->m)->ground - x[JP_ZG];
        v[n++] = b->airspeed;
        v[n++] = -xd[JP_ZG];
        for (int c = 0; c < L->n_controls; c++)
            v[n++] = L->control[c].is_angle ? u[c] / DEG : u[c];
        for (int d = 0; d < L->n_ducts; d++)
            v[n++] = b->duct[d].flow.Td;
        for (int q = 0; q < L->n_vanes; q++) /* its force along its lift direction */
            v[n++] = b->vane[q].F[0] * L->vane[q].lift[0] + b->vane[q].F[1] * L->vane[q].lift[1]
                + b->vane[q].F[2] * L->vane[q].lift[2];
        v[n++] = gear_up;
        v[n++] = cmd->roll / DEG;
        v[n++] = cmd->pitch / DEG;
        v[n++] = cmd->yaw_rate / DEG;
        v[n++] = cmd->climb_rate;
        for (int i = 0; i < b->n_gear; i++)
            v[n++] = gear[i];
        stream_row(&o->st, v);
        return stream_failed(&o->st);
    }
    double v[NHIST + JP_MAX_GEAR] = {
        t, x[JP_U], x[JP_V], x[JP_W], x[JP_P], x[JP_Q], x[JP_R], x[JP_PHI] / DEG,
        x[JP_THETA] / DEG, x[JP_PSI] / DEG, x[JP_XG], x[JP_YG], x[JP_ZG], x[JP_PE],
        jp_model_params(o->m)->ground - x[JP_ZG], b->airspeed, -xd[JP_ZG], u[JP_XI] / DEG,
        u[JP_ETA] / DEG, u[JP_ZETA] / DEG, u[JP_THR], b->duct[0].flow.Td, b->duct[1].flow.Td,
        b->vane[JP_VANE_INDEX(0, JP_VANE_ROLL)].F[1] + b->vane[JP_VANE_INDEX(1, JP_VANE_ROLL)].F[1],
        b->vane[JP_VANE_INDEX(0, JP_VANE_PITCH)].F[0] + b->vane[JP_VANE_INDEX(1, JP_VANE_PITCH)].F[0],
        b->vane[JP_VANE_INDEX(0, JP_VANE_YAW)].F[0], gear_up,
        cmd->roll / DEG, cmd->pitch / DEG, cmd->yaw_rate / DEG, cmd->climb_rate};
    for (int i = 0; i < b->n_gear; i++)
        v[NHIST + i] = gear[i];
    stream_row(&o->st, v);
    return stream_failed(&o->st); /* a write error stops the run */
}

/* How the run ended, in the chosen format. */
static void summary(const struct cli *c, const struct jp_sim_result *R, const char *ctl,
                    const struct jp_params *p, double wall, int progress)
{
    static const char *const names[] = {
        "status", "reason", "controller", "t_end_s", "altitude_m", "u_mps", "w_mps", "phi_deg",
        "theta_deg", "psi_deg", "steps", "evaluations", "wall_ms", "times_real_time"};
    static const int text[] = {1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
    if (c->format == FMT_TABLE) {
        printf("%s: %s (%s)\n", jp_sim_status_string(R->status), R->reason,
               ctl);
        printf("final: t %.3f s, altitude %.3f m, u %.4f m/s, w %.4f m/s, phi %.3f deg, theta "
               "%.3f deg, psi %.3f deg\n",
               R->t_end, p->ground - R->x[JP_ZG], R->x[JP_U], R->x[JP_W], R->x[JP_PHI] / DEG,
               R->x[JP_THETA] / DEG, R->x[JP_PSI] / DEG);
        printf("integrator: %ld steps, %ld evaluations, %.3f ms wall (the run%s%s; not the "
               "start or the schedule's trims), %.0f times faster than real time\n", R->steps,
               R->fevals, wall * 1e3, c->output ? ", with the history's rows" : "",
               progress ? ", with its progress line" : "", wall > 0 ? R->t_end / wall : INFINITY);
        return;
    }
    struct table *t = table_new(14, names, text);
    const double v[14] = {0, 0, 0, R->t_end, p->ground - R->x[JP_ZG], R->x[JP_U], R->x[JP_W],
                          R->x[JP_PHI] / DEG, R->x[JP_THETA] / DEG, R->x[JP_PSI] / DEG,
                          (double)R->steps, (double)R->fevals, wall * 1e3,
                          wall > 0 ? R->t_end / wall : NAN};
    const char *tx[14] = {jp_sim_status_string(R->status), R->reason, ctl};
    table_row(t, v, tx);
    table_print(t, c->format, stdout);
    table_free(t);
}

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* The simulated time reached, on a terminal's stderr: at each whole
 * per cent of the duration */
struct sim_progress {
    int pct; /* the last printed, -1 before the first */
};
static void sim_progress(void *ctx, double t, double duration)
{
    struct sim_progress *sp = ctx;
    const int pct = duration > 0.0 ? (int)floor(100.0 * t / duration + 1e-9) : 100;
    if (pct == sp->pct)
        return;
    sp->pct = pct;
    fprintf(stderr, "\rjp-sim: t = %.2f of %g s (%d%%)", t, duration, pct);
}

int main(int argc, char **argv)
{
    struct cli c;
    struct trimcli t;
    cli_init(&c, argv[0]);
    trimcli_init(&t);
    int mode = JP_CTL_ATTITUDE, on_ground = 0, schedule = 1, stop_td = 0;
    struct ctlopt ctl = {"--controller", 1, JP_CTL_ATTITUDE, NULL, NULL};
    double duration = 10.0, dt = 0.01, tol = 1e-7;
    const char *cmdfile = NULL, *plot = NULL;
    struct cmdctx cc;
    memset(&cc, 0, sizeof cc);
    struct gust g;
    memset(&g, 0, sizeof g);
    struct shape shapes[MAXSHAPES];
    const char *shape_args[MAXSHAPES];
    int shape_kind[MAXSHAPES], nsh = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (cli_common(&c, argc, argv, &i) || trimcli_option(&t, &c, argc, argv, &i))
            continue;
        if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
            printf(usage, ctlopt_help, trimcli_help, cli_common_help_text_for(
                "  -o, --output FILE      the time history above (the run's summary still goes\n"
                "                         to stdout; FILE written atomically: nothing\n"
                "                         half-written on an error or when SIGINT, SIGTERM or\n"
                "                         SIGHUP stops the run; a device or FIFO in place)\n", "", "s"));
            return 0;
        } else if (!strcmp(a, "--controller")) {
            ctlopt_parse(&ctl, &c, "--controller", cli_value(&c, argc, argv, &i), 1);
            mode = ctl.mode;
        } else if (!strcmp(a, "--command")) {
            cmdfile = cli_value(&c, argc, argv, &i);
        } else if (!strcmp(a, "--step") || !strcmp(a, "--doublet") || !strcmp(a, "--ramp")) {
            if (nsh >= MAXSHAPES)
                cli_die(&c, "at most %d command shapes", MAXSHAPES);
            shape_kind[nsh] = a[2] == 's' ? 0 : (a[2] == 'd' ? 1 : 2);
            shape_args[nsh++] = cli_value(&c, argc, argv, &i);
        } else if (!strcmp(a, "--gust")) {
            const char *v = cli_value(&c, argc, argv, &i);
            double gv[5];
            if (cli_parse_seq(v, ",,::", gv) != 0 || !(gv[4] > 0 && gv[4] <= 1e6)
                || !(fabs(gv[3]) <= 1e6) || !(fabs(gv[0]) <= 200.0 && fabs(gv[1]) <= 200.0
                                               && fabs(gv[2]) <= 200.0))
                cli_die(&c, "--gust %s: expected X,Y,Z:T0:DURATION (decimal numbers: m/s within "
                            "+-200, T0 within +-1e6 s, 0 < DURATION <= 1e6 s)", v);
            for (int k = 0; k < 3; k++)
                g.peak[k] = gv[k];
            g.t0 = gv[3];
            g.dur = gv[4];
            g.on = 1;
        } else if (!strcmp(a, "--on-ground")) {
            on_ground = 1;
        } else if (!strcmp(a, "--no-schedule")) {
            schedule = 0;
        } else if (!strcmp(a, "--stop-on-touchdown")) {
            stop_td = 1;
        } else if (!strcmp(a, "--duration")) {
            cli_numbers(&c, a, cli_value(&c, argc, argv, &i), &duration, 1);
            if (!(duration > 0 && duration <= 1e6))
                cli_die(&c, "--duration %g: expected a time in (0, 1e6] s", duration);
        } else if (!strcmp(a, "--output-step")) {
            cli_numbers(&c, a, cli_value(&c, argc, argv, &i), &dt, 1);
            if (!(dt > 0 && dt <= 1e6))
                cli_die(&c, "--output-step %g: expected a step in (0, 1e6] s", dt);
        } else if (!strcmp(a, "--tolerance")) {
            cli_numbers(&c, a, cli_value(&c, argc, argv, &i), &tol, 1);
            if (!(tol >= 1e-14 && tol < 1))
                cli_die(&c, "--tolerance %g: expected a number in [1e-14, 1) (below 1e-14 the "
                            "double-precision state cannot meet it: the step would shrink "
                            "without end)", tol);
        } else if (!strcmp(a, "--plot")) {
            plot = cli_value(&c, argc, argv, &i);
        } else {
            cli_die(&c, "unknown option '%s' (see --help)", a);
        }
    }
    if (plot && !c.output)
        cli_die(&c, "--plot needs -o FILE");
    if (plot && c.format == FMT_JSON)
        cli_die(&c, "--plot draws from the CSV history: it cannot go with --format json");
    if (plot) /* gnuplot reads the history back: a file, not a FIFO or stdout */
        simplot_check(&c, c.output);
    if (duration / dt > 1e8)
        cli_die(&c, "--duration %g with --output-step %g: %.3g samples, at most 1e8", duration, dt,
                duration / dt);
    for (int k = 0; k < nsh; k++)
        simcmd_shape(&c, shape_kind[k] == 0 ? "--step" : (shape_kind[k] == 1 ? "--doublet" : "--ramp"),
                     shape_args[k], shape_kind[k], &shapes[k]);
    if (cmdfile && !ctl.path) /* a controller file's: read with it, below */
        simcmd_read(&c, cmdfile, mode, &cc.s);
    if (t.have_pitch + t.have_speed == 0)
        trimcli_finish(&t, &c, "0", "0");
    if (t.n != 1)
        cli_die(&c, "the start is one operating point: give one value to --pitch or --speed");
    cli_pending(&c, c.output, NULL); /* a stop before it is written names it */
    struct jp_model *m = cli_model(&c);
    char why[256];
    int axes[4];
    if (!jp_model_axis_controls(m, axes, why, sizeof why))
        cli_die(&c, "cannot simulate: %s", why);
    ctlopt_load(&ctl, &c, m);
    const int cmode = ctlopt_command_mode(&ctl); /* how roll and pitch commands read */
    if (cmdfile && ctl.path)
        simcmd_read(&c, cmdfile, cmode, &cc.s);
    const int jetpack = jp_model_jetpack_shaped(m, NULL, 0);
    trimcli_apply(&t, &c, m);
    const struct jp_params *p = jp_model_params(m);

    /* the start: a trim, and on the ground the aircraft at rest on its legs */
    struct jp_opspec spec;
    trimcli_spec(&t, m, 0, &spec);
    struct jp_trim_result tr;
    if (jp_trim(m, &spec, NULL, &tr) != JP_TRIM_CONVERGED)
        cli_die(&c, "no trim at the start point: %s", tr.reason);
    if (tr.warning[0] && !on_ground)
        fprintf(stderr, "%s: warning: the start trim is outside the model's validity: %s\n",
                c.prog, tr.warning);
    double x0[JP_MAX_NX];
    memcpy(x0, tr.x, sizeof x0);
    struct jp_sim_config cfg;
    jp_sim_config_init(&cfg);
    cfg.mode = mode;
    cfg.statefb = ctl.fb;
    memcpy(cfg.u_trim, tr.u, sizeof cfg.u_trim);
    if (ctl.fb)
        jp_statefb_command_of_trim(ctl.fb, tr.x, &cc.base);
    else
        jp_command_of_trim(mode, tr.x, &cc.base);
    if (on_ground) {
        memset(x0, 0, sizeof x0);
        double hmax = -INFINITY;
        for (int i = 0; i < p->n_gear; i++)
            hmax = fmax(hmax, p->gear_point[i][2]);
        int nlow = 0;
        for (int i = 0; i < p->n_gear; i++)
            nlow += p->gear_point[i][2] == hmax;
        x0[JP_ZG] = p->ground - hmax + p->mass * p->gravity / (nlow * p->gear_stiffness);
        x0[JP_PSI] = t.heading * DEG;
        cc.base.roll = cc.base.pitch = cc.base.yaw_rate = cc.base.climb_rate = 0.0;
    }
    memcpy(cc.sh, shapes, sizeof shapes);
    cc.nsh = nsh;
    cfg.command = simcmd_command;
    cfg.command_ctx = &cc;
    if (ctl.fb)
        ctlopt_unflown(c.prog, ctl.fb, simcmd_command, &cc, duration, dt);
    g.base = p->wind;
    if (g.on) { /* without a gust the model's own wind (cfg.wind NULL) */
        cfg.wind = wind_at;
        cfg.wind_ctx = &g;
    }
    cfg.duration = duration;
    cfg.output_step = dt;
    cfg.stop_on_touchdown = stop_td;
    cfg.eps_abs = cfg.eps_rel = tol;
    double ff_theta[46], ff_u[46 * JP_NU];
    if (mode == JP_CTL_ATTITUDE && schedule) {
        /* level-flight trims (6-DOF ones for an aircraft that is not laterally
         * symmetric): one that trims at no attitude has none, and a schedule
         * of zeros would be no feed-forward at all */
        const int ok = jp_sim_schedule(m, -35.0 * DEG, 10.0 * DEG, 46, ff_theta, ff_u);
        if (ok == 0) {
            fprintf(stderr, "%s: no level-flight trim at any pitch attitude from -35 to 10 deg "
                            "for the feed-forward schedule; feeding forward the start trim "
                            "only, as --no-schedule\n", c.prog);
        } else {
            cfg.n_ff = 46;
            cfg.ff_theta = ff_theta;
            cfg.ff_u = ff_u;
        }
    }
    const char *cols[MAXCOLS];
    char gearcol[JP_MAX_GEAR][24], lcol[MAXCOLS][JP_NAME_LEN + 16];
    int nbase = NHIST;
    if (jetpack)
        for (int k = 0; k < NHIST; k++)
            cols[k] = hist_cols[k];
    else
        nbase = layout_columns(m, lcol, cols);
    for (int i = 0; i < p->n_gear; i++) {
        snprintf(gearcol[i], sizeof gearcol[i], "gear_%d_up_N", i + 1);
        cols[nbase + i] = gearcol[i];
    }
    const int ncols = nbase + p->n_gear;
    char cr[32], cp[32];
    snprintf(cr, sizeof cr, cmode == JP_CTL_RATE ? "cmd_roll_rate_degps" : "cmd_roll_deg");
    snprintf(cp, sizeof cp, cmode == JP_CTL_RATE ? "cmd_pitch_rate_degps" : "cmd_pitch_deg");
    cols[nbase - 4] = cr;
    cols[nbase - 3] = cp;
    /* the plot's columns exist: checked before the run */
    if (plot)
        simplot_columns(&c, plot, cols, ncols);
    struct outctx oc;
    memset(&oc, 0, sizeof oc);
    oc.m = m;
    oc.jetpack = jetpack;
    struct out o;
    if (c.output) { /* without a history file the samples are not needed */
        struct cli cc2 = c;
        stream_begin(&oc.st, out_open(&o, &cc2), c.format, ncols, cols);
        out_unlock(&o); /* the writer thread's file */
        stream_async(&oc.st); /* the rows' text on another core */
        cfg.output_f = output;
        cfg.output_ctx = &oc;
    }

    struct sim_progress sp = {-1};
    if (isatty(STDERR_FILENO)) {
        cfg.progress = sim_progress;
        cfg.progress_ctx = &sp;
    }
    struct jp_sim_result R;
    const double t0 = now();
    jp_sim_run(m, &cfg, x0, &R);
    if (sp.pct >= 0)
        fputc('\n', stderr); /* the line ends where the run did */
    if (c.output)
        stream_end(&oc.st); /* the last rows written: part of the run's time */
    const double wall = now() - t0;

    int plot_failed = 0;
    if (c.output) {
        if (out_commit(&o, &c))
            exit(2);
        if (plot && simplot_history(&c, p->name, c.output, plot) != 0) {
            fprintf(stderr, "%s: --plot: the history %s is written, its plots are not\n", c.prog,
                    c.output);
            plot_failed = 1;
        }
    }
    /* the flight outside the model's validity: every sample of the
     * history checked, or without one (whose samples are not evaluated)
     * the final state */
    if (c.output && oc.n_vortex) {
        fprintf(stderr, "%s: warning: the flight is outside the model's validity at %ld of its "
                        "%ld samples, from t = %.3f s; the deepest, at t = %.3f s: %s\n", c.prog,
                oc.n_vortex, oc.n_samples, oc.t_vortex, oc.t_deepest, oc.vortex);
    } else if (!c.output) {
        struct jp_command cmd;
        double uff[JP_NU], w[3], dy[JP_SIM_MAXN];
        struct jp_breakdown b;
        char msg[256];
        simcmd_command(&cc, R.t_end, &cmd);
        jp_sim_feedforward(&cfg, cmd.pitch, uff);
        if (cfg.wind)
            cfg.wind(cfg.wind_ctx, R.t_end, w);
        if (jp_sim_derivs_fb(m, mode, ctl.fb, R.x, &cmd, uff, cfg.wind ? w : NULL, dy, NULL, &b) == JP_OK
            && jp_vortex_ring(m, &b, msg, sizeof msg) > 0)
            fprintf(stderr, "%s: warning: the final state (t = %.3f s) is outside the model's "
                            "validity: %s (-o FILE checks every sample)\n", c.prog, R.t_end,
                    msg);
    }
    ctlopt_report(&ctl, &c, &R);
    summary(&c, &R, ctlopt_name(&ctl), p, wall, cfg.progress != NULL);
    ctlopt_free(&ctl);
    simcmd_free(&cc.s);
    free(t.values);
    jp_model_free(m);
    if (plot_failed) /* an output asked for is not made */
        return 2;
    return R.status == JP_SIM_DIVERGED || R.status == JP_SIM_INVALID || R.status == JP_SIM_ERROR;
}
