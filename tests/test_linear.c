/* Linearisation and modes: finite differences against closed forms, a
 * linear function, the error estimates at p11 trims, the eigen routine on
 * known matrices, the damp columns, heave at hover, the longitudinal-lateral
 * decoupling and the gyro coupling, and mode names along the envelope. */
#include <stdint.h>
#include <string.h>

#include "check.h"

#define DEG (M_PI / 180.0)

/* f(x, u) = A0 x + B0 u + c */
struct lin_ctx {
    int nx, nu;
    double A0[6][6], B0[6][3], c[6];
};

static int lin_fn(void *ctx, const double *x, const double *u, double *xd)
{
    const struct lin_ctx *L = ctx;
    for (int i = 0; i < L->nx; i++) {
        xd[i] = L->c[i];
        for (int j = 0; j < L->nx; j++)
            xd[i] += L->A0[i][j] * x[j];
        for (int j = 0; j < L->nu; j++)
            xd[i] += L->B0[i][j] * u[j];
    }
    return 0;
}

static void linear_function(void)
{
    struct lin_ctx L = {6, 3, {{0}}, {{0}}, {0}};
    unsigned long long seed = 5;
    for (int i = 0; i < 6; i++) {
        L.c[i] = check_rand(&seed, -3, 3);
        for (int j = 0; j < 6; j++)
            L.A0[i][j] = check_rand(&seed, -10, 10);
        for (int j = 0; j < 3; j++)
            L.B0[i][j] = check_rand(&seed, -10, 10);
    }
    double x0[6], u0[3], hx[6], hu[3];
    for (int i = 0; i < 6; i++) {
        x0[i] = check_rand(&seed, -5, 5);
        hx[i] = 1e-4;
    }
    for (int i = 0; i < 3; i++) {
        u0[i] = check_rand(&seed, -1, 1);
        hu[i] = 1e-4;
    }
    struct jp_linear lin;
    for (int st = 2; st <= 4; st += 2) {
        CHECK(jp_linearise_fn(lin_fn, &L, 6, 3, x0, u0, hx, hu, (enum jp_stencil)st, &lin) == 0,
              "status");
        for (int i = 0; i < 6; i++) {
            for (int j = 0; j < 6; j++)
                CHECK_ABS(lin.A[i][j], L.A0[i][j], 1e-9, "A of a linear f");
            for (int j = 0; j < 3; j++)
                CHECK_ABS(lin.B[i][j], L.B0[i][j], 1e-9, "B of a linear f");
        }
        /* six evaluations a column (+-h/2, +-h, +-2h) for either stencil */
        CHECK(lin.fevals == 1 + (6 + 3) * 6, "evaluations %d for stencil %d", lin.fevals, st);
        CHECK(lin.stencil == st, "stencil recorded %d", lin.stencil);
    }
    for (int i = 0; i < 6; i++)
        for (int j = 0; j < 6; j++)
            /* only rounding: 6 eps S / h with |f| <= 100 and h = 2^-13 is 1.1e-9,
             * and the measured differences add their own noise */
            CHECK(lin.errA[i][j] <= 1e-8, "error estimate of a linear f %g", lin.errA[i][j]);
}

static double colscale(const struct jp_linear *L, int j)
{
    double s = 0.0;
    for (int i = 0; i < JP_NX; i++)
        s = fmax(s, fabs(L->A[i][j]));
    return s;
}

