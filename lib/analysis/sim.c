/* Simulation with GSL's odeiv2 driver; see sim.h.
 *
 * Method: Runge-Kutta-Fehlberg 4(5) (gsl_odeiv2_step_rkf45), embedded
 * error estimate, step control on every state with the absolute error
 * scaled by the state's size (1 m/s, 0.1 rad/s, 0.1 rad, 1 m, 1 % of
 * P_max, 0.1 rad for the vanes) and a relative part.  The landing gear is
 * the stiffest part (K = 40 kN/m per leg on 220 kg: about 23 rad/s); the
 * controller's step control shortens the steps while a leg is in contact,
 * and the tests drop the aircraft onto the gear to check that it copes.
 * The step never exceeds the output step.  The default tolerance is 1e-7:
 * on the ground at rest the airspeed is near zero, where the duct CP model
 * of doc/model.md 5 is only just continuous (its height goes from 0 to
 * cp_height_max within a tiny change of the flow direction), and the step
 * count there grows as 1/tolerance (60 s of takeoff and landing: 13,000
 * steps at 1e-6, 67,000 at 1e-7, 600,000 at 1e-8); in flight it hardly
 * matters (fig13: 7,100 to 7,700 steps for 1e-6 to 1e-8).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_interp.h>
#include <gsl/gsl_odeiv2.h>

#include "jetpack/linear.h"
#include "jetpack/sim.h"
#include "jetpack/statefb.h"
#include "jetpack/trim.h"
#include "../model/attitude.h"
#include "control_sc.h"
#include "join.h"
#include "statefb_int.h"

int jp_sim_nstates(const struct jp_model *m)
{
    return jp_model_nx(m) + (jp_model_params(m)->ctl_actuator_tau > 0.0 ? 3 : 0);
}

int jp_sim_nstates_fb(const struct jp_model *m, const struct jp_statefb *fb)
{
    return jp_sim_nstates(m) + (fb ? fb->nz : 0);
}

const char *jp_sim_state_label_fb(const struct jp_model *m, const struct jp_statefb *fb, int i,
                                  char *buf, size_t n, const char **unit)
{
    const int ns = jp_sim_nstates(m);
    if (!fb || i < ns)
        return jp_sim_state_label(m, i, buf, n, unit);
    const int q = i - ns < fb->nz ? i - ns : -1;
    jp_join4(buf, n, q >= 0 ? fb->z_name[q] : "?", "", "", "");
    if (unit)
        *unit = q >= 0 ? fb->z_unit[q] : "?";
    return buf;
}

const char *jp_sim_state_label(const struct jp_model *m, int i, char *buf, size_t n,
                               const char **unit)
{
    const int nx = jp_model_nx(m);
    if (i < nx) {
        jp_join4(buf, n, jp_model_state_name(m, i), "", "", "");
        if (unit)
            *unit = jp_model_state_unit(m, i);
        return buf;
    }
    int ctl[4];
    jp_model_axis_controls(m, ctl, NULL, 0);
    const int c = i - nx < 3 ? ctl[i - nx] : -1;
    jp_join4(buf, n, c >= 0 ? jp_model_control_name(m, c) : "?", "_act", "", "");
    if (unit)
        *unit = c >= 0 ? jp_model_control_unit(m, c) : "?";
    return buf;
}

/* jp_sim_derivs_fb, with a state-feedback controller's schedule frozen
 * at airspeed V where V is a number (NaN: the state's airspeed) */
