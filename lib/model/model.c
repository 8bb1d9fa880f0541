/* The model object: parameters, environment and what is derived from them
 * (the layout, the inertia tensor and its inverse, the ducts' frames and
 * power shares, vane positions, the mirrored vane tables and their
 * interpolants, the mixer as sparse rows). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "jetpack/params.h"
#include "internal.h"

static const char *const state_names[JP_NX] = {"u", "v", "w", "p", "q", "r", "phi",
                                               "theta", "psi", "xg", "yg", "zg", "Pe"};
static const char *const state_units[JP_NX] = {"m/s", "m/s", "m/s", "rad/s", "rad/s",
                                               "rad/s", "rad", "rad", "rad", "m", "m", "m",
                                               "W"};
static const char *const control_names[JP_NU] = {"xi", "eta", "zeta", "thr"};
static const char *const control_units[JP_NU] = {"rad", "rad", "rad", "-"};

/* indices 13-15: the vane actuator states of a simulation (sim.h) */
static const char *const act_names[3] = {"xi_act", "eta_act", "zeta_act"};
const char *jp_state_name(int i)
{
    return i >= 0 && i < JP_NX ? state_names[i] : (i >= JP_NX && i < JP_NX + 3 ? act_names[i - JP_NX] : "?");
}
const char *jp_state_unit(int i)
{
    return i >= 0 && i < JP_NX ? state_units[i] : (i >= JP_NX && i < JP_NX + 3 ? "rad" : "?");
}
const char *jp_control_name(int i) { return i >= 0 && i < JP_NU ? control_names[i] : "?"; }
const char *jp_control_unit(int i) { return i >= 0 && i < JP_NU ? control_units[i] : "?"; }

const char *jp_status_string(int status)
{
    switch (status) {
    case JP_OK: return "ok";
    case JP_ENONFINITE: return "a state or control is not finite";
    case JP_ESINGULAR: return "pitch attitude at +-90 deg: Euler rates singular";
    case JP_ENEGPOWER: return "negative engine power";
    case JP_EPARAM: return "invalid parameter";
    case JP_ENOMEM: return "out of memory";
    case JP_ENOTFOUND: return "not found";
    case JP_ERANGE: return "a derivative is not finite (overflow inside the model)";
    default: return "unknown status";
    }
}

static void free_interp(struct jp_model *m)
{
    for (int t = 0; t < m->n_tables; t++) {
        if (m->table[t]) {
            gsl_interp_free(m->table[t]->interp_cl);
            gsl_interp_free(m->table[t]->interp_cd);
        }
        free(m->table[t]);
        m->table[t] = NULL;
    }
    m->n_tables = 0;
}

const char *jp_control_axis_name(int axis)
{
    static const char *const n[] = {"roll", "pitch", "yaw", "climb", "none"};
    return axis >= 0 && axis <= JP_AXIS_NONE ? n[axis] : "?";
}

/* The twin form's layout: the RH duct at duct_position, the LH one
 * mirrored, one engine, the roll, pitch and yaw vanes of each duct (the
 * LH ones mirrored, its yaw vane's lift reversed) and the controls xi,
 * eta, zeta, thr wired one to one. */
