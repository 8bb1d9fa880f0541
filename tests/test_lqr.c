/* The LQR module (lqr.h) against closed forms:
 *  - the double integrator xdot = [0 1; 0 0] x + [0; 1] u with R = 1:
 *    Q = I gives X = [sqrt 3, 1; 1, sqrt 3], K = [1, sqrt 3] and the
 *    closed-loop roots -sqrt(3)/2 +- i/2; Q = diag(1, 0) gives
 *    K = [1, sqrt 2] and the roots (-1 +- i)/sqrt 2;
 *  - the same with the position in units 1e5 smaller (K = [1e-5, sqrt 3]);
 *  - the scalar xdot = a x + u, cost q x^2 + r u^2: K = a + sqrt(a^2 + q/r);
 *  - the Riccati residual A'X + XA - X B R^-1 B' X + Q of a coupled
 *    3-state, 2-input design is at the rounding of its terms, X symmetric;
 *  - margins: L = 2/(s + 1)^3 crosses -180 deg at sqrt 3 with |L| = 1/4
 *    (upward gain margin 20 log10 4 dB) and |L| = 1 at
 *    w = sqrt(2^(2/3) - 1), phase margin 180 - 3 atan(w) deg; the double
 *    integrator's LQR loop (1 + sqrt(3) s)/s^2 has |L| = 1 at
 *    w^2 = (3 + sqrt 13)/2, phase margin atan(sqrt(3) w), no gain margin;
 *    L = 5/(s - 2) (the scalar design with a = 2, q = 5, r = 1) is real and
 *    negative only at w = 0, where the gain may fall by 2/5 (the downward
 *    margin 20 log10(2/5) dB), phase margin atan(sqrt(21)/2) at sqrt 21;
 *  - failures: an uncontrollable unstable mode, an uncontrollable neutral
 *    one, R singular or negative, Q indefinite, NaN: a status and a reason. */
#include <string.h>

#include "check.h"

#define DEG (180.0 / M_PI)

static void double_integrator(void)
{
    const double A[4] = {0, 1, 0, 0}, B[2] = {0, 1}, R[1] = {1};
    const double Q[4] = {1, 0, 0, 1}, Q1[4] = {1, 0, 0, 0};
    struct jp_lqr o;
    CHECK(jp_lqr(2, 1, A, B, Q, R, &o) == JP_LQR_OK, "status %d: %s", o.status, o.reason);
    CHECK(!strcmp(o.reason, "ok"), "reason %s", o.reason);
    CHECK_REL(o.K[0], 1.0, 1e-13, "K[0] (Q = I)");
    CHECK_REL(o.K[1], sqrt(3.0), 1e-13, "K[1] (Q = I)");
    CHECK_REL(o.X[0], sqrt(3.0), 1e-13, "X11");
    CHECK_REL(o.X[1], 1.0, 1e-13, "X12");
    CHECK_REL(o.X[2], 1.0, 1e-13, "X21");
    CHECK_REL(o.X[3], sqrt(3.0), 1e-13, "X22");
    for (int i = 0; i < 2; i++) {
        CHECK_REL(o.cl_re[i], -sqrt(3.0) / 2, 1e-13, "closed-loop real part");
        CHECK_REL(fabs(o.cl_im[i]), 0.5, 1e-13, "closed-loop imaginary part");
    }
    CHECK_REL(o.max_real, -sqrt(3.0) / 2, 1e-13, "max_real");
    CHECK(o.rcond > 0.0 && o.rcond <= 1.0, "rcond %g", o.rcond);
    CHECK(jp_lqr(2, 1, A, B, Q1, R, &o) == JP_LQR_OK, "status %d: %s", o.status, o.reason);
    CHECK_REL(o.K[0], 1.0, 1e-13, "K[0] (Q = diag(1, 0))");
    CHECK_REL(o.K[1], sqrt(2.0), 1e-13, "K[1] (Q = diag(1, 0))");
    for (int i = 0; i < 2; i++) {
        CHECK_REL(o.cl_re[i], -1 / sqrt(2.0), 1e-13, "closed-loop real part");
        CHECK_REL(fabs(o.cl_im[i]), 1 / sqrt(2.0), 1e-13, "closed-loop imaginary part");
    }
    /* its loop: (1 + sqrt(3) s) / s^2 */
    CHECK(jp_lqr(2, 1, A, B, Q, R, &o) == JP_LQR_OK, "status %d", o.status);
    struct jp_margins mg;
    CHECK(jp_lqr_margins(2, 1, A, B, o.K, 0, &mg) == 0, "margins");
    const double wc = sqrt((3.0 + sqrt(13.0)) / 2.0);
    CHECK_REL(mg.w_pm, wc, 1e-12, "crossover");
    CHECK_REL(mg.pm_deg, atan(sqrt(3.0) * wc) * DEG, 1e-11, "phase margin");
    CHECK(isinf(mg.gm_up_db) && mg.gm_up_db > 0 && isnan(mg.w_gm_up), "gm_up %g", mg.gm_up_db);
    CHECK(isinf(mg.gm_down_db) && mg.gm_down_db < 0, "gm_down %g", mg.gm_down_db);
    CHECK(jp_lqr_margins(2, 1, A, B, o.K, 1, &mg) == -1, "channel 1 of 1");
}

