/* The library's own: the modes of one linearisation as the envelope
 * computes and names them (envelope.c), for the sweep's closed loops;
 * fb: a controller file's closed loop (its integral states' names), or
 * NULL. */
#ifndef JETPACK_ENVELOPE_MODES_H
#define JETPACK_ENVELOPE_MODES_H

#include "jetpack/envelope.h"
#include "jetpack/statefb.h"

int jp_envelope_modes(const struct jp_model *m, const struct jp_linear *lin, enum jp_reduced which,
                      int mode, const struct jp_statefb *fb, struct jp_modes *ms,
                      struct jp_envelope_point *cp);

#endif
