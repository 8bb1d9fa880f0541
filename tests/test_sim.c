/* Simulation: a trim held by the attitude controller, an open-loop
 * perturbation against the linear model, a pitch step against the
 * closed-loop eigenvalues, free fall, and a drop onto the gear. */
#include <complex.h>
#include <string.h>

#include <gsl/gsl_linalg.h>

#include "check.h"

#define DEG (M_PI / 180.0)

static void trim_at(const struct jp_model *m, double V, struct jp_trim_result *r)
{
    struct jp_opspec s;
    jp_opspec_init(&s, m, JP_TRIM_LEVEL_SPEED);
    s.speed = V;
    CHECK(jp_trim(m, &s, NULL, r) == JP_TRIM_CONVERGED, "trim at %g m/s: %s", V, r->reason);
}

/* the largest deviation from the trim, in units of each state's size */
struct hold {
    const struct jp_model *m;
    const double *x0;
    double worst;
};

static int hold_out(void *ctx, double t, const double *x, const double u[JP_NU],
                    const struct jp_command *cmd)
{
    (void)u;
    (void)cmd;
    struct hold *h = ctx;
    double xs[JP_MAX_NX], us[JP_MAX_NU];
    jp_linear_sizes(h->m, xs, us);
    double C[3][3];
    jp_dcm(h->x0[JP_PHI], h->x0[JP_THETA], h->x0[JP_PSI], C);
    for (int i = 0; i < JP_NX; i++) {
        double ref = h->x0[i];
        if (i >= JP_XG && i <= JP_ZG) /* the trim flies on: x0 + C^T V t */
            ref += t * (C[0][i - JP_XG] * h->x0[JP_U] + C[1][i - JP_XG] * h->x0[JP_V]
                        + C[2][i - JP_XG] * h->x0[JP_W]);
        h->worst = fmax(h->worst, fabs(x[i] - ref) / xs[i]);
    }
    return 0;
}

/* Flies a trim with the attitude controller holding its commands for
 * duration s; returns the largest deviation (state-size units) and the
 * result in *R. */
static double fly_trim(const struct jp_model *m, const struct jp_trim_result *r, double duration,
                       struct jp_sim_result *R)
{
    struct jp_sim_config c;
    jp_sim_config_init(&c);
    c.mode = JP_CTL_ATTITUDE;
    memcpy(c.u_trim, r->u, sizeof c.u_trim);
    jp_command_of_trim(c.mode, r->x, &c.cmd0);
    c.duration = duration;
    struct hold h = {m, r->x, 0.0};
    c.output = hold_out;
    c.output_ctx = &h;
    CHECK(jp_sim_run(m, &c, r->x, R) == JP_SIM_DONE, "%s", R->reason);
    return h.worst;
}

static void trim_hold(void)
{
    struct jp_model *m = check_model("p11");
    for (double V = 0.0; V <= 20.0; V += 10.0) {
        struct jp_trim_result r;
        trim_at(m, V, &r);
        struct jp_sim_result R;
        const double worst = fly_trim(m, &r, 10.0, &R);
        CHECK(worst <= 1e-6, "V %g m/s: the trim drifts by %.3g of a state's size", V, worst);
        printf("trim hold at %g m/s for 10 s: largest deviation %.3g (state-size units), %ld steps\n",
               V, worst, R.steps);
    }
    jp_model_free(m);
}

