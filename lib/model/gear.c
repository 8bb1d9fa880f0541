/* Landing gear (42)-(47): each contact point is a spring-damper that acts
 * only while it is below the ground.  The normal force never pulls
 * (clamped at <= 0, upward only); the sliding damper, isotropic in the
 * ground plane, acts only while the point carries load. */
#include "internal.h"

int jp_gear(const struct jp_model *m, const double x[JP_NX], const double C[3][3],
            struct jp_load *out, struct jp_load *sum)
{
    const struct jp_params *p = &m->p;
    const double omega[3] = {x[JP_P], x[JP_Q], x[JP_R]};
    /* every point clear of the ground (with a margin far above rounding):
     * no point's depth can be positive, whatever the attitude */
    const int clear = x[JP_ZG] - p->ground + m->gear_reach * (1.0 + 1e-9) + 1e-6 < 0.0;
    if (clear) {
        for (int i = 0; i < p->n_gear && out; i++) {
            out[i].F[0] = out[i].F[1] = out[i].F[2] = 0.0;
            out[i].M[0] = out[i].M[1] = out[i].M[2] = 0.0;
        }
        /* the sum of the points' zeros, once: x + 0 + 0 is x + 0 */
        if (p->n_gear > 0) {
            static const struct jp_load zero;
            jp_load_add(sum, &zero);
        }
        return p->n_gear;
    }
    for (int i = 0; i < p->n_gear; i++) {
        const double *l = p->gear_point[i];
        struct jp_load Li, *L = out ? &out[i] : &Li;
        /* depth below ground, earth z of the point */
        const double depth = x[JP_ZG] + C[0][2] * l[0] + C[1][2] * l[1] + C[2][2] * l[2]
            - p->ground;
        if (!(depth > 0.0)) {
            L->F[0] = L->F[1] = L->F[2] = 0.0;
            L->M[0] = L->M[1] = L->M[2] = 0.0;
            jp_load_add(sum, L);
            continue;
        }
        double wl[3], vb[3], vg[3];
        jp_cross(omega, l, wl);
        for (int k = 0; k < 3; k++)
            vb[k] = x[JP_U + k] + wl[k];
        for (int k = 0; k < 3; k++)
            vg[k] = C[0][k] * vb[0] + C[1][k] * vb[1] + C[2][k] * vb[2];
        double N = -p->gear_stiffness * depth - p->gear_damping * vg[2];
        if (N > 0.0)
            N = 0.0;
        double Fg[3] = {0.0, 0.0, N};
        if (N < 0.0) {
            Fg[0] = -p->gear_friction * vg[0];
            Fg[1] = -p->gear_friction * vg[1];
        }
        double Fb[3];
        for (int k = 0; k < 3; k++)
            Fb[k] = C[k][0] * Fg[0] + C[k][1] * Fg[1] + C[k][2] * Fg[2];
        jp_load_at(L, l, Fb);
        jp_load_add(sum, L);
    }
    return p->n_gear;
}