static int derivs(const struct jp_model *m, int mode, const struct jp_statefb *fb, double V,
                  const double *xs, const struct jp_command *cmd, const double u_trim[JP_NU],
                  const double *wind, double *dxs, double u_out[JP_NU], struct jp_breakdown *bd)
{
    const struct jp_params *p = jp_model_params(m);
    const int nx = jp_model_nx(m), nu = jp_model_nu(m);
    double uc[JP_MAX_NU], u[JP_MAX_NU], sc[6];
    jp_attitude_sc(xs, sc); /* once, for the controller and f */
    const int sfb = mode == JP_CTL_STATEFB && fb;
    if (sfb) {
        if (isnan(V))
            V = jp_statefb_airspeed(m, xs, wind);
        jp_statefb_control_at(fb, m, V, xs, xs + jp_sim_nstates(m), cmd, uc);
    } else {
        jp_control_sc(m, mode, xs, sc, cmd, u_trim, uc);
    }
    memcpy(u, uc, sizeof(double) * (size_t)nu);
    const int lag = p->ctl_actuator_tau > 0.0;
    int ctl[4];
    if (lag) {
        jp_model_axis_controls(m, ctl, NULL, 0);
        for (int k = 0; k < 3; k++)
            u[ctl[k]] = xs[nx + k];
    }
    const int st = jp_f_wind_sc(m, xs, u, wind ? wind : p->wind, sc, dxs, bd);
    if (lag)
        for (int k = 0; k < 3; k++)
            dxs[nx + k] = (uc[ctl[k]] - xs[nx + k]) / p->ctl_actuator_tau;
    if (sfb)
        jp_statefb_integrals(fb, m, V, xs, cmd, dxs + jp_sim_nstates(m));
    if (u_out)
        memcpy(u_out, u, sizeof(double) * (size_t)nu);
    return st;
}

int jp_sim_derivs_fb(const struct jp_model *m, int mode, const struct jp_statefb *fb,
                     const double *xs, const struct jp_command *cmd, const double u_trim[JP_NU],
                     const double *wind, double *dxs, double u_out[JP_NU],
                     struct jp_breakdown *bd)
{
    return derivs(m, mode, fb, NAN, xs, cmd, u_trim, wind, dxs, u_out, bd);
}

int jp_sim_derivs(const struct jp_model *m, int mode, const double *xs,
                  const struct jp_command *cmd, const double u_trim[JP_NU], const double *wind,
                  double *dxs, double u_out[JP_NU], struct jp_breakdown *bd)
{
    return derivs(m, mode, NULL, NAN, xs, cmd, u_trim, wind, dxs, u_out, bd);
}

const char *jp_sim_status_string(int status)
{
    switch (status) {
    case JP_SIM_DONE: return "done";
    case JP_SIM_TOUCHDOWN: return "touchdown";
    case JP_SIM_DIVERGED: return "diverged";
    case JP_SIM_INVALID: return "invalid state";
    default: return "integrator error";
    }
}

void jp_sim_config_init(struct jp_sim_config *c)
{
    memset(c, 0, sizeof *c);
    c->mode = JP_CTL_NONE;
    c->duration = 10.0;
    c->output_step = 0.01;
    c->eps_abs = 1e-7;
    c->eps_rel = 1e-7;
    c->max_rate = 10.0;
    c->max_angle = 85.0 * M_PI / 180.0;
    c->max_speed = 100.0;
}

struct ctx {
    const struct jp_model *m;
    const struct jp_sim_config *c;
    const struct jp_statefb *fb; /* mode JP_CTL_STATEFB's controller, else NULL */
    int n;                       /* the simulated states */
    long fevals;
    int bad;
    double bad_x[JP_SIM_MAXN], bad_u[JP_NU], bad_w[3];
    int bad_has_wind;
    gsl_interp_accel ff_acc; /* the schedule's last interval (zero: none yet) */
    /* the integrator's last evaluation: GSL's step ends with one at its
     * end point (the derivative there, for its error control), which is
     * the next sample's (t, y) when the step ends at the sample; the
     * sample takes it, the same bits (the command, wind and feed-forward
     * are functions of t, the model of its input) */
    int keep_last, have_last; /* kept only for a run with output */
    double last_t, last_y[JP_SIM_MAXN], last_dy[JP_SIM_MAXN], last_u[JP_NU];
    struct jp_breakdown last_b;
    long sample_evals; /* the samples' own evaluations */
};

static void command_at(const struct jp_sim_config *c, double t, struct jp_command *cmd)
{
    if (c->command)
        c->command(c->command_ctx, t, cmd);
    else
        *cmd = c->cmd0;
}

/* jp_sim_feedforward, with the schedule's interval from acc's last one
 * (GSL's bisection from it) where acc is not NULL: the same interval */
