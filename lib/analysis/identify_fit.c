/* Parameter identification: the weighted least-squares fit of identify.c's
 * predictions to the data (identify.h; identify_stats.c says what it is
 * worth).
 *
 * The residual of row i, column c is (prediction - measurement) / sigma_c.
 * GSL's trust-region Levenberg-Marquardt minimises their sum of squares
 * with a central-difference Jacobian over internal variables z: an
 * unbounded parameter is scale * z (scale its starting magnitude, so that
 * the steps are alike), a bounded one lo + (hi - lo) (1 + sin z) / 2, which
 * keeps every trial inside the bounds without flattening the residuals
 * (clamping inside the residual did: the solver stopped on the bound with
 * a zero gradient).  Around that solve: the noises of the columns that
 * have none given, estimated from their own residuals; the bounds whose
 * optimum lies beyond them, held there; the parameters with no effect,
 * held at their start. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_blas.h>
#include <gsl/gsl_multifit_nlinear.h>

#include "jetpack/identify.h"
#include "jetpack/params.h"

#include "identify_fit.h"

/* the measured column k of all (trims, flight, equations), its length, or NULL */
const double *jp_fit_measured(const struct fitctx *c, int k, int *n)
{
    if (k < JP_FIT_NCOL) {
        *n = c->d ? c->d->n : 0;
        return c->d ? c->d->meas[k] : NULL;
    }
    if (k < JP_FIT_NCOL + JP_FF_NCOL) {
        *n = c->f ? c->f->n : 0;
        return c->f ? c->f->meas[k - JP_FIT_NCOL] : NULL;
    }
    *n = c->e ? c->ne : 0;
    return c->e ? c->xd[k - JP_FIT_NCOL - JP_FF_NCOL] : NULL;
}

/* a parameter's value from its internal variable, the derivative of the
 * scaled parameter (value / scale) by it, and the variable of a value.  A
 * bounded one is lo + (hi - lo) (1 + sin z) / 2 (MINUIT's): every z is
 * inside, flat only on the bounds themselves, so that a long step lands on
 * another image of the range instead of in a flat tail */
double jp_fit_to_par(const struct fitctx *c, int k, double z)
{
    const struct jp_fit_param *p = &c->p[k];
    return p->bounded ? p->lo + (p->hi - p->lo) * 0.5 * (1.0 + sin(z)) : z * c->scale[k];
}

double jp_fit_dq_dz(const struct fitctx *c, int k, double z)
{
    const struct jp_fit_param *p = &c->p[k];
    return p->bounded ? (p->hi - p->lo) * 0.5 * cos(z) / c->scale[k] : 1.0;
}

static double to_z(const struct fitctx *c, int k, double v)
{
    const struct jp_fit_param *p = &c->p[k];
    if (!p->bounded)
        return v / c->scale[k];
    /* a start on or outside a bound: just inside it */
    const double s = fmin(fmax((v - p->lo) / (p->hi - p->lo), NEAR_BOUND), 1.0 - NEAR_BOUND);
    return asin(2.0 * s - 1.0);
}

/* the parameters the solver moves: those not held */
static void free_list(struct fitctx *c)
{
    c->nfree = 0;
    for (int k = 0; k < c->np; k++)
        if (!c->held[k])
            c->idx[c->nfree++] = k;
}

/* every parameter's value: held, or from the solver's x (NULL: from z) */
static void params_of(const struct fitctx *c, const gsl_vector *x, double *par)
{
    size_t j = 0;
    for (int k = 0; k < c->np; k++)
        par[k] = c->held[k] ? c->value[k] : jp_fit_to_par(c, k, x ? gsl_vector_get(x, j++) : c->z[k]);
}

/* The model's body accelerations at the equation-error samples. */
static int ee_predict(const struct fitctx *c, const double *par, double **pred, char *why,
                      size_t nwhy)
{
    struct jp_model *m = jp_fit_candidate(c->base, c->p, c->np, par, why, nwhy);
    if (!m)
        return -1;
    const struct jp_state_data *e = c->e;
    const size_t nx = (size_t)jp_model_nx(m), nu = (size_t)jp_model_nu(m);
    for (int i = 0; i < c->ne; i++) {
        const int k = c->e0 + i;
        double xdot[JP_MAX_NX];
        const int st = jp_f(m, e->x + (size_t)k * nx, e->u + (size_t)k * nu, xdot, NULL);
        if (st != JP_OK) {
            char ex[160];
            jp_f_explain(m, e->x + (size_t)k * nx, e->u + (size_t)k * nu, NULL, ex, sizeof ex);
            snprintf(why, nwhy, "sample %d (t = %g s): the model cannot be evaluated: %s", k + 1,
                     k * e->dt, ex);
            jp_model_free(m);
            return -1;
        }
        for (int j = 0; j < JP_EE_NEQ; j++)
            if (pred[j])
                pred[j][i] = xdot[JP_U + j];
    }
    jp_model_free(m);
    return 0;
}

