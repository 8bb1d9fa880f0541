/* Identification from trim data: synthetic measurements from a "true"
 * aircraft that differs from p11 (duct height 0.30 m instead of 0.25,
 * pitch-vane area 0.07 m^2 instead of 0.06, CP height cap 0.8 m instead of
 * 1.0), Figure 12's attitudes 0-30 deg.
 *  - without noise the truth is recovered from p11's values (1e-6);
 *  - with noise of stated size, a Monte Carlo of 50 seeds, for the trims
 *    and for a pitch-command flight: the truth lies
 *    within 2 standard errors in at least 90 % of the runs per parameter,
 *    and the reported standard errors agree with the spread within 25 %;
 *  - vane area against the vane factor (they enter only as their product)
 *    is reported as unidentifiable;
 *  - bad data: too few rows, no measured column, an unknown parameter. */
#include <string.h>

#include "check.h"

#define NROW 31

static const char *const names[3] = {"duct.position.z", "vane.pitch.area", "duct.cp_height_max"};
static const double truth[3] = {0.30, 0.07, 0.8};

enum { NMC = 50 };

/* A Monte Carlo's verdict per parameter: the truth within 2 standard errors
 * in at least 90 % of the runs, and the mean standard error within 25 % of
 * the estimates' spread. */
static void mc_check(const char *what, double est[][3], double se[][3], const int inside[3],
                     int nok)
{
    CHECK(nok >= 45, "%s: %d of %d runs converged", what, nok, NMC);
    for (int k = 0; k < 3 && nok > 1; k++) {
        double mean = 0, var = 0, mse = 0;
        for (int r = 0; r < nok; r++) {
            mean += est[r][k];
            mse += se[r][k];
        }
        mean /= nok;
        mse /= nok;
        for (int r = 0; r < nok; r++)
            var += (est[r][k] - mean) * (est[r][k] - mean);
        const double spread = sqrt(var / (nok - 1));
        printf("%s, %s: truth %g, mean %.5g, spread %.3g, mean standard error %.3g, within 2 se "
               "%d of %d\n", what, names[k], truth[k], mean, spread, mse, inside[k], nok);
        CHECK(inside[k] >= 0.9 * nok, "%s, %s: truth within 2 standard errors in %d of %d runs",
              what, names[k], inside[k], nok);
        CHECK(fabs(mse / spread - 1.0) <= 0.25, "%s, %s: standard error %.3g against the spread %.3g",
              what, names[k], mse, spread);
    }
}

/* the three free parameters, unbounded */
static void free_three(struct jp_fit_param fp[3])
{
    for (int k = 0; k < 3; k++) {
        memset(&fp[k], 0, sizeof fp[k]);
        snprintf(fp[k].name, sizeof fp[k].name, "%s", names[k]);
    }
}

/* the "true" aircraft: p11 with the truth's three values */
static struct jp_model *true_model(void)
{
    struct jp_params tp = check_params("p11");
    char err[256];
    for (int k = 0; k < 3; k++)
        CHECK(jp_params_set(&tp, names[k], truth[k], err, sizeof err) == JP_OK, "%s", err);
    struct jp_model *m = jp_model_new(&tp, err, sizeof err);
    CHECK(m != NULL, "the true aircraft: %s", err);
    return m;
}

/* one Monte Carlo run's estimates, standard errors and coverage */
static void mc_add(const struct jp_fit_result *R, double est[][3], double se[][3], int inside[3],
                   int *nok)
{
    for (int k = 0; k < 3; k++) {
        est[*nok][k] = R->estimate[k];
        se[*nok][k] = R->std_error[k];
        inside[k] += fabs(R->estimate[k] - truth[k]) <= 2.0 * R->std_error[k];
    }
    (*nok)++;
}

static double gauss(unsigned long long *s)
{
    /* Box-Muller from the check generator */
    double u1 = check_rand(s, 1e-12, 1.0), u2 = check_rand(s, 0.0, 1.0);
    return sqrt(-2.0 * log(u1)) * cos(2.0 * M_PI * u2);
}

static void make_data(double *pd, double *eta, double *air, double *thr)
{
    struct jp_params p = check_params("p11");
    struct jp_fit_param fp[3];
    free_three(fp);
    for (int i = 0; i < NROW; i++)
        pd[i] = i;
    struct jp_trim_data d = {NROW, pd, {eta, air, thr, NULL}, {0, 0, 0, 0}, JP_FIT_BY_PITCH_DOWN};
    double *pred[JP_FIT_NCOL] = {eta, air, thr, NULL};
    char why[256];
    CHECK(jp_fit_predict(&p, fp, 3, truth, &d, pred, why, sizeof why) == 0, "truth: %s", why);
}

