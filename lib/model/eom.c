/* Equations of motion (51), (52): sums what the force sources return and
 * integrates nothing; xdot = f(x, u). */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_linalg.h>

#include "jetpack/duct.h"
#include "attitude.h"
#include "internal.h"

static inline void sincos_(double a, double *s, double *c)
{
    if (a == 0.0) { /* a level or north-facing attitude: sin and cos exactly, the sign kept */
        *s = a;
        *c = 1.0;
        return;
    }
    *s = sin(a); /* the compiler fuses these into one sincos */
    *c = cos(a);
}

/* Whether all n values are finite: v - v is +0 (all bits zero) for a
 * finite v and NaN for an infinite or NaN one, so the OR of the bits of
 * every v - v is zero exactly when all are finite (no branch, no chain of
 * additions; two lanes at a time where the compiler has vector types). */
static int all_finite(const double *v, int n)
{
    uint64_t bad = 0;
    int i = 0;
#if defined(__GNUC__)
    typedef double v2d __attribute__((vector_size(16), aligned(8)));
    typedef uint64_t v2u __attribute__((vector_size(16), aligned(8)));
    v2u bad2 = {0, 0};
    for (; i + 2 <= n; i += 2) {
        v2d a, d;
        memcpy(&a, v + i, sizeof a);
        d = a - a;
        v2u db;
        memcpy(&db, &d, sizeof db);
        bad2 |= db;
    }
    bad = bad2[0] | bad2[1];
#endif
    for (; i < n; i++) {
        const double d = v[i] - v[i];
        uint64_t db;
        memcpy(&db, &d, sizeof db);
        bad |= db;
    }
    return bad == 0;
}

/* theta closer than this to +-90 deg makes the Euler rates singular */
#define JP_THETA_SINGULAR 1e-6

/* The validity rules of f's input (nx states, nu controls; the names of
 * model m, or the jetpack's without one), given cos(theta) (which f has
 * computed anyway); the message is written only if msg is not NULL. */
static int check(const struct jp_model *m, const double *x, const double *u, double ct,
                 char *msg, size_t msglen)
{
    const int nx = m ? m->nx : JP_NX, nu = m ? m->nu : JP_NU;
    for (int i = 0; i < nx; i++) {
        if (!isfinite(x[i])) {
            if (msg)
                snprintf(msg, msglen, "state %s (index %d) is %g: expected a finite number",
                         m ? jp_model_state_name(m, i) : jp_state_name(i), i, x[i]);
            return JP_ENONFINITE;
        }
    }
    for (int i = 0; i < nu; i++) {
        if (!isfinite(u[i])) {
            if (msg)
                snprintf(msg, msglen, "control %s (index %d) is %g: expected a finite number",
                         m ? jp_model_control_name(m, i) : jp_control_name(i), i, u[i]);
            return JP_ENONFINITE;
        }
    }
    if (fabs(ct) < sin(JP_THETA_SINGULAR)) {
        if (msg)
            snprintf(msg, msglen,
                     "theta = %.9g rad is within 1e-6 rad of +-90 deg, where the Euler "
                     "rates are singular",
                     x[JP_THETA]);
        return JP_ESINGULAR;
    }
    for (int i = JP_PE; i < nx; i++)
        if (x[i] < 0.0) {
            if (msg)
                snprintf(msg, msglen, "engine power %s = %g W is negative: expected >= 0",
                         m ? jp_model_state_name(m, i) : jp_state_name(i), x[i]);
            return JP_ENEGPOWER;
        }
    if (msg && msglen)
        msg[0] = '\0';
    return JP_OK;
}

int jp_check_input(const double x[JP_NX], const double u[JP_NU], char *msg, size_t msglen)
{
    return check(NULL, x, u, cos(x[JP_THETA]), msg, msglen);
}

int jp_model_check_input(const struct jp_model *m, const double *x, const double *u, char *msg,
                         size_t msglen)
{
    return check(m, x, u, cos(x[JP_THETA]), msg, msglen);
}

int jp_f(const struct jp_model *m, const double x[JP_NX], const double u[JP_NU],
         double xdot[JP_NX], struct jp_breakdown *bd)
{
    return jp_f_wind(m, x, u, m->p.wind, xdot, bd);
}