/* open loop: a small perturbation follows exp(A t) over 1 s */
static void open_loop_linear(void)
{
    struct jp_model *m = check_model("p11");
    struct jp_trim_result r;
    trim_at(m, 10.0, &r);
    struct jp_linear L;
    jp_linearise(m, r.x, r.u, JP_STENCIL_4, NULL, 0, &L);
    double dx0[JP_NX] = {0};
    dx0[JP_U] = 0.05;
    dx0[JP_W] = -0.03;
    dx0[JP_Q] = 0.01;
    dx0[JP_P] = -0.005;
    dx0[JP_V] = 0.02;
    double x0[JP_NX];
    for (int i = 0; i < JP_NX; i++)
        x0[i] = r.x[i] + dx0[i];
    struct jp_sim_config c;
    jp_sim_config_init(&c);
    c.mode = JP_CTL_NONE;
    memcpy(c.u_trim, r.u, sizeof c.u_trim);
    c.duration = 1.0;
    c.eps_abs = c.eps_rel = 1e-10;
    struct jp_sim_result R;
    CHECK(jp_sim_run(m, &c, x0, &R) == JP_SIM_DONE, "%s", R.reason);
    /* the linear prediction: exp(A) dx0 over the 13 states, GSL's expm */
    gsl_matrix *A = gsl_matrix_alloc(JP_NX, JP_NX), *E = gsl_matrix_alloc(JP_NX, JP_NX);
    for (int i = 0; i < JP_NX; i++)
        for (int j = 0; j < JP_NX; j++)
            gsl_matrix_set(A, i, j, L.A[i][j]);
    CHECK(gsl_linalg_exponential_ss(A, E, GSL_PREC_DOUBLE) == 0, "expm");
    double xs[JP_MAX_NX], us[JP_MAX_NU];
    jp_linear_sizes(m, xs, us);
    /* the trim itself moves on: compare deviations from the trim at t = 1 */
    double C[3][3];
    jp_dcm(r.x[JP_PHI], r.x[JP_THETA], r.x[JP_PSI], C);
    double num = 0.0, den = 0.0;
    static const int dyn[] = {JP_U, JP_V, JP_W, JP_P, JP_Q, JP_R, JP_PHI, JP_THETA, JP_PE};
    for (int k = 0; k < 9; k++) {
        const int i = dyn[k];
        double lin = 0.0;
        for (int j = 0; j < JP_NX; j++)
            lin += gsl_matrix_get(E, i, j) * dx0[j];
        const double nl = R.x[i] - r.x[i];
        num += (nl - lin) * (nl - lin) / (xs[i] * xs[i]);
        den += lin * lin / (xs[i] * xs[i]);
    }
    const double rel = sqrt(num / den);
    CHECK(rel <= 0.01, "open loop after 1 s: nonlinear and linear differ by %.3g", rel);
    printf("open loop, 1 s: nonlinear vs exp(A t): %.3g relative\n", rel);
    gsl_matrix_free(A);
    gsl_matrix_free(E);
    jp_model_free(m);
}

struct track {
    double target, err_after, t_after;
};

static int track_out(void *ctx, double t, const double *x, const double u[JP_NU],
                     const struct jp_command *cmd)
{
    (void)u;
    (void)cmd;
    struct track *k = ctx;
    if (t >= k->t_after)
        k->err_after = fmax(k->err_after, fabs(x[JP_THETA] - k->target));
    return 0;
}

/* A 10 deg pitch step (nose down) from a level trim with the attitude controller settles
 * within 0.5 deg by the time the closed-loop eigenvalues and eigenvectors
 * predict: the envelope sum |r_i| exp(Re lambda_i t) of the modal
 * expansion of theta about the final trim drops below 0.5 deg. */
