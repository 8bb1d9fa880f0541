/* The state-feedback controller (statefb.h): the controller file's every
 * error with file and line, its law against a hand calculation, the
 * closed-loop linearisation against A - B K of the open loop, and a
 * controller with K = 0 flying as the open loop holding the trim. */
#include <errno.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "check.h"

static char dir[256];
static struct jp_model *M;
static int nfile;

/* writes text (len bytes) to a new file of dir; its path in path */
static void put(char *path, size_t n, const char *text, size_t len)
{
    snprintf(path, n, "%s/c%d.ini", dir, ++nfile);
    FILE *fp = fopen(path, "wb");
    if (!fp || fwrite(text, 1, len, fp) != len || fclose(fp) != 0) {
        fprintf(stderr, "cannot write %s: %s\n", path, strerror(errno));
        exit(1);
    }
}

static struct jp_statefb *load_text(const char *text, size_t len, char *err, size_t nerr,
                                    char *path, size_t npath)
{
    put(path, npath, text, len);
    struct jp_statefb *fb = NULL;
    jp_statefb_load(M, path, &fb, err, nerr);
    return fb;
}

/* the file fails with "PATH:LINE: " and want in the message */
static void bad_file(const char *what, const char *text, size_t len, int line, const char *want)
{
    char err[1024], path[512], pre[600];
    struct jp_statefb *fb = load_text(text, len, err, sizeof err, path, sizeof path);
    if (line > 0)
        snprintf(pre, sizeof pre, "%s:%d: ", path, line);
    else
        snprintf(pre, sizeof pre, "%s: ", path);
    CHECK(!fb && !strncmp(err, pre, strlen(pre)) && strstr(err, want),
          "%s: expected '%s...%s', got '%s'", what, pre, want, err);
    jp_statefb_free(fb);
}

#define BAD(what, text, line, want) bad_file(what, text, strlen(text), line, want)

static const char head[] =
    "[controller]\n"                                        /* 1 */
    "type = state_feedback\n"                               /* 2 */
    "aircraft = p11\n"                                      /* 3 */
    "states = u, v, w, p, q, r, phi, theta, Pe\n"           /* 4 */
    "inputs = xi, eta, zeta, thr\n";                        /* 5 */
static const char point1[] =
    "[point 1]\n"
    "airspeed_mps = 0\n"
    "x_trim = 0, 0, 0, 0, 0, 0, 0, 0, 105000\n"
    "u_trim = 0, 0, 0, 0.7\n"
    "K.xi = 0, 0, 0, 0, 0, 0, 0, 0, 0\n"
    "K.eta = 0, 0, 0, 0, 0, 0, 0, 0, 0\n"
    "K.zeta = 0, 0, 0, 0, 0, 0, 0, 0, 0\n"
    "K.thr = 0, 0, 0, 0, 0, 0, 0, 0, 0\n";

/* head, point 1, with line `line` (1-based) of that text replaced by
 * repl ("" deletes it) */
static void make(char *out, size_t n, int line, const char *repl)
{
    char all[4096];
    snprintf(all, sizeof all, "%s%s", head, point1);
    out[0] = '\0';
    int k = 1;
    for (const char *s = all; *s; k++) {
        const char *e = strchr(s, '\n');
        const size_t l = (size_t)(e - s) + 1;
        if (k == line) {
            strncat(out, repl, n - strlen(out) - 1);
            if (repl[0])
                strncat(out, "\n", n - strlen(out) - 1);
        } else {
            strncat(out, s, l < n - strlen(out) - 1 ? l : n - strlen(out) - 1);
        }
        s = e + 1;
    }
}

