/* Duct thrust: momentum theory with exit expansion, (8)-(13).
 *
 * Given the power into a duct and its axial inflow, the thrust is the root
 * of (13).  Squared, (13) is the cubic
 *     Td^3 - 2 k V1^2 Td^2 + 6 k Pd V1 Td - 4 k Pd^2 = 0,   k = rho Ar eps,
 * whose roots GSL returns in order.  Squaring adds roots of
 * 3/4 Td V1 - sqrt(...) = Pd, so a root is accepted only if it satisfies
 * the unsquared equation; the physical one is the smallest such Td >= 0.
 */
#include <math.h>
#include <stdio.h>

#include <gsl/gsl_poly.h>

#include "jetpack/duct.h"
#include "internal.h"

double jp_duct_power(double rho, double Ar, double eps, double Td, double V1)
{
    const double k = rho * Ar * eps;
    return 0.75 * Td * V1 + sqrt(Td * Td * V1 * V1 / 16.0 + Td * Td * Td / (4.0 * k));
}

/* Fills the flow from a thrust, (11), (12) and mass conservation. */
static void flow_from_thrust(double rho, double Ar, double eps, double Td, double V1,
                             struct jp_duct_flow *out)
{
    const double Vr = 0.5 * eps * V1 + sqrt(0.25 * eps * eps * V1 * V1 + eps * Td / (rho * Ar));
    out->V1 = V1;
    out->Td = Td;
    out->Vr = Vr;
    out->V4 = Vr / eps;
    out->mdot = rho * Ar * Vr;
}

/* Newton steps on the cubic T^3 + a T^2 + b T + c, kept while the
 * residual falls. */
static double polish(double a, double b, double c, double T)
{
    double g = ((T + a) * T + b) * T + c;
    for (int it = 0; it < 8 && g != 0.0; it++) {
        const double dg = (3.0 * T + 2.0 * a) * T + b;
        if (dg == 0.0)
            break;
        const double Tn = T - g / dg;
        const double gn = ((Tn + a) * Tn + b) * Tn + c;
        if (!(fabs(gn) < fabs(g)))
            break;
        const double step = fabs(Tn - T);
        T = Tn;
        g = gn;
        if (step <= 1e-15 * fabs(T))
            break;
    }
    return T;
}

static int bad_args(double rho, double Ar, double eps, double Pd, double V1)
{
    return !(rho > 0.0) || !(Ar > 0.0) || !(eps > 0.0) || !(Pd >= 0.0) || !isfinite(Pd)
        || !isfinite(V1);
}

int jp_duct_momentum(double rho, double Ar, double eps, double Pd, double V1,
                     struct jp_duct_flow *out)
{
    if (bad_args(rho, Ar, eps, Pd, V1))
        return JP_EPARAM;
    jp_duct_momentum_valid(rho, Ar, eps, Pd, V1, out);
    return JP_OK;
}

void jp_duct_momentum_valid(double rho, double Ar, double eps, double Pd, double V1,
                            struct jp_duct_flow *out)
{
    /* The exit-velocity form g(V4) = V4^3 - V1^2 V4 - 2 Pd / k = 0 has one
     * root with V4 >= |V1| (doc/model.md 4: the physical one, the smallest
     * admissible root of the cubic in Td).  With a = |V1|, c^3 = 2 Pd / k
     * and V4 = a + d it reads h(d) = d (a + d)(2a + d) - c^3 = 0, d >= 0.
     * h is increasing and convex for d >= 0, so
     *   d_lo = c^3 / ((a + c)(2a + c)) <= d <= c (h(c) >= 0),
     *   d_hi = c^3 / ((a + d_lo)(2a + d_lo)) >= d,
     * and Newton's steps from d_hi fall monotonically to the root
     * (quadratically; a few steps to the last bit).  V4 - V1 is d for
     * V1 >= 0 and 2a + d for V1 < 0: no cancellation either way.  GSL's
     * cubic in Td (jp_duct_momentum_cubic) is the reference in the tests. */
    const double k = rho * Ar * eps, a = fabs(V1), c3 = 2.0 * Pd / k;
    double d = 0.0;
    if (c3 > 0.0) {
        const double c = cbrt(c3);
        const double dlo = c3 / ((a + c) * (2.0 * a + c));
        d = c3 / ((a + dlo) * (2.0 * a + dlo));
        for (int it = 0; it < 8; it++) {
            const double p1 = a + d, p2 = 2.0 * a + d;
            const double h = d * p1 * p2 - c3;
            const double dh = p1 * p2 + d * (p1 + p2);
            const double step = h / dh;
            if (!(step > 0.0))
                break; /* monotone from above: a step up is rounding */
            d -= step;
            if (step <= 1e-16 * d)
                break;
        }
        if (d < dlo)
            d = dlo;
    }
    const double V4 = a + d;
    out->V1 = V1;
    out->V4 = V4;
    out->Vr = eps * V4;
    out->mdot = k * V4;
    out->Td = k * V4 * (V1 >= 0.0 ? d : 2.0 * a + d);
}

int jp_duct_momentum_cubic(double rho, double Ar, double eps, double Pd, double V1,
                           struct jp_duct_flow *out)
{
    if (bad_args(rho, Ar, eps, Pd, V1))
        return JP_EPARAM;
    if (Pd == 0.0)
        return jp_duct_momentum_exit_form(rho, Ar, eps, Pd, V1, out);

