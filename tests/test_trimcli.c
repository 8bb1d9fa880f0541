/* apps/common/trimcli.c, as trimcli.h promises: the trim options (one of
 * --pitch and --speed, once; each value in its range, the message naming
 * the option, the value and the range; the general options set general),
 * the defaults trimcli_finish fills, the columns of a trim row by the
 * aircraft's control names (p11's eta_deg and throttle, quad's dpitch and throttle;
 * general adds phi_deg and the roll and yaw controls), and the history's
 * state columns with their factors to SI.  What dies runs in a forked
 * child (childrun.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "childrun.h"

#include "cli.h"
#include "trimcli.h"

static struct cli c;

/* the options argv (NULL-terminated) parsed as an app does: 0, or
 * exit(3) for an argument that is no trim option */
static void parse(struct trimcli *t, const char *const *args)
{
    int argc = 0;
    while (args[argc])
        argc++;
    trimcli_init(t);
    for (int i = 0; i < argc; i++)
        if (!trimcli_option(t, &c, argc, (char **)args, &i))
            exit(3);
}

#define DIES(want, ...)                                                                     \
    do {                                                                                    \
        const char *const a_[] = {__VA_ARGS__, NULL};                                       \
        struct child ch_;                                                                   \
        struct trimcli t_;                                                                  \
        IN_CHILD(&ch_, parse(&t_, a_));                                                     \
        CHECK(child_code(&ch_) == 2 && !strcmp(ch_.err, "jp-test: " want "\n"),             \
              "%s: status %d, stderr '%s', expected 'jp-test: %s'", #__VA_ARGS__,            \
              child_code(&ch_), ch_.err, want);                                             \
    } while (0)

static void test_options(void)
{
    struct trimcli t;
    parse(&t, (const char *const[]){"--pitch", "0:30:1", "--altitude", "50", "--cold", NULL});
    CHECK(t.have_pitch && !t.have_speed && t.n == 31 && t.values[30] == 30 && !t.general
          && t.altitude == 50 && t.cold && !t.keep_going, "--pitch 0:30:1 --altitude 50 --cold");
    free(t.values);
    parse(&t, (const char *const[]){"--speed", "0:28:0.1", "--keep-going", NULL});
    CHECK(t.have_speed && t.n == 281 && t.values[123] == 12.3 && t.keep_going && t.altitude == 100,
          "--speed 0:28:0.1 --keep-going (altitude default 100)");
    free(t.values);
    parse(&t, (const char *const[]){"--climb", "-2", "--wind", "1,-5,0.5", "--turn-rate", "10",
                                    "--heading", "-360", "--sideslip", "180", NULL});
    CHECK(t.general && t.climb == -2 && t.have_wind && t.wind[0] == 1 && t.wind[1] == -5
          && t.wind[2] == 0.5 && t.turn_rate == 10 && t.heading == -360 && t.sideslip == 180,
          "the general options");
    /* an argument that is no trim option: 0, *i as it was */
    const char *const other[] = {"--aircraft", "quad"};
    int i = 0;
    trimcli_init(&t);
    CHECK(trimcli_option(&t, &c, 2, (char **)other, &i) == 0 && i == 0, "--aircraft is not one");

    DIES("give one of --pitch and --speed, once", "--pitch", "0", "--speed", "5");
    DIES("give one of --pitch and --speed, once", "--pitch", "0", "--pitch", "1");
    DIES("--pitch '0:200:100': 200 is out of range (expected -180 to 180 deg)", "--pitch", "0:200:100");
    DIES("--speed '-1': -1 is out of range (expected 0 to 1000 m/s)", "--speed", "-1");
    DIES("--speed '0:5:0': the step is 0 (expected A:B:STEP with STEP != 0)", "--speed", "0:5:0");
    DIES("--climb '101': 101 is out of range (expected -100 to 100 m/s)", "--climb", "101");
    DIES("--climb 'nan': not a number (expected a decimal number)", "--climb", "nan");
    DIES("--wind '1,2': expected 3 comma-separated numbers, got 2", "--wind", "1,2");
    DIES("--wind '0,300,0': 300 is out of range (expected -200 to 200 m/s)", "--wind", "0,300,0");
    DIES("--turn-rate '1001': 1001 is out of range (expected -1000 to 1000 deg/s)", "--turn-rate", "1001");
    DIES("--heading '361': 361 is out of range (expected -360 to 360 deg)", "--heading", "361");
    DIES("--sideslip '-181': -181 is out of range (expected -180 to 180 deg)", "--sideslip", "-181");
    DIES("--altitude '-1': -1 is out of range (expected 0 to 100000 m)", "--altitude", "-1");
    DIES("option --heading needs a value (see --help)", "--heading");
}