/* Closed forms of the parts that have one, at random states in the air. */
static void closed_forms(void)
{
    struct jp_params p = check_params("p11");
    struct jp_model *m = jp_model_new(&p, NULL, 0);
    struct jp_params pn = p;
    pn.body_cda[0] = pn.body_cda[1] = pn.body_cda[2] = 0.0;
    struct jp_model *mn = jp_model_new(&pn, NULL, 0);
    const double g = p.gravity, Hz = p.gyro_inertia * p.gyro_speed;
    unsigned long long seed = 8;
    for (int t = 0; t < 20; t++) {
        double x[JP_NX] = {0}, u[JP_NU];
        x[JP_U] = check_rand(&seed, 1, 20);
        x[JP_V] = check_rand(&seed, -4, 4);
        x[JP_W] = check_rand(&seed, -4, 4);
        x[JP_P] = check_rand(&seed, -0.5, 0.5);
        x[JP_Q] = check_rand(&seed, -0.5, 0.5);
        x[JP_R] = check_rand(&seed, -0.5, 0.5);
        const double phi = x[JP_PHI] = check_rand(&seed, -0.7, 0.7);
        const double th = x[JP_THETA] = check_rand(&seed, -0.7, 0.7);
        x[JP_PSI] = check_rand(&seed, -3, 3);
        x[JP_ZG] = -50.0;
        x[JP_PE] = check_rand(&seed, 5e4, 1.4e5);
        u[JP_XI] = check_rand(&seed, -0.3, 0.3);
        u[JP_ETA] = check_rand(&seed, -0.3, 0.3);
        u[JP_ZETA] = check_rand(&seed, -0.3, 0.3);
        u[JP_THR] = 0.7;
        struct jp_linear L, Ln;
        CHECK(jp_linearise(m, x, u, JP_STENCIL_4, NULL, 0, &L) == JP_OK, "status");
        CHECK(jp_linearise(mn, x, u, JP_STENCIL_4, NULL, 0, &Ln) == JP_OK, "status");
        const double sf = sin(phi), cf = cos(phi), st = sin(th), ct = cos(th);
        const double U = x[JP_U], V = x[JP_V], W = x[JP_W], P = x[JP_P], Q = x[JP_Q],
                     R = x[JP_R];
        /* gravity: the aero forces do not depend on the attitude without wind */
        CHECK_REL(L.A[JP_U][JP_THETA], -g * ct, 1e-7, "d u_dot / d theta");
        CHECK_REL(L.A[JP_V][JP_THETA], -g * sf * st, 1e-7, "d v_dot / d theta");
        CHECK_REL(L.A[JP_W][JP_THETA], -g * cf * st, 1e-7, "d w_dot / d theta");
        CHECK_REL(L.A[JP_V][JP_PHI], g * cf * ct, 1e-7, "d v_dot / d phi");
        CHECK_REL(L.A[JP_W][JP_PHI], -g * sf * ct, 1e-7, "d w_dot / d phi");
        /* kinematics: -omega x V (the aero of the CG formulation has no rates) */
        CHECK_REL(L.A[JP_U][JP_Q], -W, 1e-7, "d u_dot / d q");
        CHECK_REL(L.A[JP_U][JP_R], V, 1e-7, "d u_dot / d r");
        CHECK_REL(L.A[JP_V][JP_P], W, 1e-7, "d v_dot / d p");
        CHECK_REL(L.A[JP_V][JP_R], -U, 1e-7, "d v_dot / d r");
        CHECK_REL(L.A[JP_W][JP_P], -V, 1e-7, "d w_dot / d p");
        CHECK_REL(L.A[JP_W][JP_Q], U, 1e-7, "d w_dot / d q");
        /* Euler kinematics */
        CHECK_REL(L.A[JP_PHI][JP_P], 1.0, 1e-7, "d phi_dot / d p");
        CHECK_REL(L.A[JP_PHI][JP_Q], sf * st / ct, 1e-7, "d phi_dot / d q");
        CHECK_REL(L.A[JP_THETA][JP_Q], cf, 1e-7, "d theta_dot / d q");
        CHECK_REL(L.A[JP_THETA][JP_R], -sf, 1e-7, "d theta_dot / d r");
        CHECK_REL(L.A[JP_PSI][JP_R], cf / ct, 1e-7, "d psi_dot / d r");
        CHECK_REL(L.A[JP_PHI][JP_THETA], (Q * sf + R * cf) / (ct * ct), 1e-7,
                  "d phi_dot / d theta");
        /* position: C^T */
        double C[3][3];
        jp_dcm(phi, th, x[JP_PSI], C);
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                CHECK_ABS(L.A[JP_XG + i][JP_U + j], C[j][i], 1e-7,
                          "d position_dot / d velocity (unit scale: a rotation)");
        /* gyro and omega x I omega (Ixz = 0) */
        CHECK_REL(L.A[JP_P][JP_Q], (-Hz - (p.izz - p.iyy) * R) / p.ixx, 1e-7, "d p_dot / d q");
        CHECK_REL(L.A[JP_Q][JP_P], (Hz - (p.ixx - p.izz) * R) / p.iyy, 1e-7, "d q_dot / d p");
        CHECK_REL(L.A[JP_R][JP_P], -(p.iyy - p.ixx) * Q / p.izz, 1e-7, "d r_dot / d p");
        /* body drag: the difference the drag areas make, to 1e-7 of the
         * scale of the Jacobian column it sits in (the velocity columns hold
         * O(1) entries such as d xg_dot / d u) */
        const double rho = p.density;
#define DRAG(i, j, expect, what)                                                          \
    CHECK_ABS(L.A[i][j] - Ln.A[i][j], expect, 1e-7 * colscale(&L, j), what)
        DRAG(JP_U, JP_U, -rho * p.body_cda[0] * fabs(U) / p.mass, "body drag d u_dot / d u");
        DRAG(JP_V, JP_V, -rho * p.body_cda[1] * fabs(V) / p.mass, "body drag d v_dot / d v");
        DRAG(JP_W, JP_W, -rho * p.body_cda[2] * fabs(W) / p.mass, "body drag d w_dot / d w");
        DRAG(JP_Q, JP_U, p.body_position[2] * -rho * p.body_cda[0] * fabs(U) / p.iyy,
             "body drag d q_dot / d u");
#undef DRAG
        /* the engine */
        CHECK_REL(L.A[JP_PE][JP_PE], -1.0 / p.time_constant, 1e-9, "d Pe_dot / d Pe");
        CHECK_REL(L.B[JP_PE][JP_THR], p.power_max / p.time_constant, 1e-9, "d Pe_dot / d thr");
        (void)P;
    }
    jp_model_free(m);
    jp_model_free(mn);
}

/* xg and yg columns: jp_linearise leaves them out as exactly zero; the
 * finite difference of the model through the generic routine agrees */
static int model_fn(void *ctx, const double *x, const double *u, double *xd)
{
    return jp_f(ctx, x, u, xd, NULL);
}

static void position_columns(void)
{
    struct jp_params p = check_params("p11");
    p.wind[0] = 3.0;
    p.wind[1] = -2.0;
    struct jp_model *m = jp_model_new(&p, NULL, 0);
    unsigned long long seed = 77;
    for (int t = 0; t < 10; t++) {
        double x[JP_NX] = {0}, u[JP_NU] = {0.1, -0.1, 0.05, 0.7};
        x[JP_U] = check_rand(&seed, 0, 20);
        x[JP_W] = check_rand(&seed, -3, 3);
        x[JP_Q] = check_rand(&seed, -0.3, 0.3);
        x[JP_THETA] = check_rand(&seed, -0.5, 0.2);
        x[JP_PSI] = check_rand(&seed, -3, 3);
        x[JP_XG] = check_rand(&seed, -500, 500);
        x[JP_YG] = check_rand(&seed, -500, 500);
        x[JP_ZG] = t % 3 == 0 ? -1.0 : -20.0; /* sometimes on the gear */
        x[JP_PE] = 1e5;
        double xs[JP_MAX_NX], us[JP_MAX_NU], hx[JP_NX], hu[JP_NU];
        jp_linear_sizes(m, xs, us);
        for (int i = 0; i < JP_NX; i++)
            hx[i] = 1e-4 * xs[i];
        for (int i = 0; i < JP_NU; i++)
            hu[i] = 1e-4 * us[i];
        struct jp_linear G, L;
        jp_linearise_fn(model_fn, m, JP_NX, JP_NU, x, u, hx, hu, JP_STENCIL_4, &G);
        jp_linearise(m, x, u, JP_STENCIL_4, NULL, 0, &L);
        for (int i = 0; i < JP_NX; i++) {
            CHECK(G.A[i][JP_XG] == 0.0 && G.A[i][JP_YG] == 0.0, "f depends on xg or yg (%s row)",
                  jp_state_name(i));
            CHECK(L.A[i][JP_XG] == 0.0 && L.A[i][JP_YG] == 0.0, "skipped columns are zero");
        }
        CHECK(L.fevals == G.fevals - 2 * 6, "two columns skipped: %d vs %d evaluations", L.fevals,
              G.fevals);
    }
    jp_model_free(m);
}

