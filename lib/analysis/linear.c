/* Linearisation by central finite differences; see linear.h.
 *
 * One column per perturbed variable, from f at x0 +- h/2, +- h, +- 2h (six
 * evaluations).  The value is the 4-point stencil
 * (8 (f+h - f-h) - (f+2h - f-2h)) / 12h, truncation error O(h^4), or the
 * 2-point one (f+h - f-h) / 2h, O(h^2), as asked.  Each entry carries an
 * error bound made of
 *  - truncation: |D2(h) - D4(h)| (the 2-point error, which bounds the
 *    4-point one many times over where f is smooth) and the step-halving
 *    change |D4(h) - D4(h/2)|;
 *  - the smoothness checks: where f is smooth the central differences at
 *    h/2, h, 2h follow D2(s) = f' + c s^2 + O(s^4), so
 *    r_odd = |D2(2h) - 5 D2(h) + 4 D2(h/2)| is O(h^4), and the even part
 *    e(s) = (f(s) + f(-s) - 2 f0) / s is O(s), so r_even = |e(h) - 2 e(h/2)|
 *    is O(h^3).  A kink within the stencil breaks one of them: |v| v (the
 *    per-axis CP height, body drag) gives r_odd ~ k h, a corner such as a
 *    gear contact gives r_even ~ the jump of the slope;
 *  - rounding: each evaluation of f_i is taken to be within
 *    ROUND eps S_i of its exact value, S_i the size of the terms f sums for
 *    that derivative (jp_f_term_scale: at a trim they cancel, so |f| is no
 *    measure), amplified by each difference's coefficients over its step.
 * An entry whose six values are the same bits as f0 is a structural zero:
 * value and bound 0.  An entry whose checks fail is marked: its value comes from second-order
 * one-sided differences (at h/2 and, for their own check, h) on each side:
 * their mean where the two sides agree, the smooth side's where only one
 * is smooth (its bound reaching the two sides' mean), and their mean with a bound covering both where they differ
 * at the point itself (no derivative exists there: JP_FD_KINK).
 *
 * Steps are 1e-4 of a characteristic size per variable, 1e-7 for the
 * velocities (the model is only C1 in them where a component crosses
 * zero), rounded to powers of two so that x0 +- h is exact and a state
 * output's row of C is exactly a unit row.
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "jetpack/linear.h"
#include "jetpack/modes.h"

#define STEP 1e-4
#define STEP_V 1e-7
#define ROUND 4.0  /* machine epsilons of S per evaluation of f */
#define SMOOTH_TOL 0.25

static const char *const out_names[] = {"airspeed", "altitude", "climb_rate", "thrust", "nz"};
static const char *const out_units[] = {"m/s", "m", "m/s", "N", "-"};
#define NOUT_EXTRA 5

const char *jp_fd_kind_name(int kind)
{
    switch (kind) {
    case JP_FD_SMOOTH: return "smooth";
    case JP_FD_ONE_SIDED: return "one-sided";
    case JP_FD_KINK: return "kink";
    default: return "?";
    }
}

static int state_index(const char *name)
{
    for (int i = 0; i < JP_NX; i++) /* the jetpack's names (outputs: u .. Pe) */
        if (!strcmp(name, jp_state_name(i)))
            return i;
    return -1;
}

int jp_output_valid(const char *name)
{
    if (state_index(name) >= 0)
        return 1;
    for (int i = 0; i < NOUT_EXTRA; i++)
        if (!strcmp(name, out_names[i]))
            return 1;
    return 0;
}

const char *jp_output_unit(const char *name)
{
    const int s = state_index(name);
    if (s >= 0)
        return jp_state_unit(s);
    for (int i = 0; i < NOUT_EXTRA; i++)
        if (!strcmp(name, out_names[i]))
            return out_units[i];
    return "?";
}

