/* Benchmark: the cost of one evaluation of f, in ns, on one core, at a
 * spread of flight states (hover, forward flight, climb, on the gear),
 * without and with the breakdown.  Run: meson test -C build --benchmark -v */
#include <stdio.h>
#include <time.h>

#include <gsl/gsl_errno.h>

#include "benchlib.h"

int main(int argc, char **argv)
{
    const char *ac = argc > 1 ? argv[1] : "p11";
    struct jp_model *m = bench_model(ac);
    enum { NS = 64 };
    double x[NS][JP_NX], u[NS][JP_NU], xd[JP_NX];
    for (int i = 0; i < NS; i++) {
        jp_hover_point(m, i % 8 == 0 ? 0.99 : 10.0, x[i], u[i]);
        x[i][JP_U] = 0.5 * i;
        x[i][JP_W] = 0.05 * (i % 7) - 0.1;
        x[i][JP_THETA] = -0.01 * i;
        x[i][JP_Q] = 0.01 * (i % 5);
        u[i][JP_ETA] = 0.003 * (i % 11);
    }
    for (int pass = 0; pass < 2; pass++) {
        struct jp_breakdown b;
        const long n = 2000000;
        double sink = 0.0;
        double best = 1e30;
        for (int rep = 0; rep < 5; rep++) {
            const double t0 = bench_now();
            for (long k = 0; k < n; k++) {
                jp_f(m, x[k % NS], u[k % NS], xd, pass ? &b : NULL);
                sink += xd[JP_W];
            }
            const double dt = (bench_now() - t0) / n * 1e9;
            if (dt < best)
                best = dt;
        }
        printf("f evaluation%s: %.1f ns (best of 5 x %ld, checksum %.3g)\n",
               pass ? " with breakdown" : "", best, n, sink);
    }
    jp_model_free(m);
    return 0;
}