/* The double integrator with its position in units 1e5 smaller (x1 = 1e5
 * xs1, as a power in W beside an angle in rad): A = [0 1e5; 0 0],
 * Q = diag(1e-10, 1), the same problem, K = [1e-5, sqrt 3].  Unscaled,
 * SB02OD's X loses digits to the units; jp_lqr solves in the units its
 * weights make 1. */
static void badly_scaled(void)
{
    const double A[4] = {0, 1e5, 0, 0}, B[2] = {0, 1}, Q[4] = {1e-10, 0, 0, 1}, R[1] = {1};
    struct jp_lqr o;
    CHECK(jp_lqr(2, 1, A, B, Q, R, &o) == JP_LQR_OK, "status %d: %s", o.status, o.reason);
    CHECK_REL(o.K[0], 1e-5, 1e-13, "K[0], badly scaled");
    CHECK_REL(o.K[1], sqrt(3.0), 1e-13, "K[1], badly scaled");
    CHECK_REL(o.X[0], sqrt(3.0) * 1e-10, 1e-13, "X11, badly scaled");
    CHECK_REL(o.X[1], 1e-5, 1e-13, "X12, badly scaled");
    CHECK_REL(o.X[3], sqrt(3.0), 1e-13, "X22, badly scaled");
}

static void scalar(void)
{
    const double a[3] = {2.0, -1.0, 0.0}, q[3] = {5.0, 3.0, 1.0}, r[3] = {1.0, 0.5, 4.0};
    for (int k = 0; k < 3; k++) {
        struct jp_lqr o;
        const double B = 1.0;
        CHECK(jp_lqr(1, 1, &a[k], &B, &q[k], &r[k], &o) == JP_LQR_OK, "status %d: %s", o.status,
              o.reason);
        const double K = a[k] + sqrt(a[k] * a[k] + q[k] / r[k]);
        CHECK_REL(o.K[0], K, 1e-13, "scalar K");
        CHECK_REL(o.X[0], r[k] * K, 1e-13, "scalar X");
        CHECK_REL(o.cl_re[0], a[k] - K, 1e-13, "scalar root");
    }
    /* L = 5 / (s - 2): the downward margin at w = 0 */
    const double A = 2.0, b = 1.0, c = 5.0;
    struct jp_margins mg;
    CHECK(jp_loop_margins(1, &A, &b, &c, 1e-4, 1e4, 401, &mg) == 0, "margins");
    CHECK_REL(mg.gm_down_db, 20 * log10(2.0 / 5.0), 1e-13, "downward gain margin at w = 0");
    CHECK(mg.w_gm_down == 0.0, "its frequency %g", mg.w_gm_down);
    CHECK(isinf(mg.gm_up_db), "no upward margin: %g", mg.gm_up_db);
    CHECK_REL(mg.w_pm, sqrt(21.0), 1e-12, "crossover");
    CHECK_REL(mg.pm_deg, atan(sqrt(21.0) / 2) * DEG, 1e-11, "phase margin");
}

