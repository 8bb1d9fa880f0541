/* The trim's solver inside the library: the problem (trim.c sets it up
 * from an operating-point spec and reads its result), its residuals and
 * the two ways to zero them, Newton on the square system and NLopt's
 * search (trim_solve.c). */
#ifndef JETPACK_TRIM_SOLVE_H
#define JETPACK_TRIM_SOLVE_H

#include "jetpack/trim.h"

#define TOL 1e-9      /* converged: every residual acceleration at most this */
#define POLISH 1e-12  /* Newton goes on to this while the residual still falls */
#define NMAX 6

/* The trim problem: which variables are free, their bounds, which
 * accelerations are the residuals. */
struct problem {
    const struct jp_model *m;
    const struct jp_opspec *s;
    int n;                  /* free variables = residuals */
    int var[NMAX];
    double lo[NMAX], hi[NMAX];
    int res[NMAX];          /* state indices of the residual derivatives */
    int fevals;
    int bad;                /* jp_f failed (invalid input) during the search */
    int nx, nu;             /* the model's state and control counts */
    int ctl[4];             /* the controls commanding roll, pitch, yaw, climb: the trim's
                             * xi, eta, zeta, thr */
};

/* Which free variable of z sits on a bound (-1 if none): the throttle at
 * full power first, then a vane, then anything else; *side is -1 or +1. */
int trim_at_bound(const struct problem *P, const double *z, int *side);

/* The full state and controls from the free variables (unscaled). */
void trim_build(const struct problem *P, const double *z, double *x, double *u);

/* Damped Newton on every residual from z (at most maxit steps): returns
 * the steps taken, *rinf the largest residual at the end. */
int trim_newton(struct problem *P, double *z, double *rinf, int maxit);

/* With variable `at` pinned on its bound, balance every residual but the
 * one it holds (Newton on the rest).  Returns 1 if that converged and the
 * unconstrained Newton step from there would push the variable further
 * out (so no trim lies inside: the bound is active); z is then the
 * pinned point. */
int trim_pinned(struct problem *P, double *z, int at, int side, int *iters);

/* Residuals at unscaled z into r, f into xdot (if not NULL) and its
 * breakdown into bd (if not NULL: the same xdot, bit for bit); returns 0,
 * or -1 if f rejected the point. */
int trim_residual_bd(struct problem *P, const double *z, double *r, double *xdot,
                     struct jp_breakdown *bd);

/* NLopt's BOBYQA on the sum of squared residuals in the scaled variables,
 * from z (updated); returns its objective evaluations. */
int trim_search(struct problem *P, double *z);

#endif
