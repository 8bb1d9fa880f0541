/* Benchmark: linearisation + eigenvalues + modes per operating point
 * (level flight at 14 m/s), and the whole envelope of 15 speeds (0..28
 * m/s) with trims and mode tracking.
 * Run: meson test -C build --benchmark -v
 * bench_lin N: only N linearisations + modes of the point, untimed, for
 *   valgrind --tool=callgrind --toggle-collect=jp_linearise
 *   --toggle-collect=jp_reduce --toggle-collect=jp_modes_compute
 *   (the instructions per point are the total over N) */
#include <math.h>
#include <stdio.h>
#include <time.h>

#include <gsl/gsl_errno.h>

#include "benchlib.h"

int main(int argc, char **argv)
{
    struct jp_model *m = bench_model("p11");
    struct jp_opspec s;
    jp_opspec_init(&s, m, JP_TRIM_LEVEL_SPEED);
    s.speed = 14.0;
    struct jp_trim_result r;
    jp_trim(m, &s, NULL, &r);
    double xs[JP_MAX_NX], us[JP_MAX_NU], size[JP_MAX_NX];
    jp_linear_sizes(m, xs, us);
    static struct jp_linear L;
    jp_linearise(m, r.x, r.u, JP_STENCIL_4, NULL, 0, &L);
    int xi[JP_MAX_NX], ui[JP_MAX_NU], nu;
    const int n = jp_reduced_indices(&L, JP_RED_RIGID9, xi, ui, &nu);
    for (int k = 0; k < n; k++)
        size[k] = xs[xi[k]];
    static struct jp_modes ms;
    if (argc > 1) {
        const int N = atoi(argv[1]);
        for (int k = 0; k < N; k++) {
            double A[JP_NX * JP_NX];
            jp_linearise(m, r.x, r.u, JP_STENCIL_4, NULL, 0, &L);
            jp_reduce(&L, JP_RED_RIGID9, A, NULL, &nu);
            jp_modes_compute(n, A, xi, size, &ms);
        }
        printf("%d linearisations + modes at 14 m/s: %d modes\n", N, ms.n_modes);
        jp_model_free(m);
        return 0;
    }
    double best = 1e30;
    int fe = 0;
    for (int rep = 0; rep < 20; rep++) {
        const int N = 200;
        const double t0 = bench_now();
        for (int k = 0; k < N; k++) {
            double A[JP_NX * JP_NX];
            jp_linearise(m, r.x, r.u, JP_STENCIL_4, NULL, 0, &L);
            jp_reduce(&L, JP_RED_RIGID9, A, NULL, &nu);
            jp_modes_compute(n, A, xi, size, &ms);
        }
        const double dt = (bench_now() - t0) / N * 1e6;
        if (dt < best)
            best = dt;
        fe = L.fevals;
    }
    printf("linearise (4-point, 13 states + 4 inputs, %d f evaluations) + eigenvalues + modes: "
           "%.2f us per operating point\n", fe, best);
    double v[15];
    for (int k = 0; k < 15; k++)
        v[k] = 2.0 * k;
    static struct jp_envelope_point P[15];
    for (int t = 0; t < 2; t++) {
        const double step = t ? 0.1 : 0.0;
        best = 1e30;
        for (int rep = 0; rep < 10; rep++) {
            const double t0 = bench_now();
            jp_envelope(m, &s, v, 15, step, JP_RED_RIGID9, P);
            const double dt = (bench_now() - t0) * 1e3;
            if (dt < best)
                best = dt;
        }
        printf("envelope of 15 speeds 0..28 m/s (trims, linearisations, modes, tracking step "
               "%g m/s): %.3f ms\n", step, best);
    }
    jp_model_free(m);
    return 0;
}
