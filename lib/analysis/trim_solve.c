/* The trim's solver (trim_solve.h; trim.h says what a trim is): the state
 * and controls from the free variables, the residual accelerations, damped
 * Newton on the square system and on the subsystem a variable pinned on
 * its bound leaves, and NLopt's BOBYQA search (trim.c's comment says why
 * these). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_linalg.h>
#include <nlopt.h>

#include "jetpack/duct.h"
#include "jetpack/trim.h"

#include "trim_solve.h"

/* The full state and controls from the free variables (unscaled). */
void trim_build(const struct problem *P, const double *z, double *x, double *u)
{
    const struct jp_opspec *s = P->s;
    double val[JP_TV_N] = {0};
    val[JP_TV_SPEED] = s->speed;
    val[JP_TV_THETA] = s->theta;
    for (int i = 0; i < P->n; i++)
        val[P->var[i]] = z[i];
    memset(x, 0, (size_t)P->nx * sizeof x[0]);
    memset(u, 0, (size_t)P->nu * sizeof u[0]);
    const double ground = jp_model_params(P->m)->ground;
    const double th = val[JP_TV_THETA];
    x[JP_THETA] = th;
    x[JP_ZG] = ground - s->altitude;
    if (s->kind == JP_TRIM_GENERAL) {
        const double phi = val[JP_TV_PHI], psi = s->heading, W = s->turn_rate;
        x[JP_PHI] = phi;
        x[JP_PSI] = psi;
        const double Vh = val[JP_TV_SPEED];
        const double Vg[3] = {Vh * cos(s->track), Vh * sin(s->track), -s->climb};
        double C[3][3];
        jp_dcm(phi, th, psi, C);
        for (int i = 0; i < 3; i++)
            x[JP_U + i] = C[i][0] * Vg[0] + C[i][1] * Vg[1] + C[i][2] * Vg[2];
        /* a steady turn at psi_dot = W: the body rates of the Euler kinematics */
        x[JP_P] = -W * sin(th);
        x[JP_Q] = W * sin(phi) * cos(th);
        x[JP_R] = W * cos(phi) * cos(th);
    } else {
        const double V = val[JP_TV_SPEED];
        x[JP_U] = V * cos(th);
        x[JP_W] = V * sin(th);
    }
    for (int k = 0; k < 4; k++)
        u[P->ctl[k]] = val[JP_TV_XI + k];
    /* each engine at the power its throttle holds (Pe_dot = 0) */
    const struct jp_layout *L = jp_model_layout(P->m);
    double thr[JP_MAX_ENGINES];
    jp_model_throttles(P->m, u, thr);
    for (int e = 0; e < L->n_engines; e++) {
        x[JP_PE + e] = thr[e] * L->engine[e].power_max;
        if (x[JP_PE + e] < 0.0)
            x[JP_PE + e] = 0.0; /* only while the search explores; thr >= 0 is a bound */
    }
}

/* Residuals at unscaled z into r, f into xdot (if not NULL) and its
 * breakdown into bd (if not NULL: the same xdot, bit for bit); returns 0,
 * or -1 if f rejected the point. */
int trim_residual_bd(struct problem *P, const double *z, double *r, double *xdot,
                     struct jp_breakdown *bd)
{
    double x[JP_MAX_NX], u[JP_MAX_NU], xd[JP_MAX_NX];
    trim_build(P, z, x, u);
    P->fevals++;
    if (jp_f(P->m, x, u, xd, bd) != JP_OK) {
        P->bad = 1;
        for (int i = 0; i < P->n; i++)
            r[i] = 1e6;
        return -1;
    }
    for (int i = 0; i < P->n; i++)
        r[i] = xd[P->res[i]];
    if (xdot)
        memcpy(xdot, xd, sizeof(double) * (size_t)P->nx);
    return 0;
}

static int residual(struct problem *P, const double *z, double *r, double *xdot)
{
    return trim_residual_bd(P, z, r, xdot, NULL);
}

static double norm_inf(const double *r, int n)
{
    double v = 0.0;
    for (int i = 0; i < n; i++)
        v = fmax(v, fabs(r[i]));
    return v;
}

static double sumsq(const double *r, int n)
{
    double v = 0.0;
    for (int i = 0; i < n; i++)
        v += r[i] * r[i];
    return v;
}

static void clamp(const struct problem *P, double *z)
{
    for (int i = 0; i < P->n; i++)
        z[i] = fmin(fmax(z[i], P->lo[i]), P->hi[i]);
}

/* Solves the m x m system J x = b (J row-major, both overwritten) by
 * Gaussian elimination with partial pivoting, on the stack (GSL's LU
 * allocates and frees a permutation work vector at each call: a fifth of
 * a warm trim's instructions); -1 for a zero pivot (singular). */