/* a pitch-command flight: 10 deg nose down at 2 s, back at 9 s, 16 s at
 * 10 Hz; the attitude controller; measured theta, q, u, w and eta */
#define NF 161
static void flight(struct jp_flight_data *f, double *cmdp, double **meas)
{
    memset(f, 0, sizeof *f);
    f->n = NF;
    f->dt = 0.1;
    f->mode = JP_CTL_ATTITUDE;
    for (int k = 0; k < NF; k++)
        cmdp[k] = k * 0.1 >= 2.0 && k * 0.1 < 9.0 ? -10.0 * M_PI / 180.0 : 0.0;
    f->cmd[1] = cmdp;
    for (int c = 0; c < 5; c++)
        f->meas[c] = meas[c];
}

static void flight_fit(void)
{
    struct jp_params p11 = check_params("p11");
    struct jp_fit_param fp[3];
    free_three(fp);
    static double cmdp[NF], m[5][NF];
    double *meas[5] = {m[0], m[1], m[2], m[3], m[4]};
    struct jp_flight_data f;
    flight(&f, cmdp, meas);
    double *pred[JP_FF_NCOL] = {m[0], m[1], m[2], m[3], m[4], NULL};
    char why[256];
    CHECK(jp_fit_simulate(&p11, fp, 3, truth, &f, pred, why, sizeof why) == 0, "truth flight: %s", why);
    const double sg[5] = {0.2, 0.01, 0.1, 0.05, 0.5};
    for (int c = 0; c < 5; c++)
        f.sigma[c] = sg[c];
    struct jp_fit_result R;
    CHECK(jp_fit(&p11, fp, 3, NULL, &f, &R) == JP_FIT_OK, "flight fit: %s", R.reason);
    for (int k = 0; k < 3; k++)
        CHECK_REL(R.estimate[k], truth[k], 1e-6, "noise-free flight estimate");
    printf("flight, noise free: %d iterations, %d simulations, estimates %.9g %.9g %.9g (se %.3g %.3g %.3g)\n",
           R.iterations, R.fevals, R.estimate[0], R.estimate[1], R.estimate[2], R.std_error[0],
           R.std_error[1], R.std_error[2]);
    /* Monte Carlo: the same noise-free flight with noise of sg, 50 seeds */
    static double clean[5][NF], noisy[5][NF];
    memcpy(clean, m, sizeof clean);
    double est[NMC][3], se[NMC][3];
    int inside[3] = {0, 0, 0}, nok = 0;
    unsigned long long seed = 777;
    for (int c = 0; c < 5; c++)
        f.meas[c] = noisy[c];
    for (int r = 0; r < NMC; r++) {
        for (int c = 0; c < 5; c++)
            for (int k = 0; k < NF; k++)
                noisy[c][k] = clean[c][k] + sg[c] * gauss(&seed);
        if (jp_fit(&p11, fp, 3, NULL, &f, &R) != JP_FIT_OK) {
            CHECK(0, "flight seed %d: %s", r, R.reason);
            continue;
        }
        mc_add(&R, est, se, inside, &nok);
    }
    mc_check("flight", est, se, inside, nok);
    /* the answer of noisy data does not move when every noise is scaled
     * by 1 +- 1e-10 ... 1e-7 (the weighted least-squares problem is the
     * same) by more than the simulations' own noise allows: the Jacobian's
     * differences are wide enough that the noise does not steer the fit
     * (forward differences at 1e-6 moved the identification study's
     * estimates by 2e-4 and standard errors by 3 %).  That noise's floor:
     * each residual carries the integrator's 1e-10 of its value, about
     * 1e-8 of its noise here, so chi^2 (about n = 3000 terms of size 1)
     * is uncertain by about 2 sqrt(n) 1e-8 = 1e-6, and its minimum, where
     * chi^2 rises by (d/se)^2, by about 1e-3 standard errors.  Measured over
     * these seven scales: estimates moved by up to 5e-4 standard errors (1e-5
     * of themselves) and standard errors by up to 1.6e-4 of themselves, with
     * f's last bits as they are now and as they were before the vane
     * tables' mirror image (a 1e-6 bound of one scale held by chance: other
     * scales moved the old build's estimates by up to 8e-6).  The bounds:
     * 2e-3 standard errors and 1e-3 of the standard error. */
    struct jp_fit_result R2;
    CHECK(jp_fit(&p11, fp, 3, NULL, &f, &R) == JP_FIT_OK, "noisy flight: %s", R.reason);
    const double scales[7] = {1 + 1e-10, 1 - 1e-10, 1 + 3e-10, 1 + 1e-9, 1 - 1e-9, 1 + 1e-8, 1 + 1e-7};
    double worst_d = 0.0, worst_s = 0.0;
    for (int q = 0; q < 7; q++) {
        for (int c = 0; c < 5; c++)
            f.sigma[c] = sg[c] * scales[q];
        CHECK(jp_fit(&p11, fp, 3, NULL, &f, &R2) == JP_FIT_OK, "noisy flight, noise scaled: %s",
              R2.reason);
        for (int k = 0; k < 3; k++) {
            const double d = fabs(R2.estimate[k] - R.estimate[k]) / R.std_error[k];
            const double ds = fabs(R2.std_error[k] / R.std_error[k] - 1.0);
            worst_d = fmax(worst_d, d);
            worst_s = fmax(worst_s, ds);
            CHECK(d <= 2e-3, "every noise scaled by %.10g: estimate %d moved by %.3g standard "
                             "errors", scales[q], k, d);
            CHECK(ds <= 1e-3, "every noise scaled by %.10g: standard error %d moved by %.3g of "
                              "itself", scales[q], k, ds);
        }
    }
    printf("noise scaled by 1 +- 1e-10 ... 1e-7: estimates moved by up to %.3g standard errors, "
           "standard errors by up to %.3g of themselves\n", worst_d, worst_s);
    for (int c = 0; c < 5; c++)
        f.sigma[c] = sg[c];
    /* flight data without samples is refused */
    struct jp_flight_data bad = f;
    bad.n = 1;
    CHECK(jp_fit(&p11, fp, 3, NULL, &bad, &R) == JP_FIT_EINVAL, "one sample: %s", R.reason);
}

