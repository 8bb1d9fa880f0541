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

#endif