/* The weighted residuals at parameters par into f; 0, or -1 with the
 * reason in c->why. */
static int evaluate(struct fitctx *c, const double *par, gsl_vector *f)
{
    if ((c->d && jp_fit_predict(c->base, c->p, c->np, par, c->d, c->pred, c->why,
                                sizeof c->why) != 0)
        || (c->f && jp_fit_simulate(c->base, c->p, c->np, par, c->f, c->pred + JP_FIT_NCOL,
                                    c->why, sizeof c->why) != 0)
        || (c->e && ee_predict(c, par, c->pred + JP_FIT_NCOL + JP_FF_NCOL, c->why,
                               sizeof c->why) != 0))
        return -1;
    size_t k = 0;
    for (int col = 0; col < JP_FIT_NALL; col++) {
        int n;
        const double *m = jp_fit_measured(c, col, &n);
        if (!m)
            continue;
        for (int i = 0; i < n; i++) {
            const double r = (c->pred[col][i] - m[i]) / c->sigma[col];
            if (!(fabs(r) <= 1e150)) {
                /* its square would overflow chi^2 */
                snprintf(c->why, sizeof c->why, "the residual of %s row %d, %g, over its noise "
                         "%g overflows the sum of squares (a noise far too small for the "
                         "column's unit?)", jp_fit_column_of(col), i + 1, c->pred[col][i] - m[i],
                         c->sigma[col]);
                return -1;
            }
            gsl_vector_set(f, k++, r);
        }
    }
    return 0;
}

/* The solver's residual function.  Only the start must evaluate: a trial
 * point that cannot (parameters out of their valid range, a row that does
 * not trim, a flight that diverges) gets residuals far above the start's,
 * so that the solver rejects the step and shrinks its trust region. */
static int residuals(const gsl_vector *x, void *params, gsl_vector *f)
{
    struct fitctx *c = params;
    double par[JP_FIT_MAXP];
    params_of(c, x, par);
    c->fevals++;
    if (evaluate(c, par, f) != 0) {
        if (!c->started) {
            c->failed = 1;
            return GSL_EDOM;
        }
        c->rejected++;
        snprintf(c->why_rejected, sizeof c->why_rejected, "%s", c->why);
        gsl_vector_set_all(f, c->penalty);
        return GSL_SUCCESS;
    }
    c->started = 1;
    if (!(c->penalty > 0.0))
        c->penalty = 1e4 * (1.0 + gsl_blas_dnrm2(f));
    return GSL_SUCCESS;
}

/* The solver's Jacobian by central differences, each variable stepped by
 * 1e-4 of itself (1e-4 where it is 0).  Where one side of a step cannot be
 * evaluated (the trial that residuals() would reject) the other side's
 * one-sided difference from x stands in, so that a point near the edge of
 * the parameters' valid range keeps a true Jacobian instead of one made
 * of the rejection's residuals; where neither can, the column is 0. */