/* The same truth's trims given at their airspeeds: the model trims at each
 * row's airspeed and the pitch attitude becomes a measured column; the
 * truth is recovered as from the attitudes, and the operating point
 * itself is refused as a measured column. */
static void by_airspeed(double *pd, double *eta, double *air, double *thr)
{
    struct jp_params p11 = check_params("p11");
    struct jp_fit_param fp[3];
    free_three(fp);
    struct jp_trim_data d = {NROW, air, {eta, NULL, thr, pd}, {0.5, 0, 0.005, 0.2},
                             JP_FIT_BY_AIRSPEED};
    /* the model at the truth, by airspeed, gives back the attitudes */
    double e2[NROW], t2[NROW], p2[NROW];
    double *pred[JP_FIT_NCOL] = {e2, NULL, t2, p2};
    char why[256];
    CHECK(jp_fit_predict(&p11, fp, 3, truth, &d, pred, why, sizeof why) == 0, "by airspeed: %s", why);
    for (int i = 0; i < NROW; i++) {
        CHECK_ABS(p2[i], pd[i], 1e-7, "pitch-down attitude back from the trim at its airspeed");
        CHECK_ABS(e2[i], eta[i], 1e-7, "eta back from the trim at its airspeed");
    }
    struct jp_fit_result R;
    CHECK(jp_fit_trim(&p11, fp, 3, &d, &R) == JP_FIT_OK, "fit by airspeed: %s", R.reason);
    for (int k = 0; k < 3; k++)
        CHECK_REL(R.estimate[k], truth[k], 1e-6, "noise-free estimate by airspeed");
    printf("by airspeed, noise free: %d iterations, estimates %.9g %.9g %.9g\n", R.iterations,
           R.estimate[0], R.estimate[1], R.estimate[2]);
    struct jp_trim_data both = d;
    both.meas[JP_FIT_AIRSPEED] = air;
    CHECK(jp_fit_trim(&p11, fp, 3, &both, &R) == JP_FIT_EINVAL && strstr(R.reason, "operating point"),
          "the operating point as a measured column: %s", R.reason);
}

/* Equation error with measured derivatives: states and controls spread
 * about forward flight, their derivatives the true aircraft's f; the
 * residuals vanish at the truth, which is recovered from p11's values.
 * Without derivatives and with too few samples: refused. */
