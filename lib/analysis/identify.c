/* Parameter identification from trims and flights; see identify.h.
 *
 * The residual of row i, column c is (prediction - measurement) / sigma_c:
 * for trims the prediction trims level flight at the row's pitch-down
 * attitude or airspeed with the candidate parameters (warm-started along
 * the rows); for a flight it is the candidate model flown through the
 * recorded commands or controls (output error); for equation error the
 * model's body accelerations at the recorded states.  This file makes the
 * predictions; identify_fit.c fits them and says what the fit is worth. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


#include "jetpack/identify.h"
#include "jetpack/params.h"
#include "jetpack/sim.h"
#include "jetpack/trim.h"

#include "identify_fit.h"

#define DEG (M_PI / 180.0)

static const char *const col_names[JP_FIT_NCOL] = {"eta_deg", "airspeed_mps", "throttle",
                                                  "pitch_down_deg"};
static const char *const ff_names[JP_FF_NCOL] = {"theta_deg", "q_radps", "u_mps", "w_mps",
                                                 "eta_deg", "altitude_m"};

const char *jp_fit_flight_column_name(int col)
{
    return col >= 0 && col < JP_FF_NCOL ? ff_names[col] : "?";
}

static const char *const ee_names[JP_EE_NEQ] = {"u_dot_mps2", "v_dot_mps2", "w_dot_mps2",
                                                 "p_dot_radps2", "q_dot_radps2", "r_dot_radps2"};

const char *jp_fit_ee_column_name(int col)
{
    return col >= 0 && col < JP_EE_NEQ ? ee_names[col] : "?";
}

const char *jp_fit_column_name(int col)
{
    return col >= 0 && col < JP_FIT_NCOL ? col_names[col] : "?";
}

/* the control commanding pitch (0) or climb (1) of the aircraft of m, and
 * whether it is an angle (its column in deg) */
static int axis_control(const struct jp_model *m, int climb, int *angle)
{
    int ctl[4];
    jp_model_axis_controls(m, ctl, NULL, 0);
    const int c = ctl[climb ? JP_AXIS_CLIMB : JP_AXIS_PITCH];
    if (angle)
        *angle = jp_model_layout(m)->control[c].is_angle;
    return c;
}

const char *jp_fit_column_label(const struct jp_model *m, int col, char *buf, size_t n)
{
    if (col == JP_FIT_ETA || col == JP_FIT_THROTTLE)
        return jp_model_control_column(m, axis_control(m, col == JP_FIT_THROTTLE, NULL), buf, n);
    snprintf(buf, n, "%s", jp_fit_column_name(col));
    return buf;
}

const char *jp_fit_flight_column_label(const struct jp_model *m, int col, char *buf, size_t n)
{
    if (col == JP_FF_ETA)
        return jp_model_control_column(m, axis_control(m, 0, NULL), buf, n);
    snprintf(buf, n, "%s", jp_fit_flight_column_name(col));
    return buf;
}

/* The model with the candidate parameters (bounded ones clamped), or NULL
 * with the reason (identify_fit.h). */
struct jp_model *jp_fit_candidate(const struct jp_params *base, const struct jp_fit_param *p,
                                  int np, const double *par, char *why, size_t nwhy)
{
    struct jp_params q = *base;
    char err[256];
    for (int k = 0; k < np; k++) {
        double v = par[k];
        if (p[k].bounded)
            v = fmin(fmax(v, p[k].lo), p[k].hi);
        if (jp_params_set(&q, p[k].name, v, err, sizeof err) != JP_OK) {
            snprintf(why, nwhy, "%s", err);
            return NULL;
        }
    }
    struct jp_model *m = jp_model_new(&q, err, sizeof err);
    if (!m) {
        snprintf(why, nwhy, "the candidate parameters are not valid: %s", err);
        return NULL;
    }
    /* the data's columns are the controls commanding pitch and climb */
    int ctl[4];
    if (!jp_model_axis_controls(m, ctl, err, sizeof err)) {
        snprintf(why, nwhy, "cannot identify this aircraft: %s", err);
        jp_model_free(m);
        return NULL;
    }
    return m;
}

