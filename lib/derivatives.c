/* The stability and control derivative table; see derivatives.h. */
#include "jetpack/derivatives.h"

#define S(n, r, c, g, u) {n, r, c, 0, g, u}
#define C(n, r, c, u) {n, r, c, 1, JP_DG_CONTROL, u}

static const struct jp_derivative table[] = {
    /* longitudinal */
    S("Xu", JP_U, JP_U, JP_DG_LONG, "1/s"),
    S("Xw", JP_U, JP_W, JP_DG_LONG, "1/s"),
    S("Xq", JP_U, JP_Q, JP_DG_LONG, "m/(s rad)"),
    S("Xtheta", JP_U, JP_THETA, JP_DG_LONG, "m/(s^2 rad)"),
    S("X_Pe", JP_U, JP_PE, JP_DG_LONG, "m/(s^2 W)"),
    S("Zu", JP_W, JP_U, JP_DG_LONG, "1/s"),
    S("Zw", JP_W, JP_W, JP_DG_LONG, "1/s"),
    S("Zq", JP_W, JP_Q, JP_DG_LONG, "m/(s rad)"),
    S("Ztheta", JP_W, JP_THETA, JP_DG_LONG, "m/(s^2 rad)"),
    S("Z_Pe", JP_W, JP_PE, JP_DG_LONG, "m/(s^2 W)"),
    S("Mu", JP_Q, JP_U, JP_DG_LONG, "rad/(m s)"),
    S("Mw", JP_Q, JP_W, JP_DG_LONG, "rad/(m s)"),
    S("Mq", JP_Q, JP_Q, JP_DG_LONG, "1/s"),
    S("M_Pe", JP_Q, JP_PE, JP_DG_LONG, "rad/(s^2 W)"),
    /* lateral */
    S("Yv", JP_V, JP_V, JP_DG_LAT, "1/s"),
    S("Yp", JP_V, JP_P, JP_DG_LAT, "m/(s rad)"),
    S("Yr", JP_V, JP_R, JP_DG_LAT, "m/(s rad)"),
    S("Yphi", JP_V, JP_PHI, JP_DG_LAT, "m/(s^2 rad)"),
    S("Lv", JP_P, JP_V, JP_DG_LAT, "rad/(m s)"),
    S("Lp", JP_P, JP_P, JP_DG_LAT, "1/s"),
    S("Lr", JP_P, JP_R, JP_DG_LAT, "1/s"),
    S("Nv", JP_R, JP_V, JP_DG_LAT, "rad/(m s)"),
    S("Np", JP_R, JP_P, JP_DG_LAT, "1/s"),
    S("Nr", JP_R, JP_R, JP_DG_LAT, "1/s"),
    /* couplings between the longitudinal and lateral sets */
    S("Xv", JP_U, JP_V, JP_DG_CROSS, "1/s"),
    S("Xp", JP_U, JP_P, JP_DG_CROSS, "m/(s rad)"),
    S("Xr", JP_U, JP_R, JP_DG_CROSS, "m/(s rad)"),
    S("Zv", JP_W, JP_V, JP_DG_CROSS, "1/s"),
    S("Zp", JP_W, JP_P, JP_DG_CROSS, "m/(s rad)"),
    S("Zr", JP_W, JP_R, JP_DG_CROSS, "m/(s rad)"),
    S("Mv", JP_Q, JP_V, JP_DG_CROSS, "rad/(m s)"),
    S("Mp", JP_Q, JP_P, JP_DG_CROSS, "1/s"),
    S("Mr", JP_Q, JP_R, JP_DG_CROSS, "1/s"),
    S("Yu", JP_V, JP_U, JP_DG_CROSS, "1/s"),
    S("Yw", JP_V, JP_W, JP_DG_CROSS, "1/s"),
    S("Yq", JP_V, JP_Q, JP_DG_CROSS, "m/(s rad)"),
    S("Lu", JP_P, JP_U, JP_DG_CROSS, "rad/(m s)"),
    S("Lw", JP_P, JP_W, JP_DG_CROSS, "rad/(m s)"),
    S("Lq", JP_P, JP_Q, JP_DG_CROSS, "1/s"),
    S("Nu", JP_R, JP_U, JP_DG_CROSS, "rad/(m s)"),
    S("Nw", JP_R, JP_W, JP_DG_CROSS, "rad/(m s)"),
    S("Nq", JP_R, JP_Q, JP_DG_CROSS, "1/s"),
    /* controls */
    C("X_eta", JP_U, JP_ETA, "m/(s^2 rad)"),
    C("Z_eta", JP_W, JP_ETA, "m/(s^2 rad)"),
    C("M_eta", JP_Q, JP_ETA, "1/s^2"),
    C("X_thr", JP_U, JP_THR, "m/s^2"),
    C("Z_thr", JP_W, JP_THR, "m/s^2"),
    C("M_thr", JP_Q, JP_THR, "rad/s^2"),
    C("Pe_thr", JP_PE, JP_THR, "W/s"),
    C("Y_xi", JP_V, JP_XI, "m/(s^2 rad)"),
    C("L_xi", JP_P, JP_XI, "1/s^2"),
    C("N_xi", JP_R, JP_XI, "1/s^2"),
    C("Y_zeta", JP_V, JP_ZETA, "m/(s^2 rad)"),
    C("L_zeta", JP_P, JP_ZETA, "1/s^2"),
    C("N_zeta", JP_R, JP_ZETA, "1/s^2"),
};

const struct jp_derivative *jp_derivatives(int *n)
{
    *n = (int)(sizeof table / sizeof table[0]);
    return table;
}

double jp_derivative_value(const struct jp_linear *lin, const struct jp_derivative *d)
{
    return d->is_control ? lin->B[d->row][d->col] : lin->A[d->row][d->col];
}