static void equation_error(void)
{
    struct jp_params p11 = check_params("p11");
    struct jp_fit_param fp[3];
    free_three(fp);
    struct jp_model *tm = true_model();
    enum { NS = 200 };
    static double x[NS * JP_NX], u[NS * JP_NU], xd[NS * JP_NX];
    unsigned long long seed = 7;
    for (int k = 0; k < NS; k++) {
        double *xk = x + k * JP_NX, *uk = u + k * JP_NU;
        memset(xk, 0, sizeof(double) * JP_NX);
        xk[JP_U] = check_rand(&seed, 0, 25);
        xk[JP_W] = check_rand(&seed, -2, 2);
        xk[JP_Q] = check_rand(&seed, -0.5, 0.5);
        xk[JP_THETA] = check_rand(&seed, -0.5, 0.1);
        xk[JP_ZG] = -100;
        xk[JP_PE] = check_rand(&seed, 0.6, 0.9) * p11.power_max;
        uk[JP_XI] = uk[JP_ZETA] = 0;
        uk[JP_ETA] = check_rand(&seed, -0.2, 0.2);
        uk[JP_THR] = xk[JP_PE] / p11.power_max;
        CHECK(jp_f(tm, xk, uk, xd + k * JP_NX, NULL) == JP_OK, "truth f at sample %d", k);
    }
    jp_model_free(tm);
    struct jp_state_data e;
    memset(&e, 0, sizeof e);
    e.n = NS;
    e.dt = 0.01;
    e.x = x;
    e.u = u;
    e.xdot = xd;
    e.use[JP_EE_UDOT] = e.use[JP_EE_WDOT] = e.use[JP_EE_QDOT] = 1;
    struct jp_fit_result R;
    CHECK(jp_fit_all(&p11, fp, 3, NULL, NULL, &e, &R) == JP_FIT_OK, "equation error: %s", R.reason);
    for (int k = 0; k < 3; k++)
        CHECK_REL(R.estimate[k], truth[k], 1e-6, "equation-error estimate, exact derivatives");
    CHECK(R.n_used[JP_FIT_NCOL + JP_FF_NCOL + JP_EE_QDOT] == NS
              && R.n_used[JP_FIT_NCOL + JP_FF_NCOL + JP_EE_VDOT] == 0,
          "equations used: q_dot %d, v_dot %d", R.n_used[JP_FIT_NCOL + JP_FF_NCOL + JP_EE_QDOT],
          R.n_used[JP_FIT_NCOL + JP_FF_NCOL + JP_EE_VDOT]);
    CHECK(R.rms[JP_FIT_NCOL + JP_FF_NCOL + JP_EE_QDOT] < 1e-9, "q_dot residual at the truth: %g",
          R.rms[JP_FIT_NCOL + JP_FF_NCOL + JP_EE_QDOT]);
    printf("equation error, exact derivatives: %d iterations, estimates %.9g %.9g %.9g\n",
           R.iterations, R.estimate[0], R.estimate[1], R.estimate[2]);
    /* central differences need three samples */
    e.xdot = NULL;
    e.n = 2;
    CHECK(jp_fit_all(&p11, fp, 3, NULL, NULL, &e, &R) == JP_FIT_EINVAL && strstr(R.reason, "3 samples"),
          "two samples without derivatives: %s", R.reason);
    /* no equation chosen */
    e.xdot = xd;
    e.n = NS;
    memset(e.use, 0, sizeof e.use);
    CHECK(jp_fit_all(&p11, fp, 3, NULL, NULL, &e, &R) == JP_FIT_EINVAL, "no equation: %s", R.reason);
}

/* Open loop: the true aircraft's hover trim controls with a pitch-vane
 * doublet, replayed from its hover for 4 s at 50 Hz, measured theta, q, u,
 * w; the truth is recovered from p11's values.  Without the controls or
 * the initial state the replay is refused. */