static int jacobian(const gsl_vector *x, void *params, gsl_matrix *J)
{
    struct fitctx *c = params;
    const size_t n = J->size1, nf = J->size2;
    gsl_vector *xs = gsl_vector_alloc(nf), *fp = gsl_vector_alloc(n), *fm = gsl_vector_alloc(n);
    gsl_vector *f0 = NULL;
    double par[JP_FIT_MAXP];
    int rc = GSL_SUCCESS;
    gsl_vector_memcpy(xs, x);
    for (size_t j = 0; j < nf && rc == GSL_SUCCESS; j++) {
        /* GSL's own steps (multifit_nlinear/fdjac.c): delta = 1e-4 |x_j| (1e-4
         * where 0), x_j +- delta / 2 (a bounded parameter's z: 1e-4 max(|z|,
         * 1), as z near 0 is the middle of its range, not a small value) */
        const double xj = gsl_vector_get(x, j);
        double delta = 1e-4 * (c->p[c->idx[j]].bounded ? fmax(fabs(xj), 1.0) : fabs(xj));
        if (delta == 0.0)
            delta = 1e-4; /* (a bounded one's z is an angle: 1e-4 of a radian at least) */
        gsl_vector_set(xs, j, xj + 0.5 * delta);
        params_of(c, xs, par);
        c->fevals++;
        const int okp = evaluate(c, par, fp) == 0;
        gsl_vector_set(xs, j, xj - 0.5 * delta);
        params_of(c, xs, par);
        c->fevals++;
        const int okm = evaluate(c, par, fm) == 0;
        gsl_vector_set(xs, j, xj);
        double h = delta;
        if (okp != okm && !f0) {
            /* one side only: the other from the residuals at x itself */
            f0 = gsl_vector_alloc(n);
            params_of(c, x, par);
            c->fevals++;
            if (evaluate(c, par, f0) != 0) {
                c->failed = 1;
                rc = GSL_EDOM;
                break;
            }
        }
        if (okp && !okm) {
            gsl_vector_memcpy(fm, f0);
            h = 0.5 * delta;
        } else if (okm && !okp) {
            gsl_vector_memcpy(fp, f0);
            h = 0.5 * delta;
        }
        if (!okp && !okm)
            c->rejected++;
        h = 1.0 / h;
        for (size_t i = 0; i < n; i++)
            gsl_matrix_set(J, i, j, okp || okm ? (gsl_vector_get(fp, i) - gsl_vector_get(fm, i)) * h
                                               : 0.0);
    }
    gsl_vector_free(xs);
    gsl_vector_free(fp);
    gsl_vector_free(fm);
    gsl_vector_free(f0);
    return rc;
}

/* One Levenberg-Marquardt solve over the parameters not held, from z; the
 * solution back in z, its residuals and Jacobian in c->fres and c->J.
 * again: a solve from an earlier solution (no progress then means it is
 * already there); tol: the step and gradient tolerances (1e-12; looser
 * while the noises are still being estimated).  Returns GSL_SUCCESS, GSL_EDOM (c->failed, the reason in
 * c->why) or the solver's status. */
static int lm_run(struct fitctx *c, int again, double tol)
{
    const size_t n = (size_t)c->n, nf = (size_t)c->nfree;
    c->penalty = 0.0;
    if (nf == 0)
        return residuals(NULL, c, c->fres) == GSL_SUCCESS ? GSL_SUCCESS : GSL_EDOM;
    gsl_vector *x = gsl_vector_alloc(nf);
    for (size_t j = 0; j < nf; j++)
        gsl_vector_set(x, j, c->z[c->idx[j]]);
    gsl_multifit_nlinear_parameters fp = gsl_multifit_nlinear_default_parameters();
    fp.trs = gsl_multifit_nlinear_trs_lm;
    /* central differences at 1e-4 of each (scaled) parameter (jacobian()):
     * the residuals carry noise (a simulation's at its 1e-10 tolerance, a trim's Newton
     * polish), which forward differences at 1e-6 made 1e-4 of the
     * Jacobian: the Figure-13 flight's estimates then moved by 2e-4 and
     * their standard errors by 3 % when every noise was scaled by 1 + 1e-10
     * (which cannot change the answer); central ones at 1e-4 hold them
     * to the floor that the simulations' noise sets, about 1e-3 standard
     * errors (tests/test_identify.c, tests/claims.sh) */
    gsl_multifit_nlinear_workspace *w =
        gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &fp, n, nf);
    gsl_multifit_nlinear_fdf fdf = {residuals, jacobian, NULL, n, nf, c, 0, 0, 0};
    int info = 0, st = gsl_multifit_nlinear_init(x, &fdf, w);
    if (st == GSL_SUCCESS)
        st = gsl_multifit_nlinear_driver(200, tol, tol, 1e-14, NULL, NULL, &info, w);
    if (st == GSL_ENOPROG && again && !c->failed)
        st = GSL_SUCCESS; /* no step improves on the earlier solution */
    else if (st == GSL_SUCCESS)
        c->info = info;
    if ((st == GSL_EMAXITER || st == GSL_ENOPROG) && !c->failed) {
        /* the data fitted to the predictions' own precision (data made by
         * the starting aircraft): the steps are rounding's, and no test
         * of the solver's stops them */
        gsl_vector_memcpy(c->fres, gsl_multifit_nlinear_residual(w));
        if (jp_fit_residual_size(c) < 1e-9) {
            st = GSL_SUCCESS;
            c->info = 5;
        }
    }
    c->iterations += (int)gsl_multifit_nlinear_niter(w);
    if (st == GSL_SUCCESS && !c->failed) {
        const gsl_vector *pos = gsl_multifit_nlinear_position(w);
        for (size_t j = 0; j < nf; j++)
            c->z[c->idx[j]] = gsl_vector_get(pos, j);
        gsl_vector_memcpy(c->fres, gsl_multifit_nlinear_residual(w));
        gsl_matrix_view J = gsl_matrix_submatrix(c->J, 0, 0, n, nf);
        gsl_matrix_memcpy(&J.matrix, gsl_multifit_nlinear_jac(w));
    }
    gsl_multifit_nlinear_free(w);
    gsl_vector_free(x);
    return c->failed ? GSL_EDOM : st;
}