static void feedforward_acc(const struct jp_sim_config *c, gsl_interp_accel *acc, double pitch,
                            double u[JP_NU])
{
    if (c->n_ff < 1 || c->mode != JP_CTL_ATTITUDE) {
        memcpy(u, c->u_trim, sizeof(double) * JP_NU);
        return;
    }
    const int n = c->n_ff;
    if (pitch <= c->ff_theta[0]) {
        memcpy(u, c->ff_u, sizeof(double) * JP_NU);
        return;
    }
    if (pitch >= c->ff_theta[n - 1]) {
        memcpy(u, c->ff_u + (n - 1) * JP_NU, sizeof(double) * JP_NU);
        return;
    }
    /* theta[k] <= pitch < theta[k + 1] (at a knot, f = 0 there rather than
     * 1 on the interval below: the same controls) */
    const int k = (int)(acc ? gsl_interp_accel_find(acc, c->ff_theta, (size_t)n, pitch)
                            : gsl_interp_bsearch(c->ff_theta, pitch, 0, (size_t)n - 1));
    const double f = (pitch - c->ff_theta[k]) / (c->ff_theta[k + 1] - c->ff_theta[k]);
    for (int i = 0; i < JP_NU; i++)
        u[i] = (1.0 - f) * c->ff_u[k * JP_NU + i] + f * c->ff_u[(k + 1) * JP_NU + i];
}

void jp_sim_feedforward(const struct jp_sim_config *c, double pitch, double u[JP_NU])
{
    feedforward_acc(c, NULL, pitch, u);
}

/* the feed-forward at t: the controls callback, or the schedule on the
 * pitch command */
static void feedforward_at(const struct jp_sim_config *c, gsl_interp_accel *acc, double t,
                           double pitch, double u[JP_NU])
{
    if (c->controls)
        c->controls(c->controls_ctx, t, u);
    else
        feedforward_acc(c, acc, pitch, u);
}

int jp_sim_schedule(const struct jp_model *m, double theta_lo, double theta_hi, int n,
                    double *theta, double *u)
{
    int k0 = 0, ok = 0;
    for (int k = 0; k < n; k++) {
        theta[k] = n > 1 ? theta_lo + (theta_hi - theta_lo) * k / (n - 1) : theta_lo;
        if (fabs(theta[k]) < fabs(theta[k0]))
            k0 = k;
    }
    /* level trims, or for an aircraft that is not laterally symmetric the
     * 6-DOF trims at the same attitudes: which, decided at the attitude
     * nearest hover */
    struct jp_trim_result r;
    int general = 0;
    jp_trim_level(m, JP_TRIM_LEVEL_PITCH, theta[k0], &general, NULL, &r);
    /* outward from the attitude nearest hover, each from its neighbour */
    for (int dir = -1; dir <= 1; dir += 2) {
        struct jp_trim_result last;
        int have = 0;
        double good[JP_NU] = {0, 0, 0, 0};
        for (int k = dir < 0 ? k0 : k0 + 1; k >= 0 && k < n; k += dir) {
            jp_trim_level(m, JP_TRIM_LEVEL_PITCH, theta[k], &general, have ? &last : NULL, &r);
            if (r.status == JP_TRIM_CONVERGED) {
                memcpy(good, r.u, sizeof good);
                last = r;
                have = 1;
                ok++;
            }
            memcpy(u + k * JP_NU, good, sizeof good);
        }
    }
    return ok;
}

static int rhs(double t, const double y[], double dydt[], void *params)
{
    struct ctx *X = params;
    const struct jp_sim_config *c = X->c;
    struct jp_command cmd;
    command_at(c, t, &cmd);
    double w[3], *wp = NULL;
    if (c->wind) {
        c->wind(c->wind_ctx, t, w);
        wp = w;
    }
    X->fevals++;
    double uff[JP_NU];
    feedforward_at(c, &X->ff_acc, t, cmd.pitch, uff);
    double ua[JP_NU];
    X->have_last = 0;
    if (jp_sim_derivs_fb(X->m, c->mode, X->fb, y, &cmd, uff, wp, dydt, ua,
                         X->keep_last ? &X->last_b : NULL) != JP_OK) {
        X->bad = 1;
        memcpy(X->bad_x, y, sizeof(double) * (size_t)X->n);
        memcpy(X->bad_u, ua, sizeof ua);
        X->bad_has_wind = wp != NULL;
        if (wp)
            memcpy(X->bad_w, w, sizeof w);
        return GSL_EBADFUNC;
    }
    if (X->keep_last) {
        const size_t n = (size_t)X->n;
        X->have_last = 1;
        X->last_t = t;
        memcpy(X->last_y, y, n * sizeof y[0]);
        memcpy(X->last_dy, dydt, n * sizeof dydt[0]);
        memcpy(X->last_u, ua, sizeof ua);
    }
    return GSL_SUCCESS;
}