static void open_loop(void)
{
    struct jp_params p11 = check_params("p11");
    struct jp_fit_param fp[3];
    free_three(fp);
    struct jp_model *tm = true_model();
    struct jp_opspec s;
    jp_opspec_init(&s, tm, JP_TRIM_LEVEL_PITCH);
    struct jp_trim_result tr;
    CHECK(jp_trim(tm, &s, NULL, &tr) == JP_TRIM_CONVERGED, "truth hover: %s", tr.reason);
    jp_model_free(tm);
    enum { N = 201 };
    static double ctl[JP_NU][N], m[4][N];
    for (int k = 0; k < N; k++) {
        const double t = k * 0.02;
        for (int a = 0; a < JP_NU; a++)
            ctl[a][k] = tr.u[a];
        ctl[JP_ETA][k] += t >= 1.0 && t < 1.5 ? 0.05 : (t >= 1.5 && t < 2.0 ? -0.05 : 0.0);
    }
    struct jp_flight_data f;
    memset(&f, 0, sizeof f);
    f.n = N;
    f.dt = 0.02;
    f.mode = JP_CTL_NONE;
    f.hold = 1;
    for (int a = 0; a < JP_NU; a++)
        f.ctl[a] = ctl[a];
    f.x0 = tr.x;
    for (int c = 0; c < 4; c++)
        f.meas[c] = m[c];
    double *pred[JP_FF_NCOL] = {m[0], m[1], m[2], m[3], NULL, NULL};
    char why[256];
    CHECK(jp_fit_simulate(&p11, fp, 3, truth, &f, pred, why, sizeof why) == 0, "truth, open loop: %s", why);
    double dmax = 0;
    for (int k = 0; k < N; k++)
        dmax = fmax(dmax, fabs(m[0][k] - m[0][0]));
    CHECK(dmax > 0.5, "the doublet moves the attitude: %g deg at most", dmax);
    struct jp_fit_result R;
    CHECK(jp_fit(&p11, fp, 3, NULL, &f, &R) == JP_FIT_OK, "open-loop fit: %s", R.reason);
    for (int k = 0; k < 3; k++)
        CHECK_REL(R.estimate[k], truth[k], 1e-6, "noise-free open-loop estimate");
    printf("open loop, noise free: %d iterations, estimates %.9g %.9g %.9g\n", R.iterations,
           R.estimate[0], R.estimate[1], R.estimate[2]);
    f.x0 = NULL;
    CHECK(jp_fit(&p11, fp, 3, NULL, &f, &R) == JP_FIT_EINVAL && strstr(R.reason, "initial state"),
          "open loop without the initial state: %s", R.reason);
}


/* The 95 % intervals, estimate +- 1.96 standard errors, cover the truth in
 * 95 % of seeded Monte Carlo runs (200 fits of 16 trims, every other
 * attitude of Figure 12's, with noise of
 * the stated size): within the binomial band, 3 standard deviations
 * (181 to 199 of 200), with the noise given and with each column's noise
 * estimated from its own residuals (one common scale for the three
 * columns of different units covered 86 %).  A fit whose stated noise or
 * model is wrong is flagged by its chi^2. */
