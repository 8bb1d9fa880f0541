/* The linear-quadratic regulator and loop margins; see lqr.h.  The
 * Riccati equation is SLICOT's (SB02OD, Fortran: column-major arrays,
 * every argument by reference, the CHARACTER arguments' lengths as
 * hidden size_t arguments at the end); K and the checks by LAPACK. */
#include <float.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include <lapacke.h>

#include "jetpack/freq.h"
#include "jetpack/lqr.h"
#include "jetpack/modes.h"

/* SLICOT 5.0's SB02OD (libslicot). */
extern void sb02od_(const char *dico, const char *jobb, const char *fact, const char *uplo,
                    const char *jobl, const char *sort, const int *n, const int *m, const int *p,
                    const double *a, const int *lda, const double *b, const int *ldb,
                    const double *q, const int *ldq, const double *r, const int *ldr,
                    const double *l, const int *ldl, double *rcond, double *x, const int *ldx,
                    double *alfar, double *alfai, double *beta, double *s, const int *lds,
                    double *t, const int *ldt, double *u, const int *ldu, const double *tol,
                    int *iwork, double *dwork, const int *ldwork, int *bwork, int *info,
                    size_t dico_len, size_t jobb_len, size_t fact_len, size_t uplo_len,
                    size_t jobl_len, size_t sort_len);

#define NMAX JP_LQR_MAXN
#define MMAX JP_LQR_MAXU
#define EXT (2 * NMAX + MMAX) /* the extended pencil's order */

static int fail(struct jp_lqr *o, int status, const char *what, const char *why)
{
    o->status = status;
    snprintf(o->reason, sizeof o->reason, "%s %s", what, why);
    return status;
}

/* the words for SB02OD's INFO (its documentation's, with what they mean
 * for a design) */
static const char *sb02od_reason(int info)
{
    switch (info) {
    case 1:
        return "the extended Hamiltonian pencil is singular (SLICOT SB02OD INFO = 1)";
    case 2:
        return "the QZ algorithm failed (SLICOT SB02OD INFO = 2)";
    case 3:
        return "reordering the generalised eigenvalues failed (SLICOT SB02OD INFO = 3)";
    case 4:
        return "rounding moved eigenvalues of the Hamiltonian pencil across the imaginary "
               "axis after reordering: roots on or near it (an uncontrollable or undetectable "
               "mode there; SLICOT SB02OD INFO = 4)";
    case 5:
        return "the stable deflating subspace of the Hamiltonian pencil does not have the "
               "number of states as its dimension: a mode on the imaginary axis that the "
               "inputs do not reach or Q does not see (not stabilisable or not detectable; "
               "SLICOT SB02OD INFO = 5)";
    case 6:
        return "the stable subspace's U11 is singular: no stabilising solution X (not "
               "stabilisable or not detectable; SLICOT SB02OD INFO = 6)";
    default:
        return "SLICOT SB02OD failed";
    }
}

