/* A state-feedback controller with a gain schedule, read from a
 * controller file (doc/controller-files.md; jp-design writes them):
 * for each scheduled airspeed the trim state and controls and a gain
 * matrix K over named states, commanded states and integral states.
 *
 * The control law at state x with commands c and airspeed V (the true
 * airspeed of x, |air velocity|, with the wind):
 *   (x_trim, u_trim, K) interpolated linearly in V between the two
 *   scheduled points around it, held at the end points outside;
 *   e_j = x[state_j] - ref_j, ref_j the command for a commanded state,
 *   else x_trim_j (for phi, theta, psi the difference wrapped into
 *   (-pi, pi]);
 *   u = u_trim - K_x e - K_z z, each control clipped to its range.
 * Integral states z_k: dz_k/dt = command_k - measured_k (the climb rate,
 * or a state of `states` against its reference).
 *
 * In a simulation (sim.h, mode JP_CTL_STATEFB, jp_sim_config.statefb) the
 * integral states follow the actuator states; in a closed-loop
 * linearisation (jp_linearise_closed_loop_fb) they are extra states named
 * "int_<name>". */
#ifndef JETPACK_STATEFB_H
#define JETPACK_STATEFB_H

#include <stddef.h>

#include "jetpack/control.h"
#include "jetpack/export.h"
#include "jetpack/model.h"

#ifdef __cplusplus
extern "C" {
#endif

#define JP_STATEFB_MAXZ 8   /* integral states at most */
#define JP_STATEFB_MAXP 1000 /* scheduled points at most */

/* The command a commanded state follows (jp_command's member) */
enum jp_statefb_cmd { JP_SFB_CMD_NONE = -1, JP_SFB_CMD_ROLL, JP_SFB_CMD_PITCH,
                      JP_SFB_CMD_YAW_RATE };

/* A controller as read; read-only for its users. */
struct jp_statefb {
    char *path;        /* the file as given */
    char *aircraft;    /* [controller] aircraft (informational), "" if not given */
    int ns;            /* the states, the columns of K */
    int state[JP_MAX_NX]; /* the model state of each */
    int cmd[JP_MAX_NX];   /* its command (enum jp_statefb_cmd) */
    int nu;            /* the inputs: every control of the model */
    int nz;            /* integral states */
    int z_state[JP_STATEFB_MAXZ]; /* the index into the states (0 .. ns-1) of the
                                   * integrated one, or -1 for the climb rate */
    char z_name[JP_STATEFB_MAXZ][JP_NAME_LEN + 8]; /* "int_climb_rate", "int_theta" */
    char z_unit[JP_STATEFB_MAXZ][JP_NAME_LEN + 8]; /* "m", "rad s", "rad" (of r) */
    int np;            /* scheduled points */
    double *V;         /* np airspeeds (m/s), strictly increasing */
    double *x_trim;    /* np x ns */
    double *u_trim;    /* np x nu, in the model's control order */
    double *K;         /* np x nu x (ns + nz), a row per control in the model's order */
    int model_nx, model_nu; /* the model it was read for */
};

/* Reads a controller file for the aircraft m.  Returns JP_OK with *out
 * allocated (free with jp_statefb_free), or an error status with the
 * reason, "FILE:LINE: ..." (LINE 0 where no line is to blame), in err
 * (errlen bytes) and *out NULL. */
JP_API int jp_statefb_load(const struct jp_model *m, const char *path, struct jp_statefb **out,
                           char *err, size_t errlen);
JP_API void jp_statefb_free(struct jp_statefb *fb);

/* The true airspeed of state x (m/s) with the wind (earth axes; NULL: the
 * model's): the schedule's variable. */
JP_API double jp_statefb_airspeed(const struct jp_model *m, const double *x, const double *wind);

/* The control law at state x (jp_model_nx states), integral states z (nz;
 * NULL: zeros), commands cmd and wind (NULL: the model's) into u
 * (jp_model_nu controls).  Returns 1 if the airspeed is outside the
 * schedule (the end point's gains and trims held), else 0. */
JP_API int jp_statefb_control(const struct jp_statefb *fb, const struct jp_model *m,
                              const double *x, const double *z, const struct jp_command *cmd,
                              const double *wind, double *u);

/* The same with the schedule taken at airspeed V instead of the state's
 * (the linearisation freezes it at the trim's). */
JP_API int jp_statefb_control_at(const struct jp_statefb *fb, const struct jp_model *m,
                                 double V, const double *x, const double *z,
                                 const struct jp_command *cmd, double *u);

/* The integral states' derivatives at x with commands cmd (the schedule at
 * airspeed V for the references of states not commanded) into dz (nz). */
JP_API void jp_statefb_integrals(const struct jp_statefb *fb, const struct jp_model *m,
                                 double V, const double *x, const struct jp_command *cmd,
                                 double *dz);

/* The commands that hold trim x: the commanded states' values there, the
 * climb rate; the others as jp_command_of_trim's for
 * jp_statefb_command_mode. */
JP_API void jp_statefb_command_of_trim(const struct jp_statefb *fb, const double *x,
                                       struct jp_command *cmd);

/* How the pilot's roll and pitch commands are read (command files,
 * handling-quality response types): JP_CTL_RATE if each of them that is
 * given commands a rate (p, q) and one is, else JP_CTL_ATTITUDE. */
JP_API int jp_statefb_command_mode(const struct jp_statefb *fb);

#ifdef __cplusplus
}
#endif

#endif