enum { NCOV = 200, NR2 = (NROW + 1) / 2 };
static void coverage(const double *pd0, const double *eta0, const double *air0,
                     const double *thr0)
{
    double pd[NR2], eta[NR2], air[NR2], thr[NR2];
    for (int i = 0; i < NR2; i++) {
        pd[i] = pd0[2 * i];
        eta[i] = eta0[2 * i];
        air[i] = air0[2 * i];
        thr[i] = thr0[2 * i];
    }
    struct jp_params p11 = check_params("p11");
    struct jp_fit_param fp[3];
    free_three(fp);
    const double sig[3] = {0.5, 0.3, 0.005};
    for (int est = 0; est < 2; est++) {
        int inside[3] = {0, 0, 0}, nok = 0, flagged = 0;
        unsigned long long seed = 4242;
        for (int r = 0; r < NCOV; r++) {
            double e2[NR2], a2[NR2], t2[NR2];
            for (int i = 0; i < NR2; i++) {
                e2[i] = eta[i] + sig[0] * gauss(&seed);
                a2[i] = air[i] + sig[1] * gauss(&seed);
                t2[i] = thr[i] + sig[2] * gauss(&seed);
            }
            struct jp_trim_data dn = {NR2, pd, {e2, a2, t2, NULL},
                                      {est ? 0 : sig[0], est ? 0 : sig[1], est ? 0 : sig[2], 0},
                                      JP_FIT_BY_PITCH_DOWN};
            struct jp_fit_result R;
            if (jp_fit_trim(&p11, fp, 3, &dn, &R) != JP_FIT_OK) {
                CHECK(0, "coverage, seed %d: %s", r, R.reason);
                continue;
            }
            nok++;
            for (int k = 0; k < 3; k++)
                inside[k] += fabs(R.estimate[k] - truth[k]) <= 1.96 * R.std_error[k];
            flagged += R.gof == JP_FIT_GOF_TOO_LARGE || R.gof == JP_FIT_GOF_TOO_SMALL;
            CHECK(R.gof == (est ? JP_FIT_GOF_UNTESTED : R.gof) && (est || isfinite(R.p_value)),
                  "p-value only where the noise is given");
        }
        CHECK(nok == NCOV, "coverage: %d of %d fits", nok, NCOV);
        for (int k = 0; k < 3; k++) {
            printf("coverage, noise %s, %s: %d of %d inside the 95 %% interval\n",
                   est ? "estimated" : "given", names[k], inside[k], nok);
            CHECK(inside[k] >= 181 && inside[k] <= 199,
                  "coverage of the 95 %% interval, noise %s, %s: %d of %d", est ? "estimated" : "given",
                  names[k], inside[k], nok);
        }
        /* with the noise given, chi^2 outside [0.001, 0.999] in 0.2 % of
         * runs: at most 3 of 200 (a binomial tail of 1e-4) */
        if (!est)
            CHECK(flagged <= 3, "consistent data flagged in %d of %d fits", flagged, nok);
    }
    /* misstated noise: 10 times too small, 10 times too large */
    unsigned long long seed = 99;
    double e2[NR2], a2[NR2], t2[NR2];
    for (int i = 0; i < NR2; i++) {
        e2[i] = eta[i] + sig[0] * gauss(&seed);
        a2[i] = air[i] + sig[1] * gauss(&seed);
        t2[i] = thr[i] + sig[2] * gauss(&seed);
    }
    for (int m = 0; m < 2; m++) {
        const double f = m ? 10.0 : 0.1;
        struct jp_trim_data dn = {NR2, pd, {e2, a2, t2, NULL},
                                  {f * sig[0], f * sig[1], f * sig[2], 0}, JP_FIT_BY_PITCH_DOWN};
        struct jp_fit_result R;
        CHECK(jp_fit_trim(&p11, fp, 3, &dn, &R) == JP_FIT_OK, "misstated noise: %s", R.reason);
        CHECK(R.gof == (m ? JP_FIT_GOF_TOO_SMALL : JP_FIT_GOF_TOO_LARGE) && R.nwarnings >= 1
                  && strstr(R.warnings[R.nwarnings - 1], m ? "noise is overstated" : "noise is understated"),
              "noise stated %g times its size: chi^2 %g on %d (p %g), gof %s", f, R.chi2, R.dof,
              R.p_value, jp_fit_gof_name(R.gof));
    }
    /* the model wrong: the true body drag 30 % above the model's */
    struct jp_params tp = check_params("p11");
    char err[256];
    for (int k = 0; k < 3; k++)
        CHECK(jp_params_set(&tp, names[k], truth[k], err, sizeof err) == JP_OK, "%s", err);
    for (int a = 0; a < 3; a++) {
        static const char *const cda[3] = {"body.cda.x", "body.cda.y", "body.cda.z"};
        double v;
        CHECK(jp_params_get(&tp, cda[a], &v) == JP_OK, "%s", cda[a]);
        CHECK(jp_params_set(&tp, cda[a], 1.3 * v, err, sizeof err) == JP_OK, "%s", err);
    }
    double pe[NR2], pa[NR2], pt[NR2];
    double *pred[JP_FIT_NCOL] = {pe, pa, pt, NULL};
    struct jp_trim_data d0 = {NR2, pd, {pe, pa, pt, NULL}, {0, 0, 0, 0}, JP_FIT_BY_PITCH_DOWN};
    char why[256];
    CHECK(jp_fit_predict(&tp, fp, 3, truth, &d0, pred, why, sizeof why) == 0, "drag +30 %%: %s", why);
    for (int i = 0; i < NR2; i++) {
        pe[i] += sig[0] * gauss(&seed);
        pa[i] += sig[1] * gauss(&seed);
        pt[i] += sig[2] * gauss(&seed);
    }
    struct jp_trim_data dm = {NR2, pd, {pe, pa, pt, NULL}, {sig[0], sig[1], sig[2], 0},
                              JP_FIT_BY_PITCH_DOWN};
    struct jp_fit_result R;
    CHECK(jp_fit_trim(&p11, fp, 3, &dm, &R) == JP_FIT_OK, "drag +30 %%: %s", R.reason);
    CHECK(R.gof == JP_FIT_GOF_TOO_LARGE, "body drag 30 %% off, unfitted: chi^2 %g on %d (p %g) "
          "must be flagged", R.chi2, R.dof, R.p_value);
}

/* A parameter the data cannot see, a bound, a duplicate, a switch, too
 * little data. */
