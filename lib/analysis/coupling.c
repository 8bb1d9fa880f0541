/* The coupling between the longitudinal and lateral sets of a
 * linearisation, and where the reduced models part from the coupled one;
 * see linear.h (jp_coupling, jp_coupling_shift, jp_reduced_crossing).
 *
 * Its own file because it is the linearisation's one user of LAPACK
 * (through eig.h): linear.c itself, which the simulation uses for its
 * output scales, then needs no eigen solver, and an app that links the
 * library's objects without calling these (jp-sim, jp-trim, jp-eval,
 * jp-fit) does not load LAPACK and its BLAS.
 */
#include <math.h>

#include "jetpack/linear.h"
#include "jetpack/modes.h"

#include "eig.h"

void jp_coupling(const struct jp_linear *lin, double *lat_to_long, double *long_to_lat)
{
    int lg[JP_LIN_MAXN], lt[JP_LIN_MAXN], ui[JP_MAX_NU], nu;
    const int nlg = jp_reduced_indices(lin, JP_RED_LONG, lg, ui, &nu);
    const int nlt = jp_reduced_indices(lin, JP_RED_LAT, lt, ui, &nu);
    double a = 0.0, b = 0.0;
    for (int i = 0; i < nlg; i++)
        for (int j = 0; j < nlt; j++) {
            a = fmax(a, fabs(lin->A[lg[i]][lt[j]]));
            b = fmax(b, fabs(lin->A[lt[j]][lg[i]]));
        }
    *lat_to_long = a;
    *long_to_lat = b;
}

/* Greedy one-to-one matching of two root sets, nearest pair first:
 * match[i] is the root of b paired with a's i-th. */
static void match_roots(int n, const double *ar, const double *ai, int nb, const double *br,
                        const double *bi, int *match)
{
    int used_a[JP_LIN_MAXN] = {0}, used_b[JP_LIN_MAXN] = {0};
    for (int i = 0; i < n; i++)
        match[i] = -1;
    for (int round = 0; round < n && round < nb; round++) {
        double best = INFINITY;
        int bi_ = -1, bj = -1;
        for (int i = 0; i < n; i++)
            for (int j = 0; j < nb; j++)
                if (!used_a[i] && !used_b[j]) {
                    const double dd = hypot(ar[i] - br[j], ai[i] - bi[j]);
                    if (dd < best) {
                        best = dd;
                        bi_ = i;
                        bj = j;
                    }
                }
        if (bi_ < 0)
            break;
        used_a[bi_] = used_b[bj] = 1;
        match[bi_] = bj;
    }
}

void jp_coupling_errors(const struct jp_linear *lin, int n, const int *xi, double *Ec)
{
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++)
            Ec[i * n + j] = jp_is_lateral(xi[i]) == jp_is_lateral(xi[j]) ? 0.0
                : lin->errA[xi[i]][xi[j]];
}

int jp_coupling_shift(const struct jp_linear *lin, double *shift, double *re_coupled,
                      double *im_coupled)
{
    int xi[JP_LIN_MAXN], ui[JP_MAX_NU], nu;
    const int n = jp_reduced_indices(lin, JP_RED_RIGID9, xi, ui, &nu);
    double A[JP_LIN_MAXN * JP_LIN_MAXN], Ec[JP_LIN_MAXN * JP_LIN_MAXN];
    jp_reduce(lin, JP_RED_RIGID9, A, NULL, &nu);
    jp_coupling_errors(lin, n, xi, Ec);
    double wr[JP_LIN_MAXN], wi[JP_LIN_MAXN], bw[JP_LIN_MAXN];
    const int info = jp_eigx(n, A, Ec, NULL, wr, wi, NULL, NULL, bw, NULL);
    if (info)
        return info;
    return jp_coupling_shift_roots(n, xi, A, wr, wi, bw, shift, re_coupled, im_coupled);
}