static void twin_layout(const struct jp_params *p, struct jp_layout *L)
{
    memset(L, 0, sizeof *L);
    static const char *const side[2] = {"rh", "lh"};
    static const char *const kind[JP_NVANE] = {"roll", "pitch", "yaw"};
    static const double lift[JP_NVANE][3] = {{0, 1, 0}, {-1, 0, 0}, {1, 0, 0}};
    L->n_ducts = 2;
    L->n_engines = 1;
    L->n_vanes = 2 * JP_NVANE;
    L->n_controls = JP_NU;
    snprintf(L->engine[0].name, JP_NAME_LEN, "engine");
    L->engine[0].power_max = p->power_max;
    L->engine[0].time_constant = p->time_constant;
    for (int d = 0; d < 2; d++) {
        const double sg = d == 0 ? 1.0 : -1.0;
        struct jp_duct_def *D = &L->duct[d];
        snprintf(D->name, JP_NAME_LEN, "%s", side[d]);
        D->position[0] = p->duct_position[0];
        D->position[1] = sg * p->duct_position[1];
        D->position[2] = p->duct_position[2];
        D->axis[2] = 1.0;
        D->spin = 1.0;
        D->rotor_diameter = p->rotor_diameter;
        D->expansion_ratio = p->expansion_ratio;
        D->efficiency = p->duct_efficiency;
        D->cp_height_max = p->cp_height_max;
        D->engine = 0;
        for (int k = 0; k < JP_NVANE; k++) {
            struct jp_vane_def *V = &L->vane[JP_VANE_INDEX(d, k)];
            snprintf(V->name, JP_NAME_LEN, "%s_%s", kind[k], side[d]);
            V->duct = d;
            V->area = p->vane[k].area;
            V->factor = p->vane[k].factor;
            V->offset[0] = p->vane[k].offset[0];
            V->offset[1] = sg * p->vane[k].offset[1];
            V->offset[2] = p->vane[k].offset[2];
            for (int i = 0; i < 3; i++)
                V->lift[i] = lift[k][i];
            if (k == JP_VANE_YAW)
                V->lift[0] = sg;
            V->n_table = p->n_table;
            memcpy(V->deflection, p->deflection, sizeof V->deflection);
            memcpy(V->cl, p->cl, sizeof V->cl);
            memcpy(V->cd, p->cd, sizeof V->cd);
            V->max_deflection = p->max_deflection;
            L->mix[JP_VANE_INDEX(d, k)][JP_XI + k] = 1.0;
        }
    }
    L->mix[L->n_vanes][JP_THR] = 1.0;
    static const int axis[JP_NU] = {JP_AXIS_ROLL, JP_AXIS_PITCH, JP_AXIS_YAW, JP_AXIS_CLIMB};
    for (int c = 0; c < JP_NU; c++) {
        struct jp_control_def *C = &L->control[c];
        snprintf(C->name, JP_NAME_LEN, "%s", control_names[c]);
        C->axis = axis[c];
        C->is_angle = c != JP_THR;
        C->lo = c == JP_THR ? 0.0 : -p->max_deflection;
        C->hi = c == JP_THR ? 1.0 : p->max_deflection;
    }
}

/* Builds table t from a vane's CL/CD table: mirrored (CL odd, CD even),
 * GSL's Steffen interpolants and each interval's cubic taken from them. */
static int build_table(struct jp_table *t, const struct jp_vane_def *V, char *err, size_t errlen)
{
    const int n = V->n_table;
    t->n_mirror = 2 * n - 1;
    for (int i = 0; i < n; i++) {
        const int j = n - 1 - i; /* mirrored index */
        t->x[i] = -V->deflection[j];
        t->cl[i] = -V->cl[j];
        t->cd[i] = V->cd[j];
        t->x[n - 1 + i] = V->deflection[i];
        t->cl[n - 1 + i] = V->cl[i];
        t->cd[n - 1 + i] = V->cd[i];
    }
    t->x[n - 1] = 0.0;
    t->cl[n - 1] = 0.0;
    t->interp_cl = gsl_interp_alloc(gsl_interp_steffen, (size_t)t->n_mirror);
    t->interp_cd = gsl_interp_alloc(gsl_interp_steffen, (size_t)t->n_mirror);
    if (!t->interp_cl || !t->interp_cd) {
        if (err)
            snprintf(err, errlen, "out of memory for the vane table");
        return JP_ENOMEM;
    }
    if (gsl_interp_init(t->interp_cl, t->x, t->cl, (size_t)t->n_mirror)
        || gsl_interp_init(t->interp_cd, t->x, t->cd, (size_t)t->n_mirror)) {
        if (err)
            snprintf(err, errlen, "vanes.deflection: the vane table cannot be interpolated");
        return JP_EPARAM;
    }
    /* each interval's cubic, from GSL's values and slopes at its ends (a
     * cubic Hermite piece is fixed by them): f evaluates it directly */
    for (int i = 0; i + 1 < t->n_mirror; i++) {
        const double x0 = t->x[i], x1 = t->x[i + 1], h = x1 - x0;
        for (int q = 0; q < 2; q++) {
            gsl_interp *ip = q ? t->interp_cd : t->interp_cl;
            const double *y = q ? t->cd : t->cl;
            double *c = q ? t->poly_cd[i] : t->poly_cl[i];
            double d0, d1;
            if (gsl_interp_eval_deriv_e(ip, t->x, y, x0, NULL, &d0)
                || gsl_interp_eval_deriv_e(ip, t->x, y, x1, NULL, &d1)) {
                if (err)
                    snprintf(err, errlen, "vanes.deflection: the vane table cannot be interpolated");
                return JP_EPARAM;
            }
            const double s = (y[i + 1] - y[i]) / h;
            c[0] = y[i];
            c[1] = d0;
            c[2] = (3.0 * s - 2.0 * d0 - d1) / h;
            c[3] = (d0 + d1 - 2.0 * s) / (h * h);
        }
    }
    /* near uniform points (the 5 deg steps of a table in deg, in rad):
     * the interval is guessed from the spacing and then checked */
    const double mean = (t->x[t->n_mirror - 1] - t->x[0]) / (t->n_mirror - 1);
    t->inv_step = mean > 0.0 ? 1.0 / mean : 0.0;
    for (int i = 0; i + 1 < t->n_mirror; i++)
        if (!(fabs(t->x[i + 1] - t->x[i] - mean) <= 0.01 * mean))
            t->inv_step = 0.0;
    jp_table_keep_zero(t);
    return JP_OK;
}

