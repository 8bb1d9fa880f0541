/* The eigen solutions the analyses share inside the library (modes.c,
 * coupling.c, envelope.c): one dgeevx call gives a model's roots, vectors
 * and error bounds for the modes and for the coupling shift at once. */
#ifndef JETPACK_EIG_H
#define JETPACK_EIG_H

#include "jetpack/linear.h"
#include "jetpack/modes.h"

/* The lateral states of the 9-state model (the rest are longitudinal). */
static inline int jp_is_lateral(int state)
{
    return state == JP_V || state == JP_P || state == JP_R || state == JP_PHI;
}

/* jp_eig's roots and vectors (VR, VL may be NULL) by dgeevx, with
 * jp_eig_bounds' bound for entries uncertain by E (bound) and, if bound2
 * is not NULL, the same for entries uncertain by E2 (either E may be
 * NULL: the rounding alone). */
int jp_eigx(int n, const double *A, const double *E, const double *E2, double *wr, double *wi,
            double *VR, double *VL, double *bound, double *bound2);

/* jp_modes_compute_bounded, also handing back the raw roots (wr, wi: n
 * each, LAPACK's order) and their bounds for E2 (bound2), if not NULL. */
int jp_modes_compute_full(int n, const double *A, const double *E, const double *E2,
                          const int *state, const char *const *labels, int n_engines,
                          const double *size, struct jp_modes *out, double *wr, double *wi,
                          double *bound2);

/* The coupling entries' error bounds of lin's n-state reduced A over the
 * states xi: errA where one state is lateral and the other not, 0 in the
 * diagonal blocks (whose errors move both root sets alike); row-major. */
void jp_coupling_errors(const struct jp_linear *lin, int n, const int *xi, double *Ec);

/* jp_coupling_shift from the 9-state A (n x n over the states xi, as
 * jp_reduced_indices and jp_reduce give them), its roots (wr, wi) and
 * their bounds for jp_coupling_errors (bw): the decoupled blocks' roots,
 * the matching and the shift. */
int jp_coupling_shift_roots(int n, const int *xi, const double *A, const double *wr,
                            const double *wi, const double *bw, double *shift,
                            double *re_coupled, double *im_coupled);

#endif
