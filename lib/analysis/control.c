/* The rate and nested attitude controllers of doc/model.md 11; see control.h.
 * Each acts through the control that commands its axis, in that
 * control's sense (jp_model_control_sense): with the jetpack's vane sign
 * convention (a positive deflection gives a negative moment) the vane
 * laws are vane = trim - K (command - rate). */
#include <math.h>
#include <string.h>

#include "jetpack/control.h"

#include "../model/attitude.h"
#include "control_sc.h"

const char *jp_ctl_mode_name(int mode)
{
    switch (mode) {
    case JP_CTL_NONE: return "none";
    case JP_CTL_RATE: return "rate";
    case JP_CTL_ATTITUDE: return "attitude";
    case JP_CTL_STATEFB: return "statefb";
    default: return "?";
    }
}

int jp_ctl_mode_parse(const char *name)
{
    for (int k = JP_CTL_NONE; k <= JP_CTL_ATTITUDE; k++)
        if (!strcmp(name, jp_ctl_mode_name(k)))
            return k;
    return -1;
}

double jp_climb_rate_sc(const double sc[6], const double x[JP_NX])
{
    /* earth z velocity, C^T [u v w] third row */
    const double sf = sc[0], cf = sc[1], st = sc[2], ct = sc[3];
    const double zdot = -st * x[JP_U] + sf * ct * x[JP_V] + cf * ct * x[JP_W];
    return -zdot;
}

double jp_climb_rate(const double x[JP_NX])
{
    double sc[6];
    jp_attitude_sc(x, sc);
    return jp_climb_rate_sc(sc, x);
}

void jp_command_of_trim(int mode, const double x[JP_NX], struct jp_command *cmd)
{
    if (mode == JP_CTL_ATTITUDE) {
        cmd->roll = x[JP_PHI];
        cmd->pitch = x[JP_THETA];
    } else {
        cmd->roll = x[JP_P];
        cmd->pitch = x[JP_Q];
    }
    cmd->yaw_rate = x[JP_R];
    cmd->climb_rate = jp_climb_rate(x);
}

static double clamp(double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); }

void jp_control(const struct jp_model *m, int mode, const double *x,
                const struct jp_command *cmd, const double *u_trim, double *u)
{
    double sc[6];
    jp_attitude_sc(x, sc);
    jp_control_sc(m, mode, x, sc, cmd, u_trim, u);
}

void jp_control_sc(const struct jp_model *m, int mode, const double *x, const double sc[6],
                   const struct jp_command *cmd, const double *u_trim, double *u)
{
    const struct jp_params *p = jp_model_params(m);
    memcpy(u, u_trim, sizeof(double) * (size_t)jp_model_nu(m));
    if (mode == JP_CTL_NONE || mode == JP_CTL_STATEFB) /* statefb: jp_statefb_control */
        return;
    double p_cmd, q_cmd;
    const double *ki;
    if (mode == JP_CTL_ATTITUDE) {
        /* outer loop (55), (56) and the norm limit (57) */
        p_cmd = p->ctl_attitude[0] * (cmd->roll - x[JP_PHI]);
        q_cmd = p->ctl_attitude[1] * (cmd->pitch - x[JP_THETA]);
        const double n = hypot(p_cmd, q_cmd);
        if (n > p->ctl_rate_limit) {
            p_cmd *= p->ctl_rate_limit / n;
            q_cmd *= p->ctl_rate_limit / n;
        }
        ki = p->ctl_inner; /* inner loop (58), (59) */
    } else {
        p_cmd = cmd->roll;
        q_cmd = cmd->pitch;
        ki = p->ctl_rate;
    }
    /* each axis through the control that commands it, in its sense (the
     * jetpack's vanes -1: vane = trim - K (command - rate)), within its range */
    const struct jp_control_def *C = jp_model_layout(m)->control;
    int ctl[4];
    jp_model_axis_controls(m, ctl, NULL, 0);
    const double e[4] = {ki[0] * (p_cmd - x[JP_P]), ki[1] * (q_cmd - x[JP_Q]),
                         p->ctl_rate[2] * (cmd->yaw_rate - x[JP_R]),
                         p->ctl_climb * (cmd->climb_rate - jp_climb_rate_sc(sc, x))};
    for (int k = 0; k < 4; k++) {
        const int c = ctl[k];
        u[c] = clamp(u_trim[c] + jp_model_control_sense(m, c) * e[k], C[c].lo, C[c].hi);
    }
}
