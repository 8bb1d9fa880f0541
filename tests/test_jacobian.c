/* The linearisation's A and B against an accurate reference Jacobian,
 * each entry within its own stated error bound (errA, errB).
 *
 * The reference is Ridders' method (Ridders 1982; Numerical Recipes 5.7):
 * central differences at steps h0, h0/1.4, h0/1.4^2, ... extrapolated to
 * step zero in a Richardson tableau kept in long double, per entry, with
 * the tableau's own error estimate errR (the smallest difference between
 * an extrapolation and its neighbours, at the level whose estimate is
 * best), from three or four starting steps.  Its steps start at 0.3 of each state's characteristic size
 * (jp_linear_sizes), a thousand times jp_linearise's, so that the rounding
 * of f (about 1e-16 of its terms) is divided by large steps and the
 * truncation is removed by extrapolation instead of by a small step: for
 * the smooth entries errR is 1e-12 to 1e-10 of the column's scale, where
 * errA is 1e-10 to 1e-7.
 *
 * The statement tested: |A_ij - R_ij| <= errA_ij + errR_ij for every entry
 * (and the same for B), at the speed envelope's trims of all five
 * aircraft and at random flight states of p11 away from the gear.  A bound
 * that held only because the reference is vague would say nothing, so the
 * test also counts the entries where the reference is sharp (errR below a
 * tenth of errA) and requires most of the non-zero entries to be such.
 * Where f has a kink within the reference's large steps (the CP-height
 * cap, a vane's stall), errR is large: the entry is counted as not sharp.
 * Today's worst entry is at 0.67 of its bound (the envelope) and 0.11
 * (the random states); with errA and errB made ten times smaller the test
 * fails at 8 entries.  It found two false bounds, both fixed with it: the
 * vane tables' negative side ended at 0 with a jump of rounding's size
 * (2.5e-13 in p11's hover B against a bound of 1.4e-13), and a one-sided
 * entry whose sides disagree claimed only the chosen side's error.
 * Usage: test_jacobian */
#include <string.h>

#include "check.h"

#define NTAB 12
#define CON 1.4L

struct tally {
    long entries, nonzero, sharp, failed;
    double worst; /* max |A - R| / (errA + errR) */
    double worst_ratio_sharp; /* max |A - R| / errA where sharp */
};

/* Ridders' derivative of f (all rows) along input column j of x (j < nx)
 * or u (j >= nx): R[i], errR[i] */
static int ridders(const struct jp_model *m, const double *x0, const double *u0, int j,
                   double h0, double *R, double *errR)
{
    const int nx = jp_model_nx(m), nu = jp_model_nu(m);
    long double a[NTAB][NTAB][JP_MAX_NX];
    double best_err[JP_MAX_NX];
    for (int i = 0; i < nx; i++) {
        best_err[i] = INFINITY;
        R[i] = NAN;
    }
    long double h = h0;
    for (int p = 0; p < NTAB; p++, h /= CON) {
        double x[JP_MAX_NX], u[JP_MAX_NU], fp[JP_MAX_NX], fm[JP_MAX_NX];
        memcpy(x, x0, sizeof(double) * (size_t)nx);
        memcpy(u, u0, sizeof(double) * (size_t)nu);
        double *v = j < nx ? &x[j] : &u[j - nx];
        const double c = *v;
        const double hp = (double)h;
        *v = c + hp;
        const double up = *v - c; /* the step as represented */
        if (jp_f(m, x, u, fp, NULL) != JP_OK)
            return -1;
        *v = c - hp;
        const double dn = c - *v;
        if (jp_f(m, x, u, fm, NULL) != JP_OK)
            return -1;
        for (int i = 0; i < nx; i++)
            a[p][0][i] = ((long double)fp[i] - fm[i]) / ((long double)up + dn);
        long double fac = CON * CON;
        for (int q = 1; q <= p; q++, fac *= CON * CON)
            for (int i = 0; i < nx; i++) {
                a[p][q][i] = (a[p][q - 1][i] * fac - a[p - 1][q - 1][i]) / (fac - 1.0L);
                const long double e1 = fabsl(a[p][q][i] - a[p][q - 1][i]);
                const long double e2 = fabsl(a[p][q][i] - a[p - 1][q - 1][i]);
                const double e = (double)(e1 > e2 ? e1 : e2);
                if (e <= best_err[i]) {
                    best_err[i] = e;
                    R[i] = (double)a[p][q][i];
                }
            }
        /* (Numerical Recipes stops when the tableau's higher order gets
         * worse by a factor 2; each row here keeps its best anyway) */
    }
    for (int i = 0; i < nx; i++)
        errR[i] = best_err[i];
    return 0;
}