/* Error estimates at the p11 trims, below 1e-6 of each column's scale. */
static void error_estimates(void)
{
    struct jp_model *m = check_model("p11");
    struct jp_opspec s;
    jp_opspec_init(&s, m, JP_TRIM_LEVEL_SPEED);
    struct jp_trim_result r;
    double worst = 0.0;
    for (double V = 0.0; V <= 28.0; V += 2.0) {
        s.speed = V;
        CHECK(jp_trim(m, &s, NULL, &r) == JP_TRIM_CONVERGED, "trim at %g", V);
        struct jp_linear L;
        jp_linearise(m, r.x, r.u, JP_STENCIL_4, NULL, 0, &L);
        CHECK(L.trimmed, "trim check at %g: %g", V, L.max_residual);
        for (int j = 0; j < JP_NX + JP_NU; j++) {
            double sc = 0.0;
            for (int i = 0; i < JP_NX; i++)
                sc = fmax(sc, fabs(j < JP_NX ? L.A[i][j] : L.B[i][j - JP_NX]));
            for (int i = 0; i < JP_NX; i++) {
                const double e = j < JP_NX ? L.errA[i][j] : L.errB[i][j - JP_NX];
                CHECK(e <= 1e-6 * sc || (sc == 0.0 && e == 0.0),
                      "V %g: error %.3g of entry (%d,%d), column scale %.3g", V, e, i, j, sc);
                if (sc > 0.0)
                    worst = fmax(worst, e / sc);
            }
        }
    }
    printf("error estimates: worst %.3g of the column scale\n", worst);
    /* an untrimmed point is flagged, naming the residual */
    double x[JP_NX], u[JP_NU];
    jp_hover_point(m, 10.0, x, u);
    u[JP_THR] += 0.05;
    x[JP_PE] += 0.05 * jp_model_params(m)->power_max; /* more thrust than weight */
    struct jp_linear L;
    jp_linearise(m, x, u, JP_STENCIL_4, NULL, 0, &L);
    CHECK(!L.trimmed && L.max_residual_state == JP_W, "untrimmed point flagged (%s, %g)",
          jp_state_name(L.max_residual_state), L.max_residual);
    jp_model_free(m);
}

static int has_eig(const double *wr, const double *wi, int n, double re, double im, double tol)
{
    for (int k = 0; k < n; k++)
        if (fabs(wr[k] - re) <= tol && fabs(wi[k] - im) <= tol)
            return 1;
    return 0;
}

