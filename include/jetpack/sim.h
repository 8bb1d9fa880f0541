/* Simulation: the model flown by a controller, integrated with GSL's
 * odeiv2 driver (an adaptive embedded Runge-Kutta-Fehlberg 4(5) method with
 * error control), output at a fixed step, with events that stop a run.
 *
 * The simulated state is the model's 13 states, followed by the three vane
 * positions xi_act, eta_act, zeta_act when the aircraft has an actuator lag
 * (controller.actuator_time_constant > 0).
 */
#ifndef JETPACK_SIM_H
#define JETPACK_SIM_H

#include "jetpack/control.h"
#include "jetpack/export.h"
#include "jetpack/model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* the model's states, 3 vane actuators and a state-feedback controller's
 * integral states (jp_statefb_load refuses more than fit) */
#define JP_SIM_MAXN (JP_MAX_NX + 4)
#define JP_SIM_MAX_SAMPLES 1e12     /* output steps of a run at most (duration / output_step) */

/* Number of simulated states for the model (13 or 16). */
JP_API int jp_sim_nstates(const struct jp_model *m);

/* The same with the integral states of a state-feedback controller fb
 * (NULL: none) after them. */
struct jp_statefb;
JP_API int jp_sim_nstates_fb(const struct jp_model *m, const struct jp_statefb *fb);

/* The closed-loop derivative: controls from the controller (mode, cmd,
 * feed-forward u_trim) through the actuator lag, then the model with wind
 * (earth axes; NULL for the model's).  xs has jp_sim_nstates(m) entries.
 * u (may be NULL) gets the controls applied.  Returns the model's status. */
JP_API int jp_sim_derivs(const struct jp_model *m, int mode, const double *xs,
                         const struct jp_command *cmd, const double u_trim[JP_NU],
                         const double *wind, double *dxs, double u[JP_NU],
                         struct jp_breakdown *bd);

/* The same for mode JP_CTL_STATEFB with its controller fb (u_trim unused
 * then, may be NULL): xs has jp_sim_nstates_fb(m, fb) entries, the
 * integral states last.  Any other mode: jp_sim_derivs (fb unused). */
JP_API int jp_sim_derivs_fb(const struct jp_model *m, int mode, const struct jp_statefb *fb,
                            const double *xs, const struct jp_command *cmd,
                            const double u_trim[JP_NU], const double *wind, double *dxs,
                            double u[JP_NU], struct jp_breakdown *bd);

enum jp_sim_status {
    JP_SIM_DONE = 0,       /* ran to the end */
    JP_SIM_TOUCHDOWN = 1,  /* ground contact after flight (if asked to stop there) */
    JP_SIM_DIVERGED = 2,   /* a rate, attitude or speed beyond its limit */
    JP_SIM_INVALID = 3,    /* the model rejected a state (e.g. theta at 90 deg), or the
                              configuration (a duration that is not a number >= 0 of at
                              most JP_SIM_MAX_SAMPLES output steps, an output step that
                              is not finite, a layout without a control per axis) */
    JP_SIM_ERROR = 4       /* the integrator failed */
};

JP_API const char *jp_sim_status_string(int status);

struct jp_sim_config {
    int mode;                         /* enum jp_ctl_mode */
    /* mode JP_CTL_STATEFB: the controller (statefb.h), whose trims replace
     * u_trim and the feed-forward schedule; its integral states follow
     * the actuator states in the simulated state, starting at 0, and the
     * actuator states start at its controls at t = 0 */
    const struct jp_statefb *statefb;
    double u_trim[JP_NU];             /* feed-forward (held controls for JP_CTL_NONE) */
    /* commands at time t; NULL: cmd0 throughout */
    void (*command)(void *ctx, double t, struct jp_command *cmd);
    void *command_ctx;
    struct jp_command cmd0;
    /* wind (earth axes, m/s) at time t; NULL: the model's */
    void (*wind)(void *ctx, double t, double w[3]);
    void *wind_ctx;
    /* scheduled feed-forward for the attitude controller: the trim controls
     * against pitch attitude (n_ff points, ff_theta increasing, ff_u n_ff x
     * JP_NU row-major), interpolated at the pitch command; n_ff = 0: u_trim */
    int n_ff;
    const double *ff_theta;
    const double *ff_u;
    /* the feed-forward at time t, replacing u_trim and the schedule: with
     * JP_CTL_NONE the controls applied (recorded controls replayed open
     * loop); NULL: u_trim or the schedule */
    void (*controls)(void *ctx, double t, double u[JP_NU]);
    void *controls_ctx;
    double duration;                  /* s, >= 0 (JP_SIM_INVALID otherwise) */
    double output_step;               /* s; <= 0: 0.01 s */
    double eps_abs, eps_rel;          /* error control (defaults 1e-7, 1e-7; the absolute
                                         error is scaled per state by its size) */
    int stop_on_touchdown;
    double max_rate, max_angle, max_speed; /* rad/s, rad, m/s: divergence limits */
    /* called at t = 0 and every output step; a non-zero return stops the run */
    int (*output)(void *ctx, double t, const double *xs, const double u[JP_NU],
                  const struct jp_command *cmd);
    void *output_ctx;
    /* instead of output, where set: the same call with the sample's state
     * derivatives (jp_sim_nstates of them; the first jp_model_nx are f's)
     * and f's breakdown, which the run has at each sample for the controls
     * anyway (an output that needs the forces then evaluates f no second
     * time); output_ctx is its context too.  With either output, a sample
     * takes the integrator's own evaluation at its (t, xs), the last of
     * the step that ended there (the same bits), and evaluates f itself
     * only where there is none (normally only at t = 0): command, wind and
     * controls are to be functions of t, as the integrator's repeated calls
     * assume anyway */
    int (*output_f)(void *ctx, double t, const double *xs, const double u[JP_NU],
                    const struct jp_command *cmd, const double *xsdot,
                    const struct jp_breakdown *b);
    /* called at each output step's time up to the last the run reaches
     * (t = 0 first), with the duration: a user's progress, which changes
     * nothing in the run; NULL: none */
    void (*progress)(void *ctx, double t, double duration);
    void *progress_ctx;
};