/* the recorded commands, linearly interpolated */
struct flightctx {
    const struct jp_flight_data *f;
    double **pred;
    int k;
    int nu;          /* the aircraft's controls */
    int pitch;       /* the control commanding pitch, */
    int pangle;      /* an angle (its column in deg) */
};

/* where time t falls among the samples: index i and weight w of sample
 * i + 1, linear or (hold) sample i's value from its time, within rounding,
 * to the next */
static void sample_at(const struct jp_flight_data *f, double t, int *i, double *w)
{
    const double s = t / f->dt;
    int k = (int)floor(f->hold ? s + 1e-9 : s);
    if (k < 0)
        k = 0;
    if (k > f->n - 2)
        k = f->n - 2;
    *i = k;
    *w = f->hold ? (s + 1e-9 >= f->n - 1 ? 1.0 : 0.0) : fmin(fmax(s - k, 0.0), 1.0);
}

static void recorded_command(void *vctx, double t, struct jp_command *cmd)
{
    const struct jp_flight_data *f = ((const struct flightctx *)vctx)->f;
    int i;
    double w, v[4];
    sample_at(f, t, &i, &w);
    for (int a = 0; a < 4; a++)
        v[a] = f->cmd[a] ? (1.0 - w) * f->cmd[a][i] + w * f->cmd[a][i + 1] : 0.0;
    cmd->roll = v[0];
    cmd->pitch = v[1];
    cmd->yaw_rate = v[2];
    cmd->climb_rate = v[3];
}

/* the recorded controls, interpolated as the commands are */
static void recorded_controls(void *vctx, double t, double u[JP_NU])
{
    const struct flightctx *c = vctx;
    const struct jp_flight_data *f = c->f;
    int i;
    double w;
    sample_at(f, t, &i, &w);
    for (int a = 0; a < c->nu; a++)
        u[a] = (1.0 - w) * f->ctl[a][i] + w * f->ctl[a][i + 1];
}

static int sample(void *vctx, double t, const double *x, const double u[JP_NU],
                  const struct jp_command *cmd)
{
    (void)t;
    (void)cmd;
    struct flightctx *c = vctx;
    if (c->k >= c->f->n)
        return 1;
    const double v[JP_FF_NCOL] = {x[JP_THETA] * 180.0 / M_PI, x[JP_Q], x[JP_U], x[JP_W],
                                  c->pangle ? u[c->pitch] * 180.0 / M_PI : u[c->pitch],
                                  -x[JP_ZG]};
    for (int col = 0; col < JP_FF_NCOL; col++)
        if (c->pred[col])
            c->pred[col][c->k] = v[col];
    c->k++;
    return 0;
}