/* Holds at its start each parameter with no effect on the residuals there
 * (its Jacobian column below the NO_EFFECT thresholds: a level trim does
 * not see the landing gear, the engine's lag or an inertia): the solver
 * could not move it (a zero column stalls Levenberg-Marquardt) and it
 * takes no degree of freedom.  Returns 0, or -1 with the reason in R
 * where the start does not evaluate. */
static int hold_no_effect(struct fitctx *c, struct jp_fit_result *R)
{
    const size_t n = (size_t)c->n, nf = (size_t)c->nfree;
    gsl_vector *x = gsl_vector_alloc(nf);
    for (size_t j = 0; j < nf; j++)
        gsl_vector_set(x, j, c->z[c->idx[j]]);
    gsl_multifit_nlinear_parameters fp = gsl_multifit_nlinear_default_parameters();
    gsl_multifit_nlinear_workspace *w =
        gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &fp, n, nf);
    gsl_multifit_nlinear_fdf fdf = {residuals, jacobian, NULL, n, nf, c, 0, 0, 0};
    c->penalty = 0.0;
    const int st = gsl_multifit_nlinear_init(x, &fdf, w);
    int rc = 0;
    if (st != GSL_SUCCESS || c->failed) {
        R->status = JP_FIT_EINVAL;
        snprintf(R->reason, sizeof R->reason, "%s", c->failed ? c->why : gsl_strerror(st));
        rc = -1;
    } else {
        gsl_vector_memcpy(c->fres, gsl_multifit_nlinear_residual(w));
        const gsl_matrix *J = gsl_multifit_nlinear_jac(w);
        double ef[JP_FIT_MAXP], emax = 0.0;
        for (size_t j = 0; j < nf; j++) {
            ef[j] = jp_fit_effect(c, J, j, jp_fit_dq_dz(c, c->idx[j], c->z[c->idx[j]]));
            emax = fmax(emax, ef[j]);
        }
        for (size_t j = 0; j < nf; j++)
            if (!(ef[j] > NO_EFFECT_ABS && ef[j] > NO_EFFECT_REL * emax)) {
                const int k = c->idx[j];
                c->held[k] = HELD_NO_EFFECT;
                c->value[k] = jp_fit_to_par(c, k, c->z[k]);
            }
        free_list(c);
    }
    gsl_multifit_nlinear_free(w);
    gsl_vector_free(x);
    return rc;
}

/* The solve with each column's noise, where it is not given, from its
 * own residuals: sigma_c^2 = RSS_c / (n_c - h_c), iterated with the solve
 * to a fixed point (the noises weight the residuals that estimate them).
 * Returns 0, or -1 with the reason in R (status set). */