static int same_table(const struct jp_vane_def *a, const struct jp_vane_def *b)
{
    return a->n_table == b->n_table
        && !memcmp(a->deflection, b->deflection, sizeof(double) * (size_t)a->n_table)
        && !memcmp(a->cl, b->cl, sizeof(double) * (size_t)a->n_table)
        && !memcmp(a->cd, b->cd, sizeof(double) * (size_t)a->n_table);
}

void jp_layout_control_drives(const struct jp_layout *L, int c, int *vanes, int *engines)
{
    int nv = 0, ne = 0;
    for (int r = 0; r < L->n_vanes + L->n_engines; r++)
        if (L->mix[r][c] != 0.0)
            *(r < L->n_vanes ? &nv : &ne) += 1;
    if (vanes)
        *vanes = nv;
    if (engines)
        *engines = ne;
}

static void mix_row(const struct jp_layout *L, int r, struct jp_mix_row *out)
{
    out->n = 0;
    for (int c = 0; c < L->n_controls; c++)
        if (L->mix[r][c] != 0.0) {
            out->t[out->n].c = c;
            out->t[out->n++].k = L->mix[r][c];
        }
}

static int same_row(const struct jp_mix_row *a, const struct jp_mix_row *b)
{
    if (a->n != b->n)
        return 0;
    for (int i = 0; i < a->n; i++)
        if (a->t[i].c != b->t[i].c || a->t[i].k != b->t[i].k)
            return 0;
    return 1;
}

static void control_senses(struct jp_model *m);
static void axis_map(struct jp_model *m);

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* The parameters' check, with its message as "key: why". */
static int validate(const struct jp_params *p, char *err, size_t errlen)
{
    const char *key = NULL;
    char msg[256];
    if (jp_params_validate(p, &key, msg, sizeof msg) != JP_OK) {
        if (err)
            snprintf(err, errlen, "%s: %s", key, msg);
        return JP_EPARAM;
    }
    return JP_OK;
}