static void loader_errors(void)
{
    char t[4096];
    /* the valid file loads */
    char err[1024], path[512];
    make(t, sizeof t, 0, "");
    struct jp_statefb *fb = load_text(t, strlen(t), err, sizeof err, path, sizeof path);
    CHECK(fb && fb->ns == 9 && fb->nu == 4 && fb->np == 1 && fb->nz == 0, "valid file: %s", err);
    if (fb)
        CHECK(fb->u_trim[3] == 0.7 && fb->x_trim[8] == 105000.0, "values");
    jp_statefb_free(fb);

    BAD("empty file", "", 1, "no [controller] section");
    BAD("header only", head, 1, "no [point 1] section");
    make(t, sizeof t, 4, "states = u, v, w, p, q, r, phi, theta, Pf");
    BAD("unknown state", t, 4, "'Pf' is not a state of the aircraft");
    make(t, sizeof t, 4, "states = u, v, w, p, q, r, phi, theta");
    BAD("a state missing from states: x_trim too long", t, 8,
        "x_trim: more than 8 numbers, expected 8");
    make(t, sizeof t, 4, "states = u, v, w, p, q, u, phi, theta, Pe");
    BAD("duplicate state", t, 4, "states: 'u' given twice");
    make(t, sizeof t, 13, "K.thr = 0, 0, 0, 0, 0, 0, 0, 0");
    BAD("K row too short", t, 13, "K.thr: 8 numbers, expected 9");
    make(t, sizeof t, 13, "K.thr = 0, 0, 0, 0, 0, 0, 0, 0, 0, 0");
    BAD("K row too long", t, 13, "K.thr: more than 9 numbers, expected 9");
    make(t, sizeof t, 13, "");
    BAD("K row missing", t, 6, "[point 1] K.thr: missing key");
    make(t, sizeof t, 8, "x_trim = 0, 0, nan, 0, 0, 0, 0, 0, 105000");
    BAD("NaN", t, 8, "x_trim: 'nan' is not a number");
    make(t, sizeof t, 10, "K.xi = 0, 0, 0, inf, 0, 0, 0, 0, 0");
    BAD("inf", t, 10, "K.xi: 'inf' is not a number");
    make(t, sizeof t, 10, "K.xi = 0, 0, 0, 1e400, 0, 0, 0, 0, 0");
    BAD("1e400", t, 10, "K.xi: '1e400' is not a number");
    make(t, sizeof t, 10, "K.xi = 0, 0, 0, 0x10, 0, 0, 0, 0, 0");
    BAD("hex", t, 10, "'0x10' is not a number");
    make(t, sizeof t, 9, "u_trim = 0, 0, 0, 0.7\nu_trim = 0, 0, 0, 0.7");
    BAD("duplicate key", t, 10, "[point 1] u_trim: duplicate key (first given on line 9)");
    make(t, sizeof t, 5, "inputs = xi, eta, zeta, thr, flap");
    BAD("unknown input", t, 5, "'flap' is not a control of the aircraft");
    make(t, sizeof t, 5, "inputs = xi, eta, zeta");
    BAD("missing input", t, 5, "the aircraft's control 'thr' is missing");
    make(t, sizeof t, 5, "inputs = xi, eta, zeta, eta");
    BAD("duplicate input", t, 5, "'eta' given twice");
    make(t, sizeof t, 2, "type = pid");
    BAD("wrong type", t, 2, "type = pid: expected state_feedback");
    make(t, sizeof t, 2, "");
    BAD("missing type", t, 1, "[controller] type: missing key");
    make(t, sizeof t, 3, "gain = 3");
    BAD("unknown key", t, 3, "[controller] gain: unknown key");
    make(t, sizeof t, 3, "schedule = altitude_m");
    BAD("unknown schedule", t, 3, "schedule = altitude_m: expected airspeed_mps");
    make(t, sizeof t, 6, "[point 2]");
    BAD("points not numbered 1..n", t, 6, "[point 2]: the points are not numbered 1..1");
    make(t, sizeof t, 6, "[point 01]");
    BAD("a point's number with a zero", t, 6, "unknown section [point 01]");
    make(t, sizeof t, 6, "[gains]");
    BAD("unknown section", t, 6, "unknown section [gains]");
    make(t, sizeof t, 7, "");
    BAD("point missing its airspeed", t, 6, "[point 1] airspeed_mps: missing key");
    make(t, sizeof t, 7, "airspeed_mps = -1");
    BAD("negative airspeed", t, 7, "expected an airspeed >= 0");
    make(t, sizeof t, 7, "airspeed_mps = 0\nwind = 0");
    BAD("unknown key of a point", t, 8, "[point 1] wind: unknown key");
    make(t, sizeof t, 1, "[controller]\ncommands = theta:pitch, phi:pitch");
    BAD("command twice", t, 2, "commands: pitch given twice");
    make(t, sizeof t, 1, "[controller]\ncommands = psi:yaw_rate");
    BAD("commanded state not in states", t, 2, "'psi' is not one of the states");
    make(t, sizeof t, 1, "[controller]\ncommands = theta:heave");
    BAD("unknown command", t, 2, "'heave' is not a command");
    make(t, sizeof t, 1, "[controller]\ncommands = theta");
    BAD("command without a colon", t, 2, "expected STATE:COMMAND");
    make(t, sizeof t, 1, "[controller]\nintegrals = altitude");
    BAD("unknown integral", t, 2, "'altitude' is neither climb_rate nor one of the states");
    make(t, sizeof t, 1, "[controller]\nintegrals = climb_rate, climb_rate");
    BAD("integral twice", t, 2, "'climb_rate' given twice");
    make(t, sizeof t, 1, "[controller]\nintegrals = climb_rate");
    BAD("integral's gain missing from K", t, 11, "K.xi: 9 numbers, expected 10");
    BAD("key before a section", "type = state_feedback\n[controller]\n", 1,
        "key before any [section]");
    make(t, sizeof t, 4, "states u, v");
    BAD("syntax", t, 4, "syntax error");
    /* unsorted airspeeds: a second point below the first */
    {
        char two[8192];
        make(t, sizeof t, 7, "airspeed_mps = 10");
        char p2[1024];
        snprintf(p2, sizeof p2, "%s", point1);
        memcpy(strstr(p2, "[point 1]"), "[point 2]", 9);
        snprintf(two, sizeof two, "%s%s", t, p2);
        BAD("unsorted airspeeds", two, 15, "[point 2] airspeed_mps = 0: not above [point 1]'s 10");
        memcpy(strstr(p2, "airspeed_mps = 0"), "airspeed_mps = 9", 16);
        snprintf(two, sizeof two, "%s%s", t, p2); /* 10 then 10: not strictly increasing */
        char *q = strstr(two + strlen(t), "= 9");
        q[2] = '1';
        memmove(q + 4, q + 3, strlen(q + 3) + 1);
        q[3] = '0';
        BAD("equal airspeeds", two, 15, "not above [point 1]'s 10");
        make(t, sizeof t, 0, "");
        snprintf(two, sizeof two, "%s[controller]\n", t);
        BAD("duplicate section", two, 14, "[controller]: duplicate section (first on line 1)");
    }
    /* a NUL byte */
    {
        make(t, sizeof t, 0, "");
        const size_t l = strlen(t);
        t[30] = '\0'; /* within line 2 */
        bad_file("NUL byte", t, l, 2, "NUL byte");
    }
    /* an endless line */
    {
        char e2[1024];
        CHECK(jp_statefb_load(M, "/dev/zero", &fb, e2, sizeof e2) != JP_OK && !fb
                  && strstr(e2, "/dev/zero:1: ") && strstr(e2, "longer than"),
              "/dev/zero: %s", e2);
        CHECK(jp_statefb_load(M, dir, &fb, e2, sizeof e2) != JP_OK && !fb
                  && strstr(e2, "is a directory"), "a directory: %s", e2);
        char nx[600];
        snprintf(nx, sizeof nx, "%s/none.ini", dir);
        CHECK(jp_statefb_load(M, nx, &fb, e2, sizeof e2) != JP_OK && !fb
                  && strstr(e2, "cannot open the controller file"), "missing file: %s", e2);
    }
    /* a BOM, CRLF, indented keys, comments and a line longer than inih's
     * 200 characters load as the plain file */
    {
        char crlf[8192] = "\xEF\xBB\xBF";
        make(t, sizeof t, 10, "  K.xi = 0.12345678901234567, -0.12345678901234567, 1.2345678901234567e-05, "
                              "0.12345678901234567, 0.12345678901234567, 0.12345678901234567, "
                              "0.12345678901234567, 0.12345678901234567, 1.2345678901234567e-07 ; a comment");
        for (const char *s = t; *s; s++) {
            const size_t l = strlen(crlf);
            if (*s == '\n') {
                crlf[l] = '\r';
                crlf[l + 1] = '\n';
                crlf[l + 2] = '\0';
            } else {
                crlf[l] = *s;
                crlf[l + 1] = '\0';
            }
        }
        fb = load_text(crlf, strlen(crlf), err, sizeof err, path, sizeof path);
        CHECK(fb != NULL, "BOM, CRLF, long line: %s", err);
        if (fb) {
            CHECK(fb->K[0] == 0.12345678901234567 && fb->K[1] == -0.12345678901234567
                      && fb->K[8] == 1.2345678901234567e-07 && fb->u_trim[3] == 0.7,
                  "the long row's values: %.17g %.17g", fb->K[0], fb->K[8]);
            CHECK(!strcmp(fb->aircraft, "p11"), "aircraft %s", fb->aircraft);
        }
        jp_statefb_free(fb);
    }
}