void jp_linear_sizes(const struct jp_model *m, double xs[JP_MAX_NX], double us[JP_MAX_NU])
{
    static const double base[JP_NRIGID] = {1, 1, 1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 1, 1, 1};
    const struct jp_layout *L = jp_model_layout(m);
    for (int i = 0; i < JP_NRIGID; i++)
        xs[i] = base[i];
    for (int e = 0; e < L->n_engines; e++)
        xs[JP_PE + e] = 0.01 * L->engine[e].power_max;
    for (int c = 0; c < L->n_controls; c++)
        us[c] = L->control[c].is_angle ? 0.1 : 0.01;
}

int jp_output_values(const struct jp_model *m, const double *x, const double *xdot,
                     const struct jp_breakdown *b, const char *const *outputs, int ny,
                     double *y)
{
    const struct jp_params *p = jp_model_params(m);
    for (int k = 0; k < ny; k++) {
        const char *n = outputs[k];
        const int s = state_index(n);
        if (s >= 0)
            y[k] = x[s];
        else if (!strcmp(n, "airspeed"))
            y[k] = b->airspeed;
        else if (!strcmp(n, "altitude"))
            y[k] = p->ground - x[JP_ZG];
        else if (!strcmp(n, "climb_rate"))
            y[k] = -xdot[JP_ZG];
        else if (!strcmp(n, "thrust"))
            y[k] = b->duct[0].flow.Td;
        else if (!strcmp(n, "nz"))
            y[k] = -b->total.F[2] / (p->mass * p->gravity);
        else
            return JP_ENOTFOUND;
    }
    return JP_OK;
}

/* the size of the terms of each output, as jp_f_term_scale for f */
void jp_output_scales(const struct jp_model *m, const double *x, const double *S,
                          const struct jp_breakdown *b, const char *const *outputs, int ny,
                          double *Sy)
{
    const struct jp_params *p = jp_model_params(m);
    for (int k = 0; k < ny; k++) {
        const char *n = outputs[k];
        const int s = state_index(n);
        double v;
        if (s >= 0) {
            v = fabs(x[s]);
        } else if (!strcmp(n, "airspeed")) {
            v = fabs(x[JP_U]) + fabs(x[JP_V]) + fabs(x[JP_W]) + fabs(p->wind[0])
                + fabs(p->wind[1]) + fabs(p->wind[2]);
        } else if (!strcmp(n, "altitude")) {
            v = fabs(p->ground) + fabs(x[JP_ZG]);
        } else if (!strcmp(n, "climb_rate")) {
            v = S[JP_ZG];
        } else if (!strcmp(n, "thrust")) {
            v = fabs(b->duct[0].flow.Td);
        } else {
            double F = 0.0;
            for (int d = 0; d < b->n_ducts; d++)
                F += fabs(b->thrust[d].F[2]) + fabs(b->momentum_drag[d].F[2]);
            for (int q = 0; q < b->n_vanes; q++)
                F += fabs(b->vane[q].F[2]);
            F += fabs(b->body.F[2]);
            for (int g = 0; g < b->n_gear; g++)
                F += fabs(b->gear[g].F[2]);
            v = F / (p->mass * p->gravity);
        }
        Sy[k] = v;
    }
}

/* the model with outputs, as a vector function [xdot; y] */
struct mctx {
    const struct jp_model *m;
    const char *const *outputs;
    int ny;
    int nx; /* the model's states: the outputs follow them */
};

static int model_fn(void *ctx, const double *x, const double *u, double *out)
{
    const struct mctx *c = ctx;
    struct jp_breakdown b;
    const int st = jp_f(c->m, x, u, out, c->ny ? &b : NULL);
    if (st != JP_OK)
        return st;
    return jp_output_values(c->m, x, out, &b, c->outputs, c->ny, out + c->nx);
}

static int model_scale(void *ctx, const double *x, const double *u, double *S)
{
    const struct mctx *c = ctx;
    struct jp_breakdown b;
    double xd[JP_MAX_NX];
    const int st = jp_f(c->m, x, u, xd, &b);
    if (st != JP_OK)
        return st;
    jp_f_term_scale(c->m, x, u, &b, S);
    jp_output_scales(c->m, x, S, &b, c->outputs, c->ny, S + c->nx);
    return JP_OK;
}