/* The derived quantities of parameters that passed validate(). */
static int derive_valid(struct jp_model *m, char *err, size_t errlen)
{
    const struct jp_params *p = &m->p;
    if (p->explicit_layout)
        m->L = p->layout;
    else
        twin_layout(p, &m->L);
    const struct jp_layout *L = &m->L;
    m->nx = JP_NRIGID + L->n_engines;
    m->nu = L->n_controls;
    for (int i = 0; i < m->nx; i++) {
        if (i < JP_NRIGID || L->n_engines == 1)
            snprintf(m->state_names[i], sizeof m->state_names[i], "%s", state_names[i < JP_NRIGID ? i : JP_PE]);
        else
            snprintf(m->state_names[i], sizeof m->state_names[i], "Pe_%s",
                     L->engine[i - JP_NRIGID].name);
    }

    memset(m->I, 0, sizeof m->I);
    m->I[0][0] = p->ixx;
    m->I[1][1] = p->iyy;
    m->I[2][2] = p->izz;
    m->I[0][2] = m->I[2][0] = -p->ixz;
    const double det = p->ixx * p->izz - p->ixz * p->ixz;
    memset(m->Iinv, 0, sizeof m->Iinv);
    m->Iinv[0][0] = p->izz / det;
    m->Iinv[2][2] = p->ixx / det;
    m->Iinv[0][2] = m->Iinv[2][0] = p->ixz / det;
    m->Iinv[1][1] = 1.0 / p->iyy;

    m->gear_reach = 0.0;
    for (int i = 0; i < p->n_gear; i++) {
        const double *l = p->gear_point[i];
        m->gear_reach = fmax(m->gear_reach, sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]));
    }
    m->H[0] = m->H[1] = 0.0;
    m->H[2] = p->gyro_inertia * p->gyro_speed;
    int per_engine[JP_MAX_ENGINES] = {0};
    for (int d = 0; d < L->n_ducts; d++)
        per_engine[L->duct[d].engine]++;
    for (int d = 0; d < L->n_ducts; d++) {
        const struct jp_duct_def *D = &L->duct[d];
        struct jp_duct_m *dm = &m->duct[d];
        memcpy(dm->l, D->position, sizeof dm->l);
        memcpy(dm->a, D->axis, sizeof dm->a);
        /* the duct frame: e1 the body x axis made normal to the axis (the
         * body y axis for an axis along x), e2 = a x e1 */
        const double ex[3] = {1, 0, 0}, ey[3] = {0, 1, 0};
        const double *ref = fabs(dot3(dm->a, ex)) < 0.9 ? ex : ey;
        const double k = dot3(ref, dm->a);
        double e1[3] = {ref[0] - k * dm->a[0], ref[1] - k * dm->a[1], ref[2] - k * dm->a[2]};
        const double n1 = sqrt(dot3(e1, e1));
        for (int i = 0; i < 3; i++)
            dm->e1[i] = e1[i] / n1;
        jp_cross(dm->a, dm->e1, dm->e2);
        dm->aligned = dm->a[0] == 0.0 && dm->a[1] == 0.0 && dm->a[2] == 1.0;
        if (dm->aligned) {
            memcpy(dm->e1, ex, sizeof dm->e1);
            memcpy(dm->e2, ey, sizeof dm->e2);
        }
        dm->area = M_PI * D->rotor_diameter * D->rotor_diameter / 4.0;
        dm->eps = D->expansion_ratio;
        dm->hmax = D->cp_height_max;
        dm->engine = D->engine;
        dm->kshaft = 1.0 / per_engine[D->engine];
        dm->kpow = dm->kshaft * D->efficiency;
        dm->torque_k = D->reaction_torque ? -D->spin * dm->kshaft / D->rotor_speed : 0.0;
        if (D->rotor_inertia != 0.0)
            for (int i = 0; i < 3; i++)
                m->H[i] += D->spin * D->rotor_inertia * D->rotor_speed * dm->a[i];
        dm->same_flow = -1;
        for (int e = 0; e < d && dm->same_flow < 0; e++) {
            const struct jp_duct_m *o = &m->duct[e];
            if (o->area == dm->area && o->eps == dm->eps && o->hmax == dm->hmax
                && o->kpow == dm->kpow && o->engine == dm->engine
                && !memcmp(o->a, dm->a, sizeof o->a) && !memcmp(o->e1, dm->e1, sizeof o->e1))
                dm->same_flow = e;
        }
    }
    /* vanes, grouped by duct (f sums each duct's vanes with it) */
    m->n_groups = 0;
    int nv = 0;
    for (int d = 0; d < L->n_ducts; d++) {
        m->duct[d].first_vane = nv;
        for (int v = 0; v < L->n_vanes; v++)
            if (L->vane[v].duct == d)
                m->vane_of[nv++] = v;
        m->duct[d].n_vanes = nv - m->duct[d].first_vane;
    }
    free_interp(m);
    for (int v = 0; v < L->n_vanes; v++) {
        const struct jp_vane_def *V = &L->vane[v];
        struct jp_vane_m *vm = &m->vane[v];
        vm->duct = V->duct;
        for (int i = 0; i < 3; i++) {
            vm->l[i] = L->duct[V->duct].position[i] + V->offset[i];
            vm->lift[i] = V->lift[i];
        }
        vm->area = V->area;
        vm->factor = V->factor;
        int table = -1;
        for (int w = 0; w < v && table < 0; w++)
            if (same_table(&L->vane[w], V))
                table = m->group[m->vane[w].group].table;
        if (table < 0) {
            table = m->n_tables++;
            m->table[table] = calloc(1, sizeof *m->table[table]);
            const int st = m->table[table] ? build_table(m->table[table], V, err, errlen)
                                           : JP_ENOMEM;
            if (st == JP_ENOMEM && !m->table[table] && err)
                snprintf(err, errlen, "out of memory for the vane table");
            if (st != JP_OK) {
                free_interp(m);
                return st;
            }
        }
        struct jp_mix_row row;
        mix_row(L, v, &row);
        vm->group = -1;
        for (int g = 0; g < m->n_groups && vm->group < 0; g++)
            if (m->group[g].table == table && same_row(&m->group[g].mix, &row))
                vm->group = g;
        if (vm->group < 0) {
            vm->group = m->n_groups++;
            m->group[vm->group].mix = row;
            m->group[vm->group].table = table;
        }
    }
    for (int v = 0; v < L->n_vanes; v++) {
        struct jp_vane_m *vm = &m->vane[v];
        vm->index = v;
        vm->lift_axis = -1;
        vm->lift_sign = 0.0;
        for (int i = 0; i < 3; i++) {
            const int j = (i + 1) % 3, k = (i + 2) % 3;
            if (fabs(vm->lift[i]) == 1.0 && vm->lift[j] == 0.0 && vm->lift[k] == 0.0) {
                vm->lift_axis = i;
                vm->lift_sign = vm->lift[i];
            }
        }
    }
    for (int j = 0; j < L->n_vanes; j++)
        m->dvane[j] = m->vane[m->vane_of[j]];
    for (int e = 0; e < L->n_engines; e++)
        mix_row(L, L->n_vanes + e, &m->engine_mix[e]);
    axis_map(m);
    control_senses(m);
    return JP_OK;
}

