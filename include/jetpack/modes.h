/* Modal analysis: eigenvalues and eigenvectors (LAPACKE dgeev), the
 * damp-style table of each mode, participation factors, dominant states, a
 * name from them, and names carried across speeds by eigenvector matching.
 */
#ifndef JETPACK_MODES_H
#define JETPACK_MODES_H

#include "jetpack/export.h"
#include "jetpack/linear.h"
#include "jetpack/model.h"

#ifdef __cplusplus
extern "C" {
#endif

#define JP_MODES_MAXN JP_LIN_MAXN

/* Real and imaginary parts smaller than this (1/s) are reported as 0: a
 * neutral root (the yaw mode of the paper's model) comes out of a
 * finite-difference A as +-1e-8 or so, which is noise, not a divergence. */
#define JP_MODES_ZERO 1e-7

/* Eigenvalues of the n x n row-major matrix A (n <= JP_MODES_MAXN), with
 * right (VR) and left (VL) eigenvectors in LAPACK's packing: for a complex
 * pair j, j+1 the columns j and j+1 hold the real and imaginary parts of
 * the vector of wr[j] + i wi[j] (wi[j] > 0).  VR, VL may be NULL.  Returns
 * 0, or LAPACK's info. */
JP_API int jp_eig(int n, const double *A, double *wr, double *wi, double *VR, double *VL);

/* Eigenvalues of the n x n row-major A with an error bound for each
 * (bound[j], 1/s): LAPACK's bound on the rounding of the computed
 * eigenvalue (n EPS ||A|| / s(lambda), A balanced, s the reciprocal
 * condition number from dgeevx: LAPACK Users' Guide 4.8.1.1, with n for
 * its p(n)) and, if E is not NULL, the first-order
 * move that A's entries allow if each is uncertain by E (row-major, >= 0):
 * |y|^T E |x| / |y^H x| for the unit right and left vectors x, y.  Returns
 * 0, or LAPACK's info. */
JP_API int jp_eig_bounds(int n, const double *A, const double *E, double *wr, double *wi,
                         double *bound);

/* The damp-style numbers of one eigenvalue, as MATLAB's damp: damping
 * -cos(angle(lambda)) (1 for a stable real root, -1 for an unstable one
 * or for 0), natural frequency |lambda|, damped frequency |im|, period
 * 2 pi / |im| (inf if real), time constant -1 / re (negative if unstable,
 * inf if re = 0), time to half amplitude ln 2 / -re (inf unless re < 0),
 * time to double ln 2 / re (inf unless re > 0). */
struct jp_damp {
    double damping, wn, wd, period, tau, t_half, t_double;
};
JP_API void jp_damp(double re, double im, struct jp_damp *d);

struct jp_mode {
    double re, im;                     /* eigenvalue; im >= 0 (one per pair) */
    struct jp_damp d;
    double participation[JP_MODES_MAXN]; /* per state, summing to 1 */
    int n_dominant;
    int dominant[4];                   /* state positions, largest first */
    double vre[JP_MODES_MAXN], vim[JP_MODES_MAXN]; /* right vector, scaled, unit norm */
    int id;                            /* track: the same integer for the same mode at
                                        * neighbouring points of a curve (jp_modes_track) */
    char name[64];                     /* the name at this point, unique at the point */
    char rule[64];                     /* the same (kept for callers of 0.1) */
    double err;                        /* the root's error bound, 1/s (jp_eig_bounds: its
                                        * rounding, and with jp_modes_compute_bounded the
                                        * move that A's entry errors allow); a part of re,
                                        * im within it is given as 0 */
};

struct jp_modes {
    int n;                        /* states */
    int state[JP_MODES_MAXN];     /* their indices in the model's state vector */
    char label[JP_MODES_MAXN][JP_NAME_LEN + 8]; /* their names ("u", ..., "Pe_front") */
    int n_engines;                /* states JP_PE .. JP_PE + n_engines - 1 are engine powers */
    int n_modes;                  /* one per real root or complex pair */
    struct jp_mode mode[JP_MODES_MAXN];
};

/* Modes of the n x n row-major A over the given states (indices into the
 * model's state vector, for names), eigenvectors scaled by size[] (the
 * characteristic size of each state, for comparable units).  Modes are
 * sorted by real part, largest (least stable) first, and named from their
 * dominant states.  Returns 0 or LAPACK's info. */
JP_API int jp_modes_compute(int n, const double *A, const int *state, const double *size,
                            struct jp_modes *out);

/* The same for a model of any layout: the states' names (labels[k] of
 * state[k]) and the number of engines (states JP_PE .. JP_PE + n_engines -
 * 1 are engine powers; a state index beyond, an actuator of a closed
 * loop).  jp_modes_compute is this with the jetpack's names and one
 * engine. */
JP_API int jp_modes_compute_ex(int n, const double *A, const int *state,
                               const char *const *labels, int n_engines, const double *size,
                               struct jp_modes *out);

/* The same for an A whose entries are uncertain by E (row-major, >= 0; a
 * linearisation's errA, or NULL): each root's error bound (mode.err) adds
 * the first-order move that E allows, and a real or imaginary part within
 * it is 0, so a root that A cannot tell from zero is neutral and a pair
 * that it cannot tell from real roots is not called an oscillation.  The
 * envelope (envelope.h) passes the linearisation's errA. */
JP_API int jp_modes_compute_bounded(int n, const double *A, const double *E, const int *state,
                                    const char *const *labels, int n_engines,
                                    const double *size, struct jp_modes *out);

/* "oscillation" for a complex pair (im != 0), "subsidence" for a stable
 * real root, "divergence" for an unstable one, "neutral" for 0. */
JP_API const char *jp_mode_kind(double re, double im);

/* The name of a mode from its dominant states and its root, whatever the
 * neighbouring points: a base from the dominant states ("pitch", "roll",
 * "yaw", "heave", "speed", "sideslip", "engine lag", "pitch-roll
 * gyroscopic", "coupled pitch-roll") and the kind of jp_mode_kind ("heave
 * subsidence", "pitch oscillation"; "neutral yaw mode" for a zero root), or
 * the kind with the dominant states ("divergence (u theta)").  At one
 * point jp_modes_compute makes the names unique: two modes of one name get
 * their dominant states added ("roll subsidence (p phi)"). */
JP_API void jp_mode_name(const struct jp_modes *ms, const struct jp_mode *m, char *out,
                         size_t n);

/* Modal assurance criterion |a^H b|^2 / (|a|^2 |b|^2) of two modes' vectors:
 * 1 for the same shape, 0 for orthogonal. */
JP_API double jp_mode_mac(const struct jp_mode *a, const struct jp_mode *b, int n);

/* Carries the track ids from prev (a neighbouring point) to cur by the
 * best one-to-one eigenvector matches (MAC > 0.5); a mode without a match
 * gets a new id (from *next_id).  Names are not changed: a name belongs to
 * its point, the id to the curve. */
JP_API void jp_modes_track(const struct jp_modes *prev, struct jp_modes *cur, int *next_id);

#ifdef __cplusplus
}
#endif

#endif
