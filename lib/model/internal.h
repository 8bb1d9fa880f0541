/* Library-internal definitions: the model object and the per-component
 * force functions that eom.c sums.  One source file per source of force. */
#ifndef JETPACK_INTERNAL_H
#define JETPACK_INTERNAL_H

#include <gsl/gsl_interp.h>

#include "jetpack/model.h"

#define JP_TABLE2 (2 * JP_MAX_TABLE - 1)

/* A vane table, mirrored to negative deflections, with GSL's Steffen
 * interpolants of CL and CD as the cubic of each interval:
 * c[i][0] + t (c[i][1] + t (c[i][2] + t c[i][3])), t = delta - x[i]
 * (model.c takes them from GSL; vanes.c evaluates them). */
struct jp_table {
    int n_mirror;             /* points of the mirrored table */
    double inv_step;          /* 1 / the mean spacing when the points are near uniform
                               * (within 1 %): the interval's first guess; 0: bisect */
    double x[JP_TABLE2], cl[JP_TABLE2], cd[JP_TABLE2];
    double poly_cl[JP_TABLE2][4], poly_cd[JP_TABLE2][4];
    gsl_interp *interp_cl, *interp_cd;
    /* the lookup at zero deflection, kept (level flight: most lookups) by
     * jp_table_keep_zero, which building a table ends with */
    double cl0, cd0;
};

/* One term of a mixer row: coefficient k of control c. */
struct jp_mix_term {
    int c;
    double k;
};

struct jp_mix_row {
    int n;
    struct jp_mix_term t[JP_MAX_CONTROLS];
};

/* A mixer row's value at the controls u: a vane's deflection or an
 * engine's throttle (0 for an empty row). */
static inline double jp_mix_eval(const struct jp_mix_row *r, const double *u)
{
    double v = r->n ? r->t[0].k * u[r->t[0].c] : 0.0;
    for (int t = 1; t < r->n; t++)
        v += r->t[t].k * u[r->t[t].c];
    return v;
}

/* A duct as f uses it. */
struct jp_duct_m {
    double l[3];              /* m, quarter chord */
    double a[3];              /* the axis (flow direction) */
    double e1[3], e2[3];      /* the duct frame's normal axes (CP heights h~x, h~y) */
    int aligned;              /* the frame is the body frame: a = z, e1 = x, e2 = y */
    double area;              /* m^2, rotor disc */
    double eps;               /* expansion ratio */
    double hmax;              /* m, CP height cap */
    double kpow;              /* duct air power per W of its engine's shaft power */
    double kshaft;            /* the duct's share of its engine's shaft power */
    double torque_k;          /* N m per W of engine power: -spin share / speed, if reacted */
    int engine;
    int same_flow;            /* an earlier duct with the same flow at the same airspeed, or -1 */
    int first_vane, n_vanes;  /* its vanes: vane_of[first_vane .. + n_vanes) */
};

struct jp_vane_m {
    double l[3];              /* m, position */
    double lift[3];           /* unit lift direction; drag along its duct's axis */
    double area, factor;
    double lift_sign;         /* +-1 if lift is +-a body axis (lift_axis), else 0 */
    int lift_axis;            /* that axis, or -1 */
    int duct;
    int group;                /* its coefficient group */
    int index;                /* its index in the layout (and the breakdown) */
};

/* Vanes of one mixer row and one table share their deflection and
 * coefficients: f looks them up once per group (the jetpack's six vanes
 * are three groups). */
struct jp_vane_group {
    int table;
    struct jp_mix_row mix;
};

struct jp_model {
    struct jp_params p;
    /* derived, recomputed by jp_model_derive() */
    struct jp_layout L;       /* the layout (the twin form's, or p.layout) */
    int nx, nu;
    double ctl_sense[JP_MAX_CONTROLS]; /* +1 or -1: the sense of each control on its axis */
    int axis_ctl[4];              /* the control commanding roll, pitch, yaw, climb (a safe
                                   * index even when axis_ok is 0) */
    int axis_count[4];            /* how many controls command each axis */
    int axis_ok;                  /* four controls, one per axis */
    char state_names[JP_MAX_NX][JP_NAME_LEN + 4];
    double Iinv[3][3];        /* inverse inertia tensor */
    double I[3][3];           /* inertia tensor */
    struct jp_duct_m duct[JP_MAX_DUCTS];
    struct jp_vane_m vane[JP_MAX_VANES];  /* in layout order */
    struct jp_vane_m dvane[JP_MAX_VANES]; /* the same in duct order (duct_m.first_vane) */
    int n_groups;
    struct jp_vane_group group[JP_MAX_VANES];
    int vane_of[JP_MAX_VANES]; /* vane indices grouped by duct, in layout order */
    struct jp_mix_row engine_mix[JP_MAX_ENGINES];
    double H[3];              /* kg m^2/s, angular momentum of everything that spins */
    double gear_reach;        /* m, the farthest gear point from the CG (its contact test) */
    int n_tables;
    /* the distinct vane tables, each on the heap (most aircraft have one:
     * the model stays small to build, as a sweep does per design) */
    struct jp_table *table[JP_MAX_VANES];
};