static int lu_solve(double *J, int m, double *b, double *x)
{
    for (int k = 0; k < m; k++) {
        int p = k;
        for (int i = k + 1; i < m; i++)
            if (fabs(J[i * m + k]) > fabs(J[p * m + k]))
                p = i;
        if (!(J[p * m + k] != 0.0))
            return -1; /* zero or NaN pivot */
        if (p != k) {
            for (int j = k; j < m; j++) {
                const double t = J[k * m + j];
                J[k * m + j] = J[p * m + j];
                J[p * m + j] = t;
            }
            const double t = b[k];
            b[k] = b[p];
            b[p] = t;
        }
        for (int i = k + 1; i < m; i++) {
            const double l = J[i * m + k] / J[k * m + k];
            for (int j = k + 1; j < m; j++)
                J[i * m + j] -= l * J[k * m + j];
            b[i] -= l * b[k];
        }
    }
    for (int i = m - 1; i >= 0; i--) {
        double v = b[i];
        for (int j = i + 1; j < m; j++)
            v -= J[i * m + j] * x[j];
        x[i] = v / J[i * m + i];
    }
    return 0;
}

/* The Newton step of a square subsystem at z: the forward-difference
 * Jacobian of the residuals ri[] in the variables vi[] (step scaled by
 * the bound range, away from the upper bound), solved by lu_solve
 * against r (the m residuals at z).  Writes dz (z moves by -dz); returns 0,
 * or -1 for a singular Jacobian. */
static int newton_step(struct problem *P, const double *z, int m, const int *vi, const int *ri,
                       const double *r, double *dz)
{
    double J[NMAX * NMAX], zt[NMAX], rt[NMAX], b[NMAX];
    for (int jj = 0; jj < m; jj++) {
        const int j = vi[jj];
        double h = 1e-7 * (P->hi[j] - P->lo[j]);
        memcpy(zt, z, sizeof(double) * (size_t)P->n);
        if (zt[j] + h > P->hi[j])
            h = -h;
        zt[j] += h;
        residual(P, zt, rt, NULL);
        for (int i = 0; i < m; i++)
            J[i * m + jj] = (rt[ri[i]] - r[i]) / h;
    }
    memcpy(b, r, sizeof(double) * (size_t)m);
    return lu_solve(J, m, b, dz);
}

/* Damped Newton on a square subsystem: the m free variables vi[] (indices
 * into z) against the m residuals ri[] (indices into the residual vector),
 * projected onto the bounds; the other variables stay as they are.
 * Returns the iterations; z is updated in place, *rinf is the largest of
 * the m residuals at the end.  It stops early when a variable has sat on
 * a bound for three steps without the residual converging: the caller
 * then treats that bound. */
static int newton_sub(struct problem *P, double *z, int m, const int *vi, const int *ri,
                      double *rinf, int maxit)
{
    double rf[NMAX], rt[NMAX], zt[NMAX], dz[NMAX], r[NMAX];
    residual(P, z, rf, NULL);
    for (int i = 0; i < m; i++)
        r[i] = rf[ri[i]];
    double f = sumsq(r, m);
    int it, stuck = 0;
    for (it = 0; it < maxit && norm_inf(r, m) > POLISH; it++) {
        if (newton_step(P, z, m, vi, ri, r, dz) != 0)
            break;
        int ok = 0, clamped = 0;
        for (double lam = 1.0; lam > 1e-3; lam *= 0.5) {
            memcpy(zt, z, sizeof(double) * (size_t)P->n);
            for (int i = 0; i < m; i++)
                zt[vi[i]] = z[vi[i]] - lam * dz[i];
            clamped = 0;
            for (int i = 0; i < m; i++) {
                const int v = vi[i];
                if (zt[v] <= P->lo[v] || zt[v] >= P->hi[v])
                    clamped = 1;
            }
            clamp(P, zt);
            residual(P, zt, rt, NULL);
            double rs[NMAX];
            for (int i = 0; i < m; i++)
                rs[i] = rt[ri[i]];
            const double ft = sumsq(rs, m);
            if (ft < f) {
                memcpy(z, zt, sizeof(double) * (size_t)P->n);
                memcpy(r, rs, sizeof(double) * (size_t)m);
                f = ft;
                ok = 1;
                break;
            }
        }
        if (!ok)
            break;
        stuck = clamped ? stuck + 1 : 0;
        if (stuck >= 3)
            break;
        /* the step has vanished */
        int any = 0;
        for (int i = 0; i < m; i++)
            any |= fabs(dz[i]) > 1e-15 * (P->hi[vi[i]] - P->lo[vi[i]]);
        if (!any)
            break;
    }
    *rinf = norm_inf(r, m);
    return it;
}

int trim_newton(struct problem *P, double *z, double *rinf, int maxit)
{
    int all[NMAX];
    for (int i = 0; i < P->n; i++)
        all[i] = i;
    return newton_sub(P, z, P->n, all, all, rinf, maxit);
}

/* The residual a control holds: the moment of its vane, the heave force
 * of the throttle, ... (index into the residual vector, or -1). */