int jp_lqr(int n, int m, const double *A, const double *B, const double *Q, const double *R,
           struct jp_lqr *o)
{
    memset(o, 0, sizeof *o);
    o->n = n;
    o->m = m;
    o->max_real = NAN;
    o->residual = NAN;
    if (n < 1 || n > NMAX || m < 1 || m > MMAX) {
        o->status = JP_LQR_EINPUT;
        snprintf(o->reason, sizeof o->reason,
                 "%d states and %d inputs: expected 1 to %d states and 1 to %d inputs", n, m,
                 NMAX, MMAX);
        return o->status;
    }
    /* every entry finite; Q and R symmetric */
    for (int i = 0; i < n * n; i++)
        if (!isfinite(A[i]) || !isfinite(Q[i]))
            return fail(o, JP_LQR_EINPUT, isfinite(A[i]) ? "Q" : "A",
                        "has an entry that is not finite");
    for (int i = 0; i < n * m; i++)
        if (!isfinite(B[i]))
            return fail(o, JP_LQR_EINPUT, "B", "has an entry that is not finite");
    for (int i = 0; i < m * m; i++)
        if (!isfinite(R[i]))
            return fail(o, JP_LQR_EINPUT, "R", "has an entry that is not finite");
    for (int i = 0; i < n; i++)
        for (int j = 0; j < i; j++)
            if (Q[i * n + j] != Q[j * n + i])
                return fail(o, JP_LQR_EINPUT, "Q", "is not symmetric");
    for (int i = 0; i < m; i++)
        for (int j = 0; j < i; j++)
            if (R[i * m + j] != R[j * m + i])
                return fail(o, JP_LQR_EINPUT, "R", "is not symmetric");
    /* R positive definite (Cholesky), Q positive semidefinite (its least
     * eigenvalue not below the rounding of its largest) */
    double Rc[MMAX * MMAX], Qc[NMAX * NMAX], ev[NMAX];
    memcpy(Rc, R, sizeof(double) * (size_t)(m * m));
    if (LAPACKE_dpotrf(LAPACK_ROW_MAJOR, 'U', m, Rc, m) != 0)
        return fail(o, JP_LQR_EINPUT, "R",
                    "is not positive definite: a control with no weight (or a negative one) "
                    "has no optimal gain");
    memcpy(Qc, Q, sizeof(double) * (size_t)(n * n));
    if (LAPACKE_dsyev(LAPACK_ROW_MAJOR, 'N', 'U', n, Qc, n, ev) != 0)
        return fail(o, JP_LQR_EINPUT, "Q:", "the symmetric eigenvalue solver failed");
    const double qmax = fmax(fabs(ev[0]), fabs(ev[n - 1]));
    if (ev[0] < -(double)n * DBL_EPSILON * qmax) {
        o->status = JP_LQR_EINPUT;
        snprintf(o->reason, sizeof o->reason,
                 "Q is not positive semidefinite: it has the eigenvalue %.3g", ev[0]);
        return o->status;
    }

