/* Parameter identification: what a fit is worth (identify.h, identify_fit.h):
 * standard errors and correlations from the SVD of the weighted Jacobian in
 * the parameters' own coordinates, each parameter's status, chi^2 and its
 * test against the stated noise, the leverages the noise estimates need,
 * and the warnings. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_blas.h>
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_linalg.h>

#include "jetpack/control.h"
#include "jetpack/identify.h"
#include "jetpack/linear.h"

#include "identify_fit.h"

static const char *const pstatus_names[] = {"identified", "not_identifiable", "combination",
                                            "at_lower_bound", "at_upper_bound"};
static const char *const gof_names[] = {"untested", "consistent", "residuals_too_large",
                                        "residuals_too_small"};

const char *jp_fit_param_status_name(int status)
{
    return status >= 0 && status <= JP_FIT_AT_UPPER ? pstatus_names[status] : "?";
}

const char *jp_fit_gof_name(int gof)
{
    return gof >= 0 && gof <= JP_FIT_GOF_TOO_SMALL ? gof_names[gof] : "?";
}

void jp_fit_warn(struct jp_fit_result *R, const char *fmt, ...)
{
    if (R->nwarnings >= JP_FIT_MAXWARN)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(R->warnings[R->nwarnings++], sizeof R->warnings[0], fmt, ap);
    va_end(ap);
}

const char *jp_fit_column_of(int col)
{
    if (col < JP_FIT_NCOL)
        return jp_fit_column_name(col);
    if (col < JP_FIT_NCOL + JP_FF_NCOL)
        return jp_fit_flight_column_name(col - JP_FIT_NCOL);
    return jp_fit_ee_column_name(col - JP_FIT_NCOL - JP_FF_NCOL);
}

/* Each column's characteristic size in its unit, the least magnitude its
 * effects are measured against (linear.h's jp_linear_sizes: 0.1 rad, 1 m/s,
 * 0.1 rad/s, 1 m; 1 % throttle; 1 m/s^2, 1 rad/s^2): a column that stays
 * near 0 (theta in a hover) does not make a rounding's effect large. */
static const double col_size[JP_FIT_NALL] = {
    5.7295779513082321, 1.0, 0.01, 5.7295779513082321,         /* eta, airspeed, throttle, pitch */
    5.7295779513082321, 0.1, 1.0, 1.0, 5.7295779513082321, 1.0, /* theta q u w eta altitude */
    1.0, 1.0, 1.0, 1.0, 1.0, 1.0};                              /* the accelerations */

/* the column's magnitude: its largest measured value, at least its size */
static double col_magnitude(int col, const double *m, int nn)
{
    double mag = col_size[col];
    for (int i = 0; i < nn; i++)
        mag = fmax(mag, fabs(m[i]));
    return mag;
}

/* The RMS over the rows of v_k sigma_c / (the column's magnitude): a
 * vector over the residuals (the residuals, a Jacobian's column) in its
 * columns' own units, relative to their magnitudes. */
static double relative_rms(const struct fitctx *c, const gsl_vector *v)
{
    size_t k = 0;
    double s = 0.0;
    for (int col = 0; col < JP_FIT_NALL; col++) {
        int nn;
        const double *m = jp_fit_measured(c, col, &nn);
        if (!m)
            continue;
        const double f = c->sigma[col] / col_magnitude(col, m, nn);
        for (int i = 0; i < nn; i++, k++) {
            const double x = gsl_vector_get(v, k) * f;
            s += x * x;
        }
    }
    return sqrt(s / (double)(k ? k : 1));
}

double jp_fit_residual_size(const struct fitctx *c) { return relative_rms(c, c->fres); }

double jp_fit_effect(const struct fitctx *c, const gsl_matrix *J, size_t j, double dq)
{
    gsl_vector_const_view col = gsl_matrix_const_column(J, j);
    return relative_rms(c, &col.vector) / fabs(dq);
}

/* The SVD of the solver's Jacobian in the scaled parameters (value /
 * scale) with unit-norm columns: A (n x nf) becomes U, with the column
 * norms cn, singular values S and right vectors V.  A column of no effect
 * (below the NO_EFFECT thresholds) is zeroed and *effect[j] cleared. */