static void eigen(void)
{
    double wr[4], wi[4];
    /* real, mixed signs: upper triangular, the diagonal is the spectrum */
    const double T[9] = {-1, 4, 2, 0, 2, -7, 0, 0, -3};
    CHECK(jp_eig(3, T, wr, wi, NULL, NULL) == 0, "dgeev");
    CHECK(has_eig(wr, wi, 3, -1, 0, 1e-12) && has_eig(wr, wi, 3, 2, 0, 1e-12)
              && has_eig(wr, wi, 3, -3, 0, 1e-12), "triangular spectrum");
    /* complex pair sigma +- i omega, stable and unstable */
    const double Cs[4] = {-0.5, 2, -2, -0.5}, Cu[4] = {0.3, 1, -1, 0.3};
    jp_eig(2, Cs, wr, wi, NULL, NULL);
    CHECK(has_eig(wr, wi, 2, -0.5, 2, 1e-12) && has_eig(wr, wi, 2, -0.5, -2, 1e-12), "-0.5+-2i");
    jp_eig(2, Cu, wr, wi, NULL, NULL);
    CHECK(has_eig(wr, wi, 2, 0.3, 1, 1e-12) && has_eig(wr, wi, 2, 0.3, -1, 1e-12), "0.3+-i");
    /* repeated: a Jordan block and a scaled identity */
    const double J[4] = {2, 1, 0, 2}, Id[4] = {3, 0, 0, 3};
    jp_eig(2, J, wr, wi, NULL, NULL);
    CHECK(fabs(wr[0] - 2) < 1e-7 && fabs(wr[1] - 2) < 1e-7, "Jordan block: %g %g", wr[0], wr[1]);
    jp_eig(2, Id, wr, wi, NULL, NULL);
    CHECK(wr[0] == 3 && wr[1] == 3 && wi[0] == 0 && wi[1] == 0, "3 I");
    /* a similarity transform keeps the spectrum {1, -2, -0.1 +- 0.7i} */
    const double S[16] = {1, 0.5, 0, 0.2, 0, 1, 0.3, 0, 0.1, 0, 1, 0.4, 0, 0.2, 0, 1};
    const double Dm[16] = {1, 0, 0, 0, 0, -2, 0, 0, 0, 0, -0.1, 0.7, 0, 0, -0.7, -0.1};
    /* M = S D S^-1 via solving: compute S D, then M S = S D -> use the eigen
     * routine on the product with the inverse from GSL-free Gauss-Jordan */
    double Sinv[16], a[32];
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 8; j++)
            a[i * 8 + j] = j < 4 ? S[i * 4 + j] : (j - 4 == i);
    for (int c = 0; c < 4; c++) {
        const double piv = a[c * 8 + c];
        for (int j = 0; j < 8; j++)
            a[c * 8 + j] /= piv;
        for (int i = 0; i < 4; i++)
            if (i != c) {
                const double f = a[i * 8 + c];
                for (int j = 0; j < 8; j++)
                    a[i * 8 + j] -= f * a[c * 8 + j];
            }
    }
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            Sinv[i * 4 + j] = a[i * 8 + 4 + j];
    double SD[16] = {0}, M[16] = {0};
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            for (int k = 0; k < 4; k++)
                SD[i * 4 + j] += S[i * 4 + k] * Dm[k * 4 + j];
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            for (int k = 0; k < 4; k++)
                M[i * 4 + j] += SD[i * 4 + k] * Sinv[k * 4 + j];
    double VR[16], VL[16];
    jp_eig(4, M, wr, wi, VR, VL);
    /* A v = lambda v and u^H A = lambda u^H for every packed vector */
    for (int j = 0; j < 4; j++) {
        const int pair = wi[j] != 0.0, jr = wi[j] < 0.0 ? j - 1 : j;
        const double sg = wi[j] < 0.0 ? -1.0 : 1.0; /* the conjugate vector */
        double err = 0.0, errl = 0.0;
        for (int i = 0; i < 4; i++) {
            double avr = 0, avi = 0, uar = 0, uai = 0;
            for (int k = 0; k < 4; k++) {
                avr += M[i * 4 + k] * VR[k * 4 + jr];
                avi += pair ? M[i * 4 + k] * sg * VR[k * 4 + jr + 1] : 0.0;
                uar += VL[k * 4 + jr] * M[k * 4 + i];
                uai += pair ? -sg * VL[k * 4 + jr + 1] * M[k * 4 + i] : 0.0;
            }
            const double vr_ = VR[i * 4 + jr], vi_ = pair ? sg * VR[i * 4 + jr + 1] : 0.0;
            const double ur_ = VL[i * 4 + jr], ui_ = pair ? -sg * VL[i * 4 + jr + 1] : 0.0;
            /* lambda v */
            err = fmax(err, hypot(avr - (wr[j] * vr_ - wi[j] * vi_), avi - (wr[j] * vi_ + wi[j] * vr_)));
            /* (u^H A)_i = lambda u^H_i, u^H = conj(u) */
            errl = fmax(errl, hypot(uar - (wr[j] * ur_ - wi[j] * ui_), uai - (wr[j] * ui_ + wi[j] * ur_)));
        }
        CHECK(err < 1e-10, "right eigenvector %d: |A v - lambda v| = %g", j, err);
        CHECK(errl < 1e-10, "left eigenvector %d: |u^H A - lambda u^H| = %g", j, errl);
    }
    CHECK(has_eig(wr, wi, 4, 1, 0, 1e-10) && has_eig(wr, wi, 4, -2, 0, 1e-10)
              && has_eig(wr, wi, 4, -0.1, 0.7, 1e-10) && has_eig(wr, wi, 4, -0.1, -0.7, 1e-10),
          "similar matrix keeps the spectrum");

    /* jp_eig_bounds against perturbed matrices: entries uncertain by E =
     * 1e-9 |M| + 1e-10.  For a real root the worst perturbation is
     * E_ik sign(u_i v_k) (u, v its left and right vectors), which moves
     * it by |u|^T E |v| / |u^T v| to first order: the bound, less the
     * rounding part, is reached to 1e-6 of itself; random perturbations
     * within E never move a root beyond its bound. */
    double E[16], bw[4], br[4], bi[4], b0[4];
    for (int k = 0; k < 16; k++)
        E[k] = 1e-9 * fabs(M[k]) + 1e-10;
    CHECK(jp_eig_bounds(4, M, E, br, bi, bw) == 0 && jp_eig_bounds(4, M, NULL, br, bi, b0) == 0,
          "dgeevx");
    for (int j = 0; j < 4; j++) {
        CHECK(fabs(br[j] - wr[j]) <= 1e-14 && fabs(bi[j] - wi[j]) <= 1e-14,
              "jp_eig_bounds root %d: %.17g%+.17gi, jp_eig's %.17g%+.17gi", j, br[j], bi[j],
              wr[j], wi[j]);
        CHECK(b0[j] > 0.0 && b0[j] < 1e-14, "root %d: rounding bound %.3g", j, b0[j]);
    }
    for (int j = 0; j < 4; j++) {
        if (wi[j] != 0.0)
            continue;
        double uv = 0.0, P[16];
        for (int k = 0; k < 4; k++)
            uv += VL[k * 4 + j] * VR[k * 4 + j];
        for (int i = 0; i < 4; i++)
            for (int k = 0; k < 4; k++) {
                const double sgn = (VL[i * 4 + j] * VR[k * 4 + j] >= 0.0) == (uv >= 0.0) ? 1.0 : -1.0;
                P[i * 4 + k] = M[i * 4 + k] + sgn * E[i * 4 + k];
            }
        double pr[4], pi[4];
        jp_eig(4, P, pr, pi, NULL, NULL);
        double moved = INFINITY;
        for (int k = 0; k < 4; k++)
            moved = fmin(moved, hypot(pr[k] - wr[j], pi[k] - wi[j]));
        const double be = bw[j] - b0[j];
        /* moved is the difference of two computed roots, M's and P's,
         * each rounded by about b0 */
        CHECK(moved <= bw[j] + b0[j] && fabs(moved - be) <= 1e-6 * be + 2.0 * b0[j],
              "root %g: the worst perturbation moves it by %.9g, bound %.9g (E part %.9g)", wr[j],
              moved, bw[j], be);
    }
    unsigned long long seed = 7;
    double worst = 0.0;
    for (int t = 0; t < 200; t++) {
        double P[16], pr[4], pi[4];
        for (int k = 0; k < 16; k++)
            P[k] = M[k] + check_rand(&seed, -1.0, 1.0) * E[k];
        jp_eig(4, P, pr, pi, NULL, NULL);
        for (int j = 0; j < 4; j++) {
            double moved = INFINITY;
            for (int k = 0; k < 4; k++)
                moved = fmin(moved, hypot(pr[k] - wr[j], pi[k] - wi[j]));
            worst = fmax(worst, moved / (bw[j] + b0[j]));
        }
    }
    CHECK(worst <= 1.0 && worst > 0.05, "random perturbations within E: worst move %.3g of the bound",
          worst);
}

/* Names unique at the point (doc/outputs.md, Mode name): two modes of one
 * kind and family get their dominant states in brackets, and where those
 * agree too the later one (in the table's order) " #2" after them.  Two
 * subsidences over two states that are both u (-1 and -2 1/s). */
static void numbered_names(void)
{
    const int st[2] = {JP_U, JP_U};
    const double size[2] = {1.0, 1.0};
    static struct jp_modes ms;
    const double A[4] = {-1.0, 0.0, 0.0, -2.0};
    CHECK(jp_modes_compute(2, A, st, size, &ms) == 0 && ms.n_modes == 2
              && !strcmp(ms.mode[0].name, "speed subsidence (u)")
              && !strcmp(ms.mode[1].name, "speed subsidence (u) #2"),
          "the names '%s', '%s'", ms.mode[0].name, ms.mode[1].name);
}