/* the depth of the deepest gear point below the ground (m, > 0: contact) */
static double deepest(const struct jp_model *m, const double *x)
{
    const struct jp_params *p = jp_model_params(m);
    double C[3][3];
    jp_dcm(x[JP_PHI], x[JP_THETA], x[JP_PSI], C);
    double d = -INFINITY;
    for (int i = 0; i < p->n_gear; i++) {
        const double *l = p->gear_point[i];
        d = fmax(d, x[JP_ZG] + C[0][2] * l[0] + C[1][2] * l[1] + C[2][2] * l[2] - p->ground);
    }
    return d;
}

/* a divergence limit crossed, in words; 0 if none */
static int diverged(const struct jp_sim_config *c, const double *x, char *why, size_t n)
{
    static const int rates[3] = {JP_P, JP_Q, JP_R}, angles[2] = {JP_PHI, JP_THETA};
    for (int k = 0; k < 3; k++)
        if (fabs(x[rates[k]]) > c->max_rate) {
            snprintf(why, n, "diverged: |%s| = %.3g rad/s beyond %.3g rad/s",
                     jp_state_name(rates[k]), fabs(x[rates[k]]), c->max_rate);
            return 1;
        }
    for (int k = 0; k < 2; k++)
        if (fabs(x[angles[k]]) > c->max_angle) {
            snprintf(why, n, "diverged: |%s| = %.1f deg beyond %.1f deg", jp_state_name(angles[k]),
                     fabs(x[angles[k]]) * 180.0 / M_PI, c->max_angle * 180.0 / M_PI);
            return 1;
        }
    const double V = sqrt(x[JP_U] * x[JP_U] + x[JP_V] * x[JP_V] + x[JP_W] * x[JP_W]);
    if (V > c->max_speed) {
        snprintf(why, n, "diverged: speed %.3g m/s beyond %.3g m/s", V, c->max_speed);
        return 1;
    }
    return 0;
}