/* h rounded to the nearest power of two (x0 +- h then exact for |x0| below
 * 2^52 h) */
static double pow2_step(double h)
{
    if (!(h > 0.0) || !isfinite(h))
        return h;
    int e;
    const double f = frexp(h, &e); /* h = f 2^e, f in [0.5, 1) */
    return ldexp(1.0, f < M_SQRT1_2 ? e - 1 : e);
}

/* One entry from f0 and f at +h/2, -h/2, +h, -h, +2h, -2h (fv); delta is
 * the rounding bound of one evaluation. */
static void entry(double f0, const double *fv, double h, double delta, int stencil, double *val,
                  double *err, unsigned char *kind)
{
    const double fa = fv[0], ma = fv[1], fb = fv[2], mb = fv[3], fc = fv[4], mc = fv[5];
    if (fa == f0 && ma == f0 && fb == f0 && mb == f0 && fc == f0 && mc == f0) {
        /* the same bits at every point of the stencil: f_i does not depend
         * on this variable (a structural zero, such as Pe_dot against u) */
        *val = 0.0;
        *err = 0.0;
        *kind = JP_FD_SMOOTH;
        return;
    }
    const double Da = (fa - ma) / h, Db = (fb - mb) / (2.0 * h), Dc = (fc - mc) / (4.0 * h);
    const double D4b = (4.0 * Db - Dc) / 3.0, D4a = (4.0 * Da - Db) / 3.0;
    const double ea = (fa + ma - 2.0 * f0) / (0.5 * h), eb = (fb + mb - 2.0 * f0) / h;
    const double dh = delta / h;
    double v, et, rho; /* the value, its truncation estimate and its rounding bound */
    if (stencil == JP_STENCIL_4) {
        v = D4b;
        et = fabs(Db - D4b) + fabs(D4b - D4a);
        rho = 1.5 * dh;
    } else {
        v = Db;
        et = 2.0 * fabs(Db - Da);
        rho = dh;
    }
    const double r_odd = fabs(Dc - 5.0 * Db + 4.0 * Da), rho_odd = 13.5 * dh;
    const double r_even = fabs(eb - 2.0 * ea), rho_even = 20.0 * dh;
    const int smooth = r_odd <= SMOOTH_TOL * et + 2.0 * rho_odd
        && r_even <= SMOOTH_TOL * fabs(eb) + 2.0 * rho_even;
    if (smooth) {
        *val = v;
        *err = et + r_odd + 0.5 * r_even + rho;
        *kind = JP_FD_SMOOTH;
        return;
    }
    /* second-order one-sided differences at h/2, checked against those at h */
    const double R = (-3.0 * f0 + 4.0 * fa - fb) / h, R2 = (-3.0 * f0 + 4.0 * fb - fc) / (2.0 * h);
    const double L = (3.0 * f0 - 4.0 * ma + mb) / h, L2 = (3.0 * f0 - 4.0 * mb + mc) / (2.0 * h);
    const double ER = fabs(R - R2) + 20.0 * dh, EL = fabs(L - L2) + 20.0 * dh;
    const double gap = fabs(R - L);
    if (gap <= ER + EL) {
        *val = 0.5 * (R + L);
        *err = fmax(ER, EL) + 0.5 * gap;
        *kind = JP_FD_ONE_SIDED;
    } else if (ER < 0.25 * gap && EL < 0.25 * gap) {
        *val = 0.5 * (R + L);
        *err = 0.5 * gap + fmax(ER, EL);
        *kind = JP_FD_KINK;
    } else {
        /* the smoother side's, with a bound that reaches the two sides'
         * mean too: which side holds at the point is not known (a jump of
         * f at the point itself, of rounding's size, looks like this: the
         * yaw vane's at zeta = 0 in p11-original's hover, 2e-24 in u_dot,
         * gave B 8e-19 +- 4e-19 where f is flat on both sides) */
        *val = ER <= EL ? R : L;
        *err = fmin(ER, EL) + 0.5 * gap;
        *kind = JP_FD_ONE_SIDED;
    }
}

