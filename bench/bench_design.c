/* Benchmark: jp-design's work per operating point (level flight, p11,
 * 0..28 m/s in steps of 2): the trim (warm-started along the curve), the
 * linearisation, the LQR design (SLICOT's Riccati solution, K, the closed
 * loop's roots) and the four channels' margins; and the design and
 * margins alone.  The Bryson weights of jp-design's defaults.
 * Run: meson test -C build --benchmark -v */
#include <math.h>
#include <string.h>

#include "benchlib.h"

#define NP 15

/* the rigid design model's A, B, Q, R of lin */
static int design_problem(const struct jp_model *m, const struct jp_linear *L, double *A,
                          double *B, double *Q, double *R, int *nu)
{
    int xi[JP_LIN_MAXN], ui[JP_MAX_NU];
    const int n = jp_reduced_indices(L, JP_RED_RIGID9, xi, ui, nu);
    const struct jp_layout *lay = jp_model_layout(m);
    memset(Q, 0, sizeof(double) * (size_t)(n * n));
    memset(R, 0, sizeof(double) * (size_t)(*nu * *nu));
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < n; j++)
            A[i * n + j] = L->A[xi[i]][xi[j]];
        for (int j = 0; j < *nu; j++)
            B[i * *nu + j] = L->B[xi[i]][ui[j]];
        const double r = xi[i] <= JP_W ? 1.0 : xi[i] < JP_PSI ? 0.1
                         : 0.1 * lay->engine[xi[i] - JP_PE].power_max;
        Q[i * n + i] = (1.0 / r) * (1.0 / r);
    }
    for (int j = 0; j < *nu; j++) {
        const double r = 0.5 * (lay->control[ui[j]].hi - lay->control[ui[j]].lo);
        R[j * *nu + j] = (1.0 / r) * (1.0 / r);
    }
    return n;
}

int main(void)
{
    struct jp_model *m = bench_model("p11");
    static struct jp_linear L[NP];
    static struct jp_lqr D;
    struct jp_trim_result tr[NP];
    double A[NP][JP_LIN_MAXN * JP_LIN_MAXN], B[NP][JP_LIN_MAXN * JP_MAX_NU];
    double Q[JP_LIN_MAXN * JP_LIN_MAXN], R[JP_MAX_NU * JP_MAX_NU];
    int n = 0, nu = 0, failed = 0;
    double best = 1e30, best_design = 1e30;
    for (int rep = 0; rep < 20; rep++) {
        const double t0 = bench_now();
        for (int k = 0; k < NP; k++) {
            struct jp_opspec s;
            jp_opspec_init(&s, m, JP_TRIM_LEVEL_SPEED);
            s.speed = 2.0 * k;
            jp_trim(m, &s, k ? &tr[k - 1] : NULL, &tr[k]);
            jp_linearise(m, tr[k].x, tr[k].u, JP_STENCIL_4, NULL, 0, &L[k]);
            n = design_problem(m, &L[k], A[k], B[k], Q, R, &nu);
            failed += jp_lqr(n, nu, A[k], B[k], Q, R, &D) != JP_LQR_OK;
            for (int c = 0; c < nu; c++) {
                struct jp_margins mg;
                failed += jp_lqr_margins(n, nu, A[k], B[k], D.K, c, &mg) != 0;
            }
        }
        const double dt = (bench_now() - t0) / NP * 1e6;
        if (dt < best)
            best = dt;
        /* the design and margins alone, on the same matrices */
        const double t1 = bench_now();
        for (int k = 0; k < NP; k++) {
            failed += jp_lqr(n, nu, A[k], B[k], Q, R, &D) != JP_LQR_OK;
            for (int c = 0; c < nu; c++) {
                struct jp_margins mg;
                failed += jp_lqr_margins(n, nu, A[k], B[k], D.K, c, &mg) != 0;
            }
        }
        const double dd = (bench_now() - t1) / NP * 1e6;
        if (dd < best_design)
            best_design = dd;
    }
    printf("jp-design per point (p11 0..28 m/s, 15 points: warm trim + linearisation + LQR + "
           "%d channels' margins): %.1f us\n", nu, best);
    printf("LQR (SLICOT SB02OD, K, closed-loop roots) + margins alone: %.1f us per point\n",
           best_design);
    jp_model_free(m);
    if (failed) {
        fprintf(stderr, "bench_design: %d designs or margins failed\n", failed);
        return 1;
    }
    return 0;
}