/* The sense of each control on the axis it commands, at the hover point:
 * the sign of the steady change of p_dot (roll), q_dot (pitch), r_dot
 * (yaw) or -w_dot (climb) for a small positive step of the control, the
 * engines at the power of their new throttles (the controllers push each
 * control the way its axis needs).  The twin form's are the jetpack's
 * sign convention: -1 for the vanes (a positive deflection gives a
 * negative moment), +1 for the throttle. */
static void control_senses(struct jp_model *m)
{
    const struct jp_layout *L = &m->L;
    for (int c = 0; c < L->n_controls; c++)
        m->ctl_sense[c] = 1.0;
    if (!m->p.explicit_layout) {
        m->ctl_sense[JP_XI] = m->ctl_sense[JP_ETA] = m->ctl_sense[JP_ZETA] = -1.0;
        return;
    }
    double x[JP_MAX_NX], u[JP_MAX_NU], x1[JP_MAX_NX], u1[JP_MAX_NU], f0[JP_MAX_NX], f1[JP_MAX_NX];
    jp_hover_point(m, 100.0, x, u);
    double thr[JP_MAX_ENGINES];
    jp_model_throttles(m, u, thr);
    for (int e = 0; e < L->n_engines; e++)
        x[JP_PE + e] = fmax(thr[e], 0.0) * L->engine[e].power_max;
    if (jp_f(m, x, u, f0, NULL) != JP_OK)
        return;
    static const int row[4] = {JP_P, JP_Q, JP_R, JP_W};
    for (int c = 0; c < L->n_controls; c++) {
        const struct jp_control_def *C = &L->control[c];
        if (C->axis < JP_AXIS_ROLL || C->axis > JP_AXIS_CLIMB)
            continue;
        memcpy(x1, x, sizeof x1);
        memcpy(u1, u, sizeof u1);
        u1[c] += 1e-3 * (C->hi - C->lo);
        jp_model_throttles(m, u1, thr);
        for (int e = 0; e < L->n_engines; e++)
            x1[JP_PE + e] = fmax(thr[e], 0.0) * L->engine[e].power_max;
        if (jp_f(m, x1, u1, f1, NULL) != JP_OK)
            continue;
        const double d = f1[row[C->axis]] - f0[row[C->axis]];
        m->ctl_sense[c] = (C->axis == JP_AXIS_CLIMB ? -d : d) < 0.0 ? -1.0 : 1.0;
    }
}

