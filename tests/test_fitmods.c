/* jp-fit's modules against what their headers promise: fitdata.h (the
 * columns by the aircraft's names; trims and flights read, with BOM, CRLF
 * and quotes; every refusal: no rows, a row twice, a unit other than
 * jp-trim's, a cell beyond FIT_DATA_MAX, no operating point, a flight not
 * from 0 or not uniform, too few samples), fitfile.h (the fitted file:
 * the estimate in place under its comment, read back; a missing aircraft
 * file, an output that cannot be written) and fitplot.h (the CSV's columns
 * and values; the figures by the style, restyled through
 * $JETPACK_PLOT_PATH).  A refusal is run in a child, whose status (2) and
 * message are checked.  Files go to a temporary directory of its own. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "fitdata.h"
#include "fitfile.h"
#include "fitplot.h"

static int fails;
static char dir[256];
static struct cli c;
static struct fit_columns dc;

#define CHECK(cond, ...)                                         \
    do {                                                         \
        if (!(cond)) {                                           \
            fprintf(stderr, "FAIL %s:%d: ", __FILE__, __LINE__); \
            fprintf(stderr, __VA_ARGS__);                        \
            fputc('\n', stderr);                                 \
            fails++;                                             \
        }                                                        \
    } while (0)

static const char *put(const char *name, const char *text, size_t len)
{
    static char path[8][512];
    static int k;
    char *p = path[k++ % 8];
    snprintf(p, 512, "%s/%s", dir, name);
    FILE *fp = fopen(p, "wb");
    if (!fp || fwrite(text, 1, len, fp) != len || fclose(fp) != 0) {
        perror(p);
        exit(1);
    }
    return p;
}
#define PUT(name, lit) put(name, lit, sizeof lit - 1)

static char *slurp(const char *path)
{
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return NULL;
    static char buf[1 << 20];
    const size_t n = fread(buf, 1, sizeof buf - 1, fp);
    buf[n] = '\0';
    fclose(fp);
    return buf;
}

/* runs fn(arg) in a child: it must exit with status 2 and say want */
static void dies(const char *what, void (*fn)(const void *), const void *arg, const char *want)
{
    char errp[512];
    snprintf(errp, sizeof errp, "%s/stderr", dir);
    fflush(NULL);
    const pid_t pid = fork();
    if (pid == 0) {
        if (!freopen(errp, "w", stderr))
            _exit(99);
        fn(arg);
        _exit(0);
    }
    int st = 0;
    waitpid(pid, &st, 0);
    const char *e = slurp(errp);
    CHECK(WIFEXITED(st) && WEXITSTATUS(st) == 2 && e && strstr(e, want),
          "%s: status %d, said '%s', expected '%s'", what, WIFEXITED(st) ? WEXITSTATUS(st) : -1,
          e ? e : "", want);
}

static void trims_of(const void *path)
{
    struct fit_trims D;
    fit_read_trims(&c, &dc, path, JP_FIT_BY_PITCH_DOWN, &D);
}

static void flight_of(const void *path)
{
    struct fit_flight F;
    fit_read_flight(&c, &dc, path, JP_CTL_ATTITUDE, 0, &F);
}

static void fitted_to(const void *out)
{
    static struct cli c2;
    c2 = c;
    c2.output = out;
    struct jp_fit_param p[1] = {{.name = "duct.position.z"}};
    struct jp_fit_result R;
    memset(&R, 0, sizeof R);
    R.estimate[0] = 0.3;
    R.std_error[0] = 0.01;
    fit_write_aircraft(&c2, jp_model_params(cli_model(&c2)), p, 1, &R, "t.csv", NULL);
}

static void fitted_from_missing(const void *path)
{
    static struct cli c2;
    c2 = c;
    c2.output = "unused.ini";
    jp_model_params(cli_model(&c2));
    snprintf(c2.aircraft_path, sizeof c2.aircraft_path, "%s", (const char *)path);
    struct jp_fit_param p[1] = {{.name = "duct.position.z"}};
    struct jp_fit_result R;
    memset(&R, 0, sizeof R);
    fit_write_aircraft(&c2, jp_model_params(cli_model(&c)), p, 1, &R, "t.csv", NULL);
}