static int solve_with_noise(struct fitctx *c, struct jp_fit_result *R, int again)
{
    int any = 0;
    for (int col = 0; col < JP_FIT_NALL; col++)
        any |= c->estimated[col];
    double *h = any ? malloc(sizeof(double) * (size_t)c->n) : NULL;
    double prev[JP_FIT_NALL];
    int rc = -1;
    /* while the noises settle the solves stop at 1e-8; the last, from the
     * settled noises, at 1e-12 */
    int settled = !any;
    for (int it = 0; it < 51; it++) {
        const int st = lm_run(c, again || it > 0, settled ? 1e-12 : 1e-8);
        if (st != GSL_SUCCESS && it > 0 && !c->failed) {
            /* reweighted, the solver found no better point (the noises
             * came down to the predictions' own numerical noise): the last
             * solution stands, with the noises it was solved with */
            memcpy(c->sigma, prev, sizeof prev);
            rc = 0;
            goto out;
        }
        if (st != GSL_SUCCESS) {
            R->status = c->failed ? JP_FIT_EINVAL : JP_FIT_NOT_CONVERGED;
            snprintf(R->reason, sizeof R->reason, "%s", c->failed ? c->why : gsl_strerror(st));
            goto out;
        }
        if (settled) {
            rc = 0;
            goto out;
        }
        jp_fit_leverages(c, h);
        double change = 0.0, next[JP_FIT_NALL];
        size_t k = 0;
        for (int col = 0; col < JP_FIT_NALL; col++) {
            int nn;
            const double *m = jp_fit_measured(c, col, &nn);
            if (!m)
                continue;
            double rss = 0.0, lev = 0.0, mmax = 0.0;
            for (int i = 0; i < nn; i++, k++) {
                const double r = gsl_vector_get(c->fres, k) * c->sigma[col];
                rss += r * r;
                lev += h[k];
                mmax = fmax(mmax, fabs(m[i]));
            }
            if (!c->estimated[col])
                continue;
            const double dof = nn - lev;
            c->sigma_dof[col] = dof;
            if (dof < JP_FIT_MIN_NOISE_DOF) {
                R->status = JP_FIT_EINVAL;
                snprintf(R->reason, sizeof R->reason,
                         "the noise of %s (%d rows) cannot be estimated from its "
                         "residuals: the free parameters leave it %.2g degrees of freedom "
                         "(at least %d needed): give its noise", jp_fit_column_of(col), nn, dof,
                         JP_FIT_MIN_NOISE_DOF);
                goto out;
            }
            /* no noise below 1e-8 of the column's largest value (no
             * instrument resolves less; the predictions' own numerical
             * noise is about 1e-10): a column the model fits exactly
             * would weigh without bound */
            next[col] = fmax(sqrt(rss / dof), fmax(1e-8 * mmax, DBL_MIN));
            c->floored[col] = next[col] > sqrt(rss / dof);
            change = fmax(change, fabs(next[col] / c->sigma[col] - 1.0));
        }
        /* noises to 1e-4 of themselves: the standard errors to 1e-4, the
         * estimates to 1e-4 of them */
        settled = change < 1e-4;
        memcpy(prev, c->sigma, sizeof prev);
        for (int col = 0; col < JP_FIT_NALL; col++)
            if (c->estimated[col] && jp_fit_measured(c, col, &(int){0}))
                c->sigma[col] = next[col];
    }
    R->status = JP_FIT_NOT_CONVERGED;
    snprintf(R->reason, sizeof R->reason, "the noises estimated from the residuals did not "
             "settle in 50 solves: give them");
out:
    free(h);
    return rc;
}

/* Holds on its bound each bounded parameter near one (NEAR_BOUND of its
 * range) whose Newton step, the others fixed, points beyond it (its
 * derivative by a one-sided difference inward).  Returns how many were
 * newly held. */
static int hold_bounds(struct fitctx *c)
{
    int newly = 0;
    double par[JP_FIT_MAXP];
    params_of(c, NULL, par);
    gsl_vector *f2 = gsl_vector_alloc((size_t)c->n);
    for (int k = 0; k < c->np; k++) {
        const struct jp_fit_param *p = &c->p[k];
        if (!p->bounded || c->held[k])
            continue;
        const double w = p->hi - p->lo, s = (par[k] - p->lo) / w;
        if (s > NEAR_BOUND && s < 1.0 - NEAR_BOUND)
            continue;
        const int upper = s >= 0.5;
        double q[JP_FIT_MAXP];
        memcpy(q, par, sizeof q);
        q[k] = par[k] + (upper ? -1e-4 : 1e-4) * w;
        if (evaluate(c, q, f2) != 0)
            continue;
        double g = 0.0, H = 0.0;
        for (size_t i = 0; i < (size_t)c->n; i++) {
            const double d = (gsl_vector_get(f2, i) - gsl_vector_get(c->fres, i)) / (q[k] - par[k]);
            g += d * gsl_vector_get(c->fres, i);
            H += d * d;
        }
        if (!(H > 0.0))
            continue;
        const double step = -g / H;
        if (upper ? par[k] + step >= p->hi : par[k] + step <= p->lo) {
            c->held[k] = HELD_BOUND;
            c->value[k] = upper ? p->hi : p->lo;
            newly++;
        }
    }
    gsl_vector_free(f2);
    free_list(c);
    return newly;
}