/* f without the check of its result (the input is checked); sc is
 * jp_attitude_sc's of x, or NULL: computed here (in registers). */
static inline __attribute__((always_inline)) int eval(const struct jp_model *m,
    const double x[JP_NX], const double u[JP_NU], const double wind[3], const double sc[6],
    double xdot[JP_NX], struct jp_breakdown *bd);

/* the sines and cosines of x's phi, theta and psi, each a scalar of its
 * own (in eval they stay in registers) */
static inline __attribute__((always_inline)) void attitude_sc(const double x[JP_NX],
    double *sf, double *cf, double *st, double *ct, double *sp, double *cp)
{
    sincos_(x[JP_PHI], sf, cf);
    sincos_(x[JP_THETA], st, ct);
    sincos_(x[JP_PSI], sp, cp);
}

void jp_attitude_sc(const double x[JP_NX], double sc[6])
{
    attitude_sc(x, &sc[0], &sc[1], &sc[2], &sc[3], &sc[4], &sc[5]);
}

/* jp_f_wind_sc's body, inlined into it and into jp_f_wind (where sc is
 * NULL and eval's trigonometry stays in registers) */
static inline __attribute__((always_inline)) int f_sc(const struct jp_model *m,
                       const double x[JP_NX], const double u[JP_NU],
                       const double wind[3], const double sc[6], double xdot[JP_NX],
                       struct jp_breakdown *bd)
{
    if (!all_finite(wind, 3)) {
        memset(xdot, 0, (size_t)m->nx * sizeof xdot[0]);
        return JP_ENONFINITE;
    }
    /* two copies of eval: without the breakdown its stores and tests go */
    const int st = bd ? eval(m, x, u, wind, sc, xdot, bd) : eval(m, x, u, wind, sc, xdot, NULL);
    const int fin = m->nx == JP_NX ? all_finite(xdot, JP_NX) : all_finite(xdot, m->nx);
    if (st == JP_OK && !fin) {
        /* finite input that overflowed inside the model: never an OK NaN */
        memset(xdot, 0, (size_t)m->nx * sizeof xdot[0]);
        return JP_ERANGE;
    }
    return st;
}

/* flatten: the force sources' functions inlined into it (jp_f_wind_sc, the
 * simulations' f, keeps its calls: flattening it made fig13 about 1 ms
 * slower, doc/performance.md) */
__attribute__((flatten)) int jp_f_wind(const struct jp_model *m, const double x[JP_NX],
                                       const double u[JP_NU], const double wind[3],
                                       double xdot[JP_NX], struct jp_breakdown *bd)
{
    return f_sc(m, x, u, wind, NULL, xdot, bd);
}

int jp_f_wind_sc(const struct jp_model *m, const double x[JP_NX], const double u[JP_NU],
                 const double wind[3], const double sc[6], double xdot[JP_NX],
                 struct jp_breakdown *bd)
{
    return f_sc(m, x, u, wind, sc, xdot, bd);
}