/* jp_modes_compute_bounded: a part of a root within its error bound is 0,
 * so the kind says only what A resolves.  A slow real root of 2e-5 1/s
 * whose entry is uncertain by 3e-5 is neutral (a divergence without E);
 * a pair -1 +- 1e-5 i whose entries are uncertain by 1e-4 (bound 2e-4:
 * |y|^T E |x| with |x| = |y| = (1, 1)/sqrt(2)) is a subsidence, not an
 * oscillation; mode.err is jp_eig_bounds' bound of its root. */
static void bounded_modes(void)
{
    const int st[2] = {JP_U, JP_W};
    const double size[2] = {1.0, 1.0};
    static struct jp_modes ms;
    const double R[4] = {-1.0, 0.0, 0.0, 2e-5}, ER[4] = {0.0, 0.0, 0.0, 3e-5};
    CHECK(jp_modes_compute_bounded(2, R, NULL, st, NULL, 1, size, &ms) == 0 && ms.n_modes == 2
              && ms.mode[0].re == 2e-5 && !strcmp(jp_mode_kind(ms.mode[0].re, ms.mode[0].im),
                                                  "divergence"),
          "2e-5 without E: %g (%s)", ms.mode[0].re, ms.mode[0].name);
    CHECK(jp_modes_compute_bounded(2, R, ER, st, NULL, 1, size, &ms) == 0 && ms.n_modes == 2
              && ms.mode[0].re == 0.0 && ms.mode[0].im == 0.0
              && fabs(ms.mode[0].err - 3e-5) <= 1e-12 && strstr(ms.mode[0].name, "neutral"),
          "2e-5 within 3e-5: %g, err %g (%s)", ms.mode[0].re, ms.mode[0].err, ms.mode[0].name);
    CHECK(ms.mode[1].re == -1.0 && !strcmp(jp_mode_kind(ms.mode[1].re, ms.mode[1].im), "subsidence"),
          "-1 stays: %g", ms.mode[1].re);
    const double C[4] = {-1.0, 1e-5, -1e-5, -1.0}, EC[4] = {1e-4, 1e-4, 1e-4, 1e-4};
    CHECK(jp_modes_compute_bounded(2, C, NULL, st, NULL, 1, size, &ms) == 0 && ms.n_modes == 1
              && fabs(ms.mode[0].im - 1e-5) <= 1e-15
              && !strcmp(jp_mode_kind(ms.mode[0].re, ms.mode[0].im), "oscillation"),
          "-1 +- 1e-5 i without E: %g%+gi", ms.mode[0].re, ms.mode[0].im);
    CHECK(jp_modes_compute_bounded(2, C, EC, st, NULL, 1, size, &ms) == 0 && ms.n_modes == 1
              && ms.mode[0].im == 0.0 && fabs(ms.mode[0].re + 1.0) <= 1e-15
              && fabs(ms.mode[0].err - 2e-4) <= 1e-12
              && !strcmp(jp_mode_kind(ms.mode[0].re, ms.mode[0].im), "subsidence"),
          "-1 +- 1e-5 i within 2e-4: %g%+gi, err %g (%s)", ms.mode[0].re, ms.mode[0].im,
          ms.mode[0].err, ms.mode[0].name);
    double wr[2], wi[2], b[2];
    jp_eig_bounds(2, C, EC, wr, wi, b);
    CHECK(ms.mode[0].err == b[0], "mode.err %g is jp_eig_bounds' %g", ms.mode[0].err, b[0]);
}

static void damp_columns(void)
{
    struct jp_damp d;
    jp_damp(-2.0, 0.0, &d); /* stable real */
    CHECK(d.damping == 1.0 && d.wn == 2.0 && d.tau == 0.5 && isinf(d.period), "stable real");
    CHECK_REL(d.t_half, M_LN2 / 2.0, 1e-15, "stable real t_half");
    CHECK(isinf(d.t_double), "stable real has no t_double");
    jp_damp(0.5, 0.0, &d); /* unstable real: damping -1, negative time constant */
    CHECK(d.damping == -1.0 && d.tau == -2.0 && isinf(d.t_half), "unstable real");
    CHECK_REL(d.t_double, M_LN2 / 0.5, 1e-15, "unstable real t_double");
    jp_damp(-0.3, 4.0, &d); /* stable complex */
    CHECK_REL(d.wn, 5.0 * sqrt(0.0036 + 0.64), 1e-15, "wn = |lambda|");
    CHECK_REL(d.damping, 0.3 / hypot(0.3, 4.0), 1e-15, "zeta = -re / wn");
    CHECK_REL(d.wd, 4.0, 1e-15, "wd");
    CHECK_REL(d.period, 2.0 * M_PI / 4.0, 1e-15, "period");
    CHECK_REL(d.t_half, M_LN2 / 0.3, 1e-15, "complex t_half");
    jp_damp(0.2, 1.0, &d); /* unstable complex */
    CHECK(d.damping < 0.0, "unstable complex damping < 0");
    CHECK_REL(d.t_double, M_LN2 / 0.2, 1e-15, "complex t_double");
    CHECK_REL(d.tau, -5.0, 1e-15, "complex tau");
    jp_damp(0.0, 0.0, &d); /* a neutral root, as MATLAB's damp */
    CHECK(d.damping == -1.0 && d.wn == 0.0 && isinf(d.tau), "zero root");
}

static void trim_lin(struct jp_model *m, double V, struct jp_linear *L)
{
    struct jp_opspec s;
    struct jp_trim_result r;
    jp_opspec_init(&s, m, JP_TRIM_LEVEL_SPEED);
    s.speed = V;
    jp_trim(m, &s, NULL, &r);
    jp_linearise(m, r.x, r.u, JP_STENCIL_4, NULL, 0, L);
}

