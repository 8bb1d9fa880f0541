/* Modal analysis; see modes.h. */
#include <complex.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <lapacke.h>

#include "jetpack/modes.h"
#include "eig.h"
#include "join.h"

/* LAPACK's vectors of A^T (the row-major A read column-major) as A's:
 * vl holds the conjugates of A's right vectors and vr those of its left
 * ones (u^H A^T = lambda u^H gives A conj(u) = lambda conj(u)),
 * column-major: element (k, j) at [j * n + k].  Hands them back row-major
 * into VR, VL (either may be NULL), with the imaginary column of each pair
 * negated. */
static void unpack_vectors(int n, const double *wi, const double *vl, const double *vr,
                           double *VR, double *VL)
{
    for (int j = 0; j < n; j++) {
        const double sgn = j > 0 && wi[j - 1] > 0.0 && wi[j] < 0.0 ? -1.0 : 1.0;
        for (int k = 0; k < n; k++) {
            if (VR)
                VR[k * n + j] = sgn * vl[j * n + k];
            if (VL)
                VL[k * n + j] = sgn * vr[j * n + k];
        }
    }
}

int jp_eig(int n, const double *A, double *wr, double *wi, double *VR, double *VL)
{
    if (n < 1 || n > JP_MODES_MAXN)
        return -1;
    /* The row-major A is, read column-major, A^T: its eigenvalues are A's,
     * and its right and left eigenvectors are the conjugates of A's left
     * and right ones.  This spares LAPACKE's row-major transposes; with a
     * workspace here, dgeev allocates nothing. */
    enum { LWORK = 64 * JP_MODES_MAXN };
    double a[JP_MODES_MAXN * JP_MODES_MAXN], vr[JP_MODES_MAXN * JP_MODES_MAXN],
        vl[JP_MODES_MAXN * JP_MODES_MAXN], work[LWORK];
    memcpy(a, A, sizeof(double) * (size_t)(n * n));
    const lapack_int info = LAPACKE_dgeev_work(LAPACK_COL_MAJOR, VR ? 'V' : 'N', VL ? 'V' : 'N',
                                               n, a, n, wr, wi, vl, n, vr, n, work, LWORK);
    if (info != 0)
        return (int)info;
    unpack_vectors(n, wi, vl, vr, VR, VL);
    return 0;
}

/* the first-order move of root j that entries uncertain by E allow:
 * |y|^T E |x| / |y^H x| (x, y A's unit right and left vectors, here the
 * conjugates of A^T's left (vl) and right (vr) ones; a pair's columns c
 * and c + 1 hold the real and imaginary parts) */
static double moved_by(int n, const double *E, const double *vl, const double *vr,
                       const double *wi, int j, double rconde)
{
    const int c = wi[j] > 0.0 ? j : (wi[j] < 0.0 ? j - 1 : j);
    double ax[JP_MODES_MAXN], ay[JP_MODES_MAXN], m = 0.0;
    for (int k = 0; k < n; k++) {
        const double xr = vl[c * n + k], xi = wi[j] != 0.0 ? vl[(c + 1) * n + k] : 0.0;
        const double yr = vr[c * n + k], yi = wi[j] != 0.0 ? vr[(c + 1) * n + k] : 0.0;
        ax[k] = hypot(xr, xi);
        ay[k] = hypot(yr, yi);
    }
    for (int i = 0; i < n; i++)
        for (int k = 0; k < n; k++)
            m += ay[i] * E[i * n + k] * ax[k];
    return m / rconde;
}