double jp_model_control_sense(const struct jp_model *m, int c)
{
    return c >= 0 && c < m->nu ? m->ctl_sense[c] : 0.0;
}

const struct jp_layout *jp_model_layout(const struct jp_model *m) { return &m->L; }
int jp_model_nx(const struct jp_model *m) { return m->nx; }
int jp_model_nu(const struct jp_model *m) { return m->nu; }

const char *jp_model_state_name(const struct jp_model *m, int i)
{
    return i >= 0 && i < m->nx ? m->state_names[i] : "?";
}

const char *jp_model_state_unit(const struct jp_model *m, int i)
{
    return i >= 0 && i < m->nx ? state_units[i < JP_NRIGID ? i : JP_PE] : "?";
}

const char *jp_model_control_name(const struct jp_model *m, int i)
{
    return i >= 0 && i < m->nu ? m->L.control[i].name : "?";
}

const char *jp_model_control_unit(const struct jp_model *m, int i)
{
    return i >= 0 && i < m->nu ? (m->L.control[i].is_angle ? "rad" : "-") : "?";
}

const char *jp_model_control_column(const struct jp_model *m, int c, char *buf, size_t n)
{
    const char *name = jp_model_control_name(m, c);
    if (!strcmp(name, "thr") && m->L.control[c].axis == JP_AXIS_CLIMB)
        snprintf(buf, n, "throttle");
    else
        snprintf(buf, n, "%s%s", name, c >= 0 && c < m->nu && m->L.control[c].is_angle ? "_deg" : "");
    return buf;
}

/* Which control commands each axis (derived once, with the model). */
static void axis_map(struct jp_model *m)
{
    const struct jp_layout *L = &m->L;
    for (int a = 0; a < 4; a++) {
        m->axis_count[a] = 0;
        m->axis_ctl[a] = a < L->n_controls ? a : 0;
    }
    for (int c = 0; c < L->n_controls; c++)
        if (L->control[c].axis >= JP_AXIS_ROLL && L->control[c].axis <= JP_AXIS_CLIMB)
            m->axis_count[L->control[c].axis]++;
    m->axis_ok = L->n_controls == 4;
    for (int a = 0; a < 4; a++)
        m->axis_ok &= m->axis_count[a] == 1;
    for (int c = 0; m->axis_ok && c < L->n_controls; c++)
        m->axis_ctl[L->control[c].axis] = c;
}

int jp_model_axis_controls(const struct jp_model *m, int ctl[4], char *msg, size_t msglen)
{
    memcpy(ctl, m->axis_ctl, sizeof m->axis_ctl);
    if (msg && msglen) {
        if (m->axis_ok)
            msg[0] = '\0';
        else
            snprintf(msg, msglen, "the layout has %d controls commanding roll %d, pitch %d, yaw "
                     "%d, climb %d times; the trim, linearisation and controllers need four, one per axis",
                     m->L.n_controls, m->axis_count[0], m->axis_count[1], m->axis_count[2],
                     m->axis_count[3]);
    }
    return m->axis_ok;
}

void jp_model_throttles(const struct jp_model *m, const double *u, double *thr)
{
    for (int e = 0; e < m->L.n_engines; e++)
        thr[e] = jp_mix_eval(&m->engine_mix[e], u);
}