/* Defaults: no controller, 10 s, output every 0.01 s, tolerances 1e-7,
 * limits 10 rad/s, 85 deg, 100 m/s. */
JP_API void jp_sim_config_init(struct jp_sim_config *c);

struct jp_sim_result {
    int status;
    char reason[256];
    double t_end;
    int nx;
    double x[JP_SIM_MAXN];
    long steps;     /* accepted integrator steps */
    long fevals;    /* evaluations of the closed-loop derivative: the integrator's, and
                     * those of the samples that could not take one of its */
    /* a state-feedback controller's schedule (two or more points) left:
     * 1 and the first sample's time where the airspeed was outside it */
    int left_schedule;
    double t_left_schedule;
};

/* The name and unit of state i of a simulation or closed loop: the
 * model's states, then the vane actuators named after the controls they
 * lag, "NAME_act" ("xi_act" ... for the jetpack), in the control's unit.
 * Writes the name to buf (n bytes) and returns it; *unit (if not NULL)
 * gets the unit. */
JP_API const char *jp_sim_state_label(const struct jp_model *m, int i, char *buf, size_t n,
                                      const char **unit);

/* The same with the integral states of a state-feedback controller fb
 * (NULL: none) after the actuators: "int_NAME" (statefb.h). */
JP_API const char *jp_sim_state_label_fb(const struct jp_model *m, const struct jp_statefb *fb,
                                         int i, char *buf, size_t n, const char **unit);

/* Simulates from x0 (13 model states; the vane states, if any, start at
 * the feed-forward).  Returns result->status. */
JP_API int jp_sim_run(const struct jp_model *m, const struct jp_sim_config *c,
                      const double *x0, struct jp_sim_result *result);

/* Builds a feed-forward schedule: level-flight trims at n pitch attitudes
 * from theta_lo to theta_hi (rad), warm-started outward from the one
 * nearest 0; an attitude without a trim takes its neighbour's controls.
 * An aircraft that is not laterally symmetric gets the 6-DOF trims at
 * those attitudes, with no climb (jp_trim_level).
 * Writes theta[n], u[n * JP_NU]; returns the number that trimmed. */
JP_API int jp_sim_schedule(const struct jp_model *m, double theta_lo, double theta_hi, int n,
                           double *theta, double *u);

/* The feed-forward of config c for pitch command pitch (u_trim or the
 * schedule), written to u. */
JP_API void jp_sim_feedforward(const struct jp_sim_config *c, double pitch, double u[JP_NU]);

/* Linearises the closed loop about a trim (x0, u_trim) with the commands
 * that hold it: A over the simulated states (13, or 16 with the actuator
 * lag), B over the commands (roll, pitch, yaw rate, climb rate).  The
 * vane and throttle limits are not active at a trim inside them. */
struct jp_linear;
JP_API int jp_linearise_closed_loop(const struct jp_model *m, int mode, const double x0[JP_NX],
                                    const double u_trim[JP_NU], struct jp_linear *lin);

/* The same with a stencil and ny outputs (linear.h's names) for C and D,
 * which are then over the closed-loop states and the commands. */
JP_API int jp_linearise_closed_loop_ex(const struct jp_model *m, int mode,
                                       const double x0[JP_NX], const double u_trim[JP_NU],
                                       int stencil, const char *const *outputs, int ny,
                                       struct jp_linear *lin);

/* The closed loop of the aircraft with the state-feedback controller fb
 * about the trim x0, with the commands that hold it
 * (jp_statefb_command_of_trim): A over the simulated states and the
 * integral states (jp_sim_nstates_fb), B over the commands (roll, pitch,
 * yaw rate, climb rate), C, D as jp_linearise_closed_loop_ex's.  The
 * schedule is frozen at x0's airspeed (the gains and trims there, not
 * their change with the airspeed: the linear model the design assumes,
 * whose A is A - B K of the open loop).  lin->xdot0 is the closed loop's
 * residual at x0 (with the controller's controls there). */
JP_API int jp_linearise_closed_loop_fb(const struct jp_model *m, const struct jp_statefb *fb,
                                       const double x0[JP_NX], int stencil,
                                       const char *const *outputs, int ny,
                                       struct jp_linear *lin);

#ifdef __cplusplus
}
#endif

#endif
