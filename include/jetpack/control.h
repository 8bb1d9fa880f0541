/* The paper's controllers (doc/model.md 11): a rate controller on p, q, r and
 * climb rate, and a nested attitude controller (outer loop on phi, theta
 * with a norm-limited rate target (57), inner loop on p, q), yaw and climb
 * rate-controlled in both.  A trim feed-forward is added; the vanes are
 * limited to +-max_deflection and the throttle to [0, 1].  Gains come from
 * the aircraft file's [controller] section.  Pure functions of their
 * inputs. */
#ifndef JETPACK_CONTROL_H
#define JETPACK_CONTROL_H

#include "jetpack/export.h"
#include "jetpack/model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* JP_CTL_STATEFB: a state-feedback controller from a controller file
 * (statefb.h), which the simulation and the closed-loop linearisation take
 * beside the mode (jp_sim_config.statefb, jp_linearise_closed_loop_fb);
 * jp_control itself returns u_trim for it. */
enum jp_ctl_mode { JP_CTL_NONE, JP_CTL_RATE, JP_CTL_ATTITUDE, JP_CTL_STATEFB };

/* "none", "rate", "attitude", "statefb"; and back (-1 if unknown; only the
 * first three parse: a controller file is named by its path) */
JP_API const char *jp_ctl_mode_name(int mode);
JP_API int jp_ctl_mode_parse(const char *name);

/* Pilot commands, SI.  roll and pitch are attitudes phi, theta (rad) for
 * the attitude controller and rates p, q (rad/s) for the rate controller. */
struct jp_command {
    double roll, pitch;   /* rad or rad/s */
    double yaw_rate;      /* rad/s */
    double climb_rate;    /* m/s, positive up */
};

/* The controls for state x under mode, commands cmd and the trim
 * feed-forward u_trim (jp_model_nu of them); JP_CTL_NONE returns u_trim.
 * The roll, pitch, yaw and climb laws act through the controls commanding
 * those axes (jp_model_axis_controls), each in its sense
 * (jp_model_control_sense), within its range.  Writes u. */
JP_API void jp_control(const struct jp_model *m, int mode, const double *x,
                       const struct jp_command *cmd, const double *u_trim, double *u);

/* The commands that hold a trim: its attitude (or zero rates) and its
 * climb rate. */
JP_API void jp_command_of_trim(int mode, const double x[JP_NX], struct jp_command *cmd);

/* The climb rate of a state, -zg_dot (m/s). */
JP_API double jp_climb_rate(const double x[JP_NX]);

#ifdef __cplusplus
}
#endif

#endif
