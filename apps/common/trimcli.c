/* Trim options and rows shared by the apps; see trimcli.h. */
#include "trimcli.h"
#include "cli.h"
#include "args.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define DEG (M_PI / 180.0)

const char trimcli_help[] =
    "Operating points (level flight unless a general option is given):\n"
    "  --pitch A:B:STEP    pitch-down attitudes in deg (nose down positive; -180 to\n"
    "                      180), one trim each: unknowns airspeed, eta, throttle\n"
    "                      (Figure 12)\n"
    "  --speed A:B:STEP    airspeeds in m/s (0 to 1000): unknowns pitch, eta, throttle\n"
    "General steady flight (6-DOF: unknowns pitch or speed, roll, xi, eta, zeta,\n"
    "throttle; --speed is then the horizontal speed over the ground):\n"
    "  --climb VZ          climb rate, m/s (positive up; -100 to 100)\n"
    "  --wind X,Y,Z        wind velocity, earth axes (north, east, down), m/s: the\n"
    "                      way the air moves; a wind from the right of a north-facing\n"
    "                      aircraft is 0,-5,0 (each within +-200)\n"
    "  --turn-rate R       turn rate psi_dot, deg/s (positive to the right; -1000 to\n"
    "                      1000)\n"
    "  --heading H         heading psi, deg (default 0, north; -360 to 360)\n"
    "  --sideslip B        direction of the ground velocity relative to the nose, deg\n"
    "                      (the track is heading + sideslip; -180 to 180)\n"
    "  --altitude H        height above the ground, m (default 100: no gear contact;\n"
    "                      0 to 1e5)\n"
    "  --cold              trim every point from the fixed cold guess (no warm start)\n"
    "  --keep-going        exit 0 even if some points fail (they are still printed)\n"
    "For an aircraft of another layout (doc/aircraft-files.md) xi, eta, zeta and\n"
    "the throttle are its controls commanding roll, pitch, yaw and climb, and the\n"
    "columns take their names; one not laterally symmetric needs --climb 0.\n";

void trimcli_init(struct trimcli *t)
{
    memset(t, 0, sizeof *t);
    t->altitude = 100.0;
}

/* The meaningful ranges of the options (the help text gives them): an
 * attitude is an angle of at most a half turn either way, a speed is not
 * negative (the ground track is --heading + --sideslip, not a sign), a
 * climb rate and a wind component as jp-sim's commands and the aircraft
 * file's environment.wind allow, a turn rate as jp-sim's yaw-rate command. */
#define PITCH_MAX 180.0   /* deg */
#define SPEED_MAX 1000.0  /* m/s */
#define CLIMB_MAX 100.0   /* m/s */
#define TURN_MAX 1000.0   /* deg/s */
#define HEADING_MAX 360.0 /* deg */
#define SIDESLIP_MAX 180.0 /* deg */
#define ALTITUDE_MAX 1e5  /* m */
#define WIND_MAX 200.0    /* m/s */

static int values(struct cli *c, const char *opt, const char *s, double lo, double hi,
                  const char *unit, double **out)
{
    const int n = cli_range(c, opt, s, out);
    for (int k = 0; k < n; k++)
        cli_check_range(c, opt, s, (*out)[k], lo, hi, unit);
    return n;
}