int jp_eigx(int n, const double *A, const double *E, const double *E2, double *wr, double *wi,
            double *VR, double *VL, double *bound, double *bound2)
{
    if (n < 1 || n > JP_MODES_MAXN)
        return -1;
    /* As jp_eig, A^T read column-major: its right vectors (vr) are the
     * conjugates of A's left ones, its left vectors (vl) of A's right ones,
     * and its eigenvalues and their condition numbers are A's. */
    enum { LWORK = JP_MODES_MAXN * (JP_MODES_MAXN + 64) };
    double a[JP_MODES_MAXN * JP_MODES_MAXN], vr[JP_MODES_MAXN * JP_MODES_MAXN],
        vl[JP_MODES_MAXN * JP_MODES_MAXN], work[LWORK], scale[JP_MODES_MAXN],
        rconde[JP_MODES_MAXN], rcondv[JP_MODES_MAXN], abnrm;
    lapack_int ilo, ihi, iwork[2 * JP_MODES_MAXN];
    memcpy(a, A, sizeof(double) * (size_t)(n * n));
    const lapack_int info = LAPACKE_dgeevx_work(LAPACK_COL_MAJOR, 'B', 'V', 'V', 'E', n, a, n,
                                                wr, wi, vl, n, vr, n, &ilo, &ihi, scale, &abnrm,
                                                rconde, rcondv, work, LWORK, iwork);
    if (info != 0)
        return (int)info;
    for (int j = 0; j < n; j++) {
        /* LAPACK's error bound of a computed eigenvalue (Users' Guide
         * 4.8.1.1): p(n) EPS ||A|| / s, A balanced, s = |y^H x| (unit x, y)
         * the reciprocal condition number, and p(n) "a modestly growing
         * function of n" that its approximate bound leaves out: n here
         * (without it, the roots of the quad's, the tandem's, the single
         * duct's and the gyro-free jetpack's 9-state A, solved whole and
         * in its decoupled blocks, differ by up to 1.9 of those bounds) */
        const double b = n * DBL_EPSILON * abnrm / rconde[j];
        bound[j] = E ? b + moved_by(n, E, vl, vr, wi, j, rconde[j]) : b;
        if (bound2)
            bound2[j] = E2 ? b + moved_by(n, E2, vl, vr, wi, j, rconde[j]) : b;
    }
    unpack_vectors(n, wi, vl, vr, VR, VL);
    return 0;
}

int jp_eig_bounds(int n, const double *A, const double *E, double *wr, double *wi,
                  double *bound)
{
    return jp_eigx(n, A, E, NULL, wr, wi, NULL, NULL, bound, NULL);
}

void jp_damp(double re, double im, struct jp_damp *d)
{
    const double wn = hypot(re, im);
    d->wn = wn;
    d->damping = wn > 0.0 ? -re / wn : -1.0;
    d->wd = fabs(im);
    d->period = d->wd > 0.0 ? 2.0 * M_PI / d->wd : INFINITY;
    d->tau = re != 0.0 ? -1.0 / re : INFINITY;
    d->t_half = re < 0.0 ? M_LN2 / -re : INFINITY;
    d->t_double = re > 0.0 ? M_LN2 / re : INFINITY;
}

/* column j of a packed eigenvector matrix as complex vector */
static void vec(int n, const double *V, const double *wi, int j, double complex *v)
{
    for (int k = 0; k < n; k++) {
        if (wi[j] > 0.0)
            v[k] = V[k * n + j] + I * V[k * n + j + 1];
        else
            v[k] = V[k * n + j];
    }
}

static int is_engine(const struct jp_modes *ms, int s)
{
    return s >= JP_PE && s < JP_PE + ms->n_engines;
}

static int is_long(const struct jp_modes *ms, int s)
{
    return s == JP_U || s == JP_W || s == JP_Q || s == JP_THETA || is_engine(ms, s);
}

const char *jp_mode_kind(double re, double im)
{
    if (im != 0.0)
        return "oscillation";
    if (re < 0.0)
        return "subsidence";
    if (re > 0.0)
        return "divergence";
    return "neutral";
}