/* the law against a hand calculation: two points, commanded states, integrals */
static void law(void)
{
    static const char text[] =
        "[controller]\n"
        "type = state_feedback\n"
        "states = u, phi, theta, r\n"
        "inputs = thr, xi, eta, zeta\n" /* another order than the model's */
        "commands = theta:pitch, r:yaw_rate\n"
        "integrals = climb_rate, theta\n"
        "[point 2]\n" /* sections in any order, numbered */
        "airspeed_mps = 10\n"
        "x_trim = 10, 0.2, -0.1, 0\n"
        "u_trim = 0.8, 0.02, 0.04, 0.06\n"
        "K.thr  = 0.01, 0, 0, 0, -0.2, 0\n"
        "K.xi   = 0, 0.3, 0, 0, 0, 0\n"
        "K.eta  = 0, 0, 0.5, 0, 0, 0.07\n"
        "K.zeta = 0, 0, 0, 0.9, 0, 0\n"
        "[point 1]\n"
        "airspeed_mps = 0\n"
        "x_trim = 0, 0, 0, 0\n"
        "u_trim = 0.7, 0, 0, 0\n"
        "K.thr  = 0.03, 0, 0, 0, -0.4, 0\n"
        "K.xi   = 0, 0.1, 0, 0, 0, 0\n"
        "K.eta  = 0, 0, 0.3, 0, 0, 0.05\n"
        "K.zeta = 0, 0, 0, 0.7, 0, 0\n";
    char err[1024], path[512];
    struct jp_statefb *fb = load_text(text, strlen(text), err, sizeof err, path, sizeof path);
    CHECK(fb != NULL, "law file: %s", err);
    if (!fb)
        return;
    CHECK(fb->nz == 2 && !strcmp(fb->z_name[0], "int_climb_rate") && !strcmp(fb->z_name[1], "int_theta")
              && !strcmp(fb->z_unit[0], "m") && !strcmp(fb->z_unit[1], "rad s"),
          "integrals %s %s [%s] [%s]", fb->z_name[0], fb->z_name[1], fb->z_unit[0], fb->z_unit[1]);
    CHECK(jp_statefb_command_mode(fb) == JP_CTL_ATTITUDE, "theta:pitch is an attitude command");
    double x[JP_NX] = {0};
    x[JP_U] = 5.0; /* midway: airspeed 5 with no wind */
    x[JP_PHI] = 0.05;
    x[JP_THETA] = -0.02;
    x[JP_R] = 0.01;
    x[JP_PE] = 100000;
    const struct jp_command cmd = {0.3, -0.05, 0.02, 0.5};
    const double z[2] = {0.2, -0.1};
    double u[4];
    CHECK(jp_statefb_airspeed(M, x, NULL) == 5.0, "airspeed %g", jp_statefb_airspeed(M, x, NULL));
    CHECK(jp_statefb_control(fb, M, x, z, &cmd, NULL, u) == 0, "inside the schedule");
    /* midway: trims and gains the means of the two points' */
    const double e_u = 5.0 - 5.0, e_phi = 0.05 - 0.1, e_theta = -0.02 - (-0.05), e_r = 0.01 - 0.02;
    const double thr = 0.75 - 0.02 * e_u + 0.3 * z[0];
    const double xi = 0.01 - 0.2 * e_phi;
    const double eta = 0.02 - 0.4 * e_theta - 0.06 * z[1];
    const double zeta = 0.03 - 0.8 * e_r;
    CHECK_ABS(u[JP_XI], xi, 1e-15, "xi midway");
    CHECK_ABS(u[JP_ETA], eta, 1e-15, "eta midway (commanded theta, integral)");
    CHECK_ABS(u[JP_ZETA], zeta, 1e-15, "zeta midway (commanded r)");
    CHECK_ABS(u[JP_THR], thr, 1e-15, "thr midway (integral of the climb rate)");
    double dz[2];
    jp_statefb_integrals(fb, M, 5.0, x, &cmd, dz);
    CHECK_ABS(dz[0], 0.5 - jp_climb_rate(x), 1e-15, "d int_climb_rate / dt");
    CHECK_ABS(dz[1], -0.05 - (-0.02), 1e-15, "d int_theta / dt");
    /* held beyond the last point: point 2's values, and said */
    x[JP_U] = 20.0;
    CHECK(jp_statefb_control(fb, M, x, NULL, &cmd, NULL, u) == 1, "outside the schedule");
    CHECK_ABS(u[JP_XI], 0.02 - 0.3 * (0.05 - 0.2), 1e-15, "xi held at point 2");
    CHECK_ABS(u[JP_THR], 0.8 - 0.01 * (20.0 - 10.0), 1e-15, "thr held at point 2");
    /* and at the first point, inside: point 1's */
    x[JP_U] = 0.0;
    CHECK(jp_statefb_control(fb, M, x, NULL, &cmd, NULL, u) == 0, "at the first point");
    CHECK_ABS(u[JP_ETA], 0.0 - 0.3 * e_theta, 1e-15, "eta at point 1");
    /* the wind moves the airspeed: 5 m/s of head wind at u = 0 */
    const double wind[3] = {-5.0, 0, 0};
    x[JP_PHI] = x[JP_THETA] = 0.0;
    CHECK_ABS(jp_statefb_airspeed(M, x, wind), 5.0, 1e-15, "airspeed in wind");
    /* an angle's error wrapped: phi 3.0 against -3.0 is -0.283, not 6 */
    x[JP_PHI] = 3.0;
    x[JP_U] = 20.0;
    static const char wraptext[] = "[controller]\ntype = state_feedback\nstates = phi\n"
                                   "inputs = xi, eta, zeta, thr\n[point 1]\nairspeed_mps = 0\n"
                                   "x_trim = -3\nu_trim = 0, 0, 0, 0.7\nK.xi = 0.01\nK.eta = 0\n"
                                   "K.zeta = 0\nK.thr = 0\n";
    struct jp_statefb *w = load_text(wraptext, strlen(wraptext), err, sizeof err, path, sizeof path);
    CHECK(w != NULL, "wrap file: %s", err);
    if (w) {
        CHECK(jp_statefb_control(w, M, x, NULL, &cmd, NULL, u) == 0, "one point: no schedule to leave");
        CHECK_ABS(u[JP_XI], -0.01 * (6.0 - 2.0 * M_PI), 1e-15, "wrapped phi error");
    }
    jp_statefb_free(w);
    /* a limit: a large error clips the vane at its range and the throttle at 1 */
    x[JP_PHI] = -2.0;
    x[JP_U] = -1000.0; /* thr = 0.8 - 0.01 (u - 10): far above 1 */
    CHECK(jp_statefb_control(fb, M, x, NULL, &cmd, NULL, u) == 1, "outside");
    const struct jp_control_def *C = jp_model_layout(M)->control;
    CHECK(u[JP_THR] == C[JP_THR].hi && C[JP_THR].hi == 1.0, "thr clipped: %g", u[JP_THR]);
    CHECK(u[JP_XI] == C[JP_XI].hi, "xi clipped at %g: %g", C[JP_XI].hi, u[JP_XI]);
    /* the trim commands: the commanded states' values, the climb rate */
    struct jp_command c0;
    x[JP_THETA] = 0.1;
    x[JP_R] = 0.2;
    jp_statefb_command_of_trim(fb, x, &c0);
    CHECK(c0.pitch == 0.1 && c0.yaw_rate == 0.2 && c0.roll == x[JP_PHI]
              && c0.climb_rate == jp_climb_rate(x), "command of trim");
    jp_statefb_free(fb);
}