/* The force sources of a breakdown, by name, for messages. */
static int first_bad_load(const struct jp_model *m, const struct jp_breakdown *b, char *out,
                          size_t n)
{
    const struct jp_layout *L = &m->L;
    for (int d = 0; d < b->n_ducts; d++) {
        const struct jp_duct_flow *fl = &b->duct[d].flow;
        const double flow[5] = {fl->V1, fl->Td, fl->Vr, fl->V4, fl->mdot};
        if (!all_finite(flow, 5) || !all_finite(b->duct[d].cp_height, 2)) {
            snprintf(out, n, "the %s duct's momentum theory (thrust %g N, mass flow %g kg/s, "
                     "exit velocity %g m/s)", L->duct[d].name, fl->Td, fl->mdot, fl->V4);
            return 1;
        }
    }
    struct item { const struct jp_load *L; char name[JP_NAME_LEN + 32]; }
        it[4 * JP_MAX_DUCTS + JP_MAX_VANES + JP_MAX_GEAR + 3];
    int k = 0;
    for (int d = 0; d < b->n_ducts; d++) {
        it[k].L = &b->thrust[d];
        snprintf(it[k++].name, sizeof it[0].name, "%s duct thrust", L->duct[d].name);
        it[k].L = &b->momentum_drag[d];
        snprintf(it[k++].name, sizeof it[0].name, "%s duct momentum drag", L->duct[d].name);
        it[k].L = &b->cp[d];
        snprintf(it[k++].name, sizeof it[0].name, "%s duct centre of pressure", L->duct[d].name);
        it[k].L = &b->torque[d];
        snprintf(it[k++].name, sizeof it[0].name, "%s duct rotor torque", L->duct[d].name);
    }
    for (int v = 0; v < b->n_vanes; v++) {
        it[k].L = &b->vane[v];
        snprintf(it[k++].name, sizeof it[0].name, "%s vane", L->vane[v].name);
    }
    it[k].L = &b->body;
    snprintf(it[k++].name, sizeof it[0].name, "body drag");
    for (int g = 0; g < b->n_gear && g < JP_MAX_GEAR; g++) {
        it[k].L = &b->gear[g];
        snprintf(it[k++].name, sizeof it[0].name, "landing gear point %d", g + 1);
    }
    it[k].L = &b->gyro;
    snprintf(it[k++].name, sizeof it[0].name, "gyroscopic moment");
    it[k].L = &b->total;
    snprintf(it[k++].name, sizeof it[0].name, "sum of the forces");
    for (int i = 0; i < k; i++)
        if (!all_finite(it[i].L->F, 3) || !all_finite(it[i].L->M, 3)) {
            snprintf(out, n, "the %s (F = [%g, %g, %g] N, M = [%g, %g, %g] N m)", it[i].name,
                     it[i].L->F[0], it[i].L->F[1], it[i].L->F[2], it[i].L->M[0], it[i].L->M[1],
                     it[i].L->M[2]);
            return 1;
        }
    return 0;
}

int jp_f_explain(const struct jp_model *m, const double x[JP_NX], const double u[JP_NU],
                 const double wind[3], char *msg, size_t msglen)
{
    const double *w = wind ? wind : m->p.wind;
    for (int i = 0; i < 3; i++)
        if (!isfinite(w[i])) {
            snprintf(msg, msglen, "wind component %d is %g m/s: expected a finite number", i,
                     w[i]);
            return JP_ENONFINITE;
        }
    const int st = jp_model_check_input(m, x, u, msg, msglen);
    if (st != JP_OK)
        return st;
    struct jp_breakdown b;
    double xd[JP_MAX_NX];
    eval(m, x, u, w, NULL, xd, &b);
    for (int i = 0; i < m->nx; i++) {
        if (isfinite(xd[i]))
            continue;
        char src[200];
        if (!first_bad_load(m, &b, src, sizeof src))
            snprintf(src, sizeof src, "the equations of motion (inertial, gravity or kinematic "
                     "terms; every force is finite)");
        snprintf(msg, msglen, "%s_dot is %g: the model overflowed in %s (a finite but "
                 "implausibly large state, control or parameter)", jp_model_state_name(m, i), xd[i], src);
        return JP_ERANGE;
    }
    if (msglen)
        msg[0] = '\0';
    return JP_OK;
}

