/* The trim options shared by jp-trim, jp-lin and jp-sweep (--pitch,
 * --speed and the general steady-flight options), and the columns of a
 * trim row. */
#ifndef JETPACK_APPS_TRIMCLI_H
#define JETPACK_APPS_TRIMCLI_H

#include <stddef.h>

#include "jetpack/jetpack.h"

struct cli;

struct trimcli {
    int have_pitch, have_speed, general;
    double *values;  /* pitch-down attitudes (deg) or speeds (m/s) */
    int n;
    double climb, turn_rate, heading, sideslip, altitude; /* m/s, deg/s, deg, deg, m */
    double wind[3];
    int have_wind;
    int keep_going, cold;
};

extern const char trimcli_help[];

void trimcli_init(struct trimcli *t);
/* Consumes a trim option at argv[*i]; returns 1 if it was one. */
int trimcli_option(struct trimcli *t, struct cli *c, int argc, char **argv, int *i);
/* Checks the combination and fills the defaults (default_pitch e.g. "0:30:1"). */
void trimcli_finish(struct trimcli *t, struct cli *c, const char *default_pitch,
                    const char *default_speed);
/* --model's value: rigid, long or lat as the reduced model (linear.h),
 * or dies naming them (jp-lin's and jp-design's option). */
enum jp_reduced trimcli_model(const struct cli *c, const char *v);
/* Applies --wind to the model (environment.wind). */
void trimcli_apply(const struct trimcli *t, const struct cli *c, struct jp_model *m);
/* The operating-point specification of point k. */
void trimcli_spec(const struct trimcli *t, const struct jp_model *m, int k,
                  struct jp_opspec *s);

/* State i's column in jp-sim's history, in its units there: "u_mps" ...
 * "zg_m", then each engine's power "Pe_W" (one engine) or "Pe_NAME_W";
 * its factor to SI (deg to rad for the angles) in *to_si if not NULL.
 * (The controls' columns: jp_model_control_column.) */
const char *trimcli_state_column(const struct jp_model *m, int i, char *out, size_t n,
                                 double *to_si);

/* Columns of a trim row (the controls by the aircraft's names: eta_deg and
 * throttle for the jetpack; general adds phi_deg and the roll and yaw
 * controls, xi_deg and zeta_deg for the jetpack). */
int trimcli_columns(const struct jp_model *m, int general, const char **names, int *is_text);
/* Fills a row from a result (numbers blank unless converged). */
void trimcli_row(const struct jp_model *m, int general, double input_value,
                 const struct trimcli *t, const struct jp_trim_result *r, double *values,
                 const char **texts);

/* The same from a result and its extras (for results computed elsewhere,
 * as by a sweep); by_pitch / by_airspeed: the input value is a pitch-down
 * attitude (deg) or an airspeed (m/s) to show for a failed point. */
void trimcli_row_values(const struct jp_model *m, int general, double input_value,
                        int by_pitch, int by_airspeed, const struct jp_trim_result *r,
                        const struct jp_trim_extras *e, double *values, const char **texts);

#endif
