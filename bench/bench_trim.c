/* Benchmark: trims of the Figure-12 curve (31 points, p11), warm-started
 * along the curve and from cold, in us per point and f evaluations per
 * trim.  Run: meson test -C build --benchmark -v */
#include <math.h>
#include <stdio.h>
#include <time.h>

#include <gsl/gsl_errno.h>

#include "jetpack/jetpack.h"

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

int main(int argc, char **argv)
{
    gsl_set_error_handler_off();
    const char *ac = argc > 1 ? argv[1] : "p11";
    char path[1024], err[4096];
    struct jp_params p;
    if (jp_aircraft_find(ac, path, sizeof path, err, sizeof err)
        || jp_aircraft_load(path, NULL, 0, &p, err, sizeof err)) {
        fprintf(stderr, "%s\n", err);
        return 1;
    }
    struct jp_model *m = jp_model_new(&p, err, sizeof err);
    struct jp_opspec s;
    jp_opspec_init(&s, m, JP_TRIM_LEVEL_PITCH);
    for (int cold = 0; cold < 2; cold++) {
        double best = 1e30;
        long fe = 0, n = 0;
        int failed = 0;
        for (int rep = 0; rep < 30; rep++) {
            struct jp_trim_result r, last;
            const double t0 = now();
            for (int d = 0; d <= 30; d++) {
                s.theta = -d * M_PI / 180.0;
                jp_trim(m, &s, d && !cold ? &last : NULL, &r);
                last = r;
                fe += r.fevals;
                n++;
                failed += r.status != JP_TRIM_CONVERGED;
            }
            const double dt = (now() - t0) / 31 * 1e6;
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