static void pitch_step(double theta_i_deg)
{
    struct jp_model *m = check_model("p11");
    const double theta_f = (theta_i_deg - 10.0) * DEG;
    struct jp_opspec s;
    jp_opspec_init(&s, m, JP_TRIM_LEVEL_PITCH);
    struct jp_trim_result hover, fin;
    s.theta = theta_i_deg * DEG;
    jp_trim(m, &s, NULL, &hover);
    s.theta = theta_f;
    CHECK(jp_trim(m, &s, NULL, &fin) == JP_TRIM_CONVERGED, "final trim");
    /* closed loop about the final trim */
    struct jp_linear L;
    CHECK(jp_linearise_closed_loop(m, JP_CTL_ATTITUDE, fin.x, fin.u, &L) == 0, "closed loop");
    static const int idx[] = {JP_U, JP_V, JP_W, JP_P, JP_Q, JP_R, JP_PHI, JP_THETA, JP_PE};
    const int n = 9;
    double A[81], wr[9], wi[9], VR[81], VL[81];
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++)
            A[i * n + j] = L.A[idx[i]][idx[j]];
    CHECK(jp_eig(n, A, wr, wi, VR, VL) == 0, "eig");
    double dx0[9];
    for (int i = 0; i < n; i++)
        dx0[i] = hover.x[idx[i]] - fin.x[idx[i]];
    /* residues of theta (position 7) */
    double complex res[9];
    double stable = 1;
    for (int j = 0; j < n; j++) {
        const int pair = wi[j] != 0.0, jr = wi[j] < 0.0 ? j - 1 : j;
        const double sg = wi[j] < 0.0 ? -1.0 : 1.0;
        double complex uHv = 0.0, uHx = 0.0;
        for (int k = 0; k < n; k++) {
            const double complex vk = VR[k * n + jr] + (pair ? I * sg * VR[k * n + jr + 1] : 0.0);
            const double complex uk = VL[k * n + jr] + (pair ? I * sg * VL[k * n + jr + 1] : 0.0);
            uHv += conj(uk) * vk;
            uHx += conj(uk) * dx0[k];
        }
        const double complex vth = VR[7 * n + jr] + (pair ? I * sg * VR[7 * n + jr + 1] : 0.0);
        res[j] = vth * uHx / uHv;
        stable = stable && wr[j] < 0.0;
    }
    CHECK(stable, "closed loop at -10 deg stable");
    double ts = 0.0;
    for (double t = 60.0; t >= 0.0; t -= 0.01) {
        double env = 0.0;
        for (int j = 0; j < n; j++)
            env += cabs(res[j]) * exp(wr[j] * t);
        if (env > 0.5 * DEG) {
            ts = t + 0.01;
            break;
        }
    }
    struct jp_sim_config c;
    jp_sim_config_init(&c);
    c.mode = JP_CTL_ATTITUDE;
    memcpy(c.u_trim, hover.u, sizeof c.u_trim);
    c.cmd0.pitch = theta_f;
    double th[46], uu[46 * JP_NU];
    jp_sim_schedule(m, -35.0 * DEG, 10.0 * DEG, 46, th, uu);
    c.n_ff = 46;
    c.ff_theta = th;
    c.ff_u = uu;
    c.duration = ts + 10.0;
    struct track k = {theta_f, 0.0, ts};
    c.output = track_out;
    c.output_ctx = &k;
    struct jp_sim_result R;
    CHECK(jp_sim_run(m, &c, hover.x, &R) == JP_SIM_DONE, "%s", R.reason);
    CHECK(k.err_after <= 0.5 * DEG, "after the predicted %.2f s the pitch error is still %.3f deg",
          ts, k.err_after / DEG);
    printf("10 deg pitch step from %g deg: predicted settling (0.5 deg) %.2f s; largest error "
           "after it %.3f deg\n", theta_i_deg, ts, k.err_after / DEG);
    jp_model_free(m);
}

/* no power, no vanes, no body drag, no gyro: only the ducts' windmill
 * drag in descent (Pd = 0: Td = 2 k V1^2 for V1 < 0, doc/model.md 4) */
static struct jp_model *inert(void)
{
    struct jp_params p = check_params("p11");
    for (int k = 0; k < JP_NVANE; k++)
        p.vane[k].area = 0.0;
    p.body_cda[0] = p.body_cda[1] = p.body_cda[2] = 0.0;
    p.gyro_inertia = 0.0;
    char err[256];
    struct jp_model *m = jp_model_new(&p, err, sizeof err);
    CHECK(m != NULL, "%s", err);
    return m;
}

static void free_fall(void)
{
    struct jp_model *m = inert();
    double x0[JP_NX] = {0};
    x0[JP_ZG] = -100.0;
    struct jp_sim_config c;
    jp_sim_config_init(&c);
    c.duration = 3.0;
    c.eps_abs = c.eps_rel = 1e-11;
    struct jp_sim_result R;
    CHECK(jp_sim_run(m, &c, x0, &R) == JP_SIM_DONE, "%s", R.reason);
    /* the fall against the two ducts' windmill drag 2 k w^2 each, k = rho Ar eps:
     * w_dot = g - cw w^2, cw = 4 k / m, so w = sqrt(g/cw) tanh(sqrt(g cw) t) and
     * zg - zg0 = ln(cosh(sqrt(g cw) t)) / cw */
    const struct jp_params *p = jp_model_params(m);
    const double g = p->gravity, t = R.t_end;
    const double k = p->density * M_PI * p->rotor_diameter * p->rotor_diameter / 4.0
        * p->expansion_ratio;
    const double cw = 4.0 * k / p->mass, s = sqrt(g * cw);
    CHECK_REL(R.x[JP_W], sqrt(g / cw) * tanh(s * t), 1e-8, "fall w = sqrt(g/c) tanh(sqrt(g c) t)");
    CHECK_REL(R.x[JP_ZG] - x0[JP_ZG], log(cosh(s * t)) / cw, 1e-8,
              "fall zg = ln cosh(sqrt(g c) t) / c");
    CHECK(R.x[JP_W] < 0.9 * g * t, "the drag is felt: w %g against g t %g", R.x[JP_W], g * t);
    CHECK_ABS(R.x[JP_U], 0.0, 1e-12, "no horizontal motion");
    jp_model_free(m);
}