/* a controller file with the trim at airspeed V0 and gains K (nu x (ns + nz)) */
static struct jp_statefb *write_fb(const struct jp_trim_result *tr, const char *states,
                                   const int *si, int ns, const char *extra, int nz,
                                   const double *K, const double *V, int np)
{
    char text[16384], path[512], err[1024];
    int n = snprintf(text, sizeof text, "[controller]\ntype = state_feedback\nstates = %s\n"
                                        "inputs = xi, eta, zeta, thr\n%s\n", states, extra);
    for (int k = 0; k < np; k++) {
        n += snprintf(text + n, sizeof text - n, "[point %d]\nairspeed_mps = %.17g\nx_trim = ", k + 1,
                      V[k]);
        for (int j = 0; j < ns; j++)
            n += snprintf(text + n, sizeof text - n, "%s%.17g", j ? ", " : "", tr->x[si[j]]);
        n += snprintf(text + n, sizeof text - n, "\nu_trim = %.17g, %.17g, %.17g, %.17g\n", tr->u[0],
                      tr->u[1], tr->u[2], tr->u[3]);
        static const char *const in[4] = {"xi", "eta", "zeta", "thr"};
        for (int c = 0; c < 4; c++) {
            n += snprintf(text + n, sizeof text - n, "K.%s = ", in[c]);
            for (int j = 0; j < ns + nz; j++)
                n += snprintf(text + n, sizeof text - n, "%s%.17g", j ? ", " : "",
                              K[((size_t)k * 4 + c) * (ns + nz) + j]);
            n += snprintf(text + n, sizeof text - n, "\n");
        }
    }
    struct jp_statefb *fb = load_text(text, (size_t)n, err, sizeof err, path, sizeof path);
    CHECK(fb != NULL, "generated file: %s", err);
    return fb;
}