static void heave_and_coupling(void)
{
    struct jp_model *m = check_model("p11");
    struct jp_linear L;
    trim_lin(m, 0.0, &L);
    double A[81];
    int nu, xi[JP_NX], ui[JP_NU];
    jp_reduce(&L, JP_RED_RIGID9, A, NULL, &nu);
    const int n = jp_reduced_indices(&L, JP_RED_RIGID9, xi, ui, &nu);
    double wr[9], wi[9];
    jp_eig(n, A, wr, wi, NULL, NULL);
    const double Zw = L.A[JP_W][JP_W];
    int found = 0;
    for (int k = 0; k < n; k++)
        found |= fabs(wr[k] - Zw) <= 1e-6 && wi[k] == 0.0;
    CHECK(found, "a hover eigenvalue equals Zw = %.9g", Zw);
    /* Zw at hover from momentum theory: with V4^3 - V1^2 V4 = 2 Pd / k,
     * dV4/dV1 = 0 at V1 = 0, so Td = k V4 (V4 - V1) gives dTd/dV1 = -k V4
     * and the vane drag (~V4^2) does not change: Zw = -2 k V4 / m, the
     * momentum drag 2 mdot / m of the two ducts in heave */
    const struct jp_params *p = jp_model_params(m);
    const double Ar = M_PI * p->rotor_diameter * p->rotor_diameter / 4.0, k = p->density * Ar;
    double xh[JP_NX], uh[JP_NU];
    jp_hover_point(m, 100.0, xh, uh);
    const double Pd = 0.5 * p->duct_efficiency * xh[JP_PE], V4 = cbrt(2.0 * Pd / k);
    CHECK_REL(Zw, -2.0 * k * V4 / p->mass, 1e-7, "Zw at hover, momentum theory");

    /* decoupling with I_rot = 0; coupling I_rot Omega / I with it */
    struct jp_params q = *p;
    q.gyro_inertia = 0.0;
    struct jp_model *m0 = jp_model_new(&q, NULL, 0);
    const double Hz = p->gyro_inertia * p->gyro_speed;
    for (double V = 0.0; V <= 28.0; V += 4.0) {
        struct jp_linear L0, L1;
        trim_lin(m0, V, &L0);
        trim_lin(m, V, &L1);
        double a, b;
        jp_coupling(&L0, &a, &b);
        CHECK(a == 0.0 && b == 0.0, "V %g: I_rot = 0 coupling %.3g, %.3g (expected exactly 0)", V,
              a, b);
        CHECK_REL(L1.A[JP_P][JP_Q], -Hz / p->ixx, 1e-7, "Lq = -I_rot Omega / Ixx");
        CHECK_REL(L1.A[JP_Q][JP_P], Hz / p->iyy, 1e-7, "Mp = I_rot Omega / Iyy");
        jp_coupling(&L1, &a, &b);
        CHECK_REL(a, Hz / p->iyy, 1e-7, "lat -> long coupling is the gyro's");
        CHECK_REL(b, Hz / p->ixx, 1e-7, "long -> lat coupling is the gyro's");
        /* the coupling as a root shift: 0 without the gyro, and then the
         * reduced models have the coupled roots; with it, the shift is at
         * least the nutation's frequency minus the decoupled frequencies */
        double shift, sr, si, rr, ri, cr, ci;
        CHECK(jp_coupling_shift(&L0, &shift, &sr, &si) == 0 && shift == 0.0,
              "V %g: I_rot = 0 shift %.3g", V, shift);
        CHECK(jp_reduced_crossing(&L0, JP_RED_LONG, &rr, &ri, &cr, &ci) == 0
                  && jp_reduced_crossing(&L0, JP_RED_LAT, &rr, &ri, &cr, &ci) == 0,
              "V %g: a decoupled reduced model has the coupled roots", V);
        CHECK(jp_coupling_shift(&L1, &shift, &sr, &si) == 0 && shift > 1.0,
              "V %g: the gyro moves the roots by %.3g 1/s", V, shift);
        /* a thousandth of the gyro still couples measurably: less, but
         * beyond the roots' error bounds */
        struct jp_params q3 = *p;
        q3.gyro_inertia = 1e-3 * p->gyro_inertia;
        struct jp_model *m3 = jp_model_new(&q3, NULL, 0);
        struct jp_linear L3;
        trim_lin(m3, V, &L3);
        double s3;
        CHECK(jp_coupling_shift(&L3, &s3, &sr, &si) == 0 && s3 > 0.0 && s3 < shift && !isnan(sr),
              "V %g: a thousandth of the gyro moves the roots by %.3g 1/s (all of it %.3g)", V,
              s3, shift);
        jp_model_free(m3);
    }
    /* the quad at hover: its counter-rotating rotors cancel, A is block
     * triangular to 1e-27 (theta_dot's r entry, -sin(phi) at a trimmed
     * phi of 1e-27), and its roots with and without the coupling blocks
     * differ only by rounding (4e-15 1/s): no shift, and no root named */
    {
        struct jp_model *mq = check_model("quad");
        struct jp_opspec s;
        jp_opspec_init(&s, mq, JP_TRIM_GENERAL);
        s.speed = 0.0;
        struct jp_trim_result r;
        jp_trim(mq, &s, NULL, &r);
        struct jp_linear Lq;
        jp_linearise(mq, r.x, r.u, JP_STENCIL_4, NULL, 0, &Lq);
        double shift = -1.0, sr = 0.0, si = 0.0;
        CHECK(jp_coupling_shift(&Lq, &shift, &sr, &si) == 0 && shift == 0.0 && isnan(sr)
                  && isnan(si),
              "quad hover: shift %.3g (%g%+gi), expected none", shift, sr, si);
        jp_model_free(mq);
    }
    /* at 12 m/s the longitudinal model alone diverges at about +1.7 1/s, a
     * real root that the coupled model has not (its unstable roots there are
     * the coupled pitch-roll pair) */
    {
        struct jp_linear L1;
        trim_lin(m, 12.0, &L1);
        double rr, ri, cr, ci;
        CHECK(jp_reduced_crossing(&L1, JP_RED_LONG, &rr, &ri, &cr, &ci) == 1 && rr > 1.0
                  && ri == 0.0 && ci > 0.0,
              "12 m/s: the longitudinal model's divergence %.3g%+.3gi against %.3g%+.3gi", rr, ri,
              cr, ci);
    }
    jp_model_free(m0);
    jp_model_free(m);
}

static const struct jp_mode *by_name(const struct jp_modes *ms, const char *name)
{
    for (int k = 0; k < ms->n_modes; k++)
        if (!strcmp(ms->mode[k].name, name))
            return &ms->mode[k];
    return NULL;
}

/* The family of a state in a mode's name ("pitch" for q and theta). */
static const char *family(int state)
{
    switch (state) {
    case JP_U: return "speed";
    case JP_V: return "sideslip";
    case JP_W: return "heave";
    case JP_P:
    case JP_PHI: return "roll";
    case JP_Q:
    case JP_THETA: return "pitch";
    case JP_R: return "yaw";
    case JP_PE: return "engine";
    default: return "?";
    }
}