struct rest {
    const struct jp_model *m;
    double t_from, x_from[JP_NX];
    int have;
};

static int rest_out(void *ctx, double t, const double *x, const double u[JP_NU],
                    const struct jp_command *cmd)
{
    (void)u;
    (void)cmd;
    struct rest *r = ctx;
    if (!r->have && t >= r->t_from) {
        memcpy(r->x_from, x, sizeof r->x_from);
        r->have = 1;
    }
    return 0;
}

static void drop_on_gear(void)
{
    struct jp_model *m = inert();
    const struct jp_params *p = jp_model_params(m);
    double x0[JP_NX] = {0};
    x0[JP_ZG] = p->ground - 1.05 - 0.3; /* the legs 0.3 m above the ground */
    struct jp_sim_config c;
    jp_sim_config_init(&c);
    c.duration = 20.0;
    struct rest r = {m, 15.0, {0}, 0};
    c.output = rest_out;
    c.output_ctx = &r;
    struct jp_sim_result R;
    CHECK(jp_sim_run(m, &c, x0, &R) == JP_SIM_DONE, "%s", R.reason);
    /* at rest: no motion, the legs carry the weight, nothing drifts */
    for (int i = JP_U; i <= JP_R; i++)
        CHECK(fabs(R.x[i]) < 1e-6, "%s = %g at rest", jp_state_name(i), R.x[i]);
    struct jp_breakdown b;
    double xd[JP_NX], u[JP_NU] = {0};
    jp_f(m, R.x, u, xd, &b);
    double C[3][3], up = 0.0;
    jp_dcm(R.x[JP_PHI], R.x[JP_THETA], R.x[JP_PSI], C);
    for (int i = 0; i < b.n_gear; i++)
        up -= C[0][2] * b.gear[i].F[0] + C[1][2] * b.gear[i].F[1] + C[2][2] * b.gear[i].F[2];
    CHECK_REL(up, p->mass * p->gravity, 1e-6, "the gear carries the weight");
    /* each loaded leg at its static deflection: N = K depth */
    for (int i = 0; i < 3; i++) {
        const double *l = p->gear_point[i];
        const double depth = R.x[JP_ZG] + C[0][2] * l[0] + C[1][2] * l[1] + C[2][2] * l[2];
        const double N = -(C[0][2] * b.gear[i].F[0] + C[1][2] * b.gear[i].F[1]
                           + C[2][2] * b.gear[i].F[2]);
        CHECK_REL(N, p->gear_stiffness * depth, 1e-6, "leg force K x depth");
    }
    for (int i = JP_XG; i <= JP_ZG; i++)
        CHECK(fabs(R.x[i] - r.x_from[i]) < 1e-6, "%s drifts by %g m in 5 s", jp_state_name(i),
              R.x[i] - r.x_from[i]);
    printf("drop onto the gear: at rest after 20 s, pitch %.4f deg, %ld steps\n",
           R.x[JP_THETA] / DEG, R.steps);
    jp_model_free(m);
}

/* With a vane actuator lag the simulated state has the three vane
 * positions: the trim still holds, the closed loop has 16 states, and a
 * pitch step reaches the vanes later than without the lag. */
