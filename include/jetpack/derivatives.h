/* Dimensional stability and control derivatives (Padfield style: divided
 * by mass or inertia), read from a linearisation.
 *
 * They are entries of A and B: Xu = d u_dot / d u, Mq = d q_dot / d q,
 * M_eta = d q_dot / d eta, and so on.  With Ixz non-zero the rows p_dot and
 * r_dot of A already combine L and N through the inertia product, so the
 * L and N derivatives here are the textbooks' primed ones,
 * L' = (Izz L + Ixz N) / (Ixx Izz - Ixz^2), N' = (Ixz L + Ixx N) / (...).
 * The throttle acts through the engine lag: Z_thr is 0 and the thrust
 * derivatives are X_Pe, Z_Pe, M_Pe, with Pe_thr = P_max / tau_e.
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
};

/* The table of derivatives; *n gets its length. */
JP_API const struct jp_derivative *jp_derivatives(int *n);

/* The value of d in a linearisation. */
JP_API double jp_derivative_value(const struct jp_linear *lin, const struct jp_derivative *d);

#ifdef __cplusplus
}
#endif

#endif