int trimcli_option(struct trimcli *t, struct cli *c, int argc, char **argv, int *i)
{
    const char *a = argv[*i];
    if (!strcmp(a, "--pitch")) {
        if (t->have_pitch || t->have_speed)
            cli_die(c, "give one of --pitch and --speed, once");
        t->have_pitch = 1;
        t->n = values(c, a, cli_value(c, argc, argv, i), -PITCH_MAX, PITCH_MAX, "deg", &t->values);
    } else if (!strcmp(a, "--speed")) {
        if (t->have_pitch || t->have_speed)
            cli_die(c, "give one of --pitch and --speed, once");
        t->have_speed = 1;
        t->n = values(c, a, cli_value(c, argc, argv, i), 0.0, SPEED_MAX, "m/s", &t->values);
    } else if (!strcmp(a, "--climb")) {
        t->climb = cli_number_in(c, a, cli_value(c, argc, argv, i), -CLIMB_MAX, CLIMB_MAX, "m/s");
        t->general = 1;
    } else if (!strcmp(a, "--wind")) {
        const char *v = cli_value(c, argc, argv, i);
        cli_numbers(c, a, v, t->wind, 3);
        for (int k = 0; k < 3; k++)
            cli_check_range(c, a, v, t->wind[k], -WIND_MAX, WIND_MAX, "m/s");
        t->have_wind = 1;
        t->general = 1;
    } else if (!strcmp(a, "--turn-rate")) {
        t->turn_rate = cli_number_in(c, a, cli_value(c, argc, argv, i), -TURN_MAX, TURN_MAX,
                                     "deg/s");
        t->general = 1;
    } else if (!strcmp(a, "--heading")) {
        t->heading = cli_number_in(c, a, cli_value(c, argc, argv, i), -HEADING_MAX, HEADING_MAX,
                                   "deg");
        t->general = 1;
    } else if (!strcmp(a, "--sideslip")) {
        t->sideslip = cli_number_in(c, a, cli_value(c, argc, argv, i), -SIDESLIP_MAX,
                                    SIDESLIP_MAX, "deg");
        t->general = 1;
    } else if (!strcmp(a, "--altitude")) {
        t->altitude = cli_number_in(c, a, cli_value(c, argc, argv, i), 0.0, ALTITUDE_MAX, "m");
    } else if (!strcmp(a, "--cold")) {
        t->cold = 1;
    } else if (!strcmp(a, "--keep-going")) {
        t->keep_going = 1;
    } else {
        return 0;
    }
    return 1;
}

void trimcli_finish(struct trimcli *t, struct cli *c, const char *default_pitch,
                    const char *default_speed)
{
    if (t->have_pitch || t->have_speed)
        return;
    if (t->general || !default_pitch) {
        t->have_speed = 1;
        t->n = cli_range(c, "--speed", t->general ? "0" : default_speed, &t->values);
    } else {
        t->have_pitch = 1;
        t->n = cli_range(c, "--pitch", default_pitch, &t->values);
    }
}

void trimcli_apply(const struct trimcli *t, const struct cli *c, struct jp_model *m)
{
    /* every trim of a layout without one control per axis fails, and its
     * columns would be named after controls that do not command them */
    char why[256];
    int ctl[4];
    if (!jp_model_axis_controls(m, ctl, why, sizeof why))
        cli_die(c, "cannot trim this aircraft: %s", why);
    if (!t->have_wind)
        return;
    static const char *const names[3] = {"environment.wind.x", "environment.wind.y",
                                         "environment.wind.z"};
    char err[512];
    for (int k = 0; k < 3; k++)
        if (jp_param_set(m, names[k], t->wind[k], err, sizeof err) != JP_OK)
            cli_die(c, "--wind: %s", err);
}

void trimcli_spec(const struct trimcli *t, const struct jp_model *m, int k, struct jp_opspec *s)
{
    const double v = t->values[k];
    if (t->general) {
        jp_opspec_init(s, m, JP_TRIM_GENERAL);
        s->climb = t->climb;
        s->turn_rate = t->turn_rate * DEG;
        s->heading = t->heading * DEG;
        s->track = (t->heading + t->sideslip) * DEG;
        if (t->have_pitch) {
            s->fix_pitch = 1;
            s->theta = -v * DEG;
        } else {
            s->speed = v;
        }
    } else if (t->have_pitch) {
        jp_opspec_init(s, m, JP_TRIM_LEVEL_PITCH);
        s->theta = -v * DEG;
    } else {
        jp_opspec_init(s, m, JP_TRIM_LEVEL_SPEED);
        s->speed = v;
    }
    s->altitude = t->altitude;
}

/* A control's column: NAME_deg for an angle, NAME for a fraction; the
 * climb control "thr" (the jetpack's) is the column "throttle". */


const char *trimcli_state_column(const struct jp_model *m, int i, char *out, size_t n,
                                 double *to_si)
{
    static const char *const rigid[JP_NRIGID] = {
        "u_mps", "v_mps", "w_mps", "p_radps", "q_radps", "r_radps", "phi_deg", "theta_deg",
        "psi_deg", "xg_m", "yg_m", "zg_m"};
    if (i < JP_NRIGID)
        snprintf(out, n, "%s", rigid[i]);
    else
        snprintf(out, n, "%s_W", jp_model_state_name(m, i));
    if (to_si)
        *to_si = i >= JP_PHI && i <= JP_PSI ? M_PI / 180.0 : 1.0;
    return out;
}