    const double k = rho * Ar * eps;
    const double a = -2.0 * k * V1 * V1;
    const double b = 6.0 * k * Pd * V1;
    const double c = -4.0 * k * Pd * Pd;
    double r[3];
    const int n = gsl_poly_solve_cubic(a, b, c, &r[0], &r[1], &r[2]);

    /* The trigonometric formula loses the small roots next to a large one
     * (at high inflow and low power it may even report them complex), so
     * keep only the largest root R, polish it, and recover the other two
     * from Vieta's formulas, which are free of cancellation:
     * r1 r2 = -c / R, r1 + r2 = (b - r1 r2) / R. */
    double R = r[0];
    for (int i = 1; i < n; i++)
        if (fabs(r[i]) > fabs(R))
            R = r[i];
    R = polish(a, b, c, R);
    double cand[3];
    int nc = 0;
    cand[nc++] = R;
    if (R != 0.0) {
        const double q = -c / R, s = (b - q) / R;
        const double disc = s * s - 4.0 * q;
        if (disc >= -1e-12 * s * s) {
            const double t1 = 0.5 * (s + copysign(sqrt(fmax(disc, 0.0)), s));
            cand[nc++] = t1;
            if (t1 != 0.0)
                cand[nc++] = q / t1;
        }
    }
    /* ascending */
    for (int i = 0; i < nc; i++)
        for (int j = i + 1; j < nc; j++)
            if (cand[j] < cand[i]) {
                const double t = cand[i];
                cand[i] = cand[j];
                cand[j] = t;
            }
    const double scale = fabs(R) + 1e-300; /* the roots' magnitude */
    for (int i = 0; i < nc; i++) {
        double T = cand[i];
        if (T < -1e-9 * scale)
            continue;
        /* a root of the squared equation; the physical one satisfies the
         * unsquared (13).  The deflated roots are good to ~1e-12 here, and
         * only the chosen one is polished. */
        if (T != R)
            T = polish(a, b, c, T);
        if (T < 0.0)
            T = 0.0;
        const double res = jp_duct_power(rho, Ar, eps, T, V1) - Pd;
        if (fabs(res) <= 1e-8 * Pd && Pd - 0.75 * T * V1 >= -1e-12 * Pd) {
            flow_from_thrust(rho, Ar, eps, T, V1, out);
            return JP_OK;
        }
    }
    /* Not reached for valid input (the physical root always exists); the
     * exit-velocity form has a unique root and is the safe fallback. */
    return jp_duct_momentum_exit_form(rho, Ar, eps, Pd, V1, out);
}

int jp_duct_momentum_exit_form(double rho, double Ar, double eps, double Pd, double V1,
                               struct jp_duct_flow *out)
{
    if (bad_args(rho, Ar, eps, Pd, V1))
        return JP_EPARAM;
    const double k = rho * Ar * eps;
    double V4;
    if (Pd == 0.0) {
        V4 = fabs(V1);
    } else {
        double r[3];
        const int n = gsl_poly_solve_cubic(0.0, -V1 * V1, -2.0 * Pd / k, &r[0], &r[1], &r[2]);
        V4 = r[n - 1]; /* the only root above |V1| is the largest */
        for (int it = 0; it < 3; it++) {
            const double g = (V4 * V4 - V1 * V1) * V4 - 2.0 * Pd / k;
            const double dg = 3.0 * V4 * V4 - V1 * V1;
            if (dg <= 0.0)
                break;
            V4 -= g / dg;
        }
    }
    out->V1 = V1;
    out->V4 = V4;
    out->Vr = eps * V4;
    out->mdot = k * V4;
    /* V4 - V1 without cancellation: V4 (V4 - V1)(V4 + V1) = 2 Pd / k */
    const double dV = (V1 > 0.0 && Pd > 0.0) ? 2.0 * Pd / (k * V4 * (V4 + V1)) : V4 - V1;
    out->Td = k * V4 * dV;
    return JP_OK;
}

double jp_duct_hover_induced(double rho, double Ar, double eps, double Td)
{
    return Td > 0.0 ? sqrt(eps * Td / (rho * Ar)) : 0.0;
}

int jp_vortex_ring(const struct jp_model *m, const struct jp_breakdown *b, char *msg,
                   size_t msglen)
{
    int n = 0;
    size_t used = 0;
    for (int d = 0; d < b->n_ducts; d++) {
        const struct jp_duct_flow *f = &b->duct[d].flow;
        const double vh = jp_duct_hover_induced(m->p.density, m->duct[d].area, m->duct[d].eps,
                                                f->Td);
        /* below -1e-9 v_h: a V1 of rounding (a simulated hover drifts to
         * -1e-14 m/s) is no descent */
        if (!(f->V1 < -1e-9 * vh && vh > 0.0 && f->V1 >= -2.0 * vh))
            continue;
        n++;
        if (msg && used < msglen)
            used += (size_t)snprintf(msg + used, msglen - used,
                                     "%s%s duct V1/v_h = %.3g (V1 %.3g m/s, v_h %.3g m/s)",
                                     n > 1 ? "; " : "", m->L.duct[d].name, f->V1 / vh, f->V1, vh);
    }
    if (n && msg && used < msglen)
        snprintf(msg + used, msglen - used,
                 ": axial descent inflow in the vortex-ring range -2 <= V1/v_h < 0, where "
                 "momentum theory is not valid (Leishman 2006, 2.14)");
    else if (!n && msg && msglen)
        msg[0] = '\0';
    return n;
}
