/* f with the attitude's sines and cosines given: for a caller in the
 * library that needs them too (the simulation: its controller's climb
 * rate and f at the same state), which then computes them once.  Library-
 * internal (not in include/jetpack/): jp_f_wind is the model's interface,
 * and jp_f_wind_sc(m, x, u, w, sc, ...) with sc = jp_attitude_sc's of x
 * is jp_f_wind(m, x, u, w, ...), bit for bit. */
#ifndef JETPACK_ATTITUDE_H
#define JETPACK_ATTITUDE_H

#include "jetpack/model.h"

/* sc = [sin phi, cos phi, sin theta, cos theta, sin psi, cos psi] of x's
 * attitude, as f computes them (an angle of zero exactly: its sine the
 * zero itself, sign kept, and cosine 1, as sin and cos give) */
void jp_attitude_sc(const double x[JP_NX], double sc[6]);

int jp_f_wind_sc(const struct jp_model *m, const double x[JP_NX], const double u[JP_NU],
                 const double wind[3], const double sc[6], double xdot[JP_NX],
                 struct jp_breakdown *bd);

#endif