static void actuator_lag(void)
{
    struct jp_params p = check_params("p11");
    p.ctl_actuator_tau = 0.05;
    struct jp_model *m = jp_model_new(&p, NULL, 0);
    CHECK(jp_sim_nstates(m) == JP_NX + 3, "16 states with a lag");
    struct jp_trim_result r;
    trim_at(m, 10.0, &r);
    struct jp_linear L;
    CHECK(jp_linearise_closed_loop(m, JP_CTL_ATTITUDE, r.x, r.u, &L) == 0 && L.nx == JP_NX + 3,
          "closed loop over 16 states");
    /* d(vane)/d(vane state) = -1/tau */
    CHECK_REL(L.A[JP_NX + 1][JP_NX + 1], -1.0 / 0.05, 1e-6, "actuator pole");
    struct jp_sim_result R;
    const double worst = fly_trim(m, &r, 5.0, &R);
    CHECK(worst <= 1e-6, "trim with the lag drifts by %.3g", worst);
    CHECK_REL(R.x[JP_NX + 1], r.u[JP_ETA], 1e-6, "the pitch vane state stays at its trim");
    jp_model_free(m);
}

/* The feed-forward schedule: the end values beyond its ends, each knot's
 * own controls at the knot, and the straight line between two knots
 * (uneven spacing, so a wrong interval gives a wrong value) */
static void feedforward_schedule(void)
{
    const double th[5] = {-0.5, -0.3, -0.25, 0.0, 0.4};
    double uu[5 * JP_NU];
    for (int k = 0; k < 5; k++)
        for (int i = 0; i < JP_NU; i++)
            uu[k * JP_NU + i] = (k + 1) * (i + 1) + 0.1 * k * k;
    struct jp_sim_config c;
    jp_sim_config_init(&c);
    c.mode = JP_CTL_ATTITUDE;
    c.n_ff = 5;
    c.ff_theta = th;
    c.ff_u = uu;
    double u[JP_NU];
    for (int k = 0; k < 5; k++) {
        jp_sim_feedforward(&c, th[k], u);
        for (int i = 0; i < JP_NU; i++)
            CHECK(u[i] == uu[k * JP_NU + i], "knot %d control %d: %.17g, expected %.17g", k, i,
                  u[i], uu[k * JP_NU + i]);
    }
    const double beyond[2] = {-2.0, 1.0};
    for (int e = 0; e < 2; e++) {
        jp_sim_feedforward(&c, beyond[e], u);
        for (int i = 0; i < JP_NU; i++)
            CHECK(u[i] == uu[(e ? 4 : 0) * JP_NU + i], "beyond the schedule at %g: control %d %g",
                  beyond[e], i, u[i]);
    }
    for (int k = 0; k < 4; k++)
        for (int q = 1; q < 4; q++) {
            const double f = q / 4.0, t = th[k] + f * (th[k + 1] - th[k]);
            jp_sim_feedforward(&c, t, u);
            for (int i = 0; i < JP_NU; i++) {
                const double want = uu[k * JP_NU + i] + f * (uu[(k + 1) * JP_NU + i]
                                                             - uu[k * JP_NU + i]);
                CHECK(fabs(u[i] - want) <= 1e-12 * fabs(want), "between knots %d and %d at %g: "
                      "control %d %.17g, expected %.17g", k, k + 1, t, i, u[i], want);
            }
        }
    /* another mode, or no schedule: the trim's controls */
    c.mode = JP_CTL_RATE;
    for (int i = 0; i < JP_NU; i++)
        c.u_trim[i] = -1.0 - i;
    jp_sim_feedforward(&c, 0.1, u);
    for (int i = 0; i < JP_NU; i++)
        CHECK(u[i] == c.u_trim[i], "rate mode: control %d %g, expected the trim's", i, u[i]);
}

/* output_f: each sample's derivatives and breakdown are f's at the
 * sample's state and controls (recomputed here, bit for bit), with the
 * wind the run applied; its non-zero return stops the run */
struct fcheck {
    const struct jp_model *m;
    double wind[3];
    int n, bad, stop_at;
};

static void steady_wind(void *ctx, double t, double w[3])
{
    (void)t;
    const struct fcheck *f = ctx;
    memcpy(w, f->wind, sizeof f->wind);
}