int jp_fit_trim(const struct jp_params *base, const struct jp_fit_param *p, int np,
                const struct jp_trim_data *d, struct jp_fit_result *R)
{
    return jp_fit(base, p, np, d, NULL, R);
}

int jp_fit(const struct jp_params *base, const struct jp_fit_param *p, int np,
           const struct jp_trim_data *d, const struct jp_flight_data *fl,
           struct jp_fit_result *R)
{
    return jp_fit_all(base, p, np, d, fl, NULL, R);
}

/* the noise given for column col of all, or 0 */
static double given_sigma(const struct jp_trim_data *d, const struct jp_flight_data *fl,
                          const struct jp_state_data *e, int col)
{
    if (col < JP_FIT_NCOL)
        return d ? d->sigma[col] : 0.0;
    if (col < JP_FIT_NCOL + JP_FF_NCOL)
        return fl ? fl->sigma[col - JP_FIT_NCOL] : 0.0;
    return e ? e->sigma[col - JP_FIT_NCOL - JP_FF_NCOL] : 0.0;
}

/* The checks of the arguments before any evaluation; 0, or the status with
 * the reason in R. */
static int check_args(const struct jp_params *base, const struct jp_fit_param *p, int np,
                      const struct jp_trim_data *d, const struct jp_flight_data *fl,
                      int ncols, int n, struct jp_fit_result *R)
{
    R->status = JP_FIT_EINVAL;
    if (d && (d->by != JP_FIT_BY_PITCH_DOWN && d->by != JP_FIT_BY_AIRSPEED)) {
        snprintf(R->reason, sizeof R->reason, "trim data: unknown operating point %d", d->by);
        return R->status;
    }
    if (d && d->meas[d->by == JP_FIT_BY_AIRSPEED ? JP_FIT_AIRSPEED : JP_FIT_PITCH_DOWN]) {
        snprintf(R->reason, sizeof R->reason, "trim data: %s is the operating point of the rows, "
                 "not a measured column", d->by == JP_FIT_BY_AIRSPEED ? "airspeed_mps"
                                                                       : "pitch_down_deg");
        return R->status;
    }
    if (fl && !(fl->n >= 2 && fl->dt > 0.0)) {
        snprintf(R->reason, sizeof R->reason, "the flight needs at least 2 samples and a step > 0");
        return R->status;
    }
    if (np < 1 || np > JP_FIT_MAXP || ncols == 0 || n <= np) {
        snprintf(R->reason, sizeof R->reason,
                 np < 1 || np > JP_FIT_MAXP ? "expected 1 to %d free parameters"
                 : (ncols == 0 ? "no measured column%.0d"
                               : "%d residuals for the free parameters: expected more data "
                                 "than parameters"),
                 np < 1 || np > JP_FIT_MAXP ? JP_FIT_MAXP : n);
        return R->status;
    }
    for (int k = 0; k < np; k++) {
        double v;
        const char *unit = jp_params_unit(p[k].name);
        if (jp_params_get(base, p[k].name, &v) != JP_OK || !unit) {
            snprintf(R->reason, sizeof R->reason, "unknown parameter '%s'", p[k].name);
            return R->status;
        }
        if (!unit[0]) {
            snprintf(R->reason, sizeof R->reason, "%s is a switch (0 or 1), not a number that "
                     "can be fitted", p[k].name);
            return R->status;
        }
        for (int j = 0; j < k; j++)
            if (!strcmp(p[j].name, p[k].name)) {
                snprintf(R->reason, sizeof R->reason, "%s is free twice", p[k].name);
                return R->status;
            }
        if (p[k].bounded && !(isfinite(p[k].lo) && isfinite(p[k].hi) && p[k].lo < p[k].hi)) {
            snprintf(R->reason, sizeof R->reason, "%s: the bounds %g:%g are not finite with "
                     "lo < hi", p[k].name, p[k].lo, p[k].hi);
            return R->status;
        }
        double plo, phi;
        if (p[k].bounded && jp_params_range(p[k].name, &plo, &phi) == JP_OK
            && (p[k].lo < plo || p[k].hi > phi)) {
            snprintf(R->reason, sizeof R->reason, "%s: the bounds %g:%g reach beyond its "
                     "plausible range %g:%g (doc/aircraft-files.md): bound it within that",
                     p[k].name, p[k].lo, p[k].hi, plo, phi);
            return R->status;
        }
    }
    R->status = JP_FIT_OK;
    return 0;
}