int jp_sim_run(const struct jp_model *m, const struct jp_sim_config *c, const double *x0,
               struct jp_sim_result *R)
{
    memset(R, 0, sizeof *R);
    int ctl[4];
    if (!jp_model_axis_controls(m, ctl, R->reason, sizeof R->reason)) {
        R->status = JP_SIM_INVALID;
        return R->status;
    }
    /* the samples are counted in a long: a duration and step whose count
     * is no number, or beyond JP_SIM_MAX_SAMPLES, are refused, not cast */
    if (!isfinite(c->output_step)) {
        R->status = JP_SIM_INVALID;
        snprintf(R->reason, sizeof R->reason, "the output step %g s is not a finite number",
                 c->output_step);
        return R->status;
    }
    {
        const double step = c->output_step > 0.0 ? c->output_step : 0.01;
        if (!(c->duration >= 0.0 && c->duration / step <= JP_SIM_MAX_SAMPLES)) {
            R->status = JP_SIM_INVALID;
            snprintf(R->reason, sizeof R->reason, "the duration %g s with the output step %g s: "
                     "expected a duration >= 0 of at most %g samples", c->duration, step,
                     JP_SIM_MAX_SAMPLES);
            return R->status;
        }
    }
    const struct jp_statefb *fb = c->mode == JP_CTL_STATEFB ? c->statefb : NULL;
    if (c->mode == JP_CTL_STATEFB && !fb) {
        R->status = JP_SIM_INVALID;
        snprintf(R->reason, sizeof R->reason, "the state-feedback mode without a controller");
        return R->status;
    }
    const int n = jp_sim_nstates_fb(m, fb), nx = jp_model_nx(m), nsim = jp_sim_nstates(m);
    R->nx = n;
    double y[JP_SIM_MAXN];
    memcpy(y, x0, sizeof(double) * (size_t)nx);
    if (fb && nsim > nx) { /* the actuators at the controller's controls at t = 0 */
        struct jp_command cmd0;
        command_at(c, 0.0, &cmd0);
        double w[3], uc[JP_MAX_NU];
        if (c->wind)
            c->wind(c->wind_ctx, 0.0, w);
        jp_statefb_control(fb, m, x0, NULL, &cmd0, c->wind ? w : NULL, uc);
        for (int k = nx; k < nsim; k++)
            y[k] = uc[ctl[k - nx]];
    } else {
        for (int k = nx; k < nsim; k++)
            y[k] = c->u_trim[ctl[k - nx]];
    }
    for (int k = nsim; k < n; k++)
        y[k] = 0.0; /* the integral states */
    /* absolute error scales: the states' sizes */
    double xs[JP_MAX_NX], us[JP_MAX_NU], scale[JP_SIM_MAXN];
    jp_linear_sizes(m, xs, us);
    for (int k = JP_PE; k < nx; k++)
        xs[k] = fmax(xs[k], 1.0);
    for (int k = 0; k < n; k++)
        scale[k] = k < nx ? xs[k] : 0.1;
    struct ctx X;
    memset(&X, 0, sizeof X);
    X.m = m;
    X.c = c;
    X.fb = fb;
    X.n = n;
    /* with an output each sample needs its controls (and f there) */
    const int out = c->output || c->output_f;
    X.keep_last = out;
    gsl_odeiv2_system sys = {rhs, NULL, (size_t)n, &X};
    const double dt = c->output_step > 0.0 ? c->output_step : 0.01;
    gsl_odeiv2_driver *d = gsl_odeiv2_driver_alloc_scaled_new(
        &sys, gsl_odeiv2_step_rkf45, fmin(1e-3, dt), c->eps_abs, c->eps_rel, 1.0, 0.0, scale);
    if (!d) {
        R->status = JP_SIM_ERROR;
        snprintf(R->reason, sizeof R->reason, "cannot allocate the integrator");
        return R->status;
    }
    gsl_odeiv2_driver_set_hmax(d, dt);
    double t = 0.0;
    struct jp_command cmd;
    double u[JP_NU], dy[JP_SIM_MAXN];
    int airborne = deepest(m, y) < 0.0;
    const long nout = (long)floor(c->duration / dt + 1e-9);
    R->status = JP_SIM_DONE;
    for (long k = 0;; k++) {
        /* the sample at t */
        command_at(c, t, &cmd);
        double w[3], *wp = NULL;
        if (c->wind) {
            c->wind(c->wind_ctx, t, w);
            wp = w;
        }
        double uff[JP_NU];
        feedforward_at(c, &X.ff_acc, t, cmd.pitch, uff);
        /* the controls applied are only needed for the output; without one
         * the state is checked alone, which costs no evaluation of f */
        struct jp_breakdown *b = &X.last_b;
        int bad;
        if (out && X.have_last && X.last_t == t
            && !memcmp(X.last_y, y, sizeof(double) * (size_t)n)) {
            /* the integrator's own evaluation here */
            memcpy(dy, X.last_dy, sizeof(double) * (size_t)n);
            memcpy(u, X.last_u, sizeof u);
            bad = 0;
        } else if (out) {
            X.sample_evals++;
            X.have_last = 0; /* its breakdown is the sample's now */
            bad = jp_sim_derivs_fb(m, c->mode, fb, y, &cmd, uff, wp, dy, u, b) != JP_OK;
        } else {
            bad = jp_model_check_input(m, y, uff, NULL, 0) != JP_OK;
        }
        if (fb && !R->left_schedule && jp_statefb_outside(fb, jp_statefb_airspeed(m, y, wp))) {
            R->left_schedule = 1;
            R->t_left_schedule = t;
        }
        if (bad) {
            char msg[200];
            if (jp_model_check_input(m, y, out ? u : uff, msg, sizeof msg) == JP_OK)
                jp_f_explain(m, y, out ? u : uff, wp, msg, sizeof msg);
            R->status = JP_SIM_INVALID;
            snprintf(R->reason, sizeof R->reason, "at t = %.3f s: %s", t, msg);
            break;
        }
        if (c->output_f ? c->output_f(c->output_ctx, t, y, u, &cmd, dy, b)
                        : c->output && c->output(c->output_ctx, t, y, u, &cmd)) {
            snprintf(R->reason, sizeof R->reason, "stopped by the output at t = %.3f s", t);
            break;
        }
        char why[200];
        if (diverged(c, y, why, sizeof why)) {
            R->status = JP_SIM_DIVERGED;
            snprintf(R->reason, sizeof R->reason, "at t = %.3f s: %s", t, why);
            break;
        }
        /* ground contact after flight: only a run that stops there asks */
        const double depth = c->stop_on_touchdown ? deepest(m, y) : -INFINITY;
        if (depth < 0.0)
            airborne = 1;
        else if (airborne && c->stop_on_touchdown) {
            R->status = JP_SIM_TOUCHDOWN;
            snprintf(R->reason, sizeof R->reason, "touchdown at t = %.3f s", t);
            break;
        }
        if (c->progress)
            c->progress(c->progress_ctx, t, c->duration);
        if (k >= nout)
            break;
        const double t1 = (k + 1) * dt;
        const int st = gsl_odeiv2_driver_apply(d, &t, t1, y);
        if (st != GSL_SUCCESS) {
            if (X.bad) {
                char msg[200];
                jp_f_explain(m, X.bad_x, X.bad_u, X.bad_has_wind ? X.bad_w : NULL, msg,
                             sizeof msg);
                R->status = JP_SIM_INVALID;
                snprintf(R->reason, sizeof R->reason, "near t = %.3f s: %s", t, msg);
            } else {
                R->status = JP_SIM_ERROR;
                snprintf(R->reason, sizeof R->reason, "the integrator failed at t = %.3f s: %s", t,
                         gsl_strerror(st));
            }
            break;
        }
    }
    if (R->status == JP_SIM_DONE && !R->reason[0])
        snprintf(R->reason, sizeof R->reason, "ran to t = %.3f s", t);
    R->t_end = t;
    memcpy(R->x, y, sizeof(double) * (size_t)n);
    R->steps = (long)d->e->count;
    R->fevals = X.fevals + X.sample_evals;
    gsl_odeiv2_driver_free(d);
    return R->status;
}

