/* Benchmark: trims of the Figure-12 curve (31 points, p11), warm-started
 * along the curve and from cold, in us per point and f evaluations per
 * trim.  Run: meson test -C build --benchmark -v */
#include <math.h>
#include <string.h>
#include <stdio.h>
#include <time.h>

#include <gsl/gsl_errno.h>

#include "benchlib.h"

int main(int argc, char **argv)
{
    const char *ac = argc > 1 ? argv[1] : "p11";
    struct jp_model *m = bench_model(ac);
    struct jp_opspec s;
    jp_opspec_init(&s, m, JP_TRIM_LEVEL_PITCH);
    if (argc > 2) {
        /* bench_trim AIRCRAFT warm|warmonly|cold N: N curves, untimed, for
         * valgrind --tool=callgrind --toggle-collect=jp_trim (what a trim
         * costs beyond its f evaluations); warmonly: each curve's first
         * point warm from the last curve's first (the first curve's cold) */
        const int cold = strcmp(argv[2], "cold") == 0, only = strcmp(argv[2], "warmonly") == 0;
        const long N = argc > 3 ? atol(argv[3]) : 10;
        long fe = 0, n = 0;
        struct jp_trim_result first;
        for (long rep = 0; rep < N; rep++) {
            struct jp_trim_result r, last;
            for (int d = 0; d <= 30; d++) {
                s.theta = -d * M_PI / 180.0;
                const struct jp_trim_result *w = d && !cold ? &last
                    : (only && rep ? &first : NULL);
                jp_trim(m, &s, w, &r);
                if (d == 0)
                    first = r;
                last = r;
                fe += r.fevals;
                n++;
            }
        }
        printf("%ld %s trims, %.2f f evaluations per trim\n", n, cold ? "cold" : "warm",
               (double)fe / n);
        jp_model_free(m);
        return 0;
    }
    for (int cold = 0; cold < 2; cold++) {
        double best = 1e30;
        long fe = 0, n = 0;
        int failed = 0;
        for (int rep = 0; rep < 30; rep++) {
            struct jp_trim_result r, last;
            const double t0 = bench_now();
            for (int d = 0; d <= 30; d++) {
                s.theta = -d * M_PI / 180.0;
                jp_trim(m, &s, d && !cold ? &last : NULL, &r);
                last = r;
                fe += r.fevals;
                n++;
                failed += r.status != JP_TRIM_CONVERGED;
            }
            const double dt = (bench_now() - t0) / 31 * 1e6;
            if (dt < best)
                best = dt;
        }
        printf("trim %s: %.2f us per point (best of 30 curves of 31 points), %.1f f "
               "evaluations per trim%s\n",
               cold ? "cold" : "warm-started along the curve", best, (double)fe / n,
               failed ? ", SOME FAILED" : "");
    }
    jp_model_free(m);
    return 0;
}
