/* Benchmark: the cost of one evaluation of f, in ns, on one core, at a
 * spread of flight states (hover, forward flight, climb, on the gear),
 * without and with the breakdown.  Run: meson test -C build --benchmark -v
 * bench_f AIRCRAFT N: only N evaluations over the same states, untimed,
 *   for valgrind --tool=callgrind --toggle-collect=jp_f (the instructions
 *   per evaluation are the total over N) */
#include <math.h>
#include <stdio.h>
#include <string.h>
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
    if (argc > 2) {
        const long N = atol(argv[2]);
        double sink = 0.0;
        for (long k = 0; k < N; k++) {
            jp_f(m, x[k % NS], u[k % NS], xd, NULL);
            sink += xd[JP_W];
        }
        printf("%ld evaluations of f over %d states (checksum %.17g)\n", N, (int)NS, sink);
        jp_model_free(m);
        return 0;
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
    /* f per duct count: the jetpack's ducts, vanes and engine repeated on
     * a ring of N ducts (N = 1, 2, 4, 8; three vanes each, one engine,
     * the same four controls), at the same states */
    const struct jp_layout *T = jp_model_layout(m);
    const int counts[4] = {1, 2, 4, 8};
    for (int c = 0; c < 4; c++) {
        const int N = counts[c];
        struct jp_params q = *jp_model_params(m);
        struct jp_layout *L = &q.layout;
        memset(L, 0, sizeof *L);
        L->n_ducts = N;
        L->n_engines = 1;
        L->n_vanes = 3 * N;
        L->n_controls = JP_NU;
        L->engine[0] = T->engine[0];
        for (int k = 0; k < JP_NU; k++)
            L->control[k] = T->control[k];
        for (int d = 0; d < N; d++) {
            const double a = 2.0 * M_PI * (d + 0.5) / N;
            L->duct[d] = T->duct[0];
            snprintf(L->duct[d].name, JP_NAME_LEN, "d%d", d);
            L->duct[d].position[0] = 0.6 * cos(a);
            L->duct[d].position[1] = 0.6 * sin(a);
            for (int k = 0; k < 3; k++) {
                struct jp_vane_def *V = &L->vane[3 * d + k];
                *V = T->vane[k];
                snprintf(V->name, JP_NAME_LEN, "v%d_%d", d, k);
                V->duct = d;
                L->mix[3 * d + k][k] = 1.0;
            }
        }
        L->mix[3 * N][JP_THR] = 1.0;
        q.explicit_layout = 1;
        char err[512];
        struct jp_model *mn = jp_model_new(&q, err, sizeof err);
        if (!mn) {
            fprintf(stderr, "%d ducts: %s\n", N, err);
            return 1;
        }
        const long n = 2000000;
        double sink = 0.0, best = 1e30;
        for (int rep = 0; rep < 5; rep++) {
            const double t0 = bench_now();
            for (long k = 0; k < n; k++) {
                jp_f(mn, x[k % NS], u[k % NS], xd, NULL);
                sink += xd[JP_W];
            }
            const double dt = (bench_now() - t0) / n * 1e9;
            if (dt < best)
                best = dt;
        }
        printf("f evaluation, %d duct%s (explicit layout, %d vanes): %.1f ns (best of 5 x %ld, "
               "checksum %.3g)\n", N, N == 1 ? "" : "s", 3 * N, best, n, sink);
        jp_model_free(mn);
    }
    jp_model_free(m);
    return 0;
}
