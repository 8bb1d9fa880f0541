/* The speed (or attitude) envelope: trims, linearisations and modes along
 * a list of operating points, with mode names carried from point to point
 * by eigenvector matching through intermediate points. */
#ifndef JETPACK_ENVELOPE_H
#define JETPACK_ENVELOPE_H

#include "jetpack/export.h"
#include "jetpack/linear.h"
#include "jetpack/model.h"
#include "jetpack/modes.h"
#include "jetpack/trim.h"

#ifdef __cplusplus
extern "C" {
#endif

struct jp_envelope_point {
    double value;                 /* the swept value: speed (m/s) or theta (rad) */
    struct jp_trim_result trim;
    struct jp_linear lin;         /* the full linearisation (13 states, or the closed loop's) */
    struct jp_modes modes;        /* of the reduced model */
    int ok;                       /* trimmed and linearised */
    char reason[256];             /* "ok", or why not: the trim's reason, or the failure
                                   * of the linearisation or eigenvalue solver */
    /* jp_coupling_shift(&lin, ...), computed with the modes from their
     * own roots (the same numbers, one eigen solution less); set where
     * has_coupling is 1: an open loop with the 9-state modes */
    int has_coupling;
    double coupling_shift, coupling_re, coupling_im;
};

/* What an envelope run does at each point. */
struct jp_envelope_options {
    double max_step;          /* largest step between tracking points (0: none) */
    enum jp_reduced which;    /* the reduced model for the modes */
    int mode;                 /* JP_CTL_NONE (open loop) or a controller (control.h) */
    const struct jp_statefb *statefb; /* mode JP_CTL_STATEFB's controller (statefb.h):
                                       * jp_linearise_closed_loop_fb, its integral
                                       * states among the modes' */
    enum jp_stencil stencil;  /* finite-difference stencil of the linearisation */
    const char *const *outputs; /* ny output names for C and D (linear.h), may be NULL */
    int ny;
    /* called after each point with the points done and their number (a
     * user's progress; out[0 .. done-1] are final); NULL: none */
    void (*progress)(void *ctx, const struct jp_envelope_point *out, int done, int total);
    void *progress_ctx;
};

/* n zeroed points for the runs below (55 KB each), NULL if n < 1 or out of
 * memory; free them with jp_envelope_points_free.  Many points are mapped
 * on huge pages where the kernel offers them (Linux), with a page fault a
 * 2 MB instead of one a 4 KB: 281 points fault about 10 times, not 3,800.
 * An array of the caller's own works as well. */
JP_API struct jp_envelope_point *jp_envelope_points_new(int n);
JP_API void jp_envelope_points_free(struct jp_envelope_point *p);

/* Defaults: tracking every 0.1, rigid-body model, open loop, 4-point
 * stencil, no outputs. */
JP_API void jp_envelope_options_init(struct jp_envelope_options *o);

/* The envelope with the given options; see jp_envelope. */
JP_API int jp_envelope_run(const struct jp_model *m, const struct jp_opspec *base,
                           const double *values, int n, const struct jp_envelope_options *o,
                           struct jp_envelope_point *out);

/* For each values[k] (speeds for LEVEL_SPEED and GENERAL specs, theta in
 * rad for LEVEL_PITCH) trims base with that value (warm-started), linearises
 * and computes the modes of the reduced model `which`.  Between points it
 * tracks the modes through intermediate operating points no further than
 * max_step apart (0: no intermediate points), so that a mode keeps its name
 * while it changes shape.  A point that does not trim has ok = 0 and
 * restarts the names.  Returns the number of points that are ok. */
JP_API int jp_envelope(const struct jp_model *m, const struct jp_opspec *base,
                       const double *values, int n, double max_step, enum jp_reduced which,
                       struct jp_envelope_point *out);

/* The same for the aircraft with its controller (mode, control.h): the
 * closed-loop linearisation about each trim (sim.h), its modes over the
 * reduced states and, with an actuator lag, the three vane states. */
JP_API int jp_envelope_closed(const struct jp_model *m, const struct jp_opspec *base,
                              const double *values, int n, double max_step,
                              enum jp_reduced which, int mode, struct jp_envelope_point *out);

#ifdef __cplusplus
}
#endif

#endif