static void test_finish(void)
{
    struct trimcli t;
    parse(&t, (const char *const[]){NULL});
    trimcli_finish(&t, &c, "0:30:1", "0:20:5");
    CHECK(t.have_pitch && t.n == 31, "no option: the default pitch range (%d)", t.n);
    free(t.values);
    parse(&t, (const char *const[]){NULL});
    trimcli_finish(&t, &c, NULL, "0:20:5");
    CHECK(t.have_speed && t.n == 5 && t.values[4] == 20, "no default pitch: the speeds (%d)", t.n);
    free(t.values);
    parse(&t, (const char *const[]){"--climb", "1", NULL});
    trimcli_finish(&t, &c, "0:30:1", "0:20:5");
    CHECK(t.have_speed && t.n == 1 && t.values[0] == 0, "general: hover, speed 0 (%d)", t.n);
    free(t.values);
    parse(&t, (const char *const[]){"--pitch", "5", NULL});
    trimcli_finish(&t, &c, "0:30:1", "0:20:5");
    CHECK(t.have_pitch && t.n == 1 && t.values[0] == 5, "a given --pitch kept (%d)", t.n);
    free(t.values);
}

static void expect_columns(const char *ac, int general, const char *want)
{
    struct jp_model *m = check_model(ac);
    const char *names[32];
    int is_text[32];
    const int n = trimcli_columns(m, general, names, is_text);
    char got[1024] = "";
    for (int i = 0; i < n; i++) {
        strcat(got, i ? "," : "");
        strcat(got, names[i]);
        if (is_text[i])
            strcat(got, "*");
    }
    CHECK(!strcmp(got, want), "%s%s columns: '%s', expected '%s'", ac, general ? " general" : "",
          got, want);
    jp_model_free(m);
}

static void test_columns(void)
{
    expect_columns("p11", 0, "pitch_down_deg,airspeed_mps,eta_deg,throttle,thrust_per_duct_N,"
                   "engine_power_kW,mass_flow_kgps,cp_height_m,residual,status*,reason*,warning*");
    expect_columns("p11", 1, "pitch_down_deg,airspeed_mps,eta_deg,throttle,thrust_per_duct_N,"
                   "engine_power_kW,mass_flow_kgps,cp_height_m,residual,status*,phi_deg,xi_deg,"
                   "zeta_deg,reason*,warning*");
    expect_columns("quad", 0, "pitch_down_deg,airspeed_mps,dpitch,throttle,thrust_per_duct_N,"
                   "engine_power_kW,mass_flow_kgps,cp_height_m,residual,status*,reason*,warning*");
    struct jp_model *m = check_model("p11");
    char b[64];
    double f = 0;
    CHECK(!strcmp(trimcli_state_column(m, 0, b, sizeof b, &f), "u_mps") && f == 1, "state 0: %s %g", b, f);
    CHECK(!strcmp(trimcli_state_column(m, JP_THETA, b, sizeof b, &f), "theta_deg") && f == M_PI / 180,
          "theta: %s %g", b, f);
    CHECK(!strcmp(trimcli_state_column(m, JP_ZG, b, sizeof b, NULL), "zg_m"), "zg: %s", b);
    CHECK(!strcmp(trimcli_state_column(m, JP_NRIGID, b, sizeof b, &f), "Pe_W") && f == 1,
          "p11's one engine: %s %g", b, f);
    jp_model_free(m);
}

int main(void)
{
    c.prog = "jp-test";
    test_options();
    test_finish();
    test_columns();
    return check_done("trimcli");
}