/* What every name at a point must say: the kind of its root, the family of
 * a state that makes up 90 % of it, and no other mode of the same name. */
static void names_true(const struct jp_modes *ms, double v, const char *what)
{
    for (int i = 0; i < ms->n_modes; i++) {
        const struct jp_mode *md = &ms->mode[i];
        const char *kind = md->im != 0.0 ? "oscillation"
            : (md->re < 0.0 ? "subsidence" : (md->re > 0.0 ? "divergence" : "neutral"));
        CHECK(strstr(md->name, kind) != NULL, "%s %g: '%s' for the root %g%+gi (a %s)", what, v,
              md->name, md->re, md->im, kind);
        for (int k = 0; k < ms->n; k++)
            if (md->participation[k] >= 0.9)
                CHECK(strstr(md->name, family(ms->state[k])) != NULL,
                      "%s %g: '%s' is %.0f %% %s", what, v, md->name,
                      100.0 * md->participation[k], jp_state_name(ms->state[k]));
        for (int j = 0; j < i; j++)
            CHECK(strcmp(md->name, ms->mode[j].name), "%s %g: two modes named '%s'", what, v,
                  md->name);
        /* a name in a buffer too small for it is cut as snprintf cuts: the
         * part that fits, terminated; a generic name "kind (states)" drops
         * whole states instead, so it is never longer than the buffer */
        char full[128], cut[128];
        jp_mode_name(ms, md, full, sizeof full);
        const size_t len = strlen(full);
        for (size_t n = 0; n <= len + 2; n++) {
            memset(cut, '#', sizeof cut);
            jp_mode_name(ms, md, cut, n);
            if (n == 0) {
                CHECK(cut[0] == '#', "%s %g: '%s' written into 0 bytes", what, v, full);
                continue;
            }
            const size_t lc = strnlen(cut, n);
            CHECK(lc < n, "%s %g: '%s' in %zu bytes is not terminated", what, v, full, n);
            if (!strchr(full, '('))
                CHECK(lc == (len < n - 1 ? len : n - 1) && !memcmp(cut, full, lc),
                      "%s %g: '%s' in %zu bytes is '%.*s'", what, v, full, n, (int)lc, cut);
        }
    }
}

/* Names belong to the point: two tracking resolutions and a run of one
 * point give the same names; the modes with a physical signature have it
 * (engine lag at -1/tau, yaw neutral, nutation near I_rot Omega /
 * sqrt(Ixx Iyy)); the track id follows one shape (MAC > 0.5). */
static void tracking(void)
{
    struct jp_model *m = check_model("p11");
    const struct jp_params *p = jp_model_params(m);
    struct jp_opspec s;
    jp_opspec_init(&s, m, JP_TRIM_LEVEL_SPEED);
    double v[15];
    for (int k = 0; k < 15; k++)
        v[k] = 2.0 * k;
    static struct jp_envelope_point A[15], B[15], one;
    CHECK(jp_envelope(m, &s, v, 15, 0.1, JP_RED_RIGID9, A) == 15, "envelope");
    CHECK(jp_envelope(m, &s, v, 15, 0.05, JP_RED_RIGID9, B) == 15, "envelope");
    const double wnut = p->gyro_inertia * p->gyro_speed / sqrt(p->ixx * p->iyy);
    for (int k = 0; k < 15; k++) {
        CHECK(A[k].modes.n_modes == B[k].modes.n_modes, "mode count at %g", v[k]);
        CHECK(jp_envelope(m, &s, &v[k], 1, 0.1, JP_RED_RIGID9, &one) == 1, "one point");
        names_true(&A[k].modes, v[k], "open loop");
        for (int i = 0; i < A[k].modes.n_modes; i++) {
            const struct jp_mode *a = &A[k].modes.mode[i], *b = &B[k].modes.mode[i];
            const struct jp_mode *c = &one.modes.mode[i];
            /* the warm starts differ, so the trims differ by ~1e-12 */
            CHECK(fabs(a->re - b->re) < 1e-6 && fabs(a->im - b->im) < 1e-6, "same roots: %.3g %.3g",
                  a->re - b->re, a->im - b->im);
            CHECK(!strcmp(a->name, b->name), "V %g: '%s' with a 0.1 step, '%s' with 0.05", v[k],
                  a->name, b->name);
            CHECK(!strcmp(a->name, c->name), "V %g: '%s' in the envelope, '%s' alone", v[k],
                  a->name, c->name);
        }
        const struct jp_mode *e = by_name(&A[k].modes, "engine lag subsidence");
        CHECK(e && fabs(e->re + 1.0 / p->time_constant) < 1e-6 && e->im == 0.0,
              "V %g: engine lag", v[k]);
        const struct jp_mode *y = by_name(&A[k].modes, "neutral yaw mode");
        CHECK(y && y->re == 0.0 && y->im == 0.0, "V %g: yaw mode neutral", v[k]);
        const struct jp_mode *g = by_name(&A[k].modes, "pitch-roll gyroscopic oscillation");
        CHECK(g && fabs(g->im - wnut) < 0.2 * wnut, "V %g: nutation %g rad/s, expected near %g",
              v[k], g ? g->im : 0.0, wnut);
        /* consecutive points: the same track is the same shape */
        if (k >= 1) {
            for (int i = 0; i < A[k].modes.n_modes; i++) {
                const struct jp_mode *a = &A[k].modes.mode[i];
                for (int j = 0; j < i; j++)
                    CHECK(A[k].modes.mode[j].id != a->id, "V %g: track %d twice", v[k], a->id);
            }
        }
    }
    /* the closed loops: names as true there */
    for (int mode = JP_CTL_RATE; mode <= JP_CTL_ATTITUDE; mode++) {
        static struct jp_envelope_point C[15];
        struct jp_envelope_options o;
        jp_envelope_options_init(&o);
        o.mode = mode;
        CHECK(jp_envelope_run(m, &s, v, 15, &o, C) == 15, "closed loop %d", mode);
        for (int k = 0; k < 15; k++)
            names_true(&C[k].modes, v[k], mode == JP_CTL_RATE ? "rate loop" : "attitude loop");
    }
    jp_model_free(m);
}

