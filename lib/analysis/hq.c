/* Handling-quality metrics; see hq.h. */
#include <gsl/gsl_blas.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <math.h>
#include <string.h>

#include <gsl/gsl_linalg.h>

#include "jetpack/control.h"
#include "jetpack/freq.h"
#include "jetpack/hq.h"
#include "jetpack/linear.h"
#include "jetpack/model.h"
#include "jetpack/modes.h"

/* the first frequency, interpolated in log w, where f (sampled on w)
 * crosses the level going down; from index k0 up; NaN if none */
static double crossing_down(const double *w, const double *f, int n, int k0, double level)
{
    for (int k = k0; k + 1 < n; k++)
        if (f[k] >= level && f[k + 1] < level) {
            const double a = (f[k] - level) / (f[k] - f[k + 1]);
            return exp(log(w[k]) + a * (log(w[k + 1]) - log(w[k])));
        }
    return NAN;
}

/* f at frequency x, interpolated in log w; NaN outside the grid */
static double at(const double *w, const double *f, int n, double x)
{
    if (!(x >= w[0] && x <= w[n - 1]))
        return NAN;
    int k = 0;
    while (k + 2 < n && w[k + 1] < x)
        k++;
    const double a = (log(x) - log(w[k])) / (log(w[k + 1]) - log(w[k]));
    return f[k] + a * (f[k + 1] - f[k]);
}

int jp_hq_bandwidth(const double *w, const double *mag_db, const double *phase_deg, int n,
                    int response_type, struct jp_hq_bandwidth *r)
{
    r->w180 = r->w_bw_phase = r->w_bw_gain = r->w_bw = r->tau_p = NAN;
    if (n < 2)
        return -1;
    r->w_bw_phase = crossing_down(w, phase_deg, n, 0, -135.0);
    r->w180 = crossing_down(w, phase_deg, n, 0, -180.0);
    if (isfinite(r->w180)) {
        /* the gain 6 dB above the gain at w180: the last downward crossing
         * below w180 */
        const double level = at(w, mag_db, n, r->w180) + 6.0;
        for (int k = 0; k + 1 < n && w[k] < r->w180; k++)
            if (mag_db[k] >= level && mag_db[k + 1] < level) {
                const double a = (mag_db[k] - level) / (mag_db[k] - mag_db[k + 1]);
                r->w_bw_gain = exp(log(w[k]) + a * (log(w[k + 1]) - log(w[k])));
            }
        const double p2 = at(w, phase_deg, n, 2.0 * r->w180);
        if (isfinite(p2))
            r->tau_p = -(p2 + 180.0) / (180.0 / M_PI * 2.0 * r->w180);
    }
    if (response_type == JP_HQ_ATTITUDE_COMMAND)
        r->w_bw = r->w_bw_phase;
    else
        r->w_bw = isfinite(r->w_bw_gain) && r->w_bw_gain < r->w_bw_phase ? r->w_bw_gain
                                                                         : r->w_bw_phase;
    return isfinite(r->w_bw_phase) ? 0 : -1;
}

struct heavectx {
    const double *t, *y;
    int n;
};

/* the first-order lag with delay stepped at t = 0 */
static double lag_step(double K, double T, double tau, double t)
{
    return t <= tau ? 0.0 : K * (1.0 - exp(-(t - tau) / T));
}

static int heave_res(const gsl_vector *p, void *params, gsl_vector *f)
{
    const struct heavectx *c = params;
    const double K = gsl_vector_get(p, 0), T = gsl_vector_get(p, 1), tau = gsl_vector_get(p, 2);
    if (!(T > 0.0))
        return GSL_EDOM;
    for (int k = 0; k < c->n; k++)
        gsl_vector_set(f, (size_t)k, lag_step(K, T, tau, c->t[k]) - c->y[k]);
    return GSL_SUCCESS;
}

/* its Jacobian, analytic: d/dK, d/dT, d/dtau (zero before the delay) */
static int heave_jac(const gsl_vector *p, void *params, gsl_matrix *J)
{
    const struct heavectx *c = params;
    const double K = gsl_vector_get(p, 0), T = gsl_vector_get(p, 1), tau = gsl_vector_get(p, 2);
    if (!(T > 0.0))
        return GSL_EDOM;
    for (int k = 0; k < c->n; k++) {
        const double s = c->t[k] - tau;
        const double e = s > 0.0 ? exp(-s / T) : 1.0;
        gsl_matrix_set(J, (size_t)k, 0, s > 0.0 ? 1.0 - e : 0.0);
        gsl_matrix_set(J, (size_t)k, 1, s > 0.0 ? -K * e * s / (T * T) : 0.0);
        gsl_matrix_set(J, (size_t)k, 2, s > 0.0 ? -K * e / T : 0.0);
    }
    return GSL_SUCCESS;
}