/* model.c */
int jp_model_derive(struct jp_model *m, char *err, size_t errlen);

/* vector helpers */
static inline void jp_cross(const double a[3], const double b[3], double c[3])
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

/* A force F applied at point r (body axes, from the CG). */
static inline void jp_load_at(struct jp_load *L, const double r[3], const double F[3])
{
    L->F[0] = F[0];
    L->F[1] = F[1];
    L->F[2] = F[2];
    jp_cross(r, F, L->M);
}

static inline void jp_load_add(struct jp_load *acc, const struct jp_load *L)
{
    for (int i = 0; i < 3; i++) {
        acc->F[i] += L->F[i];
        acc->M[i] += L->M[i];
    }
}

/* airspeed.c: the DCM from the sines and cosines of phi, theta, psi */
void jp_dcm_sc(double sf, double cf, double st, double ct, double sp, double cp, double C[3][3]);

/* airspeed.c: the airspeed of the CG in body axes (39), V0_b = V - C Vw_g. */
void jp_airspeed(const double wind[3], const double x[JP_NX], const double C[3][3],
                 double V0b[3]);

/* engine.c: engine lag (14) of one engine (its ducts share its power: model.c). */
double jp_engine_rate(const struct jp_engine_def *e, double Pe, double thr);

/* duct_normal.c: momentum drag at the quarter chord (15)-(18) and the
 * moment of the CP offset (19)-(22). */
void jp_duct_momentum_drag(const struct jp_duct_m *d, const double V0b[3],
                           const struct jp_duct_flow *flow, struct jp_load *drag);
void jp_duct_cp(const struct jp_model *m, const struct jp_duct_m *d, const double V0b[3],
                const struct jp_duct_flow *flow, struct jp_load *cp, double cp_height[2]);

/* vanes.c: the coefficients of table t at a deflection, and the loads of
 * duct d's vanes in its slipstream of exit velocity V4 (coefficients by
 * vane group), each written to out[vane] (if not NULL) and added to sum. */
void jp_table_coefficients(const struct jp_table *t, double delta, double *cl, double *cd);
void jp_table_keep_zero(struct jp_table *t);


/* duct_thrust.c: jp_duct_momentum for arguments known to be valid (a
 * model's duct, f's checked input: Pd >= 0 and V1 finite), without their
 * tests; library-internal, so that f can inline it */
void jp_duct_momentum_valid(double rho, double Ar, double eps, double Pd, double V1,
                            struct jp_duct_flow *out);

/* body_drag.c (40), (41) */
void jp_body_drag(const struct jp_model *m, const double V0b[3], struct jp_load *out);

/* gear.c (42)-(47): each point's load added to sum in turn and written
 * to out[] (if not NULL); returns the number of points. */
int jp_gear(const struct jp_model *m, const double x[JP_NX], const double C[3][3],
            struct jp_load *out, struct jp_load *sum);

/* gyro.c (48) */
void jp_gyro(const struct jp_model *m, const double omega[3], struct jp_load *out);

/* The loads of duct d's vanes (vanes.c's part of f, inline in eom.c). */
static inline void jp_duct_vanes(const struct jp_model *m, int d, double V4, const double *cl,
                   const double *cd, struct jp_load *out, struct jp_load *sum)
{
    const struct jp_duct_m *dm = &m->duct[d];
    const double q = 0.5 * m->p.density * V4 * V4;
    const struct jp_vane_m *vm = m->dvane + dm->first_vane;
    double s0 = sum->F[0], s1 = sum->F[1], s2 = sum->F[2];
    double s3 = sum->M[0], s4 = sum->M[1], s5 = sum->M[2];
    for (int j = 0; j < dm->n_vanes; j++, vm++) {
        const double s = q * vm->area * vm->factor;
        const double L = s * cl[vm->group], D = s * cd[vm->group];
        double F[3];
        if (dm->aligned && vm->lift_axis >= 0) {
            /* lift along a body axis, drag along z: L lift + D a, its zero
             * products left out */
            F[0] = F[1] = 0.0;
            F[2] = D;
            const double Ls = vm->lift_sign * L;
            F[vm->lift_axis] = vm->lift_axis == 2 ? Ls + D : Ls;
        } else {
            const double *a = dm->a;
            for (int i = 0; i < 3; i++)
                F[i] = L * vm->lift[i] + D * a[i];
        }
        const double *r = vm->l;
        const double M0 = r[1] * F[2] - r[2] * F[1], M1 = r[2] * F[0] - r[0] * F[2],
                     M2 = r[0] * F[1] - r[1] * F[0];
        if (out) {
            struct jp_load *o = &out[vm->index];
            o->F[0] = F[0];
            o->F[1] = F[1];
            o->F[2] = F[2];
            o->M[0] = M0;
            o->M[1] = M1;
            o->M[2] = M2;
        }
        s0 += F[0];
        s1 += F[1];
        s2 += F[2];
        s3 += M0;
        s4 += M1;
        s5 += M2;
    }
    sum->F[0] = s0;
    sum->F[1] = s1;
    sum->F[2] = s2;
    sum->M[0] = s3;
    sum->M[1] = s4;
    sum->M[2] = s5;
}

#endif
