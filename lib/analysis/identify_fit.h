/* What the identification's two files share inside the library:
 * identify.c makes the model's predictions of the data, identify_fit.c
 * fits them (identify.h). */
#ifndef JETPACK_IDENTIFY_FIT_H
#define JETPACK_IDENTIFY_FIT_H

#include <stddef.h>

#include "jetpack/identify.h"

/* The model of base with the candidate values par of the parameters p
 * (bounded ones clamped), or NULL with the reason in why. */
struct jp_model *jp_fit_candidate(const struct jp_params *base, const struct jp_fit_param *p,
                                  int np, const double *par, char *why, size_t nwhy);

#include <gsl/gsl_matrix.h>
#include <gsl/gsl_vector.h>

/* A parameter has no effect on the data where a change of it by 100 % (of
 * its starting magnitude) moves the predictions by less than NO_EFFECT_ABS
 * of the measured columns' magnitudes (each at least its characteristic
 * size; RMS over the rows, jp_fit_effect: the same whatever the noises), or by less than NO_EFFECT_REL of what
 * the parameter that moves them most does.  (The trims and flights are
 * deterministic to about 1e-13 of their values, 1e-9 over the 1e-4 steps
 * of the finite differences; a parameter the data do not see gives 0.) */
#define NO_EFFECT_ABS 1e-10
#define NO_EFFECT_REL 1e-9
/* singular values of the equilibrated Jacobian below COMBINATION of the
 * largest name a combination the data cannot separate (an eigenvalue
 * ratio of 1e-6 of the information matrix); below NULL_DIR, a direction
 * the data do not see at all (infinite variance along it) */
#define COMBINATION 1e-3
#define NULL_DIR 1e-8
/* a bounded parameter this close to a bound (of its range) is tested for
 * being held there */
#define NEAR_BOUND 1e-3

/* a parameter moved by the solver, held on a bound, held at its start */
enum { FREE = 0, HELD_BOUND = 1, HELD_NO_EFFECT = 2 };

/* A fit: its data, the columns' noises, the parameters (held or moved by
 * the solver through internal variables z) and the solver's last accepted
 * point.  identify_fit.c solves it, identify_stats.c says what it is
 * worth. */
struct fitctx {
    const struct jp_params *base;
    const struct jp_fit_param *p;
    int np;
    const struct jp_trim_data *d;     /* may be NULL */
    const struct jp_flight_data *f;   /* may be NULL */
    const struct jp_state_data *e;    /* may be NULL */
    int e0, ne;                       /* the equation-error samples: e0 .. e0 + ne - 1 */
    double *xd[JP_EE_NEQ];            /* their measured derivatives */
    int n;                            /* residuals */
    double sigma[JP_FIT_NALL];        /* each column's noise, given or estimated */
    int estimated[JP_FIT_NALL];
    double sigma_dof[JP_FIT_NALL];
    int floored[JP_FIT_NALL];         /* the estimate is the floor, 1e-8 of the column's values */
    double *pred[JP_FIT_NALL];        /* trim columns, then the flight's, the equations' */
    /* the parameters: one held (HELD_BOUND on a bound, HELD_NO_EFFECT at
     * its start) has its value; the others are moved by the solver through
     * z, the free ones in idx's order */
    double scale[JP_FIT_MAXP];
    int held[JP_FIT_MAXP];
    double value[JP_FIT_MAXP], z[JP_FIT_MAXP];
    int nfree, idx[JP_FIT_MAXP];
    /* the solver's accepted point: residuals, Jacobian in z (n x nfree) */
    gsl_vector *fres;
    gsl_matrix *J;
    double penalty;                   /* a rejected trial's residuals */
    int started, failed, fevals, rejected, iterations, info;
    char why[256], why_rejected[256];
};

/* the measured column k of all (trims, flight, equations), its length, or NULL */
const double *jp_fit_measured(const struct fitctx *c, int k, int *n);

/* parameter k's value from its internal variable z, and the derivative of
 * the scaled parameter (value / scale) by z */
double jp_fit_to_par(const struct fitctx *c, int k, double z);
double jp_fit_dq_dz(const struct fitctx *c, int k, double z);

/* The effect of a parameter on the predictions from its column j of J
 * (weighted residuals by the internal variable, dq = d(value / scale) /
 * dz): the RMS over the rows of J_ij sigma_c / dq / max(|measured_c|,
 * the column's characteristic size). */
double jp_fit_effect(const struct fitctx *c, const gsl_matrix *J, size_t j, double dq);

/* The residuals at c->fres, unweighted, relative to their columns'
 * magnitudes (as jp_fit_effect's): RMS over the rows. */
double jp_fit_residual_size(const struct fitctx *c);

/* the name of column col of all for messages */
const char *jp_fit_column_of(int col);

/* appends a warning to R (at most JP_FIT_MAXWARN) */
void jp_fit_warn(struct jp_fit_result *R, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* The SVD of the solver's Jacobian in the scaled parameters with unit-norm
 * columns: A (n x nfree) becomes U, with the column norms cn, singular
 * values S and right vectors V; a column of no effect is zeroed and its
 * effect[j] cleared. */
void jp_fit_jac_svd(const struct fitctx *c, gsl_matrix *A, gsl_matrix *V, gsl_vector *S,
                    double *cn, int *effect);

/* The leverage h_i of each residual (n of them). */
void jp_fit_leverages(const struct fitctx *c, double *h);

/* The statistics at the solution into R: standard errors, correlations,
 * statuses, chi^2 and its test, the noises, the warnings. */
void jp_fit_statistics(struct fitctx *c, struct jp_fit_result *R, int any_estimated);

/* Warns when an open-loop replay's recorded controls are coarse for the
 * model's fastest mode at parameters par. */
void jp_fit_coarse_controls(const struct fitctx *c, const double *par, struct jp_fit_result *R);

#endif