/* jp_envelope_points_new: zeroed and aligned whether mapped (many points:
 * huge pages) or from calloc (few), NULL for none, and a run into it the
 * same, bit for bit, as into an array of the caller's */
static void envelope_points(void)
{
    CHECK(jp_envelope_points_new(0) == NULL && jp_envelope_points_new(-3) == NULL,
          "no points: NULL");
    jp_envelope_points_free(NULL);
    const int counts[3] = {1, 3, 300}; /* 300: 16 MB, mapped */
    for (int c = 0; c < 3; c++) {
        const int n = counts[c];
        struct jp_envelope_point *P = jp_envelope_points_new(n);
        CHECK(P != NULL, "%d points", n);
        if (!P)
            continue;
        CHECK((uintptr_t)P % 16 == 0, "%d points: aligned (%p)", n, (void *)P);
        const unsigned char *b = (const unsigned char *)P;
        size_t nonzero = 0;
        for (size_t i = 0; i < (size_t)n * sizeof *P; i++)
            nonzero += b[i] != 0;
        CHECK(nonzero == 0, "%d points: %zu bytes not zero", n, nonzero);
        P[0].value = 1.5; /* the ends are ours */
        P[n - 1].reason[sizeof P[n - 1].reason - 1] = 'x';
        CHECK(P[0].value == 1.5 && P[n - 1].reason[sizeof P[n - 1].reason - 1] == 'x', "written");
        jp_envelope_points_free(P);
    }
    struct jp_model *m = check_model("p11");
    struct jp_opspec s;
    jp_opspec_init(&s, m, JP_TRIM_LEVEL_SPEED);
    const double v[3] = {0.0, 10.0, 20.0};
    static struct jp_envelope_point own[3];
    struct jp_envelope_point *P = jp_envelope_points_new(3);
    CHECK(P != NULL, "3 points");
    if (P) {
        CHECK(jp_envelope(m, &s, v, 3, 0.1, JP_RED_RIGID9, own) == 3
              && jp_envelope(m, &s, v, 3, 0.1, JP_RED_RIGID9, P) == 3, "envelopes");
        for (int k = 0; k < 3; k++)
            CHECK(!memcmp(own[k].lin.A, P[k].lin.A, sizeof own[k].lin.A)
                  && own[k].modes.n_modes == P[k].modes.n_modes
                  && !strcmp(own[k].modes.mode[0].name, P[k].modes.mode[0].name),
                  "V %g: the same results in either array", v[k]);
        jp_envelope_points_free(P);
    }
    /* every byte of a point's parts is written by the run, whatever the
     * array held: points that trim, one that does not (60 m/s needs more
     * power than the engine has) and one beyond it, into zeroed points and
     * into points full of 0xa5, give the same trims, linearisations, modes
     * and reasons; a failed point's linearisation and modes are zero */
    const double w[4] = {10.0, 60.0, 12.0, 0.0};
    struct jp_envelope_point *Z = jp_envelope_points_new(4), *G = jp_envelope_points_new(4);
    CHECK(Z && G, "4 points");
    if (Z && G) {
        memset(G, 0xa5, 4 * sizeof *G);
        const int nz = jp_envelope(m, &s, w, 4, 0.5, JP_RED_RIGID9, Z);
        const int ng = jp_envelope(m, &s, w, 4, 0.5, JP_RED_RIGID9, G);
        CHECK(nz == 3 && ng == 3 && !Z[1].ok, "3 of 4 points: %d, %d", nz, ng);
        static const struct jp_linear zl;
        static const struct jp_modes zm;
        for (int k = 0; k < 4; k++) {
            CHECK(Z[k].value == G[k].value && Z[k].ok == G[k].ok
                      && !memcmp(&Z[k].trim, &G[k].trim, sizeof Z[k].trim)
                      && !memcmp(&Z[k].lin, &G[k].lin, sizeof Z[k].lin)
                      && !memcmp(&Z[k].modes, &G[k].modes, sizeof Z[k].modes)
                      && !memcmp(Z[k].reason, G[k].reason, sizeof Z[k].reason),
                  "V %g: a point written over 0xa5 differs from one written over zeros", w[k]);
            if (!Z[k].ok)
                CHECK(!memcmp(&G[k].lin, &zl, sizeof zl) && !memcmp(&G[k].modes, &zm, sizeof zm),
                      "V %g: a failed point's linearisation and modes are not zero", w[k]);
        }
    }
    jp_envelope_points_free(Z);
    jp_envelope_points_free(G);
    /* the coupling shift the envelope computes from its modes' roots is
     * jp_coupling_shift's, bit for bit; none with the longitudinal modes */
    const double cv[3] = {0.0, 8.0, 16.0};
    struct jp_envelope_point *C = jp_envelope_points_new(3);
    CHECK(C && jp_envelope(m, &s, cv, 3, 0.0, JP_RED_RIGID9, C) == 3, "3 points");
    for (int k = 0; C && k < 3; k++) {
        double sh, sr, si;
        CHECK(jp_coupling_shift(&C[k].lin, &sh, &sr, &si) == 0 && C[k].has_coupling
                  && !memcmp(&sh, &C[k].coupling_shift, sizeof sh)
                  && !memcmp(&sr, &C[k].coupling_re, sizeof sr)
                  && !memcmp(&si, &C[k].coupling_im, sizeof si) && sh > 1.0,
              "V %g: the envelope's coupling shift %.17g (%.17g%+.17gi), jp_coupling_shift's "
              "%.17g (%.17g%+.17gi)", cv[k], C[k].coupling_shift, C[k].coupling_re,
              C[k].coupling_im, sh, sr, si);
    }
    CHECK(C && jp_envelope(m, &s, cv, 3, 0.0, JP_RED_LONG, C) == 3 && !C[0].has_coupling
              && !C[2].has_coupling,
          "no coupling shift with the longitudinal modes");
    jp_envelope_points_free(C);
    jp_model_free(m);
}

int main(void)
{
    gsl_set_error_handler_off();
    numbered_names();
    linear_function();
    closed_forms();
    position_columns();
    error_estimates();
    eigen();
    bounded_modes();
    damp_columns();
    heave_and_coupling();
    tracking();
    envelope_points();
    return check_done("test_linear");
}
