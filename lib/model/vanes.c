/* Control vanes (26)-(38): each vane sits in a duct's slipstream and sees
 * the duct's exit velocity V4; its lift q A f CL acts along its lift
 * direction, its drag q A f CD along the duct's axis, at its position.
 *
 * The jetpack's (twin form) sign convention (doc/model.md 6): a positive
 * deflection gives a negative moment about the vane's axis.  Forces on
 * the RH duct's vanes (lift directions [0, 1, 0], [-1, 0, 0], [1, 0, 0]):
 *   roll  q A f [0, +CL(xi), CD(xi)]      (LH the same)
 *   pitch q A f [-CL(eta), 0, CD(eta)]    (LH the same)
 *   yaw   q A f [+CL(zeta), 0, CD(zeta)]  (LH: lift opposite, drag the same)
 * The CL/CD table (Figure 7) is mirrored to negative deflections, CL odd
 * and CD even, and interpolated by GSL's monotone C1 Steffen method; a
 * negative deflection takes the positive side's pieces, mirrored. */
#include <math.h>

#include <gsl/gsl_interp.h>

#include "internal.h"

static void lookup(const struct jp_table *t, double delta, double *cl, double *cd)
{
    const int n = t->n_mirror;
    const double lo = t->x[0], hi = t->x[n - 1];
    if (delta <= lo) {
        *cl = t->cl[0];
        *cd = t->cd[0];
    } else if (delta >= hi) {
        *cl = t->cl[n - 1];
        *cd = t->cd[n - 1];
    } else {
        /* the interval: the last point at or below delta (lo < delta <
         * hi), guessed from the spacing of a near-uniform table and moved
         * to it, or by bisection; then its two cubics (GSL's Steffen
         * pieces, model.c): one lookup for CL and CD, no shared state */
        int lo_i = 0;
        if (t->inv_step > 0.0) {
            const double g = (delta - lo) * t->inv_step; /* NaN: the first, as bisection */
            lo_i = g > 0.0 ? (g < n - 2 ? (int)g : n - 2) : 0;
            while (lo_i > 0 && t->x[lo_i] > delta)
                lo_i--;
            while (lo_i < n - 2 && t->x[lo_i + 1] <= delta)
                lo_i++;
        } else {
            lo_i = (int)gsl_interp_bsearch(t->x, delta, 0, (size_t)n - 1);
        }
        const double h = delta - t->x[lo_i];
        const double *a = t->poly_cl[lo_i], *b = t->poly_cd[lo_i];
        *cl = a[0] + h * (a[1] + h * (a[2] + h * a[3]));
        *cd = b[0] + h * (b[1] + h * (b[2] + h * b[3]));
    }
}

void jp_table_keep_zero(struct jp_table *t)
{
    lookup(t, 0.0, &t->cl0, &t->cd0);
}

void jp_table_coefficients(const struct jp_table *t, double delta, double *cl, double *cd)
{
    if (delta == 0.0) { /* kept at build: the same bits as the lookup */
        *cl = t->cl0;
        *cd = t->cd0;
    } else if (delta < 0.0) {
        /* the mirror image of the positive side's pieces, CL odd and CD
         * even to the last bit: the negative side's own pieces, which are
         * the same cubics mathematically, ended at 0 with the rounding of
         * their sums, a jump of about 1e-17 in CL at 0 (2.6e-16 in q_dot
         * at p11's hover, whose trim eta is -7e-15), which the
         * linearisation's bounds do not cover (tests/test_jacobian.c) */
        lookup(t, -delta, cl, cd);
        *cl = -*cl;
    } else {
        lookup(t, delta, cl, cd);
    }
}

void jp_vane_coefficients(const struct jp_model *m, double delta, double *cl, double *cd)
{
    jp_table_coefficients(m->table[m->group[m->vane[0].group].table], delta, cl, cd);
}