static void trim_at(double V, struct jp_trim_result *tr)
{
    struct jp_opspec s;
    jp_opspec_init(&s, M, JP_TRIM_LEVEL_SPEED);
    s.speed = V;
    CHECK(jp_trim(M, &s, NULL, tr) == JP_TRIM_CONVERGED, "trim at %g: %s", V, tr->reason);
}

/* A_cl against A - B K of the open loop at the same trim: each entry within
 * the sum of the error bounds (the closed loop's own, the open loop's A
 * and, through K, its B), and 1e-12 of the entry's terms for roundings.
 * Where either entry is not smooth (the hover, where the duct's CP model
 * has its kink at zero airspeed: one-sided differences, whose truncation
 * estimate is the step-halving check of a first-order difference), 4
 * times that: hover's entries differ by up to 2 times the sum. */
static void closed_loop(double V0, const double *Vs, int np, int with_integrals)
{
    struct jp_trim_result tr;
    trim_at(V0, &tr);
    static struct jp_linear open, cl;
    CHECK(jp_linearise(M, tr.x, tr.u, JP_STENCIL_4, NULL, 0, &open) == JP_OK, "open loop");
    static const int si[9] = {JP_U, JP_V, JP_W, JP_P, JP_Q, JP_R, JP_PHI, JP_THETA, JP_PE};
    const int ns = 9, nz = with_integrals ? 2 : 0, nc = ns + nz;
    /* gains of the sizes an LQR gives (per state size), a different set per point */
    unsigned long long seed = 12345 + (unsigned long long)np;
    double K[4 * 4 * 11], xs[JP_MAX_NX], us[JP_MAX_NU];
    jp_linear_sizes(M, xs, us);
    for (int k = 0; k < np; k++)
        for (int c = 0; c < 4; c++)
            for (int j = 0; j < nc; j++)
                K[((size_t)k * 4 + c) * nc + j] = check_rand(&seed, -1, 1) * us[c]
                                                  / (j < ns ? xs[si[j]] : 0.1);
    struct jp_statefb *fb = write_fb(&tr, "u, v, w, p, q, r, phi, theta, Pe", si, ns,
                                     with_integrals ? "commands = theta:pitch, phi:roll\n"
                                                      "integrals = climb_rate, theta"
                                                    : "", nz, K, Vs, np);
    if (!fb)
        return;
    CHECK(jp_linearise_closed_loop_fb(M, fb, tr.x, JP_STENCIL_4, NULL, 0, &cl) == JP_OK,
          "closed loop: %s", cl.fail_reason);
    const int nx = jp_model_nx(M);
    CHECK(cl.nu == 4, "closed loop inputs %d", cl.nu);
    /* the gains at V0, interpolated as the law does */
    double Kv[4][11];
    int k0 = 0;
    double f = 0.0;
    for (int k = 0; k + 1 < np; k++)
        if (V0 >= Vs[k] && V0 < Vs[k + 1]) {
            k0 = k;
            f = (V0 - Vs[k]) / (Vs[k + 1] - Vs[k]);
        }
    for (int c = 0; c < 4; c++)
        for (int j = 0; j < nc; j++)
            Kv[c][j] = (1 - f) * K[((size_t)k0 * 4 + c) * nc + j]
                       + (np > 1 ? f * K[((size_t)(k0 + 1) * 4 + c) * nc + j] : 0.0);
    int col[JP_MAX_NX];
    for (int i = 0; i < nx; i++)
        col[i] = -1;
    for (int j = 0; j < ns; j++)
        col[si[j]] = j;
    int nbad = 0;
    double worst = 0.0;
    /* the expected closed loop: rows of the model, then of the integrals */
    const double sf = sin(tr.x[JP_PHI]), cf = cos(tr.x[JP_PHI]), st = sin(tr.x[JP_THETA]),
                 ct = cos(tr.x[JP_THETA]);
    /* with the vane actuator lag tau the vanes act through the actuator
     * states nx .. nx+2: d act/dt = (u_controller - act) / tau */
    const double tau = jp_model_params(M)->ctl_actuator_tau;
    const int nsim = jp_sim_nstates(M), nact = nsim - nx;
    for (int i = 0; i < nsim + nz; i++)
        for (int j = 0; j < nsim + nz; j++) {
            double want, tol, size;
            /* the gain of control c on column j (none on the actuator states) */
#define GAIN(c) (j < nx ? (col[j] >= 0 ? Kv[c][col[j]] : 0.0) : j >= nsim ? Kv[c][ns + j - nsim] : 0.0)
            if (i < nx) {
                want = j < nx ? open.A[i][j] : 0.0;
                tol = j < nx ? open.errA[i][j] : 0.0;
                size = fabs(want);
                for (int c = 0; c < 4; c++) {
                    if (c < nact) { /* lagged: B through its actuator state */
                        if (j == nx + c) {
                            want += open.B[i][c];
                            tol += open.errB[i][c];
                            size += fabs(open.B[i][c]);
                        }
                        continue;
                    }
                    const double g = GAIN(c);
                    want -= open.B[i][c] * g;
                    tol += open.errB[i][c] * fabs(g);
                    size += fabs(open.B[i][c] * g);
                }
            } else if (i < nsim) { /* an actuator: (u - act) / tau */
                want = (-GAIN(i - nx) - (i == j)) / tau;
                tol = 0.0;
                size = (fabs(GAIN(i - nx)) + 1.0) / tau;
            } else if (i == nsim) { /* d int_climb_rate/dt = cmd - climb rate */
                const double u = tr.x[JP_U], v = tr.x[JP_V], w = tr.x[JP_W];
                want = j == JP_U ? -st : j == JP_V ? sf * ct : j == JP_W ? cf * ct
                     : j == JP_PHI ? cf * ct * v - sf * ct * w
                     : j == JP_THETA ? -(ct * u + sf * st * v + cf * st * w) : 0.0;
                tol = 0.0;
                size = fabs(want) + 1.0;
            } else { /* d int_theta/dt = cmd - theta */
                want = j == JP_THETA ? -1.0 : 0.0;
                tol = 0.0;
                size = 1.0;
            }
            tol += cl.errA[i][j] + 1e-12 * size;
            if (cl.kindA[i][j] != JP_FD_SMOOTH || (i < nx && j < nx && open.kindA[i][j] != JP_FD_SMOOTH))
                tol *= 4.0;
            const double d = fabs(cl.A[i][j] - want);
            if (d > tol) {
                if (nbad++ < 5)
                    fprintf(stderr, "A_cl[%d][%d] = %.17g, A - B K %.17g (diff %.3g, tol %.3g; "
                                    "kinds %d %d)\n", i, j, cl.A[i][j], want, d, tol,
                            cl.kindA[i][j], i < nx && j < nx ? open.kindA[i][j] : -1);
            }
            if (tol > 0)
                worst = fmax(worst, d / tol);
        }
#undef GAIN
    CHECK(cl.nx == nsim + nz, "closed loop of %d states", cl.nx);
    CHECK(nbad == 0, "V %g, %d points, %s%s: %d entries of A_cl differ from A - B K beyond their "
                     "error bounds", V0, np, with_integrals ? "integrals" : "no integrals",
          nact ? ", actuator lag" : "", nbad);
    printf("A_cl = A - B K at %g m/s (%d points%s%s): worst |diff| / bound %.3g\n", V0, np,
           with_integrals ? ", 2 integrals" : "", nact ? ", actuator lag" : "", worst);
    if (with_integrals && !nact) {
        /* B over the commands: theta and phi commanded (B K of their
         * columns), the integrals' commands (1) */
        for (int i = 0; i < nx; i++) {
            double wp = 0, wr = 0, tp = cl.errB[i][1], tr2 = cl.errB[i][0];
            for (int c = 0; c < 4; c++) {
                wp += open.B[i][c] * Kv[c][7];
                wr += open.B[i][c] * Kv[c][6];
                tp += open.errB[i][c] * fabs(Kv[c][7]) + 1e-12 * fabs(open.B[i][c] * Kv[c][7]);
                tr2 += open.errB[i][c] * fabs(Kv[c][6]) + 1e-12 * fabs(open.B[i][c] * Kv[c][6]);
            }
            CHECK(fabs(cl.B[i][1] - wp) <= tp, "B_cl[%d][pitch] %.17g vs %.17g", i, cl.B[i][1], wp);
            CHECK(fabs(cl.B[i][0] - wr) <= tr2, "B_cl[%d][roll] %.17g vs %.17g", i, cl.B[i][0], wr);
        }
        CHECK_ABS(cl.B[nx][3], 1.0, 1e-12, "d int_climb_rate / d cmd_climb_rate");
        CHECK_ABS(cl.B[nx + 1][1], 1.0, 1e-12, "d int_theta / d cmd_pitch");
        char lab[64];
        CHECK(!strcmp(jp_sim_state_label_fb(M, fb, nx + 1, lab, sizeof lab, NULL), "int_theta"),
              "label %s", lab);
    }
    jp_statefb_free(fb);
}

