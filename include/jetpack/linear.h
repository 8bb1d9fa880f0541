/* Linearisation: A = df/dx, B = df/du by central finite differences, and
 * the reduced models a flight-dynamics engineer reads.
 *
 * Like trim, this module drives the model through jp_f only (or through
 * any function of the same shape, jp_linear_fn), so it knows nothing of
 * ducts.
 */
#ifndef JETPACK_LINEAR_H
#define JETPACK_LINEAR_H

#include <stddef.h>

#include "jetpack/export.h"
#include "jetpack/model.h"

#ifdef __cplusplus
extern "C" {
#endif

#define JP_LIN_MAXN (JP_MAX_NX + 4) /* 12 + 8 engines, and a closed loop's 3 actuators */
#define JP_LIN_MAXY 16

/* A function xdot = fn(ctx, x, u) with nx states and nu inputs (and, for
 * jp_linearise_fny, ny outputs written after the nx derivatives); returns
 * 0 on success. */
typedef int (*jp_linear_fn)(void *ctx, const double *x, const double *u, double *xdot);

/* Optional: the size of the terms each of the nx + ny values of fn sums at
 * (x, u) (jp_f_term_scale for the model), for the rounding term of the
 * error estimates; returns 0 on success. */
typedef int (*jp_linear_scale_fn)(void *ctx, const double *x, const double *u, double *scale);

enum jp_stencil {
    JP_STENCIL_2 = 2, /* (f(+h) - f(-h)) / 2h */
    JP_STENCIL_4 = 4  /* (8 (f(+h) - f(-h)) - (f(+2h) - f(-2h))) / 12h, the default */
};

/* How an entry's value was found (the kind arrays of struct jp_linear). */
enum jp_fd_kind {
    JP_FD_SMOOTH = 0,    /* the stencil's central difference: f is smooth across it */
    JP_FD_ONE_SIDED = 1, /* f has a kink within the stencil (|v| in the CP height, a
                          * gear contact, a table node): one-sided differences from the
                          * smooth side, or both sides where they agree */
    JP_FD_KINK = 2       /* the kink is at the point itself and the one-sided
                          * derivatives differ: no derivative exists; the value is their
                          * mean and the estimate covers both */
};

/* "smooth", "one-sided", "kink" */
JP_API const char *jp_fd_kind_name(int kind);

/* Output names for C and D: any state name ("u", ..., "Pe"), or
 * "airspeed" (m/s), "altitude" (m), "climb_rate" (m/s), "thrust" (N, RH
 * duct), "nz" (normal load factor, -Fz / (m g)). */
JP_API int jp_output_valid(const char *name);
JP_API const char *jp_output_unit(const char *name);

struct jp_linear {
    int nx, nu, ny;
    /* of a model's linearisation (jp_linearise): its engines (states
     * JP_PE .. JP_PE + n_engines - 1) and the controls commanding roll,
     * pitch, yaw and climb (the reduced models' inputs); the jetpack's 1
     * and 0, 1, 2, 3 for any other function */
    int n_engines;
    int ctl[4];
    int stencil;                             /* enum jp_stencil used for the values */
    double x0[JP_LIN_MAXN], u0[JP_LIN_MAXN]; /* operating point */
    double xdot0[JP_LIN_MAXN];               /* f there: the residual */
    double A[JP_LIN_MAXN][JP_LIN_MAXN];      /* A[i][j] = d xdot_i / d x_j */
    double B[JP_LIN_MAXN][JP_LIN_MAXN];      /* B[i][j] = d xdot_i / d u_j */
    /* Error bounds per entry: truncation (the 2- against the 4-point
     * stencil, and the step-halving check of both), the rounding of f
     * (a few machine epsilons of the size of its terms over the step), and
     * at a kink the spread of the one-sided derivatives; see linear.c. */
    double errA[JP_LIN_MAXN][JP_LIN_MAXN];
    double errB[JP_LIN_MAXN][JP_LIN_MAXN];
    unsigned char kindA[JP_LIN_MAXN][JP_LIN_MAXN]; /* enum jp_fd_kind per entry */
    unsigned char kindB[JP_LIN_MAXN][JP_LIN_MAXN];
    int n_nonsmooth;                         /* entries of A, B, C, D not JP_FD_SMOOTH */
    double hx[JP_LIN_MAXN], hu[JP_LIN_MAXN]; /* the steps used (powers of two) */
    const char *yname[JP_LIN_MAXY];
    double C[JP_LIN_MAXY][JP_LIN_MAXN], D[JP_LIN_MAXY][JP_LIN_MAXN];
    double errC[JP_LIN_MAXY][JP_LIN_MAXN], errD[JP_LIN_MAXY][JP_LIN_MAXN];
    unsigned char kindC[JP_LIN_MAXY][JP_LIN_MAXN], kindD[JP_LIN_MAXY][JP_LIN_MAXN];
    int fevals;
    char fail_reason[200];                   /* why the linearisation failed, or "" */
    /* trim check */
    double max_residual;    /* largest |xdot| over u..r dots and Pe dot */
    int max_residual_state; /* which */
    int trimmed;            /* max_residual <= 1e-6 */
};

/* The outputs ny (linear.h's names) of the model at x with derivatives xdot
 * and breakdown b, into y; returns JP_OK or JP_ENOTFOUND. */
JP_API int jp_output_values(const struct jp_model *m, const double *x, const double *xdot,
                            const struct jp_breakdown *b, const char *const *outputs, int ny,
                            double *y);

/* The sizes of the terms each output sums (for the rounding estimate),
 * from S (jp_f_term_scale) and the breakdown b at x. */
JP_API void jp_output_scales(const struct jp_model *m, const double *x, const double *S,
                             const struct jp_breakdown *b, const char *const *outputs, int ny,
                             double *Sy);

/* The finite-difference steps jp_linearise starts from (before rounding to
 * powers of two): 1e-4 of jp_linear_sizes, 1e-7 for the velocities. */
JP_API void jp_linear_steps(const struct jp_model *m, double hx[JP_MAX_NX],
                            double hu[JP_MAX_NU]);

/* The characteristic size of each state and control of the model, which
 * scales the finite-difference steps (h = 1e-4 size, 1e-7 for the
 * velocities, see linear.c) and the eigenvectors:
 * 1 m/s, 0.1 rad/s, 0.1 rad, 1 m, 1 % of each engine's P_max; 0.1 rad for
 * an angle control (the vanes), 0.01 for a fraction (the throttle).  Many
 * trim values are exactly 0, so |x| is no scale.  jp_model_nx and
 * jp_model_nu entries. */
JP_API void jp_linear_sizes(const struct jp_model *m, double xs[JP_MAX_NX], double us[JP_MAX_NU]);

/* Linearises the model about (x0, u0) with the given stencil and outputs
 * (ny names, may be 0).  Returns JP_OK, or the status of jp_f if the point
 * or a perturbed point is invalid, or JP_ENOTFOUND for an unknown output.
 * Fills lin->trimmed and the largest residual: the caller warns if the
 * point is not trimmed.  A is jp_model_nx square, B has jp_model_nu
 * columns; the layout needs four controls, one per axis
 * (jp_model_axis_controls), for the reduced models. */
JP_API int jp_linearise(const struct jp_model *m, const double *x0,
                        const double *u0, enum jp_stencil stencil,
                        const char *const *outputs, int ny, struct jp_linear *lin);

/* The trim check of jp_linearise from the model's derivatives at the
 * point: the largest |xdot| over u..r dots and every engine's Pe dot
 * (lin->n_engines) into max_residual and max_residual_state, trimmed if at
 * most 1e-6. */
JP_API void jp_linear_trim_check(const double *xdot, struct jp_linear *lin);

/* The same for any function: nx, nu <= JP_LIN_MAXN, steps hx, hu (rounded
 * to powers of two, so that x +- h is exact).  The rounding term of the
 * error estimates takes |f| as the size of f's terms. */
JP_API int jp_linearise_fn(jp_linear_fn fn, void *ctx, int nx, int nu, const double *x0,
                           const double *u0, const double *hx, const double *hu,
                           enum jp_stencil stencil, struct jp_linear *lin);

/* The same with ny outputs (fn writes nx + ny values: C, D) and, if scale
 * is not NULL, the size of f's terms for the rounding estimate. */
JP_API int jp_linearise_fny(jp_linear_fn fn, jp_linear_scale_fn scale, void *ctx, int nx,
                            int nu, int ny, const double *x0, const double *u0,
                            const double *hx, const double *hu, enum jp_stencil stencil,
                            struct jp_linear *lin);

/* Reduced models: index lists into the full state and control vectors. */
enum jp_reduced { JP_RED_RIGID9, JP_RED_LONG, JP_RED_LAT };

/* Writes the state and control indices of a reduced model of lin (the
 * rigid body u v w p q r phi theta and every engine's Pe, with all four
 * controls by axis roll, pitch, yaw, climb: the jetpack's 9 states and xi
 * eta zeta thr; longitudinal u w q theta and the engines with the pitch
 * and climb controls; lateral v p r phi with the roll and yaw controls)
 * and returns the number of states; *nu gets the number of controls. */
JP_API int jp_reduced_indices(const struct jp_linear *lin, enum jp_reduced which, int *xi,
                              int *ui, int *nu);

/* Extracts the reduced A (n x n, row-major into Ar) and B (n x nu into Br). */
JP_API int jp_reduce(const struct jp_linear *lin, enum jp_reduced which, double *Ar,
                     double *Br, int *nu);

/* The largest |A| entry from lateral states into longitudinal derivatives
 * (*lat_to_long) and the reverse, in the 9-state model: zero exactly when
 * the two sets decouple (mixed units: a test of exact decoupling, not a
 * measure of its size; see jp_coupling_shift). */
JP_API void jp_coupling(const struct jp_linear *lin, double *lat_to_long, double *long_to_lat);

/* The coupling between the longitudinal (u w q theta Pe) and lateral
 * (v p r phi) subsets of the 9-state model, as what it does to the roots:
 * the eigenvalues of the 9-state A against those of A with the two
 * coupling blocks set to zero, matched one to one (nearest first).
 * *shift is the largest |lambda - lambda_decoupled| (1/s) among the
 * pairs that lie further apart than their error bounds (jp_eig_bounds:
 * each root's rounding, and for the coupled root the move that the
 * coupling entries' errA allow), 0 if no pair does: a shift at the
 * eigenvalues' rounding level (a quad's 4e-15 1/s) is no coupling that A
 * resolves.  The coupled root that moved most goes to *re_coupled,
 * *im_coupled (either may be NULL; NaN when the shift is 0).  Returns 0
 * or LAPACK's info. */
JP_API int jp_coupling_shift(const struct jp_linear *lin, double *shift, double *re_coupled,
                             double *im_coupled);

/* A root of the reduced model `which` (long or lat) that the 9-state model
 * does not have: matched one to one to the nearest coupled roots, one that
 * lies on the other side of the imaginary axis from its match (re beyond
 * +-JP_MODES_ZERO, or neutral against not), or that is unstable on either
 * side and real against complex (a divergence where the coupled model
 * has an oscillation).  Returns 1 and writes both roots (1/s) if there is
 * one, 0 if not, or < 0 if LAPACK failed. */
JP_API int jp_reduced_crossing(const struct jp_linear *lin, enum jp_reduced which,
                               double *re_reduced, double *im_reduced, double *re_coupled,
                               double *im_coupled);

#ifdef __cplusplus
}
#endif

#endif