/* the name from the dominant states, without the kind: "pitch", ... */
static const char *base_name(const struct jp_modes *ms, const struct jp_mode *m)
{
    double plong = 0.0, plat = 0.0, pp = 0.0, pq = 0.0;
    int pitchy = 0, rolly = 0;
    for (int k = 0; k < ms->n; k++) {
        const int s = ms->state[k];
        if (is_long(ms, s))
            plong += m->participation[k];
        if (jp_is_lateral(s))
            plat += m->participation[k];
        if (s == JP_P)
            pp = m->participation[k];
        if (s == JP_Q)
            pq = m->participation[k];
    }
    for (int k = 0; k < m->n_dominant; k++) {
        const int s = ms->state[m->dominant[k]];
        pitchy |= s == JP_Q || s == JP_THETA;
        rolly |= s == JP_P || s == JP_PHI;
    }
    const int top = m->n_dominant ? ms->state[m->dominant[0]] : -1;
    /* the rotor's nutation: both rates, exchanged by the gyro */
    if (pp >= 0.2 && pq >= 0.2)
        return "pitch-roll gyroscopic";
    /* the pitch and roll motions of a nearly symmetric hover, mixed by it */
    if (plong > 0.3 && plat > 0.3 && pitchy + rolly > 0)
        return "coupled pitch-roll";
    if (m->im != 0.0) {
        if (plong >= plat && pitchy)
            return "pitch";
        if (plat > plong && rolly)
            return "roll";
        if (top == JP_R)
            return "yaw";
        return NULL; /* e.g. a translational u-v oscillation: named by its states */
    }
    if (is_engine(ms, top))
        return "engine lag";
    switch (top) {
    case JP_W: return "heave";
    case JP_U: return "speed";
    case JP_V: return "sideslip";
    case JP_R: return "yaw";
    case JP_Q:
    case JP_THETA: return "pitch";
    case JP_P:
    case JP_PHI: return "roll";
    default: return NULL;
    }
}

/* The dominant states' names, largest first, as many as fit in n bytes
 * whole (a name is never cut: "Pe_m_rl" is not written as "Pe"), then
 * "..." if some did not fit and that does. */
static void dominant_list(const struct jp_modes *ms, const struct jp_mode *m, char *out, size_t n)
{
    size_t used = 0;
    if (n == 0)
        return;
    out[0] = '\0';
    for (int k = 0; k < m->n_dominant; k++) {
        const char *s = ms->label[m->dominant[k]];
        const size_t need = strlen(s) + (k ? 1 : 0);
        if (used + need + 1 > n) {
            if (used + 4 + 1 <= n)
                memcpy(out + used, " ...", 5);
            return;
        }
        jp_join4(out + used, n - used, k ? " " : "", s, "", "");
        used += need;
    }
}

void jp_mode_name(const struct jp_modes *ms, const struct jp_mode *m, char *out, size_t n)
{
    const char *kind = jp_mode_kind(m->re, m->im);
    const char *base = base_name(ms, m);
    if (base && m->im == 0.0 && m->re == 0.0) {
        jp_join4(out, n, "neutral ", base, " mode", "");
        return;
    }
    if (base) {
        jp_join4(out, n, base, " ", kind, "");
        return;
    }
    /* an honest generic name: its kind and as many whole state names as fit */
    char dom[64];
    const size_t lk = strlen(kind), room = n > lk + 3 ? n - lk - 3 : 0;
    dominant_list(ms, m, dom, room < sizeof dom ? room : sizeof dom);
    jp_join4(out, n, kind, " (", dom, ")");
}

/* Names unique at a point: a name that two modes share gets the dominant
 * states, then a number if even those agree. */
static void unique_names(struct jp_modes *ms)
{
    const int n = ms->n_modes;
    int dup[JP_MODES_MAXN] = {0};
    for (int a = 0; a < n; a++)
        for (int b = 0; b < n; b++)
            if (b != a && !strcmp(ms->mode[a].rule, ms->mode[b].rule) && !strchr(ms->mode[a].rule, '('))
                dup[a] = 1;
    for (int a = 0; a < n; a++) {
        if (!dup[a])
            continue;
        /* the rule and as many whole state names as the name's room holds,
         * leaving room for a number (" #99", below); t zeroed, so that the
         * name's bytes past its end are zero, not the stack's (a point's
         * results are the same bytes however often they are made) */
        char dom[64], t[64] = "";
        const size_t lr = strlen(ms->mode[a].rule), room = sizeof t > lr + 7 ? sizeof t - lr - 7 : 0;
        dominant_list(ms, &ms->mode[a], dom, room < sizeof dom ? room : sizeof dom);
        if (room > 1 && dom[0])
            jp_join4(t, sizeof t, ms->mode[a].rule, " (", dom, ")");
        else
            jp_join4(t, sizeof t, ms->mode[a].rule, "", "", "");
        memcpy(ms->mode[a].rule, t, sizeof t);
    }
    for (int a = 0; a < n; a++) {
        int count = 1;
        for (int b = a + 1; b < n; b++)
            if (!strcmp(ms->mode[a].rule, ms->mode[b].rule)) {
                char t[64] = "";
                snprintf(t, sizeof t, "%.58s #%d", ms->mode[b].rule, ++count % 100);
                memcpy(ms->mode[b].rule, t, sizeof t);
            }
    }
    for (int a = 0; a < n; a++)
        memcpy(ms->mode[a].name, ms->mode[a].rule, sizeof ms->mode[a].name);
}