#define NOUT (JP_LIN_MAXN + JP_LIN_MAXY)

/* The column of d out / d v for v = x (which = 0) or u (which = 1), nout
 * outputs, step h, rounding scales S: values d, bounds e, kinds k. */
static int column(jp_linear_fn fn, void *ctx, int nx, int nu, const double *x0,
                  const double *u0, const double *f0, const double *S, int which, int j,
                  double h, int nout, enum jp_stencil stencil, double *d, double *e,
                  unsigned char *k, int *fevals)
{
    static const double off[6] = {0.5, -0.5, 1.0, -1.0, 2.0, -2.0};
    double x[JP_LIN_MAXN], u[JP_LIN_MAXN], fv[6][NOUT];
    double *v = which ? u : x;
    const double *v0 = which ? u0 : x0;
    memcpy(x, x0, sizeof(double) * (size_t)nx);
    memcpy(u, u0, sizeof(double) * (size_t)nu);
    for (int q = 0; q < 6; q++) {
        v[j] = v0[j] + off[q] * h;
        const int st = fn(ctx, x, u, fv[q]);
        (*fevals)++;
        if (st)
            return st;
    }
    for (int i = 0; i < nout; i++) {
        double s = fmax(S[i], fabs(f0[i])), col[6];
        for (int q = 0; q < 6; q++) {
            col[q] = fv[q][i];
            s = fmax(s, fabs(col[q]));
        }
        entry(f0[i], col, h, ROUND * DBL_EPSILON * s, stencil, &d[i], &e[i], &k[i]);
    }
    return 0;
}

/* scale: the terms' sizes (NULL: |f|); skip: columns known to be zero
 * (NULL: none) */
static int linearise_any(jp_linear_fn fn, jp_linear_scale_fn scale, void *ctx, int nx, int nu,
                         int ny, const double *x0, const double *u0, const double *hx,
                         const double *hu, enum jp_stencil stencil, const int *skip,
                         struct jp_linear *L)
{
    if (nx < 1 || nx > JP_LIN_MAXN || nu < 0 || nu > JP_LIN_MAXN || ny < 0 || ny > JP_LIN_MAXY) {
        snprintf(L->fail_reason, sizeof L->fail_reason, "too many states, inputs or outputs");
        return JP_EPARAM;
    }
    if (stencil != JP_STENCIL_2 && stencil != JP_STENCIL_4) {
        snprintf(L->fail_reason, sizeof L->fail_reason, "stencil %d: expected 2 or 4",
                 (int)stencil);
        return JP_EPARAM;
    }
    L->nx = nx;
    L->nu = nu;
    L->ny = ny;
    L->stencil = (int)stencil;
    L->fevals = 0;
    memcpy(L->x0, x0, sizeof(double) * (size_t)nx);
    memcpy(L->u0, u0, sizeof(double) * (size_t)nu);
    for (int i = 0; i < nx; i++)
        L->hx[i] = pow2_step(hx[i]);
    for (int i = 0; i < nu; i++)
        L->hu[i] = pow2_step(hu[i]);
    double f0[NOUT], S[NOUT] = {0};
    int st = fn(ctx, x0, u0, f0);
    L->fevals++;
    if (st) {
        snprintf(L->fail_reason, sizeof L->fail_reason, "f fails at the operating point: %s",
                 jp_status_string(st));
        return st;
    }
    memcpy(L->xdot0, f0, sizeof(double) * (size_t)nx);
    const int nout = nx + ny;
    if (scale && (st = scale(ctx, x0, u0, S)) != 0) {
        snprintf(L->fail_reason, sizeof L->fail_reason, "f fails at the operating point: %s",
                 jp_status_string(st));
        return st;
    }
    double d[NOUT], e[NOUT];
    unsigned char k[NOUT];
    for (int j = 0; j < nx + nu; j++) {
        const int isx = j < nx, c = isx ? j : j - nx;
        if (isx && skip && skip[c]) {
            for (int i = 0; i < nout; i++) {
                d[i] = e[i] = 0.0;
                k[i] = JP_FD_SMOOTH;
            }
        } else if ((st = column(fn, ctx, nx, nu, x0, u0, f0, S, !isx, c, isx ? L->hx[c] : L->hu[c],
                                nout, stencil, d, e, k, &L->fevals))) {
            snprintf(L->fail_reason, sizeof L->fail_reason,
                     "f fails at a perturbed point (%s %d perturbed by its step): %s",
                     isx ? "state" : "input", c, jp_status_string(st));
            return st;
        }
        for (int i = 0; i < nout; i++) {
            L->n_nonsmooth += k[i] != JP_FD_SMOOTH;
            if (i < nx && isx) {
                L->A[i][c] = d[i];
                L->errA[i][c] = e[i];
                L->kindA[i][c] = k[i];
            } else if (i < nx) {
                L->B[i][c] = d[i];
                L->errB[i][c] = e[i];
                L->kindB[i][c] = k[i];
            } else if (isx) {
                L->C[i - nx][c] = d[i];
                L->errC[i - nx][c] = e[i];
                L->kindC[i - nx][c] = k[i];
            } else {
                L->D[i - nx][c] = d[i];
                L->errD[i - nx][c] = e[i];
                L->kindD[i - nx][c] = k[i];
            }
        }
    }
    return 0;
}