static void honesty(const double *pd, const double *eta, const double *air, const double *thr)
{
    struct jp_params p11 = check_params("p11");
    struct jp_trim_data d = {NROW, pd, {(double *)eta, (double *)air, (double *)thr, NULL},
                             {0.5, 0.3, 0.005, 0}, JP_FIT_BY_PITCH_DOWN};
    struct jp_fit_result R;
    static const char *const unseen[] = {"gear.stiffness", "engine.time_constant", "gyro.inertia",
                                         "mass.ixx", "controller.rate_gain_pitch"};
    for (int u = 0; u < 5; u++)
        for (int two = 0; two < 2; two++) {
            struct jp_fit_param fp[2];
            memset(fp, 0, sizeof fp);
            snprintf(fp[0].name, sizeof fp[0].name, "%s", two ? "duct.position.z" : unseen[u]);
            snprintf(fp[1].name, sizeof fp[1].name, "%s", unseen[u]);
            const int k = two;
            CHECK(jp_fit_trim(&p11, fp, 1 + two, &d, &R) == JP_FIT_OK, "%s: %s", unseen[u], R.reason);
            CHECK(R.param_status[k] == JP_FIT_NO_EFFECT && isinf(R.std_error[k]) && R.unidentifiable
                      && R.nwarnings >= 1 && strstr(R.warnings[0], unseen[u])
                      && strstr(R.warnings[0], "no effect on any fitted column"),
                  "%s (%d free): status %s, standard error %g, warning '%s'", unseen[u], 1 + two,
                  jp_fit_param_status_name(R.param_status[k]), R.std_error[k],
                  R.nwarnings ? R.warnings[0] : "");
            CHECK(isnan(R.correlation[k][k]) && R.dof == 3 * NROW - two, "%s: correlation %g, dof %d",
                  unseen[u], R.correlation[k][k], R.dof);
            if (two)
                CHECK(R.param_status[0] == JP_FIT_IDENTIFIED && isfinite(R.std_error[0])
                          && R.std_error[0] > 0,
                      "duct height beside %s: %s", unseen[u], jp_fit_param_status_name(R.param_status[0]));
        }
    /* bounds: the optimum inside is found as if unbounded; one beyond is
     * held on the bound, said so, no standard error */
    struct jp_fit_param fz;
    memset(&fz, 0, sizeof fz);
    snprintf(fz.name, sizeof fz.name, "duct.position.z");
    struct jp_trim_data d1 = d;
    double free_est;
    CHECK(jp_fit_trim(&p11, &fz, 1, &d1, &R) == JP_FIT_OK, "%s", R.reason);
    free_est = R.estimate[0];
    const double se = R.std_error[0];
    static const double lo[] = {0.25, 0.2, 0.1, 0.29}, hi[] = {0.35, 0.4, 0.29, 0.5};
    for (int b = 0; b < 4; b++) {
        fz.bounded = 1;
        fz.lo = lo[b];
        fz.hi = hi[b];
        CHECK(jp_fit_trim(&p11, &fz, 1, &d1, &R) == JP_FIT_OK, "bounds %g:%g: %s", lo[b], hi[b], R.reason);
        if (free_est > lo[b] && free_est < hi[b]) {
            CHECK_REL(R.estimate[0], free_est, 1e-8, "an optimum inside the bounds");
            CHECK_REL(R.std_error[0], se, 1e-5, "its standard error");
            CHECK(R.param_status[0] == JP_FIT_IDENTIFIED, "inside: %s", jp_fit_param_status_name(R.param_status[0]));
        } else {
            const int up = free_est >= hi[b];
            CHECK(R.estimate[0] == (up ? hi[b] : lo[b]) && isnan(R.std_error[0])
                      && R.param_status[0] == (up ? JP_FIT_AT_UPPER : JP_FIT_AT_LOWER) && R.nwarnings >= 1
                      && strstr(R.warnings[0], up ? "upper bound" : "lower bound"),
                  "optimum %g beyond %g:%g: estimate %g, standard error %g, status %s", free_est,
                  lo[b], hi[b], R.estimate[0], R.std_error[0], jp_fit_param_status_name(R.param_status[0]));
        }
    }
    /* a parameter free twice, a switch */
    struct jp_fit_param two[2];
    memset(two, 0, sizeof two);
    snprintf(two[0].name, sizeof two[0].name, "duct.position.z");
    snprintf(two[1].name, sizeof two[1].name, "duct.position.z");
    CHECK(jp_fit_trim(&p11, two, 2, &d, &R) == JP_FIT_EINVAL && strstr(R.reason, "free twice"),
          "duplicate: %s", R.reason);
    snprintf(two[0].name, sizeof two[0].name, "duct.local_velocity");
    CHECK(jp_fit_trim(&p11, two, 1, &d, &R) == JP_FIT_EINVAL && strstr(R.reason, "switch"),
          "switch: %s", R.reason);
    /* one row, its noise estimated: refused, not a standard error of 1e-16 */
    snprintf(two[0].name, sizeof two[0].name, "duct.position.z");
    snprintf(two[1].name, sizeof two[1].name, "vane.pitch.area");
    struct jp_trim_data one = {1, pd + 5, {(double *)eta + 5, (double *)air + 5, (double *)thr + 5, NULL},
                               {0, 0, 0, 0}, JP_FIT_BY_PITCH_DOWN};
    CHECK(jp_fit_trim(&p11, two, 2, &one, &R) == JP_FIT_EINVAL && strstr(R.reason, "degrees of freedom"),
          "one row, noise estimated: %s (status %d, standard error %g)", R.reason, R.status,
          R.std_error[0]);
}