int jp_fit_all(const struct jp_params *base, const struct jp_fit_param *p, int np,
               const struct jp_trim_data *d, const struct jp_flight_data *fl,
               const struct jp_state_data *es, struct jp_fit_result *R)
{
    memset(R, 0, sizeof *R);
    R->np = np;
    R->p_value = NAN;
    if (es && !(es->dt > 0.0 && es->x && es->u && es->n >= (es->xdot ? 1 : 3))) {
        R->status = JP_FIT_EINVAL;
        snprintf(R->reason, sizeof R->reason, "the equation-error flight needs its states, "
                 "controls, a step > 0 and at least 3 samples (1 with measured derivatives)");
        return R->status;
    }
    struct fitctx c;
    memset(&c, 0, sizeof c);
    c.d = d;
    c.f = fl;
    c.e = es;
    if (es) {
        /* the samples' stride: the aircraft's states */
        char err[256];
        struct jp_model *m0 = jp_model_new(base, err, sizeof err);
        if (!m0) {
            R->status = JP_FIT_EINVAL;
            snprintf(R->reason, sizeof R->reason, "the parameters are not valid: %.200s", err);
            return R->status;
        }
        const size_t nx = (size_t)jp_model_nx(m0);
        jp_model_free(m0);
        c.e0 = es->xdot ? 0 : 1;
        c.ne = es->xdot ? es->n : es->n - 2;
        for (int j = 0; j < JP_EE_NEQ; j++) {
            if (!es->use[j])
                continue;
            if (!(c.xd[j] = malloc(sizeof(double) * (size_t)c.ne))) {
                R->status = JP_FIT_EINVAL;
                snprintf(R->reason, sizeof R->reason, "out of memory");
                goto done;
            }
            for (int i = 0; i < c.ne; i++) {
                const int k = c.e0 + i;
                c.xd[j][i] = es->xdot ? es->xdot[(size_t)k * nx + JP_U + j]
                                      : (es->x[(size_t)(k + 1) * nx + JP_U + j]
                                         - es->x[(size_t)(k - 1) * nx + JP_U + j])
                                            / (2.0 * es->dt);
            }
        }
    }
    int ncols = 0, estimated = 0, n = 0;
    for (int col = 0; col < JP_FIT_NALL; col++) {
        int nn;
        if (!jp_fit_measured(&c, col, &nn))
            continue;
        ncols++;
        c.estimated[col] = !(given_sigma(d, fl, es, col) > 0.0);
        estimated |= c.estimated[col];
        n += nn;
    }
    if (check_args(base, p, np, d, fl, ncols, n, R) != 0)
        goto done;
    c.base = base;
    c.p = p;
    c.np = np;
    c.n = n;
    for (int col = 0; col < JP_FIT_NALL; col++) {
        const double sg = given_sigma(d, fl, es, col);
        c.sigma[col] = sg > 0.0 ? sg : 1.0;
        int nn;
        if (jp_fit_measured(&c, col, &nn) && !(c.pred[col] = malloc(sizeof(double) * (size_t)nn))) {
            R->status = JP_FIT_EINVAL;
            snprintf(R->reason, sizeof R->reason, "out of memory");
            goto done;
        }
    }
    for (int k = 0; k < np; k++) {
        double v;
        jp_params_get(base, p[k].name, &v);
        c.scale[k] = v != 0.0 ? fabs(v) : 1.0;
        c.z[k] = to_z(&c, k, v);
        c.idx[c.nfree++] = k;
    }
    c.fres = gsl_vector_alloc((size_t)n);
    c.J = gsl_matrix_calloc((size_t)n, (size_t)np);
    /* the solve; then the bounds whose optimum lies beyond them held there
     * and the others solved again, until none is newly held */
    int rc = hold_no_effect(&c, R);
    /* Given noises far larger than the residuals (chi^2 below the residual
     * count at the start) are scaled down together for the solve, to make
     * it so: the optimum is the same, but GSL's gradient test is absolute
     * for a chi^2 under 2 and would stop at once (every noise times 1e10
     * stopped at the start).  The statistics take the noises as given.  Not
     * where the start fits the data to the predictions' own precision
     * (1e-9 of the columns' magnitudes: data made by the starting aircraft):
     * its residuals are rounding, and they would be scaled up to steer. */
    double g = 1.0;
    if (rc == 0 && !estimated) {
        double chi0;
        gsl_blas_ddot(c.fres, c.fres, &chi0); /* hold_no_effect's residuals at the start */
        if (chi0 > 0.0 && chi0 < n && jp_fit_residual_size(&c) > 1e-9) {
            g = sqrt(chi0 / n);
            for (int col = 0; col < JP_FIT_NALL; col++)
                c.sigma[col] *= g;
        }
    }
    if (rc == 0)
        rc = solve_with_noise(&c, R, 0);
    for (int round = 0; rc == 0 && round < np && hold_bounds(&c) > 0; round++)
        rc = solve_with_noise(&c, R, 1);
    if (g != 1.0) {
        for (int col = 0; col < JP_FIT_NALL; col++)
            c.sigma[col] /= g;
        gsl_matrix_scale(c.J, g); /* the residuals' Jacobian at the noises given */
    }
    R->iterations = c.iterations;
    R->fevals = c.fevals;
    R->rejected = c.rejected;
    if (rc == 0) {
        /* the residuals, and the predictions the statistics use, at the
         * estimate itself */
        double par[JP_FIT_MAXP];
        params_of(&c, NULL, par);
        if (evaluate(&c, par, c.fres) != 0) {
            R->status = JP_FIT_EINVAL;
            snprintf(R->reason, sizeof R->reason, "%s", c.why);
            goto done;
        }
        jp_fit_statistics(&c, R, estimated);
        jp_fit_coarse_controls(&c, par, R);
        for (int col = 0; col < JP_FIT_NALL; col++) {
            int nn;
            const double *mc = jp_fit_measured(&c, col, &nn);
            if (!mc)
                continue;
            double sr = 0, sb = 0, sp = 0, sm = 0;
            for (int i = 0; i < nn; i++) {
                const double e = c.pred[col][i] - mc[i];
                sr += e * e;
                sb += e;
                sp += c.pred[col][i] * c.pred[col][i];
                sm += mc[i] * mc[i];
            }
            R->n_used[col] = nn;
            R->rms[col] = sqrt(sr / nn);
            R->bias[col] = sb / nn;
            R->theil[col] = sp + sm > 0 ? R->rms[col] / (sqrt(sp / nn) + sqrt(sm / nn)) : 0.0;
        }
        R->status = JP_FIT_OK;
        int used = c.nfree == 0
                       ? snprintf(R->reason, sizeof R->reason, "nothing to solve: every free "
                                  "parameter is held (no effect, or on a bound)")
                       : snprintf(R->reason, sizeof R->reason, "converged in %d iterations (%s)",
                                  R->iterations, c.info == 1 ? "small step"
                                                 : c.info == 2 ? "small gradient"
                                                 : c.info == 5 ? "the data fitted to the "
                                                                 "predictions' precision"
                                                               : "small change");
        if (c.rejected && used > 0 && (size_t)used < sizeof R->reason)
            snprintf(R->reason + used, sizeof R->reason - (size_t)used, "; %d trial steps "
                     "rejected", c.rejected);
        if (c.rejected)
            jp_fit_warn(R, "%d trial steps of the solver were rejected (the parameters not valid "
                        "there, no trim, or a diverging flight), the last: %.380s; if the "
                        "estimate lies at the edge of that region, the optimum may be beyond "
                        "it and the model or data wrong", c.rejected, c.why_rejected);
    }
done:
    gsl_vector_free(c.fres);
    gsl_matrix_free(c.J);
    for (int col = 0; col < JP_FIT_NALL; col++)
        free(c.pred[col]);
    for (int j = 0; j < JP_EE_NEQ; j++)
        free(c.xd[j]);
    return R->status;
}