int jp_linearise_fny(jp_linear_fn fn, jp_linear_scale_fn scale, void *ctx, int nx, int nu,
                     int ny, const double *x0, const double *u0, const double *hx,
                     const double *hu, enum jp_stencil stencil, struct jp_linear *lin)
{
    memset(lin, 0, sizeof *lin);
    lin->n_engines = 1;
    for (int k = 0; k < 4; k++)
        lin->ctl[k] = k;
    const int st = linearise_any(fn, scale, ctx, nx, nu, ny, x0, u0, hx, hu, stencil, NULL, lin);
    /* the residual over all of f */
    lin->max_residual = 0.0;
    for (int i = 0; i < nx; i++)
        if (fabs(lin->xdot0[i]) > lin->max_residual) {
            lin->max_residual = fabs(lin->xdot0[i]);
            lin->max_residual_state = i;
        }
    lin->trimmed = lin->max_residual <= 1e-6;
    return st;
}

int jp_linearise_fn(jp_linear_fn fn, void *ctx, int nx, int nu, const double *x0,
                    const double *u0, const double *hx, const double *hu,
                    enum jp_stencil stencil, struct jp_linear *lin)
{
    return jp_linearise_fny(fn, NULL, ctx, nx, nu, 0, x0, u0, hx, hu, stencil, lin);
}

void jp_linear_steps(const struct jp_model *m, double hx[JP_MAX_NX], double hu[JP_MAX_NU])
{
    double xs[JP_MAX_NX], us[JP_MAX_NU];
    jp_linear_sizes(m, xs, us);
    for (int i = 0; i < jp_model_nx(m); i++)
        hx[i] = (i <= JP_W ? STEP_V : STEP) * xs[i];
    for (int i = 0; i < jp_model_nu(m); i++)
        hu[i] = STEP * us[i];
}