    /* The problem in scaled units, x = S xs, u = T us, S and T diagonal
     * powers of two (exact: no rounding): each state and input in the
     * unit its weight makes 1 (s_i = 2^round(log2(Q_ii^-1/2)), 1 where
     * Q_ii = 0; t_j from R_jj), so that a state in W and one in rad are
     * alike.  As = S^-1 A S, Bs = S^-1 B T, Qs = S Q S, Rs = T R T; then
     * X = S^-1 Xs S^-1 and K = T Ks S^-1.  Unscaled, an engine's power in
     * W against angles in rad left residuals of 1e-5 of the Riccati
     * equation's terms (the quad). */
    double sx[NMAX], su[MMAX];
    for (int i = 0; i < n; i++)
        sx[i] = Q[i * n + i] > 0.0 ? exp2(round(-0.5 * log2(Q[i * n + i]))) : 1.0;
    for (int j = 0; j < m; j++)
        su[j] = exp2(round(-0.5 * log2(R[j * m + j])));
    /* SB02OD: continuous, B and R given, Q and R not factored, upper
     * triangles, no cross term, stable eigenvalues first */
    double a[NMAX * NMAX], b[NMAX * MMAX], q[NMAX * NMAX], r[MMAX * MMAX], x[NMAX * NMAX];
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < n; j++) {
            a[j * n + i] = A[i * n + j] * sx[j] / sx[i];
            q[j * n + i] = Q[i * n + j] * sx[i] * sx[j];
        }
        for (int j = 0; j < m; j++)
            b[j * n + i] = B[i * m + j] * su[j] / sx[i];
    }
    for (int i = 0; i < m; i++)
        for (int j = 0; j < m; j++)
            r[j * m + i] = R[i * m + j] * su[i] * su[j];
    static const double l_unused[1] = {0.0};
    const int ldl = 1, p = 1, ld2n = 2 * n, ldext = 2 * n + m;
    const int ldwork = 16 * NMAX + 3 * MMAX + 7 * (2 * NMAX + 1) + 16;
    const double tol = 0.0; /* SLICOT's default: EPS */
    double alfar[2 * NMAX], alfai[2 * NMAX], beta[2 * NMAX];
    double s[EXT * EXT], t[EXT * 2 * NMAX], u[4 * NMAX * NMAX], dwork[ldwork];
    int iwork[2 * NMAX + MMAX], bwork[2 * NMAX], info = 0;
    double rcond = 0.0;
    sb02od_("C", "B", "N", "U", "Z", "S", &n, &m, &p, a, &n, b, &n, q, &n, r, &m, l_unused, &ldl,
            &rcond, x, &n, alfar, alfai, beta, s, &ldext, t, &ldext, u, &ld2n, &tol, iwork, dwork,
            &ldwork, bwork, &info, 1, 1, 1, 1, 1, 1);
    o->rcond = rcond;
    o->info = info;
    if (info != 0) {
        o->status = JP_LQR_ESOLVER;
        if (info < 0)
            snprintf(o->reason, sizeof o->reason,
                     "SLICOT SB02OD rejected its argument %d (INFO = %d)", -info, info);
        else
            snprintf(o->reason, sizeof o->reason, "%s", sb02od_reason(info));
        return o->status;
    }
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++)
            o->X[i * n + j] = x[j * n + i] / (sx[i] * sx[j]);

    /* Ks = Rs^-1 Bs' Xs (Rs Ks = Bs' Xs by Rs's Cholesky factor), K = T Ks S^-1 */
    double bx[MMAX * NMAX], rs[MMAX * MMAX];
    for (int i = 0; i < m; i++) {
        for (int j = 0; j < m; j++)
            rs[i * m + j] = R[i * m + j] * su[i] * su[j];
        for (int j = 0; j < n; j++) {
            double acc = 0.0;
            for (int k = 0; k < n; k++)
                acc += B[k * m + i] * su[i] / sx[k] * x[j * n + k];
            bx[i * n + j] = acc;
        }
    }
    if (LAPACKE_dpotrf(LAPACK_ROW_MAJOR, 'U', m, rs, m) != 0
        || LAPACKE_dpotrs(LAPACK_ROW_MAJOR, 'U', m, n, rs, m, bx, n) != 0)
        return fail(o, JP_LQR_EINPUT, "R:", "the Cholesky solve failed");
    for (int i = 0; i < m; i++)
        for (int j = 0; j < n; j++)
            o->K[i * n + j] = su[i] * bx[i * n + j] / sx[j];

    /* the Riccati residual A'X + XA - XBK + Q (X B R^-1 B' X = X B K), each
     * entry (i, j) against sqrt(s_ii s_jj), s the sum of an entry's terms'
     * magnitudes (the units of states i and j, as the weights set them;
     * an off-diagonal entry's own terms can all be rounding's): weights
     * many orders of magnitude apart leave SB02OD's X loose (1e-3 for a
     * weight of 1e30 beside 1), which the caller says */
    double res[NMAX * NMAX], sz[NMAX * NMAX];
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            double r = Q[i * n + j], t = fabs(Q[i * n + j]);
            for (int k = 0; k < n; k++) {
                const double ax = A[k * n + i] * o->X[k * n + j], xa = o->X[i * n + k] * A[k * n + j];
                r += ax + xa;
                t += fabs(ax) + fabs(xa);
            }
            for (int k = 0; k < m; k++) {
                double xb = 0.0;
                for (int q = 0; q < n; q++)
                    xb += o->X[i * n + q] * B[q * m + k];
                r -= xb * o->K[k * n + j];
                t += fabs(xb * o->K[k * n + j]);
            }
            res[i * n + j] = r;
            sz[i * n + j] = t;
        }
    o->residual = 0.0;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            const double d = sqrt(sz[i * n + i] * sz[j * n + j]);
            if (d > 0.0)
                o->residual = fmax(o->residual, fabs(res[i * n + j]) / d);
        }

    /* the closed loop A - B K */
    double acl[NMAX * NMAX];
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            double acc = A[i * n + j];
            for (int k = 0; k < m; k++)
                acc -= B[i * m + k] * o->K[k * n + j];
            acl[i * n + j] = acc;
        }
    if (jp_eig(n, acl, o->cl_re, o->cl_im, NULL, NULL) != 0)
        return fail(o, JP_LQR_ESOLVER, "the closed loop:",
                    "the eigenvalue solver (LAPACK dgeev) failed on A - B K");
    int worst = 0;
    for (int i = 1; i < n; i++)
        if (o->cl_re[i] > o->cl_re[worst])
            worst = i;
    o->max_real = o->cl_re[worst];
    if (!(o->max_real < 0.0)) {
        o->status = JP_LQR_EUNSTABLE;
        snprintf(o->reason, sizeof o->reason,
                 "the closed loop A - B K keeps the root %.6g%+.6gi (real part >= 0): the "
                 "pair (A, B) is not stabilisable (a mode the inputs do not reach) or (Q, A) "
                 "not detectable", o->cl_re[worst], o->cl_im[worst]);
        return o->status;
    }
    o->status = JP_LQR_OK;
    snprintf(o->reason, sizeof o->reason, "ok");
    return JP_LQR_OK;
}