int trimcli_columns(const struct jp_model *m, int general, const char **names, int *is_text)
{
    static char ctlname[4][JP_NAME_LEN + 8];
    int ctl[4];
    jp_model_axis_controls(m, ctl, NULL, 0); /* a refused layout: every trim fails */
    for (int k = 0; k < 4; k++)
        jp_model_control_column(m, ctl[k], ctlname[k], sizeof ctlname[k]);
    const char *const cols_level[] = {
        "pitch_down_deg", "airspeed_mps", ctlname[JP_AXIS_PITCH], ctlname[JP_AXIS_CLIMB],
        "thrust_per_duct_N", "engine_power_kW", "mass_flow_kgps", "cp_height_m", "residual",
        "status", "reason", "warning"};
    const char *const cols_general[] = {
        "pitch_down_deg", "airspeed_mps", ctlname[JP_AXIS_PITCH], ctlname[JP_AXIS_CLIMB],
        "thrust_per_duct_N", "engine_power_kW", "mass_flow_kgps", "cp_height_m", "residual",
        "status", "phi_deg", ctlname[JP_AXIS_ROLL], ctlname[JP_AXIS_YAW], "reason", "warning"};
    const int n = general ? 15 : 12;
    for (int i = 0; i < n; i++) {
        names[i] = general ? cols_general[i] : cols_level[i];
        is_text[i] = !strcmp(names[i], "status") || !strcmp(names[i], "reason")
            || !strcmp(names[i], "warning");
    }
    return n;
}

void trimcli_row(const struct jp_model *m, int general, double input_value,
                 const struct trimcli *t, const struct jp_trim_result *r, double *v,
                 const char **texts)
{
    struct jp_trim_extras e;
    jp_trim_extras(m, r, &e);
    trimcli_row_values(m, general, input_value, t->have_pitch, t->have_speed && !t->general, r,
                       &e, v, texts);
}

void trimcli_row_values(const struct jp_model *m, int general, double input_value,
                        int by_pitch, int by_airspeed, const struct jp_trim_result *r,
                        const struct jp_trim_extras *e, double *v, const char **texts)
{
    int ctl[4];
    jp_model_axis_controls(m, ctl, NULL, 0); /* a refused layout: every trim fails */
    const struct jp_layout *L = jp_model_layout(m);
    double cv[4]; /* the controls in the file's units (deg for an angle) */
    for (int k = 0; k < 4; k++)
        cv[k] = L->control[ctl[k]].is_angle ? r->u[ctl[k]] * 180.0 / M_PI : r->u[ctl[k]];
    double power = 0.0; /* every engine's */
    for (int i = 0; i < L->n_engines; i++)
        power += r->x[JP_PE + i];
    const int ok = r->status == JP_TRIM_CONVERGED;
    const double nan = NAN;
    const double air = e->airspeed;
    /* a failed point shows only what identifies it: the given attitude or speed */
    /* by attitude, the attitude as given (exact); else the trimmed one */
    v[0] = by_pitch ? input_value : (ok ? -r->x[JP_THETA] * 180.0 / M_PI : nan);
    /* the operating point's value as given (a level trim at a speed flies
     * exactly that airspeed; |V0b| would differ from it by a rounding) */
    v[1] = by_airspeed ? input_value : (ok ? air : nan);
    v[2] = ok ? cv[JP_AXIS_PITCH] : nan;
    v[3] = ok ? cv[JP_AXIS_CLIMB] : nan;
    v[4] = ok ? e->thrust : nan;
    v[5] = ok ? power / 1000.0 : nan;
    v[6] = ok ? e->mdot : nan;
    v[7] = ok ? e->cp_height : nan;
    v[8] = r->residual;
    texts[9] = jp_trim_status_string(r->status);
    if (general) {
        v[10] = ok ? r->x[JP_PHI] * 180.0 / M_PI : nan;
        v[11] = ok ? cv[JP_AXIS_ROLL] : nan;
        v[12] = ok ? cv[JP_AXIS_YAW] : nan;
        texts[13] = ok ? "" : r->reason;
        texts[14] = ok ? r->warning : "";
    } else {
        texts[10] = ok ? "" : r->reason;
        texts[11] = ok ? r->warning : "";
    }
}

enum jp_reduced trimcli_model(const struct cli *c, const char *v)
{
    if (!strcmp(v, "rigid"))
        return JP_RED_RIGID9;
    if (!strcmp(v, "long"))
        return JP_RED_LONG;
    if (!strcmp(v, "lat"))
        return JP_RED_LAT;
    cli_die(c, "--model %s: expected rigid, long or lat", v);
}
