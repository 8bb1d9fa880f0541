/* Linearisation by central finite differences; see linear.h.
 *
 * One column per perturbed variable.  The 4-point stencil
 * (8 (f+h - f-h) - (f+2h - f-2h)) / 12h has a truncation error of O(h^4);
 * the 2-point one from the same +-h evaluations has O(h^2), and their
 * difference estimates the error of the 2-point result (an upper bound on
 * that of the 4-point one).  Steps are 1e-4 of a characteristic size per
 * variable: small enough that h^2 terms are ~1e-8 of a derivative, large
 * enough that rounding (1e-16 |f| / h) stays ~1e-11.  The velocities take
 * 1e-7 of their size: the model is only C1 in them where a component
 * crosses zero (body drag |V| V, and the per-axis CP height, which grows as
 * |V0y| in sideslip), and there a central difference is off by O(h).
 */
#include <math.h>
#include <string.h>

#include "jetpack/linear.h"

#define STEP 1e-4
#define STEP_V 1e-7

static const char *const out_names[] = {"airspeed", "altitude", "climb_rate", "thrust", "nz"};
static const char *const out_units[] = {"m/s", "m", "m/s", "N", "-"};
#define NOUT_EXTRA 5

static int state_index(const char *name)
{
    for (int i = 0; i < JP_NX; i++)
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

void jp_linear_sizes(const struct jp_model *m, double xs[JP_NX], double us[JP_NU])
{
    static const double base[JP_NX] = {1, 1, 1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 1, 1, 1, 0};
    for (int i = 0; i < JP_NX; i++)
        xs[i] = base[i];
    xs[JP_PE] = 0.01 * jp_model_params(m)->power_max;
    us[JP_XI] = us[JP_ETA] = us[JP_ZETA] = 0.1;
    us[JP_THR] = 0.01;
}

/* the model with outputs, as a vector function [xdot; y] */
struct mctx {
    const struct jp_model *m;
    const char *const *outputs;
    int ny;
};

static int model_fn(void *ctx, const double *x, const double *u, double *out)
{
    const struct mctx *c = ctx;
    struct jp_breakdown b;
    const int st = jp_f(c->m, x, u, out, c->ny ? &b : NULL);
    if (st != JP_OK)
        return st;
    const struct jp_params *p = jp_model_params(c->m);
    for (int k = 0; k < c->ny; k++) {
        const char *n = c->outputs[k];
        const int s = state_index(n);
        double y = 0.0;
        if (s >= 0) {
            y = x[s];
        } else if (!strcmp(n, "airspeed")) {
            y = b.airspeed;
        } else if (!strcmp(n, "altitude")) {
            y = p->ground - x[JP_ZG];
        } else if (!strcmp(n, "climb_rate")) {
            y = -out[JP_ZG];
        } else if (!strcmp(n, "thrust")) {
            y = b.duct[0].flow.Td;
        } else if (!strcmp(n, "nz")) {
            y = -b.total.F[2] / (p->mass * p->gravity);
        }
        out[JP_NX + k] = y;
    }
    return 0;
}

/* Columns of d out / d v for v = x (which = 0) or u (which = 1); nout
 * outputs.  D2/D4 into col2/col4 (nout each). */
static int column(jp_linear_fn fn, void *ctx, int nx, int nu, const double *x0,
                  const double *u0, int which, int j, double h, int nout,
                  enum jp_stencil stencil, double *d4, double *err, int *fevals)
{
    double x[JP_LIN_MAXN], u[JP_LIN_MAXN];
    double fp[JP_LIN_MAXN + JP_LIN_MAXY], fm[JP_LIN_MAXN + JP_LIN_MAXY];
    double fp2[JP_LIN_MAXN + JP_LIN_MAXY], fm2[JP_LIN_MAXN + JP_LIN_MAXY];
    double *v = which ? u : x;
    const double *v0 = which ? u0 : x0;
    int st;
    memcpy(x, x0, sizeof(double) * (size_t)nx);
    memcpy(u, u0, sizeof(double) * (size_t)nu);
    v[j] = v0[j] + h;
    if ((st = fn(ctx, x, u, fp)))
        return st;
    v[j] = v0[j] - h;
    if ((st = fn(ctx, x, u, fm)))
        return st;
    *fevals += 2;
    if (stencil == JP_STENCIL_4) {
        v[j] = v0[j] + 2.0 * h;
        if ((st = fn(ctx, x, u, fp2)))
            return st;
        v[j] = v0[j] - 2.0 * h;
        if ((st = fn(ctx, x, u, fm2)))
            return st;
        *fevals += 2;
    }
    for (int i = 0; i < nout; i++) {
        const double D2 = (fp[i] - fm[i]) / (2.0 * h);
        if (stencil == JP_STENCIL_4) {
            const double D4 = (8.0 * (fp[i] - fm[i]) - (fp2[i] - fm2[i])) / (12.0 * h);
            d4[i] = D4;
            err[i] = fabs(D2 - D4);
        } else {
            d4[i] = D2;
            err[i] = NAN; /* no estimate from one stencil */
        }
    }
    return 0;
}

/* skip: columns known to be zero (NULL: none) */
static int linearise_any(jp_linear_fn fn, void *ctx, int nx, int nu, int ny, const double *x0,
                         const double *u0, const double *hx, const double *hu,
                         enum jp_stencil stencil, const int *skip, struct jp_linear *L)
{
    if (nx < 1 || nx > JP_LIN_MAXN || nu < 0 || nu > JP_LIN_MAXN || ny < 0 || ny > JP_LIN_MAXY)
        return JP_EPARAM;
    L->nx = nx;
    L->nu = nu;
    L->ny = ny;
    L->fevals = 0;
    memcpy(L->x0, x0, sizeof(double) * (size_t)nx);
    memcpy(L->u0, u0, sizeof(double) * (size_t)nu);
    memcpy(L->hx, hx, sizeof(double) * (size_t)nx);
    memcpy(L->hu, hu, sizeof(double) * (size_t)nu);
    double f0[JP_LIN_MAXN + JP_LIN_MAXY];
    int st = fn(ctx, x0, u0, f0);
    if (st)
        return st;
    L->fevals++;
    memcpy(L->xdot0, f0, sizeof(double) * (size_t)nx);
    const int nout = nx + ny;
    double d[JP_LIN_MAXN + JP_LIN_MAXY], e[JP_LIN_MAXN + JP_LIN_MAXY];
    for (int j = 0; j < nx; j++) {
        if (skip && skip[j]) {
            for (int i = 0; i < nout; i++)
                d[i] = e[i] = 0.0;
        } else if ((st = column(fn, ctx, nx, nu, x0, u0, 0, j, hx[j], nout, stencil, d, e,
                                &L->fevals))) {
            return st;
        }
        for (int i = 0; i < nx; i++) {
            L->A[i][j] = d[i];
            L->errA[i][j] = e[i];
        }
        for (int k = 0; k < ny; k++)
            L->C[k][j] = d[nx + k];
    }
    for (int j = 0; j < nu; j++) {
        if ((st = column(fn, ctx, nx, nu, x0, u0, 1, j, hu[j], nout, stencil, d, e, &L->fevals)))
            return st;
        for (int i = 0; i < nx; i++) {
            L->B[i][j] = d[i];
            L->errB[i][j] = e[i];
        }
        for (int k = 0; k < ny; k++)
            L->D[k][j] = d[nx + k];
    }
    return 0;
}

int jp_linearise_fn(jp_linear_fn fn, void *ctx, int nx, int nu, const double *x0,
                    const double *u0, const double *hx, const double *hu,
                    enum jp_stencil stencil, struct jp_linear *lin)
{
    memset(lin, 0, sizeof *lin);
    const int st = linearise_any(fn, ctx, nx, nu, 0, x0, u0, hx, hu, stencil, NULL, lin);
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

int jp_linearise(const struct jp_model *m, const double x0[JP_NX], const double u0[JP_NU],
                 enum jp_stencil stencil, const char *const *outputs, int ny,
                 struct jp_linear *lin)
{
    memset(lin, 0, sizeof *lin);
    for (int k = 0; k < ny; k++)
        if (!jp_output_valid(outputs[k]))
            return JP_ENOTFOUND;
    double xs[JP_NX], us[JP_NU], hx[JP_NX], hu[JP_NU];
    jp_linear_sizes(m, xs, us);
    for (int i = 0; i < JP_NX; i++)
        hx[i] = (i <= JP_W ? STEP_V : STEP) * xs[i];
    for (int i = 0; i < JP_NU; i++)
        hu[i] = STEP * us[i];
    struct mctx c = {m, outputs, ny};
    /* f does not depend on xg and yg at all (a flat ground, a uniform wind:
     * MODEL.md 1, 7), so their columns are zero without evaluation; the
     * tests check that against the finite difference */
    int skip[JP_NX] = {0};
    skip[JP_XG] = skip[JP_YG] = 1;
    for (int k = 0; k < ny; k++)
        if (!strcmp(outputs[k], "xg") || !strcmp(outputs[k], "yg"))
            skip[JP_XG] = skip[JP_YG] = 0; /* an output that does */
    const int st = linearise_any(model_fn, &c, JP_NX, JP_NU, ny, x0, u0, hx, hu, stencil, skip,
                                 lin);
    for (int k = 0; k < ny; k++)
        lin->yname[k] = outputs[k];
    jp_linear_trim_check(lin->xdot0, lin);
    return st;
}

void jp_linear_trim_check(const double xdot[JP_NX], struct jp_linear *lin)
{
    /* the accelerations and the engine */
    lin->max_residual = 0.0;
    lin->max_residual_state = JP_U;
    static const int chk[] = {JP_U, JP_V, JP_W, JP_P, JP_Q, JP_R, JP_PE};
    for (int k = 0; k < 7; k++) {
        const double r = fabs(xdot[chk[k]]);
        if (r > lin->max_residual) {
            lin->max_residual = r;
            lin->max_residual_state = chk[k];
        }
    }
    lin->trimmed = lin->max_residual <= 1e-6;
}

int jp_reduced_indices(enum jp_reduced which, int xi[JP_NX], int ui[JP_NU], int *nu)
{
    static const int r9[] = {JP_U, JP_V, JP_W, JP_P, JP_Q, JP_R, JP_PHI, JP_THETA, JP_PE};
    static const int lg[] = {JP_U, JP_W, JP_Q, JP_THETA, JP_PE};
    static const int lt[] = {JP_V, JP_P, JP_R, JP_PHI};
    static const int u4[] = {JP_XI, JP_ETA, JP_ZETA, JP_THR};
    static const int ulg[] = {JP_ETA, JP_THR};
    static const int ult[] = {JP_XI, JP_ZETA};
    const int *s, *c;
    int n;
    switch (which) {
    case JP_RED_RIGID9: s = r9; n = 9; c = u4; *nu = 4; break;
    case JP_RED_LONG: s = lg; n = 5; c = ulg; *nu = 2; break;
    default: s = lt; n = 4; c = ult; *nu = 2; break;
    }
    memcpy(xi, s, sizeof(int) * (size_t)n);
    memcpy(ui, c, sizeof(int) * (size_t)*nu);
    return n;
}

int jp_reduce(const struct jp_linear *lin, enum jp_reduced which, double *Ar, double *Br, int *nu)
{
    int xi[JP_NX], ui[JP_NU];
    const int n = jp_reduced_indices(which, xi, ui, nu);
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < n; j++)
            Ar[i * n + j] = lin->A[xi[i]][xi[j]];
        if (Br)
            for (int j = 0; j < *nu; j++)
                Br[i * *nu + j] = lin->B[xi[i]][ui[j]];
    }
    return n;
}

void jp_coupling(const struct jp_linear *lin, double *lat_to_long, double *long_to_lat)
{
    static const int lg[] = {JP_U, JP_W, JP_Q, JP_THETA, JP_PE};
    static const int lt[] = {JP_V, JP_P, JP_R, JP_PHI};
    double a = 0.0, b = 0.0;
    for (int i = 0; i < 5; i++)
        for (int j = 0; j < 4; j++) {
            a = fmax(a, fabs(lin->A[lg[i]][lt[j]]));
            b = fmax(b, fabs(lin->A[lt[j]][lg[i]]));
        }
    *lat_to_long = a;
    *long_to_lat = b;
}