int jp_model_jetpack_shaped(const struct jp_model *m, char *msg, size_t msglen)
{
    static const int axis[JP_NU] = {JP_AXIS_ROLL, JP_AXIS_PITCH, JP_AXIS_YAW, JP_AXIS_CLIMB};
    const struct jp_layout *L = &m->L;
    char why[200] = "";
    if (L->n_ducts != 2 || L->n_engines != 1 || L->n_vanes != 2 * JP_NVANE
        || L->n_controls != JP_NU)
        snprintf(why, sizeof why, "not the jetpack's layout (2 ducts, 1 engine, 6 vanes, 4 "
                 "controls): it has %d ducts, %d engines, %d vanes, %d controls", L->n_ducts,
                 L->n_engines, L->n_vanes, L->n_controls);
    for (int c = 0; !why[0] && c < JP_NU; c++)
        if (L->control[c].axis != axis[c])
            snprintf(why, sizeof why, "not the jetpack's layout: control %d (%s) commands %s, "
                     "not %s", c + 1, L->control[c].name,
                     jp_control_axis_name(L->control[c].axis), jp_control_axis_name(axis[c]));
    /* vane JP_VANE_INDEX(d, k) on duct d, driven by control k alone; the
     * engine by the throttle alone */
    for (int r = 0; !why[0] && r <= L->n_vanes; r++) {
        const int want = r < L->n_vanes ? JP_XI + r % JP_NVANE : JP_THR;
        int ok = r == L->n_vanes || L->vane[r].duct == r / JP_NVANE;
        for (int c = 0; c < JP_NU; c++)
            ok &= (L->mix[r][c] != 0.0) == (c == want);
        if (!ok)
            snprintf(why, sizeof why, "not the jetpack's layout: %s %s is not %s%s driven by %s "
                     "alone", r < L->n_vanes ? "vane" : "engine",
                     r < L->n_vanes ? L->vane[r].name : L->engine[0].name,
                     r < L->n_vanes ? "on duct " : "", r < L->n_vanes ? L->duct[r / JP_NVANE].name : "",
                     L->control[want].name);
    }
    if (msg && msglen)
        snprintf(msg, msglen, "%s", why);
    return !why[0];
}

int jp_model_derive(struct jp_model *m, char *err, size_t errlen)
{
    return validate(&m->p, err, errlen) != JP_OK ? JP_EPARAM : derive_valid(m, err, errlen);
}

struct jp_model *jp_model_new(const struct jp_params *p, char *err, size_t errlen)
{
    struct jp_model *m = calloc(1, sizeof *m);
    if (!m) {
        if (err)
            snprintf(err, errlen, "out of memory");
        return NULL;
    }
    m->p = *p;
    if (jp_model_derive(m, err, errlen) != JP_OK) {
        jp_model_free(m);
        return NULL;
    }
    return m;
}

struct jp_model *jp_model_clone(const struct jp_model *m)
{
    return m ? jp_model_new(&m->p, NULL, 0) : NULL;
}

void jp_model_free(struct jp_model *m)
{
    if (!m)
        return;
    free_interp(m);
    free(m);
}

const struct jp_params *jp_model_params(const struct jp_model *m) { return &m->p; }

int jp_model_set_params(struct jp_model *m, const struct jp_params *p, char *err, size_t errlen)
{
    /* in place (a sweep does this per design): the derived quantities are
     * recomputed from the parameters alone, and should that fail (after
     * the parameters' own check: out of memory, a table GSL cannot
     * interpolate) the old parameters derive the old model again */
    if (validate(p, err, errlen) != JP_OK)
        return JP_EPARAM;
    struct jp_params *old = malloc(sizeof *old);
    if (!old) {
        if (err)
            snprintf(err, errlen, "out of memory");
        return JP_ENOMEM;
    }
    *old = m->p;
    m->p = *p;
    const int st = derive_valid(m, err, errlen);
    if (st != JP_OK) {
        m->p = *old;
        derive_valid(m, NULL, 0);
    }
    free(old);
    return st;
}

int jp_param_get(const struct jp_model *m, const char *name, double *value)
{
    return jp_params_get(&m->p, name, value);
}

int jp_param_set(struct jp_model *m, const char *name, double value, char *err, size_t errlen)
{
    struct jp_params p = m->p;
    char msg[256];
    const int st = jp_params_set(&p, name, value, msg, sizeof msg);
    if (st == JP_ENOTFOUND) {
        char near[256];
        jp_params_suggest(&m->p, name, near, sizeof near);
        if (err)
            snprintf(err, errlen, "%s; closest valid names: %s", msg, near);
        return st;
    }
    if (st != JP_OK) {
        if (err)
            snprintf(err, errlen, "%s", msg);
        return st;
    }
    return jp_model_set_params(m, &p, err, errlen);
}