static int f_out(void *ctx, double t, const double *x, const double u[JP_NU],
                 const struct jp_command *cmd, const double *xd, const struct jp_breakdown *b)
{
    (void)t;
    (void)cmd;
    struct fcheck *f = ctx;
    double want[JP_MAX_NX];
    struct jp_breakdown wb;
    jp_f_wind(f->m, x, u, f->wind, want, &wb);
    const int nx = jp_model_nx(f->m);
    f->bad += memcmp(want, xd, sizeof(double) * (size_t)nx) != 0
        || memcmp(wb.total.F, b->total.F, sizeof wb.total.F) != 0
        || wb.duct[0].flow.Td != b->duct[0].flow.Td || wb.airspeed != b->airspeed;
    return ++f->n == f->stop_at;
}

static void output_with_f(void)
{
    struct jp_model *m = check_model("p11");
    double x0[JP_NX], u0[JP_NU];
    CHECK(jp_hover_point(m, 5.0, x0, u0) == JP_OK, "hover point");
    struct fcheck f = {m, {1.0, -0.5, 0.2}, 0, 0, 0};
    struct jp_sim_config c;
    jp_sim_config_init(&c);
    c.mode = JP_CTL_ATTITUDE;
    memcpy(c.u_trim, u0, sizeof c.u_trim);
    c.duration = 2.0;
    c.output_step = 0.05;
    c.wind = steady_wind;
    c.wind_ctx = &f;
    c.output_f = f_out;
    c.output_ctx = &f;
    struct jp_sim_result R;
    CHECK(jp_sim_run(m, &c, x0, &R) == JP_SIM_DONE, "%s", R.reason);
    CHECK(f.n == 41 && f.bad == 0, "output_f: %d samples (expected 41), %d not f's", f.n, f.bad);
    /* the samples take the integrator's own evaluation at their (t, y),
     * its step's last, and evaluate f themselves only where it has none:
     * at t = 0; the run is the same without them */
    {
        struct jp_sim_config c0 = c;
        c0.output_f = NULL;
        struct jp_sim_result R0;
        CHECK(jp_sim_run(m, &c0, x0, &R0) == JP_SIM_DONE, "%s", R0.reason);
        CHECK(R.fevals == R0.fevals + 1 && R.steps == R0.steps
                  && !memcmp(R.x, R0.x, sizeof(double) * (size_t)R.nx),
              "with samples: %ld evaluations and %ld steps, without: %ld and %ld (expected one "
              "evaluation more, the first sample's, and the same run)", R.fevals, R.steps,
              R0.fevals, R0.steps);
    }
    f.n = f.bad = 0;
    f.stop_at = 5;
    jp_sim_run(m, &c, x0, &R);
    CHECK(f.n == 5 && strstr(R.reason, "stopped by the output"), "output_f stops the run: %d "
          "samples, '%s'", f.n, R.reason);
    jp_model_free(m);
}

/* The simulation's derivatives (jp_sim_derivs: its controller and f share
 * the attitude's sines and cosines, computed once) are the public
 * controller and f composed, bit for bit: both control modes, the jetpack
 * and the quad, states with angles of zero, of negative zero and of any
 * size, with and without the breakdown. */