void jp_lqr_broken_loop(int n, int m, const double *A, const double *B, const double *K,
                        int channel, double *Ai, double *bi, double *ci)
{
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < n; j++) {
            double acc = A[i * n + j];
            for (int k = 0; k < m; k++)
                if (k != channel)
                    acc -= B[i * m + k] * K[k * n + j];
            Ai[i * n + j] = acc;
        }
        bi[i] = B[i * m + channel];
        ci[i] = K[channel * n + i];
    }
}

/* |L| in dB and arg L in deg (principal value) at one frequency */
static int response_at(int n, const double *A, const double *b, const double *c, double w,
                       double *mag_db, double *phase_deg)
{
    return jp_freq_response_ss(n, A, b, c, 0.0, &w, 1, mag_db, phase_deg);
}

/* g at w: 0, the magnitude in dB; 1, sin of the phase (0 where L is real) */
static int g_at(int n, const double *A, const double *b, const double *c, int which, double w,
                double *g)
{
    double mag, ph;
    if (response_at(n, A, b, c, w, &mag, &ph) != 0)
        return -1;
    *g = which ? sin(ph * M_PI / 180.0) : mag;
    return 0;
}

/* The root of g (which) between lo and hi, where g changes sign, by the
 * Illinois method (regula falsi with the stale end's value halved:
 * superlinear, and the root stays bracketed) in ln w, to the rounding of
 * w: a dozen evaluations where bisection takes fifty. */
static int refine(int n, const double *A, const double *b, const double *c, int which,
                  double lo, double hi, double *w_out, double *mag_out, double *phase_out)
{
    double ga, gb;
    if (g_at(n, A, b, c, which, lo, &ga) != 0 || g_at(n, A, b, c, which, hi, &gb) != 0)
        return -1;
    double ta = log(lo), tb = log(hi);
    int side = 0;
    for (int it = 0; it < 100 && ga != 0.0 && gb != 0.0; it++) {
        if (fabs(exp(tb) - exp(ta)) <= 4.0 * DBL_EPSILON * fmax(exp(ta), exp(tb)))
            break;
        double tc = tb - gb * (tb - ta) / (gb - ga);
        /* a step that leaves the bracket's inside (rounding): bisect */
        if (!(tc > fmin(ta, tb) && tc < fmax(ta, tb)))
            tc = 0.5 * (ta + tb);
        double gc;
        if (g_at(n, A, b, c, which, exp(tc), &gc) != 0)
            return -1;
        if ((gc < 0.0) != (gb < 0.0)) {
            ta = tb;
            ga = gb;
            side = 0;
        } else if (side++) {
            ga *= 0.5; /* the same end kept twice running: Illinois */
        }
        tb = tc;
        gb = gc;
    }
    *w_out = fabs(ga) < fabs(gb) ? exp(ta) : exp(tb);
    return response_at(n, A, b, c, *w_out, mag_out, phase_out);
}