void jp_fit_jac_svd(const struct fitctx *c, gsl_matrix *A, gsl_matrix *V, gsl_vector *S,
                    double *cn, int *effect)
{
    const size_t nf = (size_t)c->nfree;
    double emax = 0.0, ef[JP_FIT_MAXP];
    for (size_t j = 0; j < nf; j++) {
        const int k = c->idx[j];
        const double s = jp_fit_dq_dz(c, k, c->z[k]);
        gsl_vector_view col = gsl_matrix_column(A, j);
        gsl_vector_const_view src = gsl_matrix_const_column(c->J, j);
        gsl_vector_memcpy(&col.vector, &src.vector);
        gsl_vector_scale(&col.vector, s != 0.0 ? 1.0 / s : 0.0); /* (cos z < 0: another image) */
        cn[j] = gsl_blas_dnrm2(&col.vector);
        ef[j] = s != 0.0 ? jp_fit_effect(c, c->J, j, s) : 0.0;
        emax = fmax(emax, ef[j]);
    }
    for (size_t j = 0; j < nf; j++) {
        gsl_vector_view col = gsl_matrix_column(A, j);
        effect[j] = isfinite(cn[j]) && cn[j] > 0.0 && ef[j] > NO_EFFECT_ABS
                    && ef[j] > NO_EFFECT_REL * emax;
        gsl_vector_scale(&col.vector, effect[j] ? 1.0 / cn[j] : 0.0);
    }
    gsl_vector *work = gsl_vector_alloc(nf);
    gsl_linalg_SV_decomp(A, V, S, work);
    gsl_vector_free(work);
}

/* The leverage of each residual, h_i, the diagonal of the hat matrix
 * J (J^T J)^+ J^T: the share of the parameters' degrees of freedom that
 * residual i gives up. */
void jp_fit_leverages(const struct fitctx *c, double *h)
{
    const size_t n = (size_t)c->n, nf = (size_t)c->nfree;
    for (size_t i = 0; i < n; i++)
        h[i] = 0.0;
    if (nf == 0)
        return;
    gsl_matrix *A = gsl_matrix_alloc(n, nf), *V = gsl_matrix_alloc(nf, nf);
    gsl_vector *S = gsl_vector_alloc(nf);
    double cn[JP_FIT_MAXP];
    int effect[JP_FIT_MAXP];
    jp_fit_jac_svd(c, A, V, S, cn, effect);
    const double smax = gsl_vector_get(S, 0);
    for (size_t j = 0; j < nf; j++)
        if (gsl_vector_get(S, j) > NULL_DIR * smax)
            for (size_t i = 0; i < n; i++)
                h[i] += gsl_matrix_get(A, i, j) * gsl_matrix_get(A, i, j);
    gsl_matrix_free(A);
    gsl_matrix_free(V);
    gsl_vector_free(S);
}

/* The statistics at the solution: standard errors and correlations from
 * the SVD of the weighted Jacobian in the scaled parameters, what each
 * parameter's status is, chi^2 and its test, and the warnings. */
