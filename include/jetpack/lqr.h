/* Linear-quadratic regulator: the continuous algebraic Riccati equation
 * A'X + XA - X B R^-1 B' X + Q = 0 solved by SLICOT's SB02OD (the method
 * of deflating subspaces: the stable subspace of the extended Hamiltonian
 * pencil, by QZ), the gain K = R^-1 B' X (u = -K x), the closed loop's
 * eigenvalues eig(A - B K), and the gain and phase margins of each control
 * channel with the loop broken at the plant input. */
#ifndef JETPACK_LQR_H
#define JETPACK_LQR_H

#include "jetpack/export.h"
#include "jetpack/linear.h"

#ifdef __cplusplus
extern "C" {
#endif

#define JP_LQR_MAXN JP_LIN_MAXN /* states */
#define JP_LQR_MAXU JP_MAX_NU   /* inputs */

/* jp_lqr's outcome */
enum jp_lqr_status {
    JP_LQR_OK = 0,
    JP_LQR_EINPUT = 1,    /* sizes out of range, a non-finite entry, Q not symmetric
                           * positive semidefinite or R not symmetric positive definite */
    JP_LQR_ESOLVER = 2,   /* SLICOT SB02OD returned INFO != 0 (in info) */
    JP_LQR_EUNSTABLE = 3  /* a solution whose closed loop is not stable: the pair
                           * (A, B) is not stabilisable (or (Q, A) not detectable) */
};

struct jp_lqr {
    int n, m;
    int status;                  /* enum jp_lqr_status */
    char reason[256];            /* "ok", or why not, in words */
    int info;                    /* SB02OD's INFO (0 unless status is JP_LQR_ESOLVER) */
    double rcond;                /* SB02OD's estimate of the reciprocal condition number of
                                  * the stable subspace's U11 (X = U21 U11^-1) */
    double X[JP_LQR_MAXN * JP_LQR_MAXN]; /* the stabilising solution, n x n row-major */
    double K[JP_LQR_MAXU * JP_LQR_MAXN]; /* the gain, m x n row-major */
    double cl_re[JP_LQR_MAXN], cl_im[JP_LQR_MAXN]; /* eig(A - B K), LAPACK dgeev's order */
    double max_real;             /* their largest real part (1/s) */
    double residual;             /* the Riccati equation's residual at X, its largest entry
                                  * against the sum of that entry's terms' magnitudes
                                  * (about 1e-13 normally; loose, 1e-3, for weights many
                                  * orders of magnitude apart); NaN before K */
};

/* The LQR design for xdot = A x + B u (A n x n, B n x m, row-major; n from 1
 * to JP_LQR_MAXN, m from 1 to JP_LQR_MAXU) with the cost integral of
 * x'Qx + u'Ru (Q n x n symmetric positive semidefinite, R m x m symmetric
 * positive definite, no cross term).  The equation is solved in the units
 * the weights make 1 (each state and input scaled by the power of two
 * nearest Q_ii^-1/2, R_jj^-1/2: exact), so that a power in W beside an
 * angle in rad loses no digits.  Fills out (its K, X and closed-loop
 * roots where status is JP_LQR_OK, its reason always) and returns
 * out->status.  jp_lqr keeps no state of its own (SB02OD's Fortran locals
 * are its build's: not checked for threads here). */
JP_API int jp_lqr(int n, int m, const double *A, const double *B, const double *Q,
                  const double *R, struct jp_lqr *out);

/* Gain and phase margins of a single loop L(s) = c (sI - A)^-1 b under
 * negative feedback (the loop closes as A - b c), from its frequency
 * response (freq.h) on nw frequencies spaced logarithmically from w0 to w1
 * (rad/s), each crossing found between two of them refined (Illinois
 * method, in ln w) to the rounding of w:
 *  - phase crossovers, where L(jw) is real and negative: at each the gain
 *    factor 1/|L| would put the loop through -1; for a stable closed loop
 *    the nearest factor above 1 is the upward gain margin, the nearest
 *    below 1 the downward one (dB: +20 log10 of the factor); w = 0 is one
 *    where L(0) = -c A^-1 b is negative (A has no root within
 *    JP_MODES_ZERO of 0, modes.h: else L(0) is infinite or rounding);
 *  - gain crossovers, where |L(jw)| = 1: the phase margin is the smallest
 *    phase change, lag or lead, that puts L(jw) at -1, 180 - |arg L| (deg,
 *    from 0 to 180), the least over the crossovers.
 * A margin with no crossing within [w0, w1] is infinite (gm_up_db +inf,
 * gm_down_db -inf, pm_deg +inf) and its frequency NaN.  Returns 0, or -1
 * if the response cannot be computed (a frequency at an eigenvalue of A,
 * n or nw out of range, w0 or w1 not 0 < w0 < w1). */
struct jp_margins {
    double gm_up_db, w_gm_up;     /* dB (> 0) and rad/s */
    double gm_down_db, w_gm_down; /* dB (< 0) and rad/s */
    double pm_deg, w_pm;          /* deg and rad/s */
    int n_phase_crossings, n_gain_crossings;
};
JP_API int jp_loop_margins(int n, const double *A, const double *b, const double *c, double w0,
                           double w1, int nw, struct jp_margins *out);

/* The loop of a state feedback u = -K x broken at plant input `channel`,
 * the other inputs' loops closed: L(s) = K_i (sI - A_i)^-1 b_i with
 * A_i = A - B K + b_i K_i (b_i column `channel` of B, K_i row `channel` of
 * K), into Ai (n x n row-major), bi and ci (n each). */
JP_API void jp_lqr_broken_loop(int n, int m, const double *A, const double *B, const double *K,
                               int channel, double *Ai, double *bi, double *ci);

/* The margins of channel `channel` of the state feedback (jp_lqr_broken_loop
 * and jp_loop_margins on JP_LQR_MARGIN_NW frequencies from JP_LQR_MARGIN_W0
 * to JP_LQR_MARGIN_W1 rad/s). */
#define JP_LQR_MARGIN_W0 1e-4
#define JP_LQR_MARGIN_W1 1e4
#define JP_LQR_MARGIN_NW 401
JP_API int jp_lqr_margins(int n, int m, const double *A, const double *B, const double *K,
                          int channel, struct jp_margins *out);

#ifdef __cplusplus
}
#endif

#endif