int jp_fit_simulate(const struct jp_params *base, const struct jp_fit_param *p, int np,
                    const double *par, const struct jp_flight_data *f, double **pred,
                    char *why, size_t nwhy)
{
    struct jp_model *m = jp_fit_candidate(base, p, np, par, why, nwhy);
    if (!m)
        return -1;
    /* the start: the trim at the first pitch command (attitude control), or
     * hover; open loop, the recorded initial state */
    struct jp_trim_result tr;
    const int nx = jp_model_nx(m), nu = jp_model_nu(m);
    if (f->mode == JP_CTL_NONE) {
        int have = f->x0 != NULL;
        for (int a = 0; a < nu; a++)
            have &= f->ctl[a] != NULL;
        if (!have) {
            snprintf(why, nwhy, "an open-loop replay needs the recorded controls and the "
                                "initial state");
            jp_model_free(m);
            return -1;
        }
        memset(&tr, 0, sizeof tr);
        memcpy(tr.x, f->x0, sizeof(double) * (size_t)nx);
        for (int a = 0; a < nu; a++)
            tr.u[a] = f->ctl[a][0];
    } else {
        const int cmode = f->mode == JP_CTL_STATEFB && f->statefb
                              ? jp_statefb_command_mode(f->statefb) : f->mode;
        const double theta = cmode == JP_CTL_ATTITUDE && f->cmd[1] ? f->cmd[1][0] : 0.0;
        if (jp_trim_level(m, JP_TRIM_LEVEL_PITCH, theta, NULL, NULL, &tr) != JP_TRIM_CONVERGED) {
            snprintf(why, nwhy, "no trim at the flight's start: %s", tr.reason);
            jp_model_free(m);
            return -1;
        }
    }
    struct jp_sim_config cfg;
    jp_sim_config_init(&cfg);
    cfg.mode = f->mode;
    cfg.statefb = f->mode == JP_CTL_STATEFB ? f->statefb : NULL;
    memcpy(cfg.u_trim, tr.u, sizeof cfg.u_trim);
    struct flightctx fc = {f, pred, 0, nu, 0, 0};
    fc.pitch = axis_control(m, 0, &fc.pangle);
    cfg.command = recorded_command;
    cfg.command_ctx = &fc;
    if (f->mode == JP_CTL_NONE) {
        cfg.controls = recorded_controls;
        cfg.controls_ctx = &fc;
    }
    cfg.duration = (f->n - 1) * f->dt;
    cfg.output_step = f->dt;
    cfg.output = sample;
    cfg.output_ctx = &fc;
    /* tight error control: the residuals then move smoothly with the
     * parameters, which the finite-difference Jacobian needs */
    cfg.eps_abs = cfg.eps_rel = 1e-10;
    double ff_theta[46], ff_u[46 * JP_NU];
    if (f->mode == JP_CTL_ATTITUDE
        && jp_sim_schedule(m, -35.0 * M_PI / 180.0, 10.0 * M_PI / 180.0, 46, ff_theta, ff_u) > 0) {
        /* the feed-forward scheduled on the pitch command, as jp-sim flies
         * (an aircraft that trims at no attitude: the start trim's, as there) */
        cfg.n_ff = 46;
        cfg.ff_theta = ff_theta;
        cfg.ff_u = ff_u;
    }
    struct jp_sim_result R;
    jp_sim_run(m, &cfg, tr.x, &R);
    jp_model_free(m);
    if (R.status != JP_SIM_DONE || fc.k != f->n) {
        snprintf(why, nwhy, "the model's flight with the candidate parameters stopped: %s%s",
                 R.reason, f->mode == JP_CTL_NONE
                               ? " (open loop an unstable aircraft diverges from small "
                                 "errors: fit a shorter record, or fly the commands through "
                                 "the controller)"
                               : "");
        return -1;
    }
    return 0;
}

int jp_fit_predict(const struct jp_params *base, const struct jp_fit_param *p, int np,
                   const double *par, const struct jp_trim_data *d, double **pred, char *why,
                   size_t nwhy)
{
    struct jp_model *m = jp_fit_candidate(base, p, np, par, why, nwhy);
    if (!m)
        return -1;
    const int by_speed = d->by == JP_FIT_BY_AIRSPEED;
    int pa, ca; /* the pitch and climb controls, angles or not */
    const int pc = axis_control(m, 0, &pa), cc = axis_control(m, 1, &ca);
    struct jp_trim_result r, last;
    int have = 0, general = 0; /* level trims, or 6-DOF ones where those leave a lateral residual */
    for (int i = 0; i < d->n; i++) {
        jp_trim_level(m, by_speed ? JP_TRIM_LEVEL_SPEED : JP_TRIM_LEVEL_PITCH,
                      by_speed ? d->op[i] : -d->op[i] * DEG, &general, have ? &last : NULL, &r);
        if (r.status != JP_TRIM_CONVERGED) {
            snprintf(why, nwhy, "row %d (%s %g %s) does not trim with the candidate "
                     "parameters: %s", i + 1, by_speed ? "airspeed" : "pitch-down", d->op[i],
                     by_speed ? "m/s" : "deg", r.reason);
            jp_model_free(m);
            return -1;
        }
        last = r;
        have = 1;
        struct jp_trim_extras e;
        jp_trim_extras(m, &r, &e);
        const double v[JP_FIT_NCOL] = {pa ? r.u[pc] / DEG : r.u[pc], e.airspeed,
                                       ca ? r.u[cc] / DEG : r.u[cc],
                                       -r.x[JP_THETA] / DEG};
        for (int c = 0; c < JP_FIT_NCOL; c++)
            if (pred[c])
                pred[c][i] = v[c];
    }
    jp_model_free(m);
    return 0;
}