static void third_order(void)
{
    /* 2 / (s + 1)^3 in controllable form */
    const double A[9] = {0, 1, 0, 0, 0, 1, -1, -3, -3}, b[3] = {0, 0, 1}, c[3] = {2, 0, 0};
    struct jp_margins mg;
    CHECK(jp_loop_margins(3, A, b, c, 1e-4, 1e4, 401, &mg) == 0, "margins");
    CHECK_REL(mg.w_gm_up, sqrt(3.0), 1e-12, "phase crossover");
    CHECK_REL(mg.gm_up_db, 20 * log10(4.0), 1e-11, "upward gain margin");
    CHECK(isinf(mg.gm_down_db), "no downward margin: %g", mg.gm_down_db);
    const double wc = sqrt(pow(2.0, 2.0 / 3.0) - 1.0);
    CHECK_REL(mg.w_pm, wc, 1e-12, "gain crossover");
    CHECK_REL(mg.pm_deg, 180.0 - 3 * atan(wc) * DEG, 1e-11, "phase margin");
    CHECK(mg.n_phase_crossings == 1 && mg.n_gain_crossings == 1, "%d %d", mg.n_phase_crossings,
          mg.n_gain_crossings);
    /* a grid with no crossing: all infinite */
    CHECK(jp_loop_margins(3, A, b, c, 1e2, 1e3, 11, &mg) == 0, "margins");
    CHECK(isinf(mg.gm_up_db) && isinf(mg.pm_deg) && isnan(mg.w_pm), "none: %g %g", mg.gm_up_db,
          mg.pm_deg);
    CHECK(jp_loop_margins(3, A, b, c, 0.0, 1e3, 11, &mg) == -1, "w0 = 0");
    CHECK(jp_loop_margins(3, A, b, c, 1.0, 1.0, 11, &mg) == -1, "w0 = w1");
}

/* A coupled design: the residual of the Riccati equation and the broken
 * loops' closed loops equal A - B K */
static void coupled(void)
{
    const int n = 3, m = 2;
    const double A[9] = {0.2, 1.0, 0.0, -0.5, -0.1, 2.0, 0.3, 0.0, -1.5};
    const double B[6] = {1.0, 0.0, 0.5, 2.0, 0.0, -1.0};
    const double Q[9] = {2.0, 0.5, 0.0, 0.5, 1.0, 0.0, 0.0, 0.0, 3.0};
    const double R[4] = {1.0, 0.2, 0.2, 0.5};
    struct jp_lqr o;
    CHECK(jp_lqr(n, m, A, B, Q, R, &o) == JP_LQR_OK, "status %d: %s", o.status, o.reason);
    double Ri[4];
    const double det = R[0] * R[3] - R[1] * R[2];
    Ri[0] = R[3] / det, Ri[1] = -R[1] / det, Ri[2] = -R[2] / det, Ri[3] = R[0] / det;
    double big = 0.0, res = 0.0;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            CHECK(o.X[i * n + j] == o.X[j * n + i] || fabs(o.X[i * n + j] - o.X[j * n + i])
                  <= 1e-14 * fabs(o.X[i * n + j]), "X symmetric at %d %d", i, j);
            double t1 = 0.0, t2 = 0.0, t3 = 0.0;
            for (int k = 0; k < n; k++) {
                t1 += A[k * n + i] * o.X[k * n + j];
                t2 += o.X[i * n + k] * A[k * n + j];
            }
            for (int p = 0; p < m; p++)
                for (int q = 0; q < m; q++) {
                    double xb_ip = 0.0, bx_qj = 0.0;
                    for (int k = 0; k < n; k++) {
                        xb_ip += o.X[i * n + k] * B[k * m + p];
                        bx_qj += B[k * m + q] * o.X[k * n + j];
                    }
                    t3 += xb_ip * Ri[p * m + q] * bx_qj;
                }
            res = fmax(res, fabs(t1 + t2 - t3 + Q[i * n + j]));
            big = fmax(big, fmax(fabs(t1) + fabs(t2), fabs(t3)));
        }
    CHECK(res <= 1e-13 * big, "Riccati residual %g of terms %g", res, big);
    CHECK(o.max_real < 0.0, "stable: %g", o.max_real);
    /* each broken loop closed again is A - B K */
    for (int ch = 0; ch < m; ch++) {
        double Ai[9], bi[3], ci[3];
        jp_lqr_broken_loop(n, m, A, B, o.K, ch, Ai, bi, ci);
        for (int i = 0; i < n; i++)
            for (int j = 0; j < n; j++) {
                double acl = A[i * n + j];
                for (int k = 0; k < m; k++)
                    acl -= B[i * m + k] * o.K[k * n + j];
                CHECK_ABS(Ai[i * n + j] - bi[i] * ci[j], acl, 1e-14, "broken loop closed");
            }
        struct jp_margins mg;
        CHECK(jp_lqr_margins(n, m, A, B, o.K, ch, &mg) == 0, "margins");
        /* LQR's guarantee with this R (not diagonal: none for one channel;
         * only that a gain crossover exists, finite) */
        CHECK(isfinite(mg.pm_deg) && mg.pm_deg > 0.0, "pm %g", mg.pm_deg);
    }
}