int jp_modes_compute(int n, const double *A, const int *state, const double *size,
                     struct jp_modes *out)
{
    return jp_modes_compute_ex(n, A, state, NULL, 1, size, out);
}

int jp_modes_compute_ex(int n, const double *A, const int *state, const char *const *labels,
                        int n_engines, const double *size, struct jp_modes *out)
{
    return jp_modes_compute_bounded(n, A, NULL, state, labels, n_engines, size, out);
}

int jp_modes_compute_bounded(int n, const double *A, const double *E, const int *state,
                             const char *const *labels, int n_engines, const double *size,
                             struct jp_modes *out)
{
    return jp_modes_compute_full(n, A, E, NULL, state, labels, n_engines, size, out, NULL, NULL,
                                 NULL);
}

int jp_modes_compute_full(int n, const double *A, const double *E, const double *E2,
                          const int *state, const char *const *labels, int n_engines,
                          const double *size, struct jp_modes *out, double *wr_out,
                          double *wi_out, double *bound2)
{
    memset(out, 0, sizeof *out);
    if (n < 1 || n > JP_MODES_MAXN)
        return -1;
    out->n_engines = n_engines;
    for (int k = 0; k < n; k++)
        jp_join4(out->label[k], sizeof out->label[k], labels ? labels[k] : jp_state_name(state[k]),
              "", "", "");
    double wr[JP_MODES_MAXN], wi[JP_MODES_MAXN], VR[JP_MODES_MAXN * JP_MODES_MAXN],
        VL[JP_MODES_MAXN * JP_MODES_MAXN], bnd[JP_MODES_MAXN];
    const int info = jp_eigx(n, A, E, E2, wr, wi, VR, VL, bnd, bound2);
    if (info)
        return info;
    if (wr_out)
        memcpy(wr_out, wr, sizeof(double) * (size_t)n);
    if (wi_out)
        memcpy(wi_out, wi, sizeof(double) * (size_t)n);
    out->n = n;
    memcpy(out->state, state, sizeof(int) * (size_t)n);
    /* one mode per real root or pair (the conjugate column skipped); a
     * part within the root's error bound, or below the finite-difference
     * noise JP_MODES_ZERO, is zero: its sign, or whether the root is real,
     * is more than A can tell */
    int nm = 0, col[JP_MODES_MAXN];
    double kre[JP_MODES_MAXN], kim[JP_MODES_MAXN];
    for (int j = 0; j < n; j++) {
        if (wi[j] < 0.0)
            continue;
        col[nm] = j;
        kre[nm] = fabs(wr[j]) < JP_MODES_ZERO || fabs(wr[j]) <= bnd[j] ? 0.0 : wr[j];
        kim[nm] = fabs(wi[j]) < JP_MODES_ZERO || fabs(wi[j]) <= bnd[j] ? 0.0 : wi[j];
        nm++;
    }
    /* least stable first; ties (pairs) by frequency: the order is decided
     * on the eigenvalues alone, and each mode is then made in its place */
    for (int a = 0; a < nm; a++)
        for (int b = a + 1; b < nm; b++)
            if (kre[b] > kre[a] || (kre[b] == kre[a] && kim[b] > kim[a])) {
                const int tc = col[a];
                const double tr = kre[a], ti = kim[a];
                col[a] = col[b], kre[a] = kre[b], kim[a] = kim[b];
                col[b] = tc, kre[b] = tr, kim[b] = ti;
            }
    for (int k = 0; k < nm; k++) {
        const int j = col[k];
        struct jp_mode *m = &out->mode[k];
        m->re = kre[k];
        m->im = kim[k];
        m->err = bnd[j];
        jp_damp(m->re, m->im, &m->d);
        double complex r[JP_MODES_MAXN], l[JP_MODES_MAXN];
        vec(n, VR, wi, j, r);
        vec(n, VL, wi, j, l);
        /* participation |l_k^* r_k|, normalised to sum 1 (scale-free) */
        double sum = 0.0;
        for (int k = 0; k < n; k++) {
            m->participation[k] = cabs(conj(l[k]) * r[k]);
            sum += m->participation[k];
        }
        for (int k = 0; k < n; k++)
            m->participation[k] = sum > 0.0 ? m->participation[k] / sum : 0.0;
        /* dominant: participation at least 0.1, largest first, at most 4 */
        int order[JP_MODES_MAXN];
        for (int k = 0; k < n; k++)
            order[k] = k;
        for (int a = 0; a < n; a++)
            for (int b = a + 1; b < n; b++)
                if (m->participation[order[b]] > m->participation[order[a]]) {
                    const int t = order[a];
                    order[a] = order[b];
                    order[b] = t;
                }
        m->n_dominant = 0;
        for (int k = 0; k < n && m->n_dominant < 4; k++)
            if (m->participation[order[k]] >= 0.1 || k == 0)
                m->dominant[m->n_dominant++] = order[k];
        /* the right vector in comparable units, unit norm */
        double nrm = 0.0;
        for (int k = 0; k < n; k++) {
            const double complex v = r[k] / size[k];
            m->vre[k] = creal(v);
            m->vim[k] = cimag(v);
            nrm += creal(v) * creal(v) + cimag(v) * cimag(v);
        }
        nrm = sqrt(nrm);
        for (int k = 0; k < n; k++) {
            m->vre[k] /= nrm;
            m->vim[k] /= nrm;
        }
        m->id = -1;
    }
    out->n_modes = nm;
    for (int k = 0; k < nm; k++) {
        jp_mode_name(out, &out->mode[k], out->mode[k].rule, sizeof out->mode[k].rule);
        out->mode[k].name[0] = '\0';
    }
    unique_names(out);
    return 0;
}

