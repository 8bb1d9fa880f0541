/* Ducted-fan momentum theory (doc/model.md section 4), exposed for analyses
 * and tests. */
#ifndef JETPACK_DUCT_H
#define JETPACK_DUCT_H

#include "jetpack/export.h"
#include "jetpack/model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Thrust and flow of one duct with rotor area Ar (m^2), expansion ratio eps,
 * air density rho, shaft power into the duct Pd >= 0 (W) and axial inflow V1
 * (m/s): the root of (13), found as the unique root V4 >= |V1| of the
 * exit-velocity form by bracketed Newton steps (duct_thrust.c says why it
 * is the physical one and why the steps converge); Pd = 0 is the limit
 * Pd -> 0+.  Fills out; returns JP_OK or JP_EPARAM for Pd < 0 or
 * non-positive rho, Ar, eps. */
JP_API int jp_duct_momentum(double rho, double Ar, double eps, double Pd, double V1,
                            struct jp_duct_flow *out);

/* The same from the cubic of (13) in Td, solved with gsl_poly_solve_cubic:
 * the smallest Td >= 0 satisfying the unsquared (13), polished by Newton
 * steps (the reference the tests hold jp_duct_momentum to). */
JP_API int jp_duct_momentum_cubic(double rho, double Ar, double eps, double Pd, double V1,
                                  struct jp_duct_flow *out);

/* The same from the exit-velocity form V4^3 - V1^2 V4 - 2 Pd / k = 0
 * (k = rho Ar eps), root V4 >= |V1|: the independent cross-check. */
JP_API int jp_duct_momentum_exit_form(double rho, double Ar, double eps, double Pd,
                                      double V1, struct jp_duct_flow *out);

/* The ideal power of (13) for thrust Td at inflow V1. */
JP_API double jp_duct_power(double rho, double Ar, double eps, double Td, double V1);

/* The induced velocity at the rotor in hover for thrust Td, from (11) at
 * V1 = 0: v_h = sqrt(eps Td / (rho Ar)) (m/s; 0 for Td <= 0). */
JP_API double jp_duct_hover_induced(double rho, double Ar, double eps, double Td);

/* Momentum theory's validity in descent.  Leishman, Principles of
 * Helicopter Aerodynamics (2nd ed., 2006), section 2.14 and Fig. 2.20:
 * the momentum-theory solution does not exist in axial descent for
 * -2 <= V_c / v_h <= 0 (the vortex-ring and turbulent-wake states), v_h the
 * hover induced velocity.  Applied per duct to its axial inflow, with
 * V_c = V1 and v_h of jp_duct_hover_induced at the duct's thrust, whatever
 * the edgewise speed (conservative).  Returns the number of ducts of the
 * breakdown b in that range (V1 < 0 and V1 >= -2 v_h; V1 within 1e-9 v_h
 * of 0, a rounding's, as a simulated hover's, is no descent) and, if there are
 * any, writes one line into msg (if not NULL) naming them with V1 / v_h. */
JP_API int jp_vortex_ring(const struct jp_model *m, const struct jp_breakdown *b, char *msg,
                          size_t msglen);

#ifdef __cplusplus
}
#endif

#endif
