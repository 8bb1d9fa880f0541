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

/* A function xdot = fn(ctx, x, u) with nx states and nu inputs; returns 0
 * on success. */
typedef int (*jp_linear_fn)(void *ctx, const double *x, const double *u, double *xdot);

enum jp_stencil {
    JP_STENCIL_2 = 2, /* (f(+h) - f(-h)) / 2h */
    JP_STENCIL_4 = 4  /* (8 (f(+h) - f(-h)) - (f(+2h) - f(-2h))) / 12h, the default */
};

#define JP_LIN_MAXN 16
#define JP_LIN_MAXY 16

/* Output names for C and D: any state name ("u", ..., "Pe"), or
 * "airspeed" (m/s), "altitude" (m), "climb_rate" (m/s), "thrust" (N, RH
 * duct), "nz" (normal load factor, -Fz / (m g)). */
JP_API int jp_output_valid(const char *name);
JP_API const char *jp_output_unit(const char *name);

struct jp_linear {
    int nx, nu, ny;
    double x0[JP_LIN_MAXN], u0[JP_LIN_MAXN]; /* operating point */
    double xdot0[JP_LIN_MAXN];               /* f there: the residual */
    double A[JP_LIN_MAXN][JP_LIN_MAXN];      /* A[i][j] = d xdot_i / d x_j */
    double B[JP_LIN_MAXN][JP_LIN_MAXN];      /* B[i][j] = d xdot_i / d u_j */
    double errA[JP_LIN_MAXN][JP_LIN_MAXN];   /* |2-point - 4-point| per entry */
    double errB[JP_LIN_MAXN][JP_LIN_MAXN];
    double hx[JP_LIN_MAXN], hu[JP_LIN_MAXN]; /* the steps used */
    const char *yname[JP_LIN_MAXY];
    double C[JP_LIN_MAXY][JP_LIN_MAXN], D[JP_LIN_MAXY][JP_LIN_MAXN];
    int fevals;
    /* trim check */
    double max_residual;    /* largest |xdot| over u..r dots and Pe dot */
    int max_residual_state; /* which */
    int trimmed;            /* max_residual <= 1e-6 */
};

/* The characteristic size of each state and control of the model, which
 * scales the finite-difference steps (h = 1e-4 size, 1e-7 for the
 * velocities, see linear.c) and the eigenvectors:
 * 1 m/s, 0.1 rad/s, 0.1 rad, 1 m, 1 % of P_max; 0.1 rad for the vanes, 0.01
 * for the throttle.  Many trim values are exactly 0, so |x| is no scale. */
JP_API void jp_linear_sizes(const struct jp_model *m, double xs[JP_NX], double us[JP_NU]);

/* Linearises the model about (x0, u0) with the given stencil and outputs
 * (ny names, may be 0).  Returns JP_OK, or the status of jp_f if the point
 * or a perturbed point is invalid, or JP_ENOTFOUND for an unknown output.
 * Fills lin->trimmed and the largest residual: the caller warns if the
 * point is not trimmed. */
JP_API int jp_linearise(const struct jp_model *m, const double x0[JP_NX],
                        const double u0[JP_NU], enum jp_stencil stencil,
                        const char *const *outputs, int ny, struct jp_linear *lin);

/* The trim check of jp_linearise from the model's derivatives at the
 * point: the largest |xdot| over u..r dots and Pe dot into max_residual
 * and max_residual_state, trimmed if at most 1e-6. */
JP_API void jp_linear_trim_check(const double xdot[JP_NX], struct jp_linear *lin);

/* The same for any function: nx, nu <= JP_LIN_MAXN, steps hx, hu. */
JP_API int jp_linearise_fn(jp_linear_fn fn, void *ctx, int nx, int nu, const double *x0,
                           const double *u0, const double *hx, const double *hu,
                           enum jp_stencil stencil, struct jp_linear *lin);

/* Reduced models: index lists into the full state and control vectors. */
enum jp_reduced { JP_RED_RIGID9, JP_RED_LONG, JP_RED_LAT };

/* Writes the state and control indices of a reduced model (9-state rigid
 * body u v w p q r phi theta Pe with all four controls; longitudinal u w q
 * theta Pe with eta thr; lateral v p r phi with xi zeta) and returns the
 * number of states; *nu gets the number of controls. */
JP_API int jp_reduced_indices(enum jp_reduced which, int xi[JP_NX], int ui[JP_NU], int *nu);

/* Extracts the reduced A (n x n, row-major into Ar) and B (n x nu into Br). */
JP_API int jp_reduce(const struct jp_linear *lin, enum jp_reduced which, double *Ar,
                     double *Br, int *nu);

/* The size of the coupling between the longitudinal and the lateral
 * subsets in the 9-state model: the largest |A| entry from lateral states
 * into longitudinal derivatives (*lat_to_long) and the reverse. */
JP_API void jp_coupling(const struct jp_linear *lin, double *lat_to_long, double *long_to_lat);

#ifdef __cplusplus
}
#endif

#endif