/* records the states at every sample */
struct rec {
    int n, cap, nx;
    double *x;
};

static int rec_out(void *ctx, double t, const double *x, const double u[JP_NU],
                   const struct jp_command *cmd)
{
    (void)t;
    (void)u;
    (void)cmd;
    struct rec *r = ctx;
    if (r->n < r->cap)
        memcpy(r->x + (size_t)r->n * r->nx, x, sizeof(double) * (size_t)r->nx);
    r->n++;
    return 0;
}

/* K = 0 and u_trim the trim: the open loop holding the trim (mode none),
 * bit for bit, with the integral states beside it */
static void zero_gain_flight(void)
{
    struct jp_trim_result tr;
    trim_at(0.0, &tr);
    static const int si[9] = {JP_U, JP_V, JP_W, JP_P, JP_Q, JP_R, JP_PHI, JP_THETA, JP_PE};
    double K[4 * 11] = {0};
    const double V[1] = {0.0};
    struct jp_statefb *fb = write_fb(&tr, "u, v, w, p, q, r, phi, theta, Pe", si, 9,
                                     "integrals = climb_rate", 1, K, V, 1);
    if (!fb)
        return;
    double x0[JP_MAX_NX];
    memcpy(x0, tr.x, sizeof x0);
    x0[JP_Q] = 0.05; /* a disturbance: the open loop departs from the trim */
    x0[JP_W] = -0.5;
    enum { N = 301 };
    static double xa[N * JP_SIM_MAXN], xb[N * JP_SIM_MAXN];
    struct rec ra = {0, N, jp_model_nx(M), xa}, rb = {0, N, jp_model_nx(M) + 1, xb};
    struct jp_sim_config c;
    jp_sim_config_init(&c);
    c.mode = JP_CTL_NONE;
    memcpy(c.u_trim, tr.u, sizeof c.u_trim);
    c.duration = 3.0;
    c.output = rec_out;
    c.output_ctx = &ra;
    struct jp_sim_result Ra, Rb;
    jp_sim_run(M, &c, x0, &Ra);
    c.mode = JP_CTL_STATEFB;
    c.statefb = fb;
    memset(c.u_trim, 0, sizeof c.u_trim); /* unused: the file's trim */
    c.output_ctx = &rb;
    jp_sim_run(M, &c, x0, &Rb);
    CHECK(Ra.status == JP_SIM_DONE && Rb.status == JP_SIM_DONE, "runs: %s / %s", Ra.reason, Rb.reason);
    CHECK(ra.n == N && rb.n == N && Rb.nx == jp_model_nx(M) + 1, "samples %d %d, states %d", ra.n,
          rb.n, Rb.nx);
    int same = 1;
    for (int k = 0; k < N && k < ra.n; k++)
        for (int i = 0; i < jp_model_nx(M); i++)
            same &= xa[(size_t)k * ra.nx + i] == xb[(size_t)k * rb.nx + i];
    CHECK(same, "K = 0 flies the open loop bit for bit");
    CHECK(fabs(Ra.x[JP_Q]) > 0.01 || fabs(Ra.x[JP_THETA] - tr.x[JP_THETA]) > 0.01,
          "the open loop departs (q %g)", Ra.x[JP_Q]);
    /* the integral of the climb rate is the altitude lost: zg(T) - zg(0) */
    CHECK_ABS(Rb.x[jp_model_nx(M)], Rb.x[JP_ZG] - x0[JP_ZG], 1e-5, "int_climb_rate");
    CHECK(!Rb.left_schedule, "one point: no schedule to leave");
    jp_statefb_free(fb);
    /* a schedule that starts above hover: left at t = 0, said in the result */
    const double V2[2] = {1.0, 5.0};
    double K2[2 * 4 * 9] = {0};
    fb = write_fb(&tr, "u, v, w, p, q, r, phi, theta, Pe", si, 9, "", 0, K2, V2, 2);
    if (!fb)
        return;
    c.statefb = fb;
    c.output = NULL;
    jp_sim_run(M, &c, tr.x, &Rb);
    CHECK(Rb.left_schedule == 1 && Rb.t_left_schedule == 0.0, "left the schedule: %d at %g",
          Rb.left_schedule, Rb.t_left_schedule);
    c.statefb = NULL;
    CHECK(jp_sim_run(M, &c, tr.x, &Rb) == JP_SIM_INVALID, "statefb mode without a controller");
    jp_statefb_free(fb);
}