/* every entry of L against the reference at its point */
static void compare(const struct jp_model *m, const struct jp_linear *L, const char *what,
                    struct tally *t)
{
    const int nx = jp_model_nx(m), nu = jp_model_nu(m);
    double xs[JP_MAX_NX], us[JP_MAX_NU];
    jp_linear_sizes(m, xs, us);
    for (int j = 0; j < nx + nu; j++) {
        const double size = j < nx ? xs[j] : us[j - nx];
        /* from three starting steps, 0.3, 0.03 and 0.003 of the size (the
         * velocities' four 3e-3 to 3e-6: the model is only C1 where a
         * component crosses zero, and at a trim one is near): a kink within
         * the larger steps spoils their tableau, the smaller ones step past
         * it less.  Each entry takes the sharpest,
         * its error widened where another start disagrees with it by more
         * than that start's own error (a tableau can look sharp by chance) */
        double Rk[6][JP_MAX_NX], ek[6][JP_MAX_NX];
        int nk = 0;
        const int velocity = j < 3; /* u, v, w */
        for (double c = velocity ? 3e-3 : 0.3; nk < (velocity ? 4 : 3); c *= 0.1)
            if (ridders(m, L->x0, L->u0, j, c * size, Rk[nk], ek[nk]) == 0)
                nk++;
            else
                break;
        const int got = nk > 0;
        double R[JP_MAX_NX], errR[JP_MAX_NX];
        for (int i = 0; i < nx && got; i++) {
            int b = 0;
            for (int k = 1; k < nk; k++)
                if (ek[k][i] < ek[b][i])
                    b = k;
            R[i] = Rk[b][i];
            errR[i] = ek[b][i];
            for (int k = 0; k < nk; k++)
                errR[i] = fmax(errR[i], fabs(Rk[k][i] - R[i]) - ek[k][i]);
        }
        if (!got) {
            CHECK(0, "%s: the reference's steps in column %d leave the model's domain", what, j);
            continue;
        }
        for (int i = 0; i < nx; i++) {
            const double v = j < nx ? L->A[i][j] : L->B[i][j - nx];
            const double e = j < nx ? L->errA[i][j] : L->errB[i][j - nx];
            const double d = fabs(v - R[i]);
            t->entries++;
            if (v != 0.0 || R[i] != 0.0)
                t->nonzero++;
            const int sharp = errR[i] <= 0.1 * e && (v != 0.0 || R[i] != 0.0);
            t->sharp += sharp;
            if (e + errR[i] > 0.0)
                t->worst = fmax(t->worst, d / (e + errR[i]));
            if (sharp)
                t->worst_ratio_sharp = fmax(t->worst_ratio_sharp, d / e);
            if (!(d <= e + errR[i])) {
                t->failed++;
                CHECK(0, "%s: %s[%d][%d] = %.17g, reference %.17g +- %.3g: off by %.3g, "
                         "beyond its bound %.3g", what, j < nx ? "A" : "B", i,
                      j < nx ? j : j - nx, v, R[i], errR[i], d, e);
            }
        }
    }
}

static void envelope(const char *name, double climb_general, int min_points, struct tally *t)
{
    struct jp_model *m = check_model(name);
    struct jp_opspec s;
    jp_opspec_init(&s, m, climb_general ? JP_TRIM_GENERAL : JP_TRIM_LEVEL_SPEED);
    struct jp_trim_result r, last;
    int have = 0, n = 0;
    for (double V = 0.0; V <= 28.0; V += 2.0) {
        jp_opspec_set_value(&s, V);
        jp_trim(m, &s, have ? &last : NULL, &r);
        if (r.status != JP_TRIM_CONVERGED)
            continue;
        last = r;
        have = 1;
        struct jp_linear L;
        if (jp_linearise(m, r.x, r.u, JP_STENCIL_4, NULL, 0, &L) != JP_OK)
            continue;
        char what[96];
        snprintf(what, sizeof what, "%s at %g m/s", name, V);
        compare(m, &L, what, t);
        n++;
    }
    CHECK(n >= min_points, "%s: only %d of the envelope's points trim", name, n);
    jp_model_free(m);
}

static void random_states(struct tally *t)
{
    struct jp_model *m = check_model("p11");
    unsigned long long seed = 20261224;
    for (int k = 0; k < 60; k++) {
        double x[JP_NX] = {0}, u[JP_NU];
        x[JP_U] = check_rand(&seed, -25, 25);
        x[JP_V] = check_rand(&seed, -8, 8);
        x[JP_W] = check_rand(&seed, -8, 8);
        for (int i = JP_P; i <= JP_R; i++)
            x[i] = check_rand(&seed, -1, 1);
        x[JP_PHI] = check_rand(&seed, -0.8, 0.8);
        x[JP_THETA] = check_rand(&seed, -1.0, 1.0);
        x[JP_PSI] = check_rand(&seed, -3, 3);
        x[JP_ZG] = check_rand(&seed, -200, -20); /* well above the gear */
        x[JP_PE] = check_rand(&seed, 30000, 140000);
        for (int i = 0; i < 3; i++)
            u[i] = check_rand(&seed, -0.4, 0.4);
        u[JP_THR] = check_rand(&seed, 0.2, 0.9);
        struct jp_linear L;
        if (jp_linearise(m, x, u, JP_STENCIL_4, NULL, 0, &L) != JP_OK)
            continue;
        char what[64];
        snprintf(what, sizeof what, "p11 random state %d", k);
        compare(m, &L, what, t);
    }
    jp_model_free(m);
}

static void report(const char *what, const struct tally *t)
{
    printf("%s: %ld entries (%ld non-zero), %ld with a sharp reference, %ld beyond their bound; "
           "worst |A - R| / (errA + errR) %.3g, worst |A - R| / errA where sharp %.3g\n", what,
           t->entries, t->nonzero, t->sharp, t->failed, t->worst, t->worst_ratio_sharp);
    CHECK(t->sharp >= t->nonzero / 2, "%s: a sharp reference for only %ld of %ld non-zero entries",
          what, t->sharp, t->nonzero);
}

int main(void)
{
    gsl_set_error_handler_off();
    struct tally env = {0}, rnd = {0};
    envelope("p11", 0, 15, &env);
    envelope("p11-original", 0, 2, &env); /* needs more power beyond 2 m/s */
    envelope("quad", 1, 10, &env);
    envelope("single-duct", 1, 5, &env);
    envelope("tandem", 1, 5, &env);
    report("envelope", &env);
    random_states(&rnd);
    report("random states", &rnd);
    return check_done("test_jacobian");
}