int jp_loop_margins(int n, const double *A, const double *b, const double *c, double w0,
                    double w1, int nw, struct jp_margins *o)
{
    o->gm_up_db = INFINITY;
    o->gm_down_db = -INFINITY;
    o->pm_deg = INFINITY;
    o->w_gm_up = o->w_gm_down = o->w_pm = NAN;
    o->n_phase_crossings = o->n_gain_crossings = 0;
    enum { NWMAX = 4001 };
    if (n < 1 || n > JP_LIN_MAXN || nw < 2 || nw > NWMAX || !(w0 > 0.0) || !(w1 > w0)
        || !isfinite(w1))
        return -1;
    double w[NWMAX], mag[NWMAX], ph[NWMAX];
    jp_freq_grid(w0, w1, nw, w);
    if (jp_freq_response_ss(n, A, b, c, 0.0, w, nw, mag, ph) != 0)
        return -1;
    /* w = 0: L(0) = -c A^-1 b, real; negative is a phase crossover (the
     * Nyquist curve starts on the negative real axis: a gain factor
     * 1/|L(0)| moves a real root through 0).  A singular (an integrator
     * in the loop) has no L(0), nor has an A with a root that is 0 within
     * JP_MODES_ZERO (the neutral yaw of a hover): its L(0) is rounding. */
    double m0, p0, wr[JP_LIN_MAXN], wi[JP_LIN_MAXN];
    const double zero = 0.0;
    if (jp_eig(n, A, wr, wi, NULL, NULL) != 0)
        return -1;
    int integrator = 0; /* a root within JP_MODES_ZERO of 0 (modes.h): L(0) is rounding */
    for (int i = 0; i < n; i++)
        integrator |= hypot(wr[i], wi[i]) < JP_MODES_ZERO;
    if (!integrator && jp_freq_response_ss(n, A, b, c, 0.0, &zero, 1, &m0, &p0) == 0
        && fabs(fabs(p0) - 180.0) < 1e-12 && isfinite(m0)) {
        o->n_phase_crossings++;
        if (-m0 >= 0.0) {
            o->gm_up_db = -m0;
            o->w_gm_up = 0.0;
        } else {
            o->gm_down_db = -m0;
            o->w_gm_down = 0.0;
        }
    }
    for (int k = 0; k + 1 < nw; k++) {
        /* a phase crossover: the unwrapped phase passes -180 + 360 j */
        if (floor((ph[k] + 180.0) / 360.0) != floor((ph[k + 1] + 180.0) / 360.0)) {
            double wc, m, p;
            if (refine(n, A, b, c, 1, w[k], w[k + 1], &wc, &m, &p) != 0)
                return -1;
            o->n_phase_crossings++;
            const double gm = -m; /* dB: the factor 1/|L| */
            if (gm >= 0.0 && gm < o->gm_up_db) {
                o->gm_up_db = gm;
                o->w_gm_up = wc;
            } else if (gm < 0.0 && gm > o->gm_down_db) {
                o->gm_down_db = gm;
                o->w_gm_down = wc;
            }
        }
        /* a gain crossover */
        if ((mag[k] < 0.0) != (mag[k + 1] < 0.0)) {
            double wc, m, p;
            if (refine(n, A, b, c, 0, w[k], w[k + 1], &wc, &m, &p) != 0)
                return -1;
            o->n_gain_crossings++;
            const double pm = 180.0 - fabs(p); /* p in (-180, 180] */
            if (pm < o->pm_deg) {
                o->pm_deg = pm;
                o->w_pm = wc;
            }
        }
    }
    return 0;
}

int jp_lqr_margins(int n, int m, const double *A, const double *B, const double *K, int channel,
                   struct jp_margins *out)
{
    if (n < 1 || n > NMAX || m < 1 || m > MMAX || channel < 0 || channel >= m)
        return -1;
    double Ai[NMAX * NMAX], bi[NMAX], ci[NMAX];
    jp_lqr_broken_loop(n, m, A, B, K, channel, Ai, bi, ci);
    return jp_loop_margins(n, Ai, bi, ci, JP_LQR_MARGIN_W0, JP_LQR_MARGIN_W1, JP_LQR_MARGIN_NW,
                           out);
}