/* the closed loop as a function of (state, commands) for jp_linearise_fny,
 * with its outputs after the state derivatives */
struct clctx {
    const struct jp_model *m;
    int mode;
    const double *u_trim;
    const char *const *outputs;
    int ny;
    const struct jp_statefb *fb; /* JP_CTL_STATEFB's, with its schedule frozen at V */
    double V;
};

static int cl_fn(void *ctx, const double *x, const double *u, double *xd)
{
    const struct clctx *c = ctx;
    const struct jp_command cmd = {u[0], u[1], u[2], u[3]};
    struct jp_breakdown b;
    double ua[JP_MAX_NU];
    const int st = derivs(c->m, c->mode, c->fb, c->V, x, &cmd, c->u_trim, NULL, xd, ua, &b);
    if (st != JP_OK || !c->ny)
        return st;
    return jp_output_values(c->m, x, xd, &b, c->outputs, c->ny, xd + jp_sim_nstates_fb(c->m, c->fb));
}

static int cl_scale(void *ctx, const double *x, const double *u, double *S)
{
    const struct clctx *c = ctx;
    const struct jp_command cmd = {u[0], u[1], u[2], u[3]};
    const struct jp_params *p = jp_model_params(c->m);
    struct jp_breakdown b;
    double xd[JP_SIM_MAXN], ua[JP_MAX_NU], uc[JP_MAX_NU];
    const int st = derivs(c->m, c->mode, c->fb, c->V, x, &cmd, c->u_trim, NULL, xd, ua, &b);
    if (st != JP_OK)
        return st;
    jp_f_term_scale(c->m, x, ua, &b, S);
    const int n = jp_sim_nstates(c->m), nx = jp_model_nx(c->m);
    if (c->fb)
        jp_statefb_control_at(c->fb, c->m, c->V, x, x + n, &cmd, uc);
    else
        jp_control(c->m, c->mode, x, &cmd, c->u_trim, uc);
    int ctl[4];
    jp_model_axis_controls(c->m, ctl, NULL, 0);
    for (int k = nx; k < n; k++)
        S[k] = (fabs(uc[ctl[k - nx]]) + fabs(x[k])) / p->ctl_actuator_tau;
    const int nf = jp_sim_nstates_fb(c->m, c->fb);
    if (c->fb) {
        double dz[JP_STATEFB_MAXZ];
        jp_statefb_integral_terms(c->fb, c->m, c->V, x, &cmd, dz, S + n);
    }
    jp_output_scales(c->m, x, S, &b, c->outputs, c->ny, S + nf);
    return 0;
}

int jp_linearise_closed_loop(const struct jp_model *m, int mode, const double x0[JP_NX],
                             const double u_trim[JP_NU], struct jp_linear *lin)
{
    return jp_linearise_closed_loop_ex(m, mode, x0, u_trim, JP_STENCIL_4, NULL, 0, lin);
}