int main(void)
{
    gsl_set_error_handler_off();
    const char *t = getenv("TMPDIR");
    snprintf(dir, sizeof dir, "%s/test_statefb.XXXXXX", t && *t ? t : "/tmp");
    if (!mkdtemp(dir)) {
        fprintf(stderr, "mkdtemp: %s\n", strerror(errno));
        return 1;
    }
    M = check_model("p11");
    loader_errors();
    law();
    const double V1[1] = {0.0}, V3[2] = {5.0, 15.0};
    closed_loop(0.0, V1, 1, 0);
    closed_loop(0.0, V1, 1, 1);
    closed_loop(10.0, V3, 2, 0); /* the gains interpolated midway, frozen there */
    closed_loop(10.0, V3, 2, 1);
    /* with the vane actuator lag: the actuator states between the model's
     * and the integrals' */
    {
        struct jp_model *m0 = M;
        M = jp_model_clone(m0);
        char err[256];
        CHECK(jp_param_set(M, "controller.actuator_time_constant", 0.05, err, sizeof err) == 0,
              "lag: %s", err);
        closed_loop(10.0, V3, 2, 1);
        closed_loop(0.0, V1, 1, 1);
        jp_model_free(M);
        M = m0;
    }
    zero_gain_flight();
    jp_model_free(M);
    for (int k = 1; k <= nfile; k++) {
        char p[600];
        snprintf(p, sizeof p, "%s/c%d.ini", dir, k);
        unlink(p);
    }
    rmdir(dir);
    return check_done("test_statefb");
}
