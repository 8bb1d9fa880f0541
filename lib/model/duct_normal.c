/* Duct normal force and centre of pressure, (15)-(22).
 *
 * The duct straightens the air that passes it, so the airspeed component
 * normal to its axis is absorbed: the momentum drag -mdot [V0x, V0y, 0]
 * acts at the quarter chord.  The stream tube turns through alpha on an
 * arc of its own radius; the turning point, where the normal force acts,
 * lies h = r tan(alpha/2) above the quarter chord, r = sqrt(mdot/(pi rho V0)),
 * capped smoothly at cp_height_max (doc/model.md 5, a choice that keeps hover
 * linearisable). */
#include <math.h>

#include "internal.h"

/* tanh(z) for z >= 0 by glibc's own formulas (s_tanh.c: z below 2^-55
 * is its own tanh, above 22 it is 1, between them from expm1), the same
 * bits as its tanh without its argument's sign and range tests */
static inline double tanh_pos(double z)
{
    if (!(z < 22.0))
        return z == z ? 1.0 : z;
    if (z < 0x1p-55)
        return z;
    if (z >= 1.0)
        return 1.0 - 2.0 / (expm1(2.0 * z) + 2.0);
    const double t = expm1(-2.0 * z);
    return -t / (t + 2.0);
}

/* jp_cp_height's body given r (or 0: computed here, once, into *r) */
static inline double cp_height_r(double mdot, double rho, double V0, double Vn, double V1,
                                 double hmax, double *r_)
{
    if (V0 <= 0.0)
        return hmax;
    /* tan(alpha/2) for alpha = atan2(|Vn|, V1), by the half-angle identities
     * sin a / (1 + cos a) = (1 - cos a) / sin a, each used where it has no
     * cancellation; alpha = 180 deg (Vn = 0, V1 < 0) gives h = inf, h~ = hmax */
    const double an = fabs(Vn);
    if (an == 0.0 && V1 >= 0.0)
        return 0.0; /* axial inflow (or none along this axis): alpha = 0 */
    if (*r_ == 0.0)
        *r_ = sqrt(mdot / (M_PI * rho * V0));
    const double r = *r_;
    const double hyp = sqrt(an * an + V1 * V1); /* airspeeds: no overflow */
    const double t = V1 >= 0.0 ? an / (hyp + V1) : (an > 0.0 ? (hyp - V1) / an : INFINITY);
    return hmax * tanh_pos(r * t / hmax);
}

double jp_cp_height(double mdot, double rho, double V0, double Vn, double V1, double hmax)
{
    double r = 0.0;
    return cp_height_r(mdot, rho, V0, Vn, V1, hmax, &r);
}

/* the duct frame's components of a body vector and back */
static void to_duct(const struct jp_duct_m *d, const double v[3], double out[3])
{
    out[0] = d->e1[0] * v[0] + d->e1[1] * v[1] + d->e1[2] * v[2];
    out[1] = d->e2[0] * v[0] + d->e2[1] * v[1] + d->e2[2] * v[2];
    out[2] = d->a[0] * v[0] + d->a[1] * v[1] + d->a[2] * v[2];
}

static void to_body(const struct jp_duct_m *d, const double v[3], double out[3])
{
    for (int i = 0; i < 3; i++)
        out[i] = d->e1[i] * v[0] + d->e2[i] * v[1] + d->a[i] * v[2];
}

/* the momentum drag and CP moment of a duct whose frame is not the body's */
static __attribute__((noinline)) void drag_general(const struct jp_duct_m *d, const double V0b[3],
                                                   const struct jp_duct_flow *flow,
                                                   struct jp_load *drag)
{
    double Vd[3], F[3];
    to_duct(d, V0b, Vd);
    const double Fd[3] = {-flow->mdot * Vd[0], -flow->mdot * Vd[1], 0.0};
    to_body(d, Fd, F);
    jp_load_at(drag, d->l, F);
}

void jp_duct_momentum_drag(const struct jp_duct_m *d, const double V0b[3],
                           const struct jp_duct_flow *flow, struct jp_load *drag)
{
    if (!d->aligned) {
        drag_general(d, V0b, flow, drag);
        return;
    }
    const double Fn[3] = {-flow->mdot * V0b[0], -flow->mdot * V0b[1], 0.0};
    jp_load_at(drag, d->l, Fn);
}

/* (22): CP points [0, 0, -h] crossed with the normal-force components
 * (duct frame); a pure moment, the same wherever the duct sits */
static void cp_moment(double mdot, double hx, double hy, const double Vd[2], double M[3])
{
    M[0] = -hy * mdot * Vd[1];
    M[1] = hx * mdot * Vd[0];
    M[2] = 0.0;
}

static __attribute__((noinline)) void cp_general(const struct jp_model *m,
                                                 const struct jp_duct_m *d, const double V0b[3],
                                                 double V0, const struct jp_duct_flow *flow,
                                                 struct jp_load *cp, double cp_height[2])
{
    double Vd[3], Md[3];
    to_duct(d, V0b, Vd);
    const double hx = jp_cp_height(flow->mdot, m->p.density, V0, Vd[0], flow->V1, d->hmax);
    const double hy = jp_cp_height(flow->mdot, m->p.density, V0, Vd[1], flow->V1, d->hmax);
    cp_height[0] = hx;
    cp_height[1] = hy;
    cp->F[0] = cp->F[1] = cp->F[2] = 0.0;
    cp_moment(flow->mdot, hx, hy, Vd, Md);
    to_body(d, Md, cp->M);
}

void jp_duct_cp(const struct jp_model *m, const struct jp_duct_m *d, const double V0b[3],
                const struct jp_duct_flow *flow, struct jp_load *cp, double cp_height[2])
{
    const double V0 = sqrt(V0b[0] * V0b[0] + V0b[1] * V0b[1] + V0b[2] * V0b[2]);
    if (!d->aligned) {
        cp_general(m, d, V0b, V0, flow, cp, cp_height);
        return;
    }
    const double mdot = flow->mdot;
    const double rho = m->p.density, hmax = d->hmax;
    double r = 0.0; /* the stream tube's radius, once for both axes */
    const double hx = cp_height_r(mdot, rho, V0, V0b[0], flow->V1, hmax, &r);
    const double hy = cp_height_r(mdot, rho, V0, V0b[1], flow->V1, hmax, &r);
    cp_height[0] = hx;
    cp_height[1] = hy;
    cp->F[0] = cp->F[1] = cp->F[2] = 0.0;
    cp_moment(mdot, hx, hy, V0b, cp->M);
}