static int closed_loop(const struct jp_model *m, int mode, const struct jp_statefb *fb,
                       const double x0[JP_NX], const double u_trim[JP_NU], int stencil,
                       const char *const *outputs, int ny, struct jp_linear *lin);

int jp_linearise_closed_loop_ex(const struct jp_model *m, int mode, const double x0[JP_NX],
                                const double u_trim[JP_NU], int stencil,
                                const char *const *outputs, int ny, struct jp_linear *lin)
{
    if (mode == JP_CTL_STATEFB) { /* its controller is jp_linearise_closed_loop_fb's */
        memset(lin, 0, sizeof *lin);
        snprintf(lin->fail_reason, sizeof lin->fail_reason,
                 "the state-feedback mode without a controller");
        return JP_EPARAM;
    }
    return closed_loop(m, mode, NULL, x0, u_trim, stencil, outputs, ny, lin);
}

int jp_linearise_closed_loop_fb(const struct jp_model *m, const struct jp_statefb *fb,
                                const double x0[JP_NX], int stencil,
                                const char *const *outputs, int ny, struct jp_linear *lin)
{
    if (!fb || fb->model_nx != jp_model_nx(m) || fb->model_nu != jp_model_nu(m)) {
        memset(lin, 0, sizeof *lin);
        snprintf(lin->fail_reason, sizeof lin->fail_reason,
                 "the controller was not read for this aircraft");
        return JP_EPARAM;
    }
    return closed_loop(m, JP_CTL_STATEFB, fb, x0, NULL, stencil, outputs, ny, lin);
}

static int closed_loop(const struct jp_model *m, int mode, const struct jp_statefb *fb,
                       const double x0[JP_NX], const double u_trim[JP_NU], int stencil,
                       const char *const *outputs, int ny, struct jp_linear *lin)
{
    int ctl[4];
    if (!jp_model_axis_controls(m, ctl, NULL, 0)) {
        memset(lin, 0, sizeof *lin);
        jp_model_axis_controls(m, ctl, lin->fail_reason, sizeof lin->fail_reason);
        return JP_EPARAM;
    }
    const int nsim = jp_sim_nstates(m), n = jp_sim_nstates_fb(m, fb), nx = jp_model_nx(m);
    _Static_assert(JP_SIM_MAXN <= JP_LIN_MAXN, "the closed loop's states fit a linearisation");
    double hu_m[JP_MAX_NU], x[JP_SIM_MAXN], hx[JP_LIN_MAXN], hu[4];
    jp_linear_steps(m, hx, hu_m);
    memcpy(x, x0, sizeof(double) * (size_t)nx);
    struct jp_command c0;
    double V = NAN, uc[JP_MAX_NU];
    if (fb) {
        jp_statefb_command_of_trim(fb, x0, &c0);
        V = jp_statefb_airspeed(m, x0, NULL);
        jp_statefb_control_at(fb, m, V, x0, NULL, &c0, uc); /* the actuators' trim */
        u_trim = uc;
    } else {
        jp_command_of_trim(mode, x0, &c0);
    }
    for (int k = nx; k < nsim; k++) {
        x[k] = u_trim[ctl[k - nx]];
        hx[k] = 1e-5;
    }
    for (int k = nsim; k < n; k++) { /* the integral states, from 0 */
        x[k] = 0.0;
        hx[k] = 1e-5;
    }
    const double cmd[4] = {c0.roll, c0.pitch, c0.yaw_rate, c0.climb_rate};
    for (int k = 0; k < 4; k++)
        hu[k] = 1e-5;
    for (int k = 0; k < ny; k++)
        if (!jp_output_valid(outputs[k])) {
            memset(lin, 0, sizeof *lin);
            return JP_ENOTFOUND;
        }
    struct clctx c = {m, mode, u_trim, outputs, ny, fb, V};
    const int st = jp_linearise_fny(cl_fn, cl_scale, &c, n, 4, ny, x, cmd, hx, hu,
                                    (enum jp_stencil)stencil, lin);
    lin->n_engines = jp_model_layout(m)->n_engines; /* its inputs are the commands (ctl 0..3) */
    for (int k = 0; k < ny; k++)
        lin->yname[k] = outputs[k];
    return st;
}