static void derivs_compose(void)
{
    static const char *const aircraft[2] = {"p11", "quad"};
    int bad = 0, n = 0;
    for (int a = 0; a < 2; a++) {
        struct jp_params p = check_params(aircraft[a]);
        struct jp_model *m = jp_model_new(&p, NULL, 0);
        CHECK(m != NULL, "%s", aircraft[a]);
        if (!m)
            continue;
        const int nx = jp_model_nx(m), nu = jp_model_nu(m);
        double x0[JP_MAX_NX], u0[JP_MAX_NU];
        jp_hover_point(m, 10.0, x0, u0);
        unsigned long long r = 88172645463325252ULL;
        for (int k = 0; k < 400; k++) {
            double x[JP_MAX_NX];
            memcpy(x, x0, sizeof x);
            for (int i = 0; i < JP_NRIGID; i++)
                x[i] += (i >= JP_PHI && i <= JP_PSI ? 1.5 : 4.0) * check_rand(&r, -0.5, 0.5);
            if (k % 4 == 0) /* zero angles exactly: f's shortcut */
                x[JP_PHI] = x[JP_PSI] = 0.0;
            if (k % 8 == 1)
                x[JP_PHI] = x[JP_THETA] = x[JP_PSI] = -0.0;
            const struct jp_command cmd = {0.01 * (k % 5), -0.02 * (k % 3), 0.1, 0.5 - 0.1 * (k % 7)};
            for (int mode = JP_CTL_NONE; mode <= JP_CTL_ATTITUDE; mode++) {
                struct jp_breakdown b1, b2;
                double d1[JP_SIM_MAXN], d2[JP_MAX_NX], u1[JP_MAX_NU], u2[JP_MAX_NU];
                memset(&b1, 0, sizeof b1);
                memset(&b2, 0, sizeof b2);
                const int with_b = k % 2;
                const int s1 = jp_sim_derivs(m, mode, x, &cmd, u0, NULL, d1, u1, with_b ? &b1 : NULL);
                jp_control(m, mode, x, &cmd, u0, u2);
                const int s2 = jp_f_wind(m, x, u2, p.wind, d2, with_b ? &b2 : NULL);
                bad += s1 != s2 || memcmp(d1, d2, sizeof(double) * (size_t)nx) != 0
                    || memcmp(u1, u2, sizeof(double) * (size_t)nu) != 0
                    || (with_b && memcmp(&b1.total, &b2.total, sizeof b1.total) != 0);
                n++;
            }
            /* and the climb rate the controller holds: jp_climb_rate's */
            const double c1 = jp_climb_rate(x);
            const double sf = sin(x[JP_PHI]), cf = cos(x[JP_PHI]);
            const double st = sin(x[JP_THETA]), ct = cos(x[JP_THETA]);
            const double c2 = -(-st * x[JP_U] + sf * ct * x[JP_V] + cf * ct * x[JP_W]);
            bad += memcmp(&c1, &c2, sizeof c1) != 0;
        }
        jp_model_free(m);
    }
    CHECK(bad == 0, "jp_sim_derivs differs from jp_control and jp_f_wind composed in %d of %d cases",
          bad, n);
}

/* a duration or output step the run cannot count is refused with a
 * status and a reason, never cast to the sample count (UBSan reported
 * 1e20 s through the API; NaN and inf ran) */
static void bad_duration(void)
{
    struct jp_model *m = check_model("p11");
    struct jp_trim_result r;
    trim_at(m, 10.0, &r);
    static const double durations[] = {1e20, INFINITY, NAN, -1.0, 1e11};
    static const double steps[] = {0.01, 0.01, 0.01, 0.01, 1e-3};
    for (int k = 0; k < 5; k++) {
        struct jp_sim_config c;
        jp_sim_config_init(&c);
        c.mode = JP_CTL_NONE;
        memcpy(c.u_trim, r.u, sizeof c.u_trim);
        c.duration = durations[k];
        c.output_step = steps[k];
        struct jp_sim_result R;
        CHECK(jp_sim_run(m, &c, r.x, &R) == JP_SIM_INVALID && strstr(R.reason, "the duration")
                  && R.t_end == 0.0,
              "duration %g s, step %g s: status %d, %s", durations[k], steps[k], R.status,
              R.reason);
    }
    struct jp_sim_config c;
    jp_sim_config_init(&c);
    c.mode = JP_CTL_NONE;
    memcpy(c.u_trim, r.u, sizeof c.u_trim);
    c.output_step = NAN;
    struct jp_sim_result R;
    CHECK(jp_sim_run(m, &c, r.x, &R) == JP_SIM_INVALID && strstr(R.reason, "output step"),
          "output step NaN: status %d, %s", R.status, R.reason);
    /* a duration of 0 is the initial sample alone */
    c.output_step = 0.01;
    c.duration = 0.0;
    CHECK(jp_sim_run(m, &c, r.x, &R) == JP_SIM_DONE && R.t_end == 0.0, "duration 0: %s",
          R.reason);
    jp_model_free(m);
}

int main(void)
{
    gsl_set_error_handler_off();
    trim_hold();
    open_loop_linear();
    bad_duration();
    /* from forward-flight trims; from hover the step crosses the strongly
     * nonlinear region near zero airspeed (Mu falls from 0.46 to 0.07
     * rad/(m s) by 10 m/s) and the linear prediction is optimistic */
    pitch_step(-5.0);
    pitch_step(-10.0);
    pitch_step(-15.0);
    free_fall();
    drop_on_gear();
    actuator_lag();
    feedforward_schedule();
    output_with_f();
    derivs_compose();
    return check_done("test_sim");
}