double jp_mode_mac(const struct jp_mode *a, const struct jp_mode *b, int n)
{
    double complex s = 0.0;
    double na = 0.0, nb = 0.0;
    for (int k = 0; k < n; k++) {
        const double complex va = a->vre[k] + I * a->vim[k];
        const double complex vb = b->vre[k] + I * b->vim[k];
        s += conj(va) * vb;
        na += creal(conj(va) * va);
        nb += creal(conj(vb) * vb);
    }
    /* a complex vector and its conjugate describe the same mode: compare
     * with both and keep the better */
    double complex s2 = 0.0;
    for (int k = 0; k < n; k++) {
        const double complex va = a->vre[k] - I * a->vim[k];
        const double complex vb = b->vre[k] + I * b->vim[k];
        s2 += conj(va) * vb;
    }
    const double m1 = creal(s * conj(s)), m2 = creal(s2 * conj(s2));
    return (m1 > m2 ? m1 : m2) / (na * nb);
}

void jp_modes_track(const struct jp_modes *prev, struct jp_modes *cur, int *next_id)
{
    const int np = prev ? prev->n_modes : 0, nc = cur->n_modes;
    int taken_p[JP_MODES_MAXN] = {0}, done_c[JP_MODES_MAXN] = {0};
    double mac[JP_MODES_MAXN][JP_MODES_MAXN];
    for (int i = 0; i < nc; i++)
        for (int j = 0; j < np; j++)
            mac[i][j] = jp_mode_mac(&cur->mode[i], &prev->mode[j], cur->n);
    /* greedy: the best remaining pair first; names stay those of the point */
    for (;;) {
        double best = 0.5;
        int bi = -1, bj = -1;
        for (int i = 0; i < nc; i++)
            for (int j = 0; j < np; j++)
                if (!done_c[i] && !taken_p[j] && mac[i][j] > best) {
                    best = mac[i][j];
                    bi = i;
                    bj = j;
                }
        if (bi < 0)
            break;
        done_c[bi] = taken_p[bj] = 1;
        cur->mode[bi].id = prev->mode[bj].id;
    }
    /* the rest (new modes, the second root of a pair that split) are new */
    for (int i = 0; i < nc; i++)
        if (!done_c[i])
            cur->mode[i].id = (*next_id)++;
}
