/* The controllers with the attitude's sines and cosines given
 * (../model/attitude.h's jp_attitude_sc of x): the simulation computes
 * them once for its controller and f.  Library-internal; with sc of x,
 * jp_control_sc is jp_control and jp_climb_rate_sc jp_climb_rate, bit
 * for bit (control.h). */
#ifndef JETPACK_CONTROL_SC_H
#define JETPACK_CONTROL_SC_H

#include "jetpack/control.h"

double jp_climb_rate_sc(const double sc[6], const double x[JP_NX]);
void jp_control_sc(const struct jp_model *m, int mode, const double *x, const double sc[6],
                   const struct jp_command *cmd, const double *u_trim, double *u);

#endif