static int residual_of(const struct problem *P, int var)
{
    int want;
    switch (var) {
    case JP_TV_ETA: want = JP_Q; break;
    case JP_TV_XI: want = JP_P; break;
    case JP_TV_ZETA: want = JP_R; break;
    case JP_TV_THR: want = JP_W; break;
    case JP_TV_SPEED:
    case JP_TV_THETA: want = JP_U; break;
    case JP_TV_PHI: want = JP_V; break;
    default: return -1;
    }
    for (int i = 0; i < P->n; i++)
        if (P->res[i] == want)
            return i;
    return -1;
}

/* Which free variable of z sits on a bound (-1 if none): the throttle at
 * full power first, then a vane, then anything else; *side is -1 or +1. */
int trim_at_bound(const struct problem *P, const double *z, int *side)
{
    int thr = -1, vane = -1, other = -1;
    int sd[NMAX];
    for (int i = 0; i < P->n; i++) {
        const double tol = 1e-7 * (P->hi[i] - P->lo[i]);
        sd[i] = z[i] <= P->lo[i] + tol ? -1 : (z[i] >= P->hi[i] - tol ? 1 : 0);
        if (!sd[i])
            continue;
        const int v = P->var[i];
        if (v == JP_TV_THR && thr < 0)
            thr = i;
        else if (v >= JP_TV_XI && v <= JP_TV_ZETA && vane < 0)
            vane = i;
        else if (other < 0)
            other = i;
    }
    const int at = thr >= 0 && sd[thr] > 0 ? thr : (vane >= 0 ? vane : (thr >= 0 ? thr : other));
    *side = at >= 0 ? sd[at] : 0;
    return at;
}

/* With variable `at` pinned on its bound, balance every residual but the
 * one it holds (Newton on the rest).  Returns 1 if that converged and the
 * unconstrained Newton step from there would push the variable further
 * out (so no trim lies inside: the bound is active); z is then the
 * pinned point. */
int trim_pinned(struct problem *P, double *z, int at, int side, int *iters)
{
    const int drop = residual_of(P, P->var[at]);
    if (drop < 0)
        return 0;
    double zp[NMAX];
    memcpy(zp, z, sizeof(double) * (size_t)P->n);
    zp[at] = side > 0 ? P->hi[at] : P->lo[at];
    int vi[NMAX], ri[NMAX], m = 0, k = 0;
    for (int i = 0; i < P->n; i++)
        if (i != at)
            vi[m++] = i;
    for (int i = 0; i < P->n; i++)
        if (i != drop)
            ri[k++] = i;
    double rinf;
    *iters += newton_sub(P, zp, m, vi, ri, &rinf, 20);
    if (!(rinf <= TOL))
        return 0;
    /* the full Newton step's component along the pinned variable */
    const int n = P->n;
    double r[NMAX], dz[NMAX];
    int all[NMAX];
    for (int i = 0; i < n; i++)
        all[i] = i;
    residual(P, zp, r, NULL);
    if (newton_step(P, zp, n, all, all, r, dz) != 0)
        return 0;
    /* Newton moves z by -dz */
    if ((side > 0 && -dz[at] <= 0.0) || (side < 0 && -dz[at] >= 0.0))
        return 0;
    memcpy(z, zp, sizeof(double) * (size_t)n);
    return 1;
}

/* NLopt objective in scaled variables. */
struct nlo {
    struct problem *P;
    int iters;
};

static double objective(unsigned n, const double *y, double *grad, void *data)
{
    (void)grad; /* BOBYQA is derivative-free */
    struct nlo *o = data;
    struct problem *P = o->P;
    double z[NMAX] = {0}, r[NMAX];
    for (unsigned i = 0; i < n; i++)
        z[i] = P->lo[i] + y[i] * (P->hi[i] - P->lo[i]);
    o->iters++;
    residual(P, z, r, NULL);
    return sumsq(r, (int)n);
}

int trim_search(struct problem *P, double *z)
{
    const int n = P->n;
    nlopt_opt opt = nlopt_create(NLOPT_LN_BOBYQA, (unsigned)n);
    if (!opt)
        return 0;
    double lo[NMAX], hi[NMAX], y[NMAX], step[NMAX];
    for (int i = 0; i < n; i++) {
        lo[i] = 0.0;
        hi[i] = 1.0;
        y[i] = (z[i] - P->lo[i]) / (P->hi[i] - P->lo[i]);
        y[i] = fmin(fmax(y[i], 0.0), 1.0);
        step[i] = 0.1;
    }
    struct nlo o = {P, 0};
    nlopt_set_lower_bounds(opt, lo);
    nlopt_set_upper_bounds(opt, hi);
    nlopt_set_initial_step(opt, step);
    nlopt_set_min_objective(opt, objective, &o);
    nlopt_set_stopval(opt, 1e-22);
    nlopt_set_xtol_rel(opt, 1e-12);
    nlopt_set_ftol_abs(opt, 1e-26);
    nlopt_set_maxeval(opt, 4000);
    double f;
    nlopt_optimize(opt, y, &f); /* any stop is judged by the residual below */
    nlopt_destroy(opt);
    for (int i = 0; i < n; i++)
        z[i] = P->lo[i] + y[i] * (P->hi[i] - P->lo[i]);
    return o.iters;
}