void jp_fit_statistics(struct fitctx *c, struct jp_fit_result *R, int any_estimated)
{
    const int np = c->np, nf = c->nfree;
    for (int a = 0; a < np; a++)
        for (int b = 0; b < np; b++)
            R->correlation[a][b] = NAN;
    int rank = 0;
    for (int k = 0; k < np; k++) {
        R->estimate[k] = c->held[k] ? c->value[k] : jp_fit_to_par(c, k, c->z[k]);
        R->std_error[k] = NAN;
        R->param_status[k] = c->held[k] == HELD_NO_EFFECT ? JP_FIT_NO_EFFECT
                             : c->held[k] == HELD_BOUND ? (c->value[k] == c->p[k].lo ? JP_FIT_AT_LOWER
                                                                                      : JP_FIT_AT_UPPER)
                                                        : JP_FIT_IDENTIFIED;
        if (c->held[k] == HELD_NO_EFFECT)
            R->std_error[k] = INFINITY;
    }
    if (nf > 0) {
        const size_t n = (size_t)c->n;
        gsl_matrix *A = gsl_matrix_alloc(n, (size_t)nf), *V = gsl_matrix_alloc((size_t)nf, (size_t)nf);
        gsl_vector *S = gsl_vector_alloc((size_t)nf);
        double cn[JP_FIT_MAXP];
        int effect[JP_FIT_MAXP];
        jp_fit_jac_svd(c, A, V, S, cn, effect);
        const double smax = gsl_vector_get(S, 0);
        double cov[JP_FIT_MAXP][JP_FIT_MAXP];
        int infinite[JP_FIT_MAXP] = {0};
        for (int a = 0; a < nf; a++)
            for (int b = 0; b < nf; b++) {
                double s = 0.0;
                for (int i = 0; i < nf; i++) {
                    const double si = gsl_vector_get(S, (size_t)i);
                    if (si > NULL_DIR * smax)
                        s += gsl_matrix_get(V, (size_t)a, (size_t)i)
                             * gsl_matrix_get(V, (size_t)b, (size_t)i) / (si * si);
                    else if (a == b && fabs(gsl_matrix_get(V, (size_t)a, (size_t)i)) > 1e-6)
                        infinite[a] = 1;
                }
                cov[a][b] = s;
            }
        for (int i = 0; i < nf; i++)
            rank += gsl_vector_get(S, (size_t)i) > NULL_DIR * smax;
        for (int a = 0; a < nf; a++) {
            const int k = c->idx[a];
            if (!effect[a]) {
                R->param_status[k] = JP_FIT_NO_EFFECT;
                R->std_error[k] = INFINITY;
                continue;
            }
            R->std_error[k] = infinite[a] ? INFINITY : sqrt(cov[a][a]) / cn[a] * c->scale[k];
            for (int b = 0; b < nf; b++)
                if (effect[b] && !infinite[a] && !infinite[b])
                    R->correlation[k][c->idx[b]] = cov[a][b] / sqrt(cov[a][a] * cov[b][b]);
        }
        /* a combination the data cannot separate: the right singular vector
         * of the smallest singular value among the parameters with an
         * effect (the eigenvector of the information matrix with unit
         * diagonal) */
        int ne = 0;
        for (int a = 0; a < nf; a++)
            ne += effect[a];
        const double smin = ne > 0 ? gsl_vector_get(S, (size_t)ne - 1) : 0.0;
        if (ne > 1 && !(smin > COMBINATION * smax)) {
            R->unidentifiable = 1;
            size_t used = (size_t)snprintf(R->warning, sizeof R->warning,
                                           "the data cannot identify the combination");
            for (int a = 0; a < nf && used < sizeof R->warning; a++) {
                const double v = gsl_matrix_get(V, (size_t)a, (size_t)ne - 1);
                if (effect[a] && fabs(v) > 0.1) {
                    used += (size_t)snprintf(R->warning + used, sizeof R->warning - used,
                                             " %+.2f %s", v, c->p[c->idx[a]].name);
                    R->param_status[c->idx[a]] = JP_FIT_COMBINATION;
                }
            }
            if (used < sizeof R->warning)
                snprintf(R->warning + used, sizeof R->warning - used,
                         " (smallest to largest eigenvalue of the scaled information matrix "
                         "%.2g): fix one of them or add data that separates them",
                         (smin / smax) * (smin / smax));
            jp_fit_warn(R, "%s", R->warning);
        }
        gsl_matrix_free(A);
        gsl_matrix_free(V);
        gsl_vector_free(S);
    }
    for (int k = 0; k < np; k++) {
        const struct jp_fit_param *p = &c->p[k];
        if (R->param_status[k] == JP_FIT_NO_EFFECT) {
            R->unidentifiable = 1;
            jp_fit_warn(R, "%s is not identifiable from this data: it has no effect on any "
                        "fitted column%s (its estimate is its start%s, its standard error "
                        "infinite): fix it, or add data it affects", p->name,
                        p->bounded ? " over its bounds" : "",
                        p->bounded ? ", moved inside its bounds" : "");
        } else if (c->held[k] == HELD_BOUND) {
            jp_fit_warn(R, "%s is held at its %s bound %.10g: the optimum lies beyond it; its "
                        "standard error does not hold there, the others' are with it held "
                        "(widen the bound, or the model or data are wrong)", p->name,
                        c->value[k] == p->lo ? "lower" : "upper", c->value[k]);
        }
    }
    double chi2;
    gsl_blas_ddot(c->fres, c->fres, &chi2);
    R->chi2 = chi2;
    R->dof = c->n - rank;
    R->p_value = NAN;
    R->gof = JP_FIT_GOF_UNTESTED;
    if (!any_estimated && R->dof > 0) {
        R->p_value = gsl_cdf_chisq_Q(chi2, R->dof);
        R->gof = R->p_value < 0.001 ? JP_FIT_GOF_TOO_LARGE
                 : (R->p_value > 0.999 ? JP_FIT_GOF_TOO_SMALL : JP_FIT_GOF_CONSISTENT);
        if (R->gof == JP_FIT_GOF_TOO_LARGE)
            jp_fit_warn(R, "chi^2 %.4g on %d degrees of freedom (p = %.2g): the residuals are "
                        "larger than the stated noise allows: the noise is understated or the "
                        "model is wrong (an unfitted parameter, a missing effect); the standard "
                        "errors do not hold", chi2, R->dof, R->p_value);
        else if (R->gof == JP_FIT_GOF_TOO_SMALL)
            jp_fit_warn(R, "chi^2 %.4g on %d degrees of freedom (p = %.4g): the residuals are "
                        "smaller than the stated noise allows: the noise is overstated (or the "
                        "samples are not independent); the standard errors are too large",
                        chi2, R->dof, R->p_value);
    }
    for (int col = 0; col < JP_FIT_NALL; col++) {
        int nn;
        if (!jp_fit_measured(c, col, &nn))
            continue;
        R->sigma[col] = c->sigma[col];
        R->sigma_estimated[col] = c->estimated[col];
        R->sigma_dof[col] = c->estimated[col] ? c->sigma_dof[col] : NAN;
        if (c->estimated[col] && c->floored[col])
            jp_fit_warn(R, "the noise of %s is estimated at its floor, %.3g (1e-8 of the column's "
                        "largest value): the model fits it to its own numerical precision (data "
                        "without noise?), and its weight in the fit is that floor's",
                        jp_fit_column_of(col), c->sigma[col]);
        if (c->estimated[col] && c->sigma_dof[col] < 10)
            jp_fit_warn(R, "the noise of %s is estimated from %.3g degrees of freedom: it, and "
                        "so the standard errors, are uncertain by about %.0f %% (give the "
                        "noise, or more data)", jp_fit_column_of(col), c->sigma_dof[col],
                        100.0 / sqrt(2.0 * c->sigma_dof[col]));
    }
}