int jp_linearise(const struct jp_model *m, const double *x0, const double *u0,
                 enum jp_stencil stencil, const char *const *outputs, int ny,
                 struct jp_linear *lin)
{
    memset(lin, 0, sizeof *lin);
    if (ny < 0 || ny > JP_LIN_MAXY)
        return JP_EPARAM;
    if (!jp_model_axis_controls(m, lin->ctl, lin->fail_reason, sizeof lin->fail_reason))
        return JP_EPARAM;
    lin->n_engines = jp_model_layout(m)->n_engines;
    const int nx = jp_model_nx(m), nu = jp_model_nu(m);
    for (int k = 0; k < ny; k++)
        if (!jp_output_valid(outputs[k])) {
            snprintf(lin->fail_reason, sizeof lin->fail_reason, "unknown output '%s'",
                     outputs[k]);
            return JP_ENOTFOUND;
        }
    double hx[JP_MAX_NX], hu[JP_MAX_NU];
    jp_linear_steps(m, hx, hu);
    struct mctx c = {m, outputs, ny, nx};
    /* f does not depend on xg and yg at all (a flat ground, a uniform wind:
     * doc/model.md 1, 7), so their columns are zero without evaluation; the
     * tests check that against the finite difference */
    int skip[JP_MAX_NX] = {0};
    skip[JP_XG] = skip[JP_YG] = 1;
    for (int k = 0; k < ny; k++)
        if (!strcmp(outputs[k], "xg") || !strcmp(outputs[k], "yg"))
            skip[JP_XG] = skip[JP_YG] = 0; /* an output that does */
    const int st = linearise_any(model_fn, model_scale, &c, nx, nu, ny, x0, u0, hx, hu,
                                 stencil, skip, lin);
    for (int k = 0; k < ny; k++)
        lin->yname[k] = outputs[k];
    jp_linear_trim_check(lin->xdot0, lin);
    return st;
}

void jp_linear_trim_check(const double *xdot, struct jp_linear *lin)
{
    /* the accelerations and the engines */
    lin->max_residual = 0.0;
    lin->max_residual_state = JP_U;
    const int ne = lin->n_engines > 0 ? lin->n_engines : 1;
    for (int k = JP_U; k < JP_PE + ne; k++) {
        if (k > JP_R && k < JP_PE)
            continue;
        const double r = fabs(xdot[k]);
        if (r > lin->max_residual) {
            lin->max_residual = r;
            lin->max_residual_state = k;
        }
    }
    lin->trimmed = lin->max_residual <= 1e-6;
}

int jp_reduced_indices(const struct jp_linear *lin, enum jp_reduced which, int *xi, int *ui,
                       int *nu)
{
    static const int rigid[] = {JP_U, JP_V, JP_W, JP_P, JP_Q, JP_R, JP_PHI, JP_THETA};
    static const int lg[] = {JP_U, JP_W, JP_Q, JP_THETA};
    static const int lt[] = {JP_V, JP_P, JP_R, JP_PHI};
    const int ne = lin->n_engines > 0 ? lin->n_engines : 1;
    const int *c = lin->ctl; /* roll, pitch, yaw, climb */
    int n = 0;
    switch (which) {
    case JP_RED_RIGID9:
        for (int k = 0; k < 8; k++)
            xi[n++] = rigid[k];
        for (int e = 0; e < ne; e++)
            xi[n++] = JP_PE + e;
        ui[0] = c[0], ui[1] = c[1], ui[2] = c[2], ui[3] = c[3];
        *nu = 4;
        break;
    case JP_RED_LONG:
        for (int k = 0; k < 4; k++)
            xi[n++] = lg[k];
        for (int e = 0; e < ne; e++)
            xi[n++] = JP_PE + e;
        ui[0] = c[1], ui[1] = c[3];
        *nu = 2;
        break;
    default:
        for (int k = 0; k < 4; k++)
            xi[n++] = lt[k];
        ui[0] = c[0], ui[1] = c[2];
        *nu = 2;
        break;
    }
    return n;
}

int jp_reduce(const struct jp_linear *lin, enum jp_reduced which, double *Ar, double *Br, int *nu)
{
    int xi[JP_LIN_MAXN], ui[JP_MAX_NU];
    const int n = jp_reduced_indices(lin, which, xi, ui, nu);
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < n; j++)
            Ar[i * n + j] = lin->A[xi[i]][xi[j]];
        if (Br)
            for (int j = 0; j < *nu; j++)
                Br[i * *nu + j] = lin->B[xi[i]][ui[j]];
    }
    return n;
}
