/* The state-feedback controller's internals shared with sim.c.
 * Library-internal. */
#ifndef JETPACK_STATEFB_INT_H
#define JETPACK_STATEFB_INT_H

#include "jetpack/statefb.h"

/* jp_statefb_integrals, with the size of each derivative's terms (its
 * command and its measurement, for the linearisation's rounding
 * estimate) into size (nz; may be NULL) */
void jp_statefb_integral_terms(const struct jp_statefb *fb, const struct jp_model *m, double V,
                               const double *x, const struct jp_command *cmd, double *dz,
                               double *size);

/* 1 if airspeed V is outside the schedule (of two or more points) */
int jp_statefb_outside(const struct jp_statefb *fb, double V);

#endif