/* An open-loop replay interpolates the recorded controls between samples:
 * sampled every dt, a control varying at the model's fastest mode
 * (|lambda|, from the linearisation at the flight's first sample with the
 * estimates) is misrepresented by about (|lambda| dt)^2 / 8 of its
 * variation, which biases the estimates (6 standard errors from p11's
 * Figure-13 flight recorded at 10 Hz, none at 100 Hz).  Warns above
 * |lambda| dt = COARSE_CONTROLS (0.1 % of the variation). */
#define COARSE_CONTROLS 0.09
void jp_fit_coarse_controls(const struct fitctx *c, const double *par, struct jp_fit_result *R)
{
    const struct jp_flight_data *f = c->f;
    if (!f || f->mode != JP_CTL_NONE || !f->x0)
        return;
    char why[256];
    struct jp_model *m = jp_fit_candidate(c->base, c->p, c->np, par, why, sizeof why);
    if (!m)
        return;
    const int nx = jp_model_nx(m), nu = jp_model_nu(m);
    double u0[JP_MAX_NU];
    for (int a = 0; a < nu; a++)
        u0[a] = f->ctl[a] ? f->ctl[a][0] : 0.0;
    struct jp_linear *lin = malloc(sizeof *lin);
    if (lin && jp_linearise(m, f->x0, u0, JP_STENCIL_4, NULL, 0, lin) == JP_OK) {
        gsl_matrix *A = gsl_matrix_alloc((size_t)nx, (size_t)nx);
        for (int i = 0; i < nx; i++)
            for (int j = 0; j < nx; j++)
                gsl_matrix_set(A, (size_t)i, (size_t)j, lin->A[i][j]);
        gsl_vector_complex *ev = gsl_vector_complex_alloc((size_t)nx);
        gsl_eigen_nonsymm_workspace *w = gsl_eigen_nonsymm_alloc((size_t)nx);
        double wmax = 0.0;
        if (gsl_eigen_nonsymm(A, ev, w) == GSL_SUCCESS)
            for (int i = 0; i < nx; i++)
                wmax = fmax(wmax, gsl_complex_abs(gsl_vector_complex_get(ev, (size_t)i)));
        if (wmax * f->dt > COARSE_CONTROLS)
            jp_fit_warn(R, "the recorded controls are sampled every %g s, coarse for the model's "
                        "fastest mode (|lambda| %.3g 1/s at the first sample): replayed open "
                        "loop, their %s between samples misrepresents a control varying at that "
                        "rate by about %.2g %% and biases the estimates; record the controls at "
                        "least every %.2g s, or fly the recorded commands through the "
                        "controller (--controller), which needs no controls",
                        f->dt, wmax, f->hold ? "hold" : "linear interpolation",
                        100.0 * wmax * f->dt * wmax * f->dt / 8.0, COARSE_CONTROLS / wmax);
        gsl_eigen_nonsymm_free(w);
        gsl_vector_complex_free(ev);
        gsl_matrix_free(A);
    }
    free(lin);
    jp_model_free(m);
}