int jp_hq_heave_fit(const double *t, const double *y, int n, struct jp_hq_heave *r)
{
    memset(r, 0, sizeof *r);
    r->K = r->T = r->tau = r->rms = r->r2 = NAN;
    if (n < 4)
        return -1;
    /* the start: the final value, the 63 % time, no delay */
    const double K0 = y[n - 1];
    if (!(fabs(K0) > 0.0))
        return -1;
    double T0 = t[n - 1] / 3.0, tau0 = 0.0;
    for (int k = 0; k < n; k++)
        if (fabs(y[k]) >= 0.632 * fabs(K0)) {
            T0 = fmax(t[k], 1e-3);
            break;
        }
    for (int k = 0; k < n; k++)
        if (fabs(y[k]) > 0.05 * fabs(K0)) {
            tau0 = fmax(0.0, t[k] - 0.05 * T0);
            break;
        }
    struct heavectx c = {t, y, n};
    gsl_multifit_nlinear_parameters fp = gsl_multifit_nlinear_default_parameters();
    fp.trs = gsl_multifit_nlinear_trs_lm;
    gsl_multifit_nlinear_workspace *ws =
        gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &fp, (size_t)n, 3);
    gsl_multifit_nlinear_fdf fdf = {heave_res, heave_jac, NULL, (size_t)n, 3, &c, 0, 0, 0};
    double p0[3] = {K0, T0, tau0};
    gsl_vector_view x = gsl_vector_view_array(p0, 3);
    int info = 0, st = gsl_multifit_nlinear_init(&x.vector, &fdf, ws);
    if (st == GSL_SUCCESS)
        st = gsl_multifit_nlinear_driver(500, 1e-14, 1e-14, 1e-15, NULL, NULL, &info, ws);
    int rc = -1;
    if (st == GSL_SUCCESS) {
        const gsl_vector *p = gsl_multifit_nlinear_position(ws);
        r->K = gsl_vector_get(p, 0);
        r->T = gsl_vector_get(p, 1);
        r->tau = gsl_vector_get(p, 2);
        r->iterations = (int)gsl_multifit_nlinear_niter(ws);
        double ss = 0, mean = 0, st2 = 0;
        for (int k = 0; k < n; k++)
            mean += y[k] / n;
        for (int k = 0; k < n; k++) {
            const double e = lag_step(r->K, r->T, r->tau, t[k]) - y[k];
            ss += e * e;
            st2 += (y[k] - mean) * (y[k] - mean);
        }
        r->rms = sqrt(ss / n);
        r->r2 = st2 > 0 ? 1.0 - ss / st2 : NAN;
        rc = 0;
    }
    gsl_multifit_nlinear_free(ws);
    return rc;
}

/* the step response of c x + d u to input `in` of the closed loop over n
 * samples of dt: exact (zero-order hold, the matrix exponential of the
 * augmented system), y[0] = 0 before the step */
static int step_response(const struct jp_linear *L, int in, const double *c, double d, double dt,
                         int n, double *t, double *y)
{
    const int nx = L->nx;
    gsl_matrix *M = gsl_matrix_calloc((size_t)nx + 1, (size_t)nx + 1);
    gsl_matrix *E = gsl_matrix_alloc((size_t)nx + 1, (size_t)nx + 1);
    for (int i = 0; i < nx; i++) {
        for (int j = 0; j < nx; j++)
            gsl_matrix_set(M, (size_t)i, (size_t)j, L->A[i][j] * dt);
        gsl_matrix_set(M, (size_t)i, (size_t)nx, L->B[i][in] * dt);
    }
    const int st = gsl_linalg_exponential_ss(M, E, GSL_PREC_DOUBLE);
    /* Phi and Gamma as plain arrays for the loop */
    double Phi[JP_LIN_MAXN * JP_LIN_MAXN], Gam[JP_LIN_MAXN];
    for (int i = 0; i < nx; i++) {
        for (int j = 0; j < nx; j++)
            Phi[i * nx + j] = gsl_matrix_get(E, (size_t)i, (size_t)j);
        Gam[i] = gsl_matrix_get(E, (size_t)i, (size_t)nx);
    }
    double x[JP_LIN_MAXN] = {0}, xn[JP_LIN_MAXN];
    for (int k = 0; k < n && st == GSL_SUCCESS; k++) {
        t[k] = k * dt;
        double v = k ? d : 0.0;
        for (int i = 0; i < nx; i++)
            v += c[i] * x[i];
        y[k] = v;
        for (int i = 0; i < nx; i++) {
            double s = Gam[i];
            const double *row = Phi + i * nx;
            for (int j = 0; j < nx; j++)
                s += row[j] * x[j];
            xn[i] = s;
        }
        memcpy(x, xn, sizeof(double) * (size_t)nx);
    }
    gsl_matrix_free(M);
    gsl_matrix_free(E);
    return st == GSL_SUCCESS ? 0 : -1;
}