static void failures(void)
{
    struct jp_lqr o;
    /* the unstable mode 1 is not reached by the input */
    const double A[4] = {1, 0, 0, -1}, B[2] = {0, 1}, Q[4] = {1, 0, 0, 1}, R[1] = {1};
    const int st = jp_lqr(2, 1, A, B, Q, R, &o);
    CHECK(st == JP_LQR_ESOLVER || st == JP_LQR_EUNSTABLE, "unstabilisable: %d %s", st, o.reason);
    CHECK(strlen(o.reason) > 20 && strcmp(o.reason, "ok"), "reason: %s", o.reason);
    fprintf(stderr, "unstabilisable: %s\n", o.reason);
    /* a neutral mode the input does not reach */
    const double A0[4] = {0, 0, 0, -1};
    const int st0 = jp_lqr(2, 1, A0, B, Q, R, &o);
    CHECK(st0 == JP_LQR_ESOLVER || st0 == JP_LQR_EUNSTABLE, "neutral: %d %s", st0, o.reason);
    fprintf(stderr, "neutral: %s\n", o.reason);
    const double R0[1] = {0}, Rn[1] = {-1};
    CHECK(jp_lqr(2, 1, A, B, Q, R0, &o) == JP_LQR_EINPUT && strstr(o.reason, "R is not positive"),
          "R = 0: %s", o.reason);
    CHECK(jp_lqr(2, 1, A, B, Q, Rn, &o) == JP_LQR_EINPUT, "R < 0: %s", o.reason);
    const double Qi[4] = {1, 2, 2, 1};
    CHECK(jp_lqr(2, 1, A, B, Qi, R, &o) == JP_LQR_EINPUT && strstr(o.reason, "semidefinite"),
          "Q indefinite: %s", o.reason);
    const double Qa[4] = {1, 0.5, 0, 1};
    CHECK(jp_lqr(2, 1, A, B, Qa, R, &o) == JP_LQR_EINPUT && strstr(o.reason, "symmetric"),
          "Q asymmetric: %s", o.reason);
    const double An[4] = {1, NAN, 0, -1};
    CHECK(jp_lqr(2, 1, An, B, Q, R, &o) == JP_LQR_EINPUT && strstr(o.reason, "A has"),
          "NaN: %s", o.reason);
    CHECK(jp_lqr(0, 1, A, B, Q, R, &o) == JP_LQR_EINPUT, "n = 0: %s", o.reason);
    CHECK(jp_lqr(2, JP_LQR_MAXU + 1, A, B, Q, R, &o) == JP_LQR_EINPUT, "m too big: %s", o.reason);
}

int main(void)
{
    double_integrator();
    badly_scaled();
    scalar();
    third_order();
    coupled();
    failures();
    return check_done("lqr");
}
