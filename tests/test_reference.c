/* Reference data: p11's and p11-original's f on 3000 random states, their
 * trims along the Figure 12 curve, the speed envelope and general steady
 * flights, and their linearisations, stored in tests/reference/ (written
 * with --write DIR: `build/tests/test_reference --write tests/reference`,
 * only for a change meant to move them, with the reason in its commit).
 * f is compared at 4e-14 of its scale (at least 1, or its largest state
 * derivative's)
 * and the trims at 1e-13: a faster f may move f's last bits (issue 33's
 * decision), by 1.6e-15 of the scale when the vane tables' negative side
 * became the positive side's mirror image.  The linearisations are not
 * stored: the finite differences amplify f's last bits (1.6e-15 in f and
 * the trims moved A by up to 8.7e-9 of its scale, and an entry of 5e-27,
 * a product of the trim's near-zero quantities, by 2 % where the trim
 * point moved by 1e-15), so a stored copy says nothing of an entry's
 * truth; tests/test_jacobian.c checks A and B against an accurate
 * reference Jacobian, each entry within its own error bound.
 * Usage: test_reference [--write DIR] */
#include <string.h>

#include "check.h"

#define NF 3000
#define TOL_F 4e-14 /* f */
#define TOL 1e-13  /* the trims */

static FILE *ref_fp;
static int writing;
static long n_compared;
static double worst, worst_of[2]; /* f, trims */

/* one number: written, or read and compared (scale: the size it is
 * relative to, at least 1) */
static void num(double v, double scale, const char *what, int k)
{
    if (writing) {
        fprintf(ref_fp, "%.17g\n", v);
        return;
    }
    double r;
    if (fscanf(ref_fp, "%lf", &r) != 1) {
        CHECK(0, "reference data ends early at %s %d", what, k);
        return;
    }
    const double s = fmax(1.0, fmax(fabs(scale), fabs(r)));
    const double e = fabs(v - r) / s;
    worst = fmax(worst, e);
    const int cat = what[0] == 'f' ? 0 : 1;
    worst_of[cat] = fmax(worst_of[cat], e);
    n_compared++;
    if (!(e <= (cat == 0 ? TOL_F : TOL)))
        CHECK(0, "%s %d: %.17g, reference %.17g (%.3g of its scale)", what, k, v, r, e);
}

static void random_state(unsigned long long *seed, double x[JP_NX], double u[JP_NU])
{
    x[JP_U] = check_rand(seed, -30, 30);
    x[JP_V] = check_rand(seed, -10, 10);
    x[JP_W] = check_rand(seed, -10, 10);
    for (int i = JP_P; i <= JP_R; i++)
        x[i] = check_rand(seed, -1, 1);
    x[JP_PHI] = check_rand(seed, -1, 1);
    x[JP_THETA] = check_rand(seed, -1.3, 1.3);
    x[JP_PSI] = check_rand(seed, -3, 3);
    x[JP_XG] = check_rand(seed, -100, 100);
    x[JP_YG] = check_rand(seed, -100, 100);
    x[JP_ZG] = check_rand(seed, -20, 0.5); /* sometimes on the gear */
    x[JP_PE] = check_rand(seed, 0, 149140);
    for (int i = 0; i < 3; i++)
        u[i] = check_rand(seed, -0.6, 0.6);
    u[JP_THR] = check_rand(seed, 0, 1);
}

static void trims(const struct jp_model *m, enum jp_trim_kind kind, int fix_pitch, double lo,
                  double hi, double step, double climb, double wind_y, double turn,
                  const char *what)
{
    struct jp_opspec s;
    jp_opspec_init(&s, m, kind);
    s.fix_pitch = fix_pitch;
    s.climb = climb;
    s.turn_rate = turn;
    struct jp_trim_result r, last;
    int have = 0, k = 0;
    for (double v = lo; v <= hi + 1e-9; v += step, k++) {
        jp_opspec_set_value(&s, v);
        jp_trim(m, &s, have ? &last : NULL, &r);
        if (jp_trim_can_start(&r)) {
            last = r;
            have = 1;
        }
        num(r.status, 1, what, k);
        if (r.status != JP_TRIM_CONVERGED)
            continue;
        for (int i = 0; i < JP_NX; i++)
            num(r.x[i], i == JP_PE ? 1e5 : 1, what, k);
        for (int i = 0; i < JP_NU; i++)
            num(r.u[i], 1, what, k);
    }
    (void)wind_y;
}

static void aircraft(const char *name, const char *dir)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s.txt", dir, name);
    ref_fp = fopen(path, writing ? "w" : "r");
    CHECK(ref_fp != NULL, "cannot open %s", path);
    if (!ref_fp)
        return;
    struct jp_model *m = check_model(name);
    unsigned long long seed = 20261214;
    for (int k = 0; k < NF; k++) {
        double x[JP_NX], u[JP_NU], xd[JP_NX];
        random_state(&seed, x, u);
        const int st = jp_f(m, x, u, xd, NULL);
        num(st, 1, "f status", k);
        double sc = 1.0;
        for (int i = 0; i < JP_NX; i++)
            sc = fmax(sc, fabs(xd[i]));
        for (int i = 0; i < JP_NX; i++)
            num(xd[i], i == JP_PE ? fabs(xd[i]) : sc, "f", k);
    }
    const double DEG = M_PI / 180.0;
    trims(m, JP_TRIM_LEVEL_PITCH, 0, -30 * DEG, 0, DEG, 0, 0, 0, "fig12 trim");
    trims(m, JP_TRIM_LEVEL_SPEED, 0, 0, 28, 2, 0, 0, 0, "speed trim");
    trims(m, JP_TRIM_GENERAL, 0, 0, 20, 5, 2, 0, 0, "climb trim");
    trims(m, JP_TRIM_GENERAL, 0, 5, 15, 5, 0, 0, 10 * DEG, "turn trim");
    jp_model_free(m);
    if (!writing) {
        double extra;
        CHECK(fscanf(ref_fp, "%lf", &extra) != 1, "%s: reference data longer than computed", name);
    }
    fclose(ref_fp);
}

int main(int argc, char **argv)
{
    gsl_set_error_handler_off();
    const char *dir = JP_TEST_REFERENCE_DIR;
    if (argc == 3 && !strcmp(argv[1], "--write")) {
        writing = 1;
        dir = argv[2];
    }
    aircraft("p11", dir);
    aircraft("p11-original", dir);
    if (!writing)
        printf("reference data: %ld numbers, worst %.3g of their scale (f %.3g, trims %.3g)\n",
               n_compared, worst, worst_of[0], worst_of[1]);
    return check_done("test_reference");
}