int main(void)
{
    gsl_set_error_handler_off();
    struct jp_params p11 = check_params("p11");
    double pd[NROW], eta[NROW], air[NROW], thr[NROW];
    make_data(pd, eta, air, thr);
    struct jp_fit_param fp[3];
    free_three(fp);
    /* noise free */
    struct jp_trim_data d = {NROW, pd, {eta, air, thr, NULL}, {0.5, 0.3, 0.005, 0}, JP_FIT_BY_PITCH_DOWN};
    struct jp_fit_result R;
    CHECK(jp_fit_trim(&p11, fp, 3, &d, &R) == JP_FIT_OK, "noise-free fit: %s", R.reason);
    for (int k = 0; k < 3; k++)
        CHECK_REL(R.estimate[k], truth[k], 1e-6, "noise-free estimate");
    printf("noise free: %d iterations, %d evaluations, estimates %.9g %.9g %.9g\n", R.iterations,
           R.fevals, R.estimate[0], R.estimate[1], R.estimate[2]);
    /* Monte Carlo */
    const double sig[3] = {0.5, 0.3, 0.005};
    double est[NMC][3], se[NMC][3];
    int inside[3] = {0, 0, 0}, nok = 0;
    unsigned long long seed = 12345;
    for (int r = 0; r < NMC; r++) {
        double e2[NROW], a2[NROW], t2[NROW];
        for (int i = 0; i < NROW; i++) {
            e2[i] = eta[i] + sig[0] * gauss(&seed);
            a2[i] = air[i] + sig[1] * gauss(&seed);
            t2[i] = thr[i] + sig[2] * gauss(&seed);
        }
        struct jp_trim_data dn = {NROW, pd, {e2, a2, t2, NULL}, {sig[0], sig[1], sig[2], 0},
                                  JP_FIT_BY_PITCH_DOWN};
        if (jp_fit_trim(&p11, fp, 3, &dn, &R) != JP_FIT_OK) {
            CHECK(0, "seed %d: %s", r, R.reason);
            continue;
        }
        mc_add(&R, est, se, inside, &nok);
    }
    mc_check("trims", est, se, inside, nok);
    /* an unidentifiable pair: area and factor enter as their product */
    struct jp_fit_param pair[2];
    memset(pair, 0, sizeof pair);
    snprintf(pair[0].name, sizeof pair[0].name, "vane.pitch.area");
    snprintf(pair[1].name, sizeof pair[1].name, "vane.pitch.factor");
    CHECK(jp_fit_trim(&p11, pair, 2, &d, &R) == JP_FIT_OK && R.unidentifiable
              && strstr(R.warning, "vane.pitch.area") && strstr(R.warning, "vane.pitch.factor"),
          "area and factor: %s / %s", R.reason, R.warning);
    CHECK(jp_fit_trim(&p11, fp, 2, &d, &R) == JP_FIT_OK && !R.unidentifiable,
          "duct height and vane area are identifiable: %s", R.warning);
    /* bad data */
    struct jp_trim_data few = {1, pd, {eta, NULL, NULL, NULL}, {0.5, 0, 0, 0}, JP_FIT_BY_PITCH_DOWN};
    CHECK(jp_fit_trim(&p11, fp, 3, &few, &R) == JP_FIT_EINVAL && strstr(R.reason, "more data"),
          "fewer data than parameters: %s", R.reason);
    struct jp_trim_data none = {NROW, pd, {NULL, NULL, NULL, NULL}, {0, 0, 0, 0}, JP_FIT_BY_PITCH_DOWN};
    CHECK(jp_fit_trim(&p11, fp, 3, &none, &R) == JP_FIT_EINVAL, "no column: %s", R.reason);
    struct jp_fit_param bad;
    memset(&bad, 0, sizeof bad);
    snprintf(bad.name, sizeof bad.name, "duct.nonsense");
    CHECK(jp_fit_trim(&p11, &bad, 1, &d, &R) == JP_FIT_EINVAL && strstr(R.reason, "unknown parameter"),
          "unknown parameter: %s", R.reason);
    coverage(pd, eta, air, thr);
    honesty(pd, eta, air, thr);
    by_airspeed(pd, eta, air, thr);
    equation_error();
    open_loop();
    flight_fit();
    return check_done("test_identify");
}
