/* Dimensional stability and control derivatives in Padfield's convention
 * (Helicopter Flight Dynamics, 2nd ed., 4.1): the aerodynamic and
 * propulsive forces and moments per unit mass or inertia, Xu = (1/m) dX/du,
 * Zq = (1/m) dZ/dq, Lv = (1/Ixx) dL/dv, M_eta = (1/Iyy) dM/deta.  The
 * kinematic, gravity and inertial terms of the equations of motion (Zq's
 * U0, Xq's -W0, Xtheta's -g cos theta, Yphi's g cos phi cos theta, the
 * omega x I omega terms of a turn) stay in A and are not part of any
 * derivative; the rotor's gyroscopic moment is (it is the propulsor's).
 * With Ixz non-zero L and N are the textbooks' primed ones,
 * L' = (Izz L + Ixz N) / (Ixx Izz - Ixz^2), N' = (Ixz L + Ixx N) / (...).
 * The table covers every force X, Y, Z and moment L, M, N against every
 * state that f depends on (u v w p q r phi theta psi zg Pe) and the three
 * vanes; the throttle acts only through the engine lag (Pe_dot), so its
 * force and moment derivatives are zero by construction and not listed
 * (B's Pe_dot/thr = P_max / tau_e is the engine's).
 */
#ifndef JETPACK_DERIVATIVES_H
#define JETPACK_DERIVATIVES_H

#include "jetpack/export.h"
#include "jetpack/linear.h"

#ifdef __cplusplus
extern "C" {
#endif

enum jp_deriv_group { JP_DG_LONG, JP_DG_LAT, JP_DG_CROSS, JP_DG_CONTROL };

struct jp_derivative {
    const char *name;  /* "Xu", "M_eta", ... */
    int row;           /* state index of the derivative's row */
    int col;           /* state or control index */
    int is_control;
    int group;         /* enum jp_deriv_group */
    const char *unit;  /* "1/s", "m/(s rad)", ... */
    int classic;       /* one of the derivatives the textbooks list for a symmetric
                        * aircraft: always shown; the others where not zero */
};

/* The jetpack's table of derivatives (controls xi, eta, zeta; one
 * engine); *n gets its length. */
JP_API const struct jp_derivative *jp_derivatives(int *n);

/* The table of an aircraft of any layout: X, Y, Z, L, M, N against u v w p
 * q r phi theta psi zg, each engine's power (X_Pe, or X_Pe_NAME for
 * several engines) and each control that drives a vane, by its name
 * (M_eta, N_zeta; per rad for an angle control, per unit for a fraction);
 * a control that drives only throttles acts through the engine lags and
 * has no column.  For the twin form the same as jp_derivatives. */
#define JP_DERIV_MAX (6 * (10 + JP_MAX_ENGINES + JP_MAX_CONTROLS))
struct jp_derivative_table {
    int n;
    struct jp_derivative d[JP_DERIV_MAX];
    char name[JP_DERIV_MAX][JP_NAME_LEN + 8];
};
JP_API void jp_derivative_table(const struct jp_model *m, struct jp_derivative_table *t);

/* The value of d in a linearisation of the model m (the A or B entry
 * less jp_derivative_inertial); *err (if not NULL) gets its error bound,
 * that of the entry. */
JP_API double jp_derivative_value(const struct jp_model *m, const struct jp_linear *lin,
                                  const struct jp_derivative *d, double *err);

/* The part of A[row][col] at the state x that is not a force or moment:
 * kinematic (-omega x V), gravity (g C[.][2]) and inertial
 * (-I^-1 omega x I omega) terms, in closed form. */
JP_API double jp_derivative_inertial(const struct jp_model *m, const double x[JP_NX], int row,
                                     int col);

#ifdef __cplusplus
}
#endif

#endif