int main(void)
{
    snprintf(dir, sizeof dir, "%s/test_fitmods.XXXXXX", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
    if (!mkdtemp(dir)) {
        perror("mkdtemp");
        return 1;
    }
    cli_init(&c, "jp-fit");
    struct jp_model *m = cli_model(&c);
    fit_columns(m, &dc);
    /* the columns by p11's names, and the quad's */
    CHECK(!strcmp(dc.trim[JP_FIT_ETA], "eta_deg") && !strcmp(dc.trim[JP_FIT_AIRSPEED], "airspeed_mps")
              && !strcmp(dc.trim[JP_FIT_THROTTLE], "throttle")
              && !strcmp(dc.trim[JP_FIT_PITCH_DOWN], "pitch_down_deg"),
          "trim columns %s %s %s %s", dc.trim[0], dc.trim[1], dc.trim[2], dc.trim[3]);
    CHECK(!strcmp(dc.flight[JP_FF_THETA], "theta_deg") && !strcmp(dc.flight[JP_FF_ETA], "eta_deg"),
          "flight columns %s %s", dc.flight[JP_FF_THETA], dc.flight[JP_FF_ETA]);
    {
        struct cli cq = c; /* (cli_init once: it registers stdout's check at exit) */
        cq.aircraft = "quad";
        struct jp_model *mq = cli_model(&cq);
        struct fit_columns q;
        fit_columns(mq, &q);
        CHECK(!strcmp(q.trim[JP_FIT_ETA], "dpitch") && !strcmp(q.flight[JP_FF_ETA], "dpitch"),
              "the quad's pitch control: %s %s", q.trim[JP_FIT_ETA], q.flight[JP_FF_ETA]);
        jp_model_free(mq);
        fit_columns(m, &dc); /* p11's again (trim_known: the last call's names) */
    }

    /* trims: BOM, CRLF, a comment, quoted fields, other columns ignored */
    struct fit_trims D;
    fit_read_trims(&c, &dc, PUT("t.csv", "\xEF\xBB\xBFpitch_down_deg,\"eta_deg\",note,throttle\r\n"
                                         "# measured\r\n0,1.5,\"a, b\",0.5\r\n10,\"2.5\",x,0.25\r\n"),
                   JP_FIT_BY_PITCH_DOWN, &D);
    CHECK(D.n == 2 && D.pd[0] == 0 && D.pd[1] == 10 && D.has[JP_FIT_ETA] && D.has[JP_FIT_THROTTLE]
              && !D.has[JP_FIT_AIRSPEED] && !D.has[JP_FIT_PITCH_DOWN] && D.col[JP_FIT_ETA][1] == 2.5
              && D.col[JP_FIT_THROTTLE][1] == 0.25,
          "trims read: n %d", D.n);
    fit_trims_free(&D);
    dies("header only", trims_of, PUT("h.csv", "pitch_down_deg,eta_deg\n"), "h.csv: no rows");
    dies("empty", trims_of, PUT("e.csv", ""), "e.csv: no rows");
    dies("missing", trims_of, "/nonexistent-jetpack/t.csv",
         "--trim-data /nonexistent-jetpack/t.csv: No such file or directory");
    dies("a row twice", trims_of, PUT("d.csv", "pitch_down_deg,eta_deg\n0,1\n5,2\n0,1\n"),
         "d.csv:4: the same row as line 2 (a repeated row counts one measurement twice");
    dies("eta_rad", trims_of, PUT("u.csv", "pitch_down_deg,eta_rad\n0,1\n"),
         "u.csv:1: column 'eta_rad': expected eta_deg (the unit jp-trim writes)");
    dies("1e300", trims_of, PUT("b.csv", "pitch_down_deg,eta_deg\n0,1e300\n"),
         "b.csv:2: eta_deg is '1e300': expected a number from -1e+09 to 1e+09");
    dies("NaN", trims_of, PUT("n.csv", "pitch_down_deg,eta_deg\n0,NaN\n"),
         "n.csv:2: eta_deg is 'NaN': expected a number (a row without a trim cannot be fitted");
    dies("pitch 200", trims_of, PUT("p.csv", "pitch_down_deg,eta_deg\n200,1\n"),
         "p.csv:2: pitch_down_deg is '200': expected a number from -180 to 180");
    dies("no operating point", trims_of, PUT("o.csv", "eta_deg\n1\n"),
         "o.csv:1: no pitch_down_deg column (the operating point of each row");
    dies("no measured column", trims_of, PUT("m.csv", "pitch_down_deg,x\n1,2\n"),
         "m.csv:1: no measured column: expected any of");
    dies("a quote out of place", trims_of, PUT("q.csv", "pitch_down_deg,eta_deg\n0,1\"\n"),
         "q.csv:2: field 2: a quote out of place");
    dies("a NUL byte", trims_of, put("z.csv", "pitch_down_deg,eta_deg\n0,\0\n", 26),
         "z.csv:2: the line contains a NUL byte");

    /* flights: commands in rad, times from 0 in uniform steps */
    struct fit_flight F;
    fit_read_flight(&c, &dc, PUT("f.csv", "time_s,cmd_pitch_deg,theta_deg\r\n0,0,1\r\n0.1,90,2\r\n"
                                          "0.2,-90,3\r\n"), JP_CTL_ATTITUDE, 0, &F);
    CHECK(F.n == 3 && F.t[2] == 0.2 && F.has_cmd[1] && !F.has_cmd[0] && F.has[JP_FF_THETA]
              && !F.has[JP_FF_Q] && fabs(F.cmd[1][1] - M_PI / 2) < 1e-15 && F.col[JP_FF_THETA][2] == 3,
          "flight read: n %d", F.n);
    fit_flight_free(&F);
    dies("not from 0", flight_of, PUT("f1.csv", "time_s,theta_deg\n1,0\n2,0\n"),
         "f1.csv:2: the flight starts at t = 1 s: expected 0");
    dies("not uniform", flight_of, PUT("f2.csv", "time_s,theta_deg\n0,0\n0.1,0\n0.3,0\n"),
         "f2.csv:4: time 0.3 s is off the uniform step 0.1 s");
    dies("one sample", flight_of, PUT("f3.csv", "time_s,theta_deg\n0,0\n"), "f3.csv: fewer than 2 samples");
    dies("time_ms", flight_of, PUT("f4.csv", "time_ms,theta_deg\n0,0\n"),
         "f4.csv:1: column 'time_ms': expected time_s or t_s (the unit jp-sim writes)");
    dies("theta_rad", flight_of, PUT("f5.csv", "time_s,theta_rad\n0,0\n"),
         "f5.csv:1: column 'theta_rad': expected theta_deg (the unit jp-sim writes)");
    dies("no time", flight_of, PUT("f6.csv", "theta_deg\n0\n"), "f6.csv:1: no time_s column (or t_s)");

    /* the fitted file: the estimate in place under its comment, loadable */
    {
        char out[512];
        snprintf(out, sizeof out, "%s/fitted.ini", dir);
        pid_t pid = fork();
        if (pid == 0) {
            fitted_to(out);
            _exit(0);
        }
        int st;
        waitpid(pid, &st, 0);
        const char *text = slurp(out);
        CHECK(WIFEXITED(st) && WEXITSTATUS(st) == 0 && text
                  && strstr(text, "; fitted by jp-fit: duct.position.z = 0.3 +- 0.01 (1 sigma, "
                                  "identified) from t.csv\nposition = 0, 0.55, 0.3 ;"),
              "fitted file: status %d, %s", st, text ? text : "(none)");
        struct jp_params back;
        char err[512];
        double z = 0;
        CHECK(jp_aircraft_load(out, NULL, 0, &back, err, sizeof err) == JP_OK
                  && jp_params_get(&back, "duct.position.z", &z) == JP_OK && z == 0.3,
              "fitted file read back: z %g %s", z, err);
        char bad[600];
        snprintf(bad, sizeof bad, "%s/no-such-dir/fitted.ini", dir);
        dies("-o in a missing directory", fitted_to, bad, "no-such-dir/fitted.ini");
        dies("the aircraft file gone", fitted_from_missing, "/nonexistent-jetpack/p11.ini",
             "-o: reading /nonexistent-jetpack/p11.ini: No such file or directory");
    }

    /* the plot: the CSV's columns and values, the figure by the style */
    {
        static const double op[3] = {0, 10, 20}, eta[3] = {1, 2, 3};
        struct jp_trim_data d;
        memset(&d, 0, sizeof d);
        d.n = 3;
        d.op = op;
        d.meas[JP_FIT_ETA] = eta;
        struct jp_fit_param p[1] = {{.name = "duct.position.z"}};
        double est = 0.3, z0;
        jp_params_get(jp_model_params(m), "duct.position.z", &z0);
        char prefix[512], csv[600], png[600], svg[600];
        snprintf(prefix, sizeof prefix, "%s/fig", dir);
        snprintf(csv, sizeof csv, "%s-trims.csv", prefix);
        snprintf(png, sizeof png, "%s-trims.png", prefix);
        snprintf(svg, sizeof svg, "%s-trims.svg", prefix);
        /* a style of its own through $JETPACK_PLOT_PATH, first */
        PUT("fit-trims.gp", "set datafile separator ','\nset terminal svg\nset output svg_file\n"
                            "set title 'own style: '.fig_title.x_label.' '.label_1.' '.unit_1\n"
                            "col = 'fitted_'.column_1\n"
                            "plot data_file using x_column:col\nunset output\n"
                            "set terminal pngcairo\nset output png_file\nplot x\nunset output\n");
        setenv("JETPACK_PLOT_PATH", dir, 1);
        const int have_gnuplot = system("gnuplot --version > /dev/null 2>&1") == 0;
        const int rc = fit_plot(&c, &dc, jp_model_params(m), prefix, p, 1, &est, &d, NULL);
        const char *t = slurp(csv);
        CHECK(t && !strncmp(t, "pitch_down_deg,measured_eta_deg,start_eta_deg,fitted_eta_deg,"
                               "residual_eta_deg\n0,1,", 66),
              "plot CSV: %.200s", t ? t : "(none)");
        double x, me, st, fi, re;
        int rows = 0, right = 1;
        for (const char *l = t ? strchr(t, '\n') : NULL; l && l[1]; l = strchr(l + 1, '\n'), rows++)
            right &= sscanf(l + 1, "%lf,%lf,%lf,%lf,%lf", &x, &me, &st, &fi, &re) == 5
                     && x == op[rows] && me == eta[rows] && re == fi - me && isfinite(st);
        CHECK(rows == 3 && right, "plot CSV rows %d: %s", rows, t ? t : "");
        if (have_gnuplot) {
            const char *s = slurp(svg);
            CHECK(rc == 0 && s && strstr(s, "own style: Fit of p11 to measured trims")
                      && strstr(s, "pitch-down attitude [deg] pitch-vane deflection eta [deg] [deg]"),
                  "the style of $JETPACK_PLOT_PATH: rc %d", rc);
            /* and the figure's own style */
            unsetenv("JETPACK_PLOT_PATH");
            CHECK(fit_plot(&c, &dc, jp_model_params(m), prefix, p, 1, &est, &d, NULL) == 0
                      && (s = slurp(svg)) && !strstr(s, "own style")
                      && strstr(s, "residual [deg]"), "the installed style");
        }
        (void)z0;
    }
    jp_model_free(m);
    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0)
        fprintf(stderr, "could not remove %s\n", dir);
    if (fails)
        fprintf(stderr, "%d checks failed\n", fails);
    else
        printf("fit modules: all checks passed\n");
    return fails ? 1 : 0;
}