/* axis as a single-input single-output model of the closed loop: its
 * command's input index, the output row c over the states and d */
static int axis_io(const struct jp_linear *cl, int axis, double *c, double *d)
{
    /* the input of each axis: the closed loop's command (ctl 0..3: roll,
     * pitch, yaw, climb), or the open loop's control commanding it */
    static const int axis_of[JP_HQ_NAXES] = {1, 0, 2, 3}, state[3] = {JP_THETA, JP_PHI, JP_PSI};
    const int in = cl->ctl[axis_of[axis]];
    for (int j = 0; j < cl->nx; j++)
        c[j] = axis == JP_HQ_CLIMB ? -cl->A[JP_ZG][j] : (j == state[axis]);
    *d = axis == JP_HQ_CLIMB ? -cl->B[JP_ZG][in] : 0.0;
    return in;
}

int jp_hq_response(const struct jp_linear *cl, int axis, const double *w, int nw,
                   double *mag_db, double *phase_deg)
{
    if (axis < 0 || axis >= JP_HQ_NAXES || cl->nu < 4)
        return -1;
    const int n = cl->nx;
    double A[JP_LIN_MAXN * JP_LIN_MAXN], b[JP_LIN_MAXN], c[JP_LIN_MAXN], d;
    const int in = axis_io(cl, axis, c, &d);
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < n; j++)
            A[i * n + j] = cl->A[i][j];
        b[i] = cl->B[i][in];
    }
    return jp_freq_response_ss(n, A, b, c, d, w, nw, mag_db, phase_deg);
}

int jp_hq_point(const struct jp_linear *cl, int mode, int nw, double w0, double w1,
                struct jp_hq_point *r)
{
    memset(r, 0, sizeof *r);
    enum { MAXW = 4096 };
    if (nw < 2 || nw > MAXW || cl->nu < 4)
        return -1;
    double w[MAXW], mag[MAXW], ph[MAXW];
    jp_freq_grid(w0, w1, nw, w);
    const int att = mode == JP_CTL_ATTITUDE ? JP_HQ_ATTITUDE_COMMAND : JP_HQ_RATE_COMMAND;
    struct jp_hq_bandwidth *bw[3] = {&r->pitch, &r->roll, &r->yaw};
    for (int a = JP_HQ_PITCH; a <= JP_HQ_YAW; a++) {
        if (mode == JP_CTL_NONE) { /* the open loop has no attitude command */
            bw[a]->w180 = bw[a]->w_bw_phase = bw[a]->w_bw_gain = bw[a]->w_bw = NAN;
            bw[a]->tau_p = NAN;
            continue;
        }
        if (jp_hq_response(cl, a, w, nw, mag, ph) != 0)
            return -1;
        jp_hq_bandwidth(w, mag, ph, nw, a != JP_HQ_YAW ? att : JP_HQ_RATE_COMMAND, bw[a]);
    }
    /* the climb rate's step response to the climb-rate command (closed
     * loop) or to the throttle (open loop: its input 3 too) */
    double c[JP_LIN_MAXN], d;
    const int in = axis_io(cl, JP_HQ_CLIMB, c, &d);
    enum { NS = 501 };
    double t[NS], y[NS];
    if (step_response(cl, in, c, d, 0.01, NS, t, y) == 0)
        r->heave_ok = jp_hq_heave_fit(t, y, NS, &r->heave) == 0;
    double A[JP_LIN_MAXN * JP_LIN_MAXN], wr[JP_LIN_MAXN], wi[JP_LIN_MAXN];
    for (int i = 0; i < cl->nx; i++)
        for (int j = 0; j < cl->nx; j++)
            A[i * cl->nx + j] = cl->A[i][j];
    r->max_real = -INFINITY;
    if (jp_eig(cl->nx, A, wr, wi, NULL, NULL) == 0)
        for (int i = 0; i < cl->nx; i++)
            r->max_real = fmax(r->max_real, wr[i]);
    return 0;
}

int jp_hq_midterm(const struct jp_modes *ms, struct jp_hq_midterm *r)
{
    r->mode = NULL;
    r->wn = r->damping = NAN;
    r->n_oscillatory = 0;
    for (int k = 0; k < ms->n_modes; k++) {
        const struct jp_mode *md = &ms->mode[k];
        if (!(md->im > 0.0))
            continue;
        r->n_oscillatory++;
        if (!r->mode || md->d.damping < r->damping) {
            r->mode = md->name;
            r->wn = md->d.wn;
            r->damping = md->d.damping;
        }
    }
    return r->mode ? 0 : -1;
}