int jp_coupling_shift_roots(int n, const int *xi, const double *A, const double *wr,
                            const double *wi, const double *bw, double *shift,
                            double *re_coupled, double *im_coupled)
{
    /* the decoupled roots are those of its two diagonal blocks, each
     * solved on its own (a quarter of the work of the whole) */
    double dr[JP_LIN_MAXN], di[JP_LIN_MAXN], bd[JP_LIN_MAXN];
    int nd = 0, info;
    for (int lat = 0; lat < 2; lat++) {
        int idx[JP_LIN_MAXN], nb = 0;
        for (int i = 0; i < n; i++)
            if (jp_is_lateral(xi[i]) == lat)
                idx[nb++] = i;
        if (nb == 0)
            continue;
        double Ab[JP_LIN_MAXN * JP_LIN_MAXN];
        for (int i = 0; i < nb; i++)
            for (int j = 0; j < nb; j++)
                Ab[i * nb + j] = A[idx[i] * n + idx[j]];
        if ((info = jp_eig_bounds(nb, Ab, NULL, dr + nd, di + nd, bd + nd)) != 0)
            return info;
        nd += nb;
    }
    int match[JP_LIN_MAXN];
    match_roots(n, wr, wi, nd, dr, di, match);
    /* a root has moved where its distance from its match is beyond the
     * two roots' error bounds: their rounding, and what the coupling
     * entries' finite-difference errors allow */
    double worst = 0.0;
    int wk = -1;
    for (int i = 0; i < n; i++) {
        if (match[i] < 0)
            continue;
        const double dd = hypot(wr[i] - dr[match[i]], wi[i] - di[match[i]]);
        if (dd > bw[i] + bd[match[i]] && dd > worst) {
            worst = dd;
            wk = i;
        }
    }
    *shift = worst;
    if (re_coupled)
        *re_coupled = wk >= 0 ? wr[wk] : NAN;
    if (im_coupled)
        *im_coupled = wk >= 0 ? fabs(wi[wk]) : NAN;
    return 0;
}

int jp_reduced_crossing(const struct jp_linear *lin, enum jp_reduced which, double *re_reduced,
                        double *im_reduced, double *re_coupled, double *im_coupled)
{
    int nu;
    double A[JP_LIN_MAXN * JP_LIN_MAXN], Ar[JP_LIN_MAXN * JP_LIN_MAXN];
    const int n = jp_reduce(lin, JP_RED_RIGID9, A, NULL, &nu);
    const int nr = jp_reduce(lin, which, Ar, NULL, &nu);
    double wr[JP_LIN_MAXN], wi[JP_LIN_MAXN], rr[JP_LIN_MAXN], ri[JP_LIN_MAXN];
    if (jp_eig(n, A, wr, wi, NULL, NULL) || jp_eig(nr, Ar, rr, ri, NULL, NULL))
        return -1;
    int match[JP_LIN_MAXN];
    match_roots(nr, rr, ri, n, wr, wi, match);
    for (int i = 0; i < nr; i++) {
        const int j = match[i];
        if (j < 0)
            continue;
        const double a = rr[i], b = wr[j];
        const int sa = a > JP_MODES_ZERO ? 1 : (a < -JP_MODES_ZERO ? -1 : 0);
        const int sb = b > JP_MODES_ZERO ? 1 : (b < -JP_MODES_ZERO ? -1 : 0);
        const int real_a = fabs(ri[i]) <= JP_MODES_ZERO, real_b = fabs(wi[j]) <= JP_MODES_ZERO;
        /* across the axis, or unstable on one side and of another character
         * (a divergence where the coupled model oscillates) */
        if (sa != sb || ((sa > 0 || sb > 0) && real_a != real_b)) {
            *re_reduced = a;
            *im_reduced = fabs(ri[i]);
            *re_coupled = b;
            *im_coupled = fabs(wi[j]);
            return 1;
        }
    }
    return 0;
}