static inline __attribute__((always_inline)) int eval(const struct jp_model *m,
    const double x[JP_NX], const double u[JP_NU], const double wind[3], const double sc[6],
    double xdot[JP_NX], struct jp_breakdown *bd)
{
    /* the trigonometry of the attitude, once, here or by the caller (a
     * non-finite angle gives NaN, which the check below rejects first) */
    double sf, cf, stt, ct, sp, cp;
    if (sc)
        sf = sc[0], cf = sc[1], stt = sc[2], ct = sc[3], sp = sc[4], cp = sc[5];
    else
        attitude_sc(x, &sf, &cf, &stt, &ct, &sp, &cp);
    /* valid input, the jetpack's counts: the quick test; else check's */
    const int quick = m->nx == JP_NX && m->nu == JP_NU && all_finite(x, JP_NX)
        && all_finite(u, JP_NU) && fabs(ct) >= sin(JP_THETA_SINGULAR) && x[JP_PE] >= 0.0;
    const int st = quick ? JP_OK : check(m, x, u, ct, NULL, 0);
    if (st != JP_OK) {
        memset(xdot, 0, (size_t)m->nx * sizeof xdot[0]);
        return st;
    }
    /* the breakdown is written only when the caller asks for it (bd):
     * each load is computed into a local and summed from there */
    const struct jp_params *p = &m->p;
    const struct jp_layout *L = &m->L;
    if (bd) {
        bd->n_ducts = L->n_ducts;
        bd->n_vanes = L->n_vanes;
        bd->n_engines = L->n_engines;
    }

    double C[3][3];
    jp_dcm_sc(sf, cf, stt, ct, sp, cp, C);
    const double omega[3] = {x[JP_P], x[JP_Q], x[JP_R]};
    const double V[3] = {x[JP_U], x[JP_V], x[JP_W]};
    double V0b[3];
    jp_airspeed(wind, x, (const double(*)[3])C, V0b);

    struct jp_load total = {{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};

    /* vane deflections through the mixer, and their coefficients (a vane
     * with the deflection and table of an earlier one shares its lookup) */
    double cl[JP_MAX_VANES], cd[JP_MAX_VANES], dl[JP_MAX_VANES];
    for (int g = 0; g < m->n_groups; g++) {
        const struct jp_vane_group *vg = &m->group[g];
        dl[g] = jp_mix_eval(&vg->mix, u);
        jp_table_coefficients(m->table[vg->table], dl[g], &cl[g], &cd[g]);
    }
    if (bd)
        for (int v = 0; v < L->n_vanes; v++)
            bd->deflection[v] = dl[m->vane[v].group];

    /* each duct's flow, CP load and heights (a duct alike an earlier one
     * that sees the CG airspeed takes that one's: the same bits) */
    struct jp_duct_flow flow[JP_MAX_DUCTS];
    struct jp_load cpl[JP_MAX_DUCTS];
    double cph[JP_MAX_DUCTS][2];
    struct jp_load duct_total;
    for (int d = 0; d < L->n_ducts; d++) {
        const struct jp_duct_m *dm = &m->duct[d];
        const double *l_d = dm->l;
        double V0d[3];
        if (p->local_velocity) {
            double wl[3];
            jp_cross(omega, l_d, wl);
            for (int i = 0; i < 3; i++)
                V0d[i] = V0b[i] + wl[i];
        } else {
            for (int i = 0; i < 3; i++)
                V0d[i] = V0b[i];
        }
        const double Pe = x[JP_PE + dm->engine];
        int src = d;
        if (dm->same_flow >= 0 && !p->local_velocity) {
            /* ducts alike that see the CG airspeed: the same flow and CP, the same bits */
            src = dm->same_flow;
        } else {
            const double V1 = dm->aligned ? -V0d[2]
                : -(dm->a[0] * V0d[0] + dm->a[1] * V0d[1] + dm->a[2] * V0d[2]);
            jp_duct_momentum_valid(p->density, dm->area, dm->eps, dm->kpow * Pe, V1, &flow[d]);
            jp_duct_cp(m, dm, V0d, &flow[d], &cpl[d], cph[d]);
        }
        const struct jp_duct_flow *fl = &flow[src];
        struct jp_load thrust, drag, tq;
        if (dm->aligned) {
            const double Ft[3] = {0.0, 0.0, -fl->Td};
            jp_load_at(&thrust, l_d, Ft);
        } else {
            const double Td = fl->Td;
            const double Ft[3] = {-Td * dm->a[0], -Td * dm->a[1], -Td * dm->a[2]};
            jp_load_at(&thrust, l_d, Ft);
        }
        jp_duct_momentum_drag(dm, V0d, fl, &drag);
        if (dm->torque_k != 0.0) {
            for (int i = 0; i < 3; i++) {
                tq.F[i] = 0.0;
                tq.M[i] = dm->torque_k * Pe * dm->a[i];
            }
        } else {
            tq = (struct jp_load){{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
        }
        /* each duct is summed on its own, then the ducts are added: in
         * symmetric flight the moments of a mirrored pair then cancel
         * exactly, bit for bit, and the longitudinal and lateral Jacobian
         * blocks decouple exactly */
        duct_total = thrust;
        jp_load_add(&duct_total, &drag);
        jp_load_add(&duct_total, &cpl[src]);
        jp_duct_vanes(m, d, fl->V4, cl, cd, bd ? bd->vane : NULL, &duct_total);
        if (dm->torque_k != 0.0)
            jp_load_add(&duct_total, &tq);
        if (d == 0)
            total = duct_total;
        else
            jp_load_add(&total, &duct_total);
        if (bd) {
            struct jp_duct_info *info = &bd->duct[d];
            for (int i = 0; i < 3; i++)
                info->V0b[i] = V0d[i];
            info->flow = *fl;
            info->cp_height[0] = cph[src][0];
            info->cp_height[1] = cph[src][1];
            bd->thrust[d] = thrust;
            bd->momentum_drag[d] = drag;
            bd->cp[d] = cpl[src];
            bd->torque[d] = tq;
        }
    }

    struct jp_load body, gyro;
    jp_body_drag(m, V0b, &body);
    jp_load_add(&total, &body);

    const int n_gear = jp_gear(m, x, (const double(*)[3])C, bd ? bd->gear : NULL, &total);

    jp_gyro(m, omega, &gyro);
    jp_load_add(&total, &gyro);
    if (bd) {
        bd->body = body;
        bd->n_gear = n_gear;
        bd->gyro = gyro;
        bd->total = total;
        for (int i = 0; i < 3; i++)
            bd->V0b[i] = V0b[i];
        bd->airspeed = sqrt(V0b[0] * V0b[0] + V0b[1] * V0b[1] + V0b[2] * V0b[2]);
    }

    /* translational: [u,v,w]_dot = F/m - omega x V + C [0, 0, g] */
    double wV[3];
    jp_cross(omega, V, wV);
    for (int i = 0; i < 3; i++)
        xdot[JP_U + i] = total.F[i] / p->mass - wV[i] + C[i][2] * p->gravity;

    /* rotational: omega_dot = I^-1 (M - omega x I omega) */
    double Iw[3], wIw[3], rhs[3];
    for (int i = 0; i < 3; i++)
        Iw[i] = m->I[i][0] * omega[0] + m->I[i][1] * omega[1] + m->I[i][2] * omega[2];
    jp_cross(omega, Iw, wIw);
    for (int i = 0; i < 3; i++)
        rhs[i] = total.M[i] - wIw[i];
    for (int i = 0; i < 3; i++)
        xdot[JP_P + i] = m->Iinv[i][0] * rhs[0] + m->Iinv[i][1] * rhs[1] + m->Iinv[i][2] * rhs[2];

    /* Euler angle rates */
    const double tt = stt / ct;
    const double qr = omega[1] * sf + omega[2] * cf;
    xdot[JP_PHI] = omega[0] + qr * tt;
    xdot[JP_THETA] = omega[1] * cf - omega[2] * sf;
    xdot[JP_PSI] = qr / ct;

    /* position: body to earth is C^T */
    for (int i = 0; i < 3; i++)
        xdot[JP_XG + i] = C[0][i] * V[0] + C[1][i] * V[1] + C[2][i] * V[2];

    for (int e = 0; e < L->n_engines; e++) {
        const double thr = jp_mix_eval(&m->engine_mix[e], u);
        if (bd)
            bd->throttle[e] = thr;
        xdot[JP_PE + e] = jp_engine_rate(&L->engine[e], x[JP_PE + e], thr);
    }
    return JP_OK;
}

/* The controls that give the engines' throttles thr[] with every vane at
 * zero: the mixer's rows solved by least squares (GSL's SVD, a minimum-
 * norm answer where controls are redundant); the largest row residual. */
static double mixer_solve(const struct jp_model *m, const double thr[JP_MAX_ENGINES], double *u)
{
    const struct jp_layout *L = &m->L;
    const int rows = L->n_vanes + L->n_engines, nu = L->n_controls;
    const int nr = rows > nu ? rows : nu; /* GSL's SVD wants rows >= columns */
    gsl_matrix *A = gsl_matrix_calloc((size_t)nr, (size_t)nu);
    gsl_matrix *V = gsl_matrix_alloc((size_t)nu, (size_t)nu);
    gsl_vector *S = gsl_vector_alloc((size_t)nu), *w = gsl_vector_alloc((size_t)nu);
    gsl_vector *bv = gsl_vector_calloc((size_t)nr), *xv = gsl_vector_alloc((size_t)nu);
    double worst = INFINITY;
    if (A && V && S && w && bv && xv) {
        for (int r = 0; r < rows; r++)
            for (int c = 0; c < nu; c++)
                gsl_matrix_set(A, (size_t)r, (size_t)c, L->mix[r][c]);
        for (int e = 0; e < L->n_engines; e++)
            gsl_vector_set(bv, (size_t)(L->n_vanes + e), thr[e]);
        gsl_matrix *A0 = gsl_matrix_alloc((size_t)nr, (size_t)nu);
        if (A0) {
            gsl_matrix_memcpy(A0, A);
            if (gsl_linalg_SV_decomp(A, V, S, w) == GSL_SUCCESS) {
                /* drop singular values below the rounding of the largest */
                const double smax = gsl_vector_get(S, 0);
                for (int i = 0; i < nu; i++)
                    if (gsl_vector_get(S, (size_t)i) < 1e-12 * smax)
                        gsl_vector_set(S, (size_t)i, 0.0);
                if (gsl_linalg_SV_solve(A, V, S, bv, xv) == GSL_SUCCESS) {
                    worst = 0.0;
                    for (int c = 0; c < nu; c++)
                        u[c] = gsl_vector_get(xv, (size_t)c);
                    for (int r = 0; r < rows; r++) {
                        double v = 0.0;
                        for (int c = 0; c < nu; c++)
                            v += gsl_matrix_get(A0, (size_t)r, (size_t)c) * u[c];
                        worst = fmax(worst, fabs(v - gsl_vector_get(bv, (size_t)r)));
                    }
                }
            }
            gsl_matrix_free(A0);
        }
    }
    gsl_matrix_free(A);
    gsl_matrix_free(V);
    gsl_vector_free(S);
    gsl_vector_free(w);
    gsl_vector_free(bv);
    gsl_vector_free(xv);
    return worst;
}

int jp_hover_point(const struct jp_model *m, double alt, double x[JP_NX], double u[JP_NU])
{
    const struct jp_params *p = &m->p;
    const struct jp_layout *L = &m->L;
    memset(x, 0, (size_t)m->nx * sizeof x[0]);
    memset(u, 0, (size_t)m->nu * sizeof u[0]);
    x[JP_ZG] = p->ground - alt;
    if (!p->explicit_layout) {
        /* Net force per duct at rest: Td minus the drag of its three vanes at
         * zero deflection, q_d = rho V4^2 / 2 = Td / (2 Ar eps) at V1 = 0. */
        double cl0, cd0;
        jp_vane_coefficients(m, 0.0, &cl0, &cd0);
        double sa = 0.0;
        for (int k = 0; k < JP_NVANE; k++)
            sa += p->vane[k].area * p->vane[k].factor;
        const double area = m->duct[0].area;
        const double net = 1.0 - cd0 * sa / (2.0 * area * p->expansion_ratio);
        const double Td = 0.5 * p->mass * p->gravity / net;
        const double Pd = jp_duct_power(p->density, area, p->expansion_ratio, Td, 0.0);
        x[JP_PE] = 2.0 * Pd / p->duct_efficiency;
        u[JP_THR] = x[JP_PE] / p->power_max;
        return net > 0.0 && u[JP_THR] <= 1.0 ? JP_OK : JP_EPARAM;
    }
    /* Any layout: the weight shared equally by the ducts, each duct's net
     * upward force its thrust's vertical part less its vanes' drag at zero
     * deflection (q = Td / (2 Ar eps) at rest); an engine's power is what
     * its ducts need (they share it equally: the most demanding sets it);
     * the controls from the mixer with the vanes at zero. */
    double Pe[JP_MAX_ENGINES] = {0};
    int ok = 1;
    for (int d = 0; d < L->n_ducts; d++) {
        const struct jp_duct_m *dm = &m->duct[d];
        double sa = 0.0;
        for (int q = 0; q < dm->n_vanes; q++) {
            const int v = m->vane_of[dm->first_vane + q];
            double cl0, cd0;
            jp_table_coefficients(m->table[m->group[m->vane[v].group].table], 0.0, &cl0, &cd0);
            sa += cd0 * m->vane[v].area * m->vane[v].factor * dm->a[2];
        }
        const double net = dm->a[2] - sa / (2.0 * dm->area * dm->eps);
        ok &= net > 0.0;
        const double Td = p->mass * p->gravity / L->n_ducts / net;
        const double Pd = jp_duct_power(p->density, dm->area, dm->eps, Td, 0.0);
        Pe[dm->engine] = fmax(Pe[dm->engine], Pd / dm->kpow);
    }
    double thr[JP_MAX_ENGINES];
    for (int e = 0; e < L->n_engines; e++) {
        x[JP_PE + e] = Pe[e];
        thr[e] = Pe[e] / L->engine[e].power_max;
        ok &= thr[e] <= 1.0;
    }
    const double worst = mixer_solve(m, thr, u);
    return ok && worst <= 1e-9 ? JP_OK : JP_EPARAM;
}

/* Sum of |components| of every load's force and moment, by axis. */
static void load_mag(const struct jp_load *L, double F[3], double M[3])
{
    for (int i = 0; i < 3; i++) {
        F[i] += fabs(L->F[i]);
        M[i] += fabs(L->M[i]);
    }
}

void jp_f_term_scale(const struct jp_model *m, const double x[JP_NX], const double u[JP_NU],
                     const struct jp_breakdown *b, double S[JP_NX])
{
    const struct jp_params *p = &m->p;
    double F[3] = {0, 0, 0}, M[3] = {0, 0, 0};
    for (int d = 0; d < b->n_ducts; d++) {
        load_mag(&b->thrust[d], F, M);
        load_mag(&b->momentum_drag[d], F, M);
        load_mag(&b->cp[d], F, M);
        load_mag(&b->torque[d], F, M);
        const struct jp_duct_m *dm = &m->duct[d];
        for (int q = 0; q < dm->n_vanes; q++)
            load_mag(&b->vane[m->vane_of[dm->first_vane + q]], F, M);
    }
    load_mag(&b->body, F, M);
    for (int g = 0; g < b->n_gear; g++)
        load_mag(&b->gear[g], F, M);
    load_mag(&b->gyro, F, M);
    const double w[3] = {fabs(x[JP_P]), fabs(x[JP_Q]), fabs(x[JP_R])};
    const double V[3] = {fabs(x[JP_U]), fabs(x[JP_V]), fabs(x[JP_W])};
    double C[3][3];
    jp_dcm(x[JP_PHI], x[JP_THETA], x[JP_PSI], C);
    /* the terms of omega x V and omega x I omega, in magnitude */
    double Iw[3];
    for (int i = 0; i < 3; i++)
        Iw[i] = fabs(m->I[i][0]) * w[0] + fabs(m->I[i][1]) * w[1] + fabs(m->I[i][2]) * w[2];
    for (int i = 0; i < 3; i++) {
        const int j = (i + 1) % 3, k = (i + 2) % 3;
        S[JP_U + i] = F[i] / p->mass + w[j] * V[k] + w[k] * V[j] + fabs(C[i][2]) * p->gravity;
        M[i] += w[j] * Iw[k] + w[k] * Iw[j];
    }
    for (int i = 0; i < 3; i++)
        S[JP_P + i] = fabs(m->Iinv[i][0]) * M[0] + fabs(m->Iinv[i][1]) * M[1]
            + fabs(m->Iinv[i][2]) * M[2];
    const double sf = fabs(sin(x[JP_PHI])), cf = fabs(cos(x[JP_PHI]));
    const double ct = fabs(cos(x[JP_THETA])), tt = fabs(tan(x[JP_THETA]));
    const double qr = w[1] * sf + w[2] * cf;
    S[JP_PHI] = w[0] + qr * tt;
    S[JP_THETA] = w[1] * cf + w[2] * sf;
    S[JP_PSI] = qr / ct;
    for (int i = 0; i < 3; i++)
        S[JP_XG + i] = fabs(C[0][i]) * V[0] + fabs(C[1][i]) * V[1] + fabs(C[2][i]) * V[2];
    for (int e = 0; e < b->n_engines; e++) {
        const struct jp_engine_def *E = &m->L.engine[e];
        S[JP_PE + e] = (fabs(b->throttle[e]) * E->power_max + fabs(x[JP_PE + e])) / E->time_constant;
    }
    (void)u;
}
