/* The apps' controller options; see ctlopt.h. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include "jetpack/control.h"
#include "jetpack/sim.h"
#include "jetpack/statefb.h"

#include "ctlopt.h"
#include "cli.h"

const char ctlopt_help[] =
    "                      Any other value is the path of a controller file: state\n"
    "                      feedback with a gain schedule in airspeed, as jp-design\n"
    "                      writes (doc/controller-files.md);\n";

void ctlopt_parse(struct ctlopt *o, const struct cli *c, const char *opt, const char *value,
                  int allow_none)
{
    o->opt = opt;
    o->allow_none = allow_none;
    o->path = NULL;
    o->fb = NULL;
    const int mode = jp_ctl_mode_parse(value);
    if (mode == JP_CTL_NONE && !allow_none)
        cli_die(c, "%s %s: expected rate, attitude or a controller file", opt, value);
    if (mode >= 0) {
        o->mode = mode;
        return;
    }
    if (!value[0])
        cli_die(c, "%s '': expected %srate, attitude or the path of a controller file", opt,
                allow_none ? "none, " : "");
    o->mode = JP_CTL_STATEFB;
    o->path = value;
}

void ctlopt_load(struct ctlopt *o, const struct cli *c, const struct jp_model *m)
{
    if (!o->path)
        return;
    struct stat st;
    if (stat(o->path, &st) != 0 && errno == ENOENT) /* a misspelt name, most likely */
        cli_die(c, "%s %s: expected %srate or attitude, or a controller file: no such file",
                o->opt, o->path, o->allow_none ? "none, " : "");
    char err[1024];
    if (jp_statefb_load(m, o->path, &o->fb, err, sizeof err) != JP_OK)
        cli_die(c, "%s: the controller file: %s", o->opt, err);
}

const char *ctlopt_name(const struct ctlopt *o)
{
    return o->path ? o->path : jp_ctl_mode_name(o->mode);
}

int ctlopt_command_mode(const struct ctlopt *o)
{
    return o->fb ? jp_statefb_command_mode(o->fb) : o->mode;
}

void ctlopt_report(const struct ctlopt *o, const struct cli *c, const struct jp_sim_result *R)
{
    if (!o->fb || !R->left_schedule)
        return;
    fprintf(stderr, "%s: warning: the flight left the schedule at t = %.3f s (the controller "
                    "file's airspeeds are %g to %g m/s; beyond them the end point's gains and "
                    "trims are held)\n", c->prog, R->t_left_schedule, o->fb->V[0],
            o->fb->V[o->fb->np - 1]);
}

void ctlopt_free(struct ctlopt *o)
{
    jp_statefb_free(o->fb);
    o->fb = NULL;
}

int ctlopt_integral_longitudinal(const struct jp_statefb *fb, int k)
{
    if (!fb || k < 0 || k >= fb->nz)
        return 0;
    const int j = fb->z_state[k];
    if (j < 0)
        return 1;
    const int s = fb->state[j];
    return !(s == JP_V || s == JP_P || s == JP_R || s == JP_PHI || s == JP_PSI || s == JP_YG);
}

/* A controller file flies only the commands it names (its commands'
 * states, an integral of the climb rate): a command that moves on a
 * channel the file does not fly is said once on stderr, with where it
 * first moves (sampled at the output step, or finer, over the flight),
 * rather than silently left out. */
void ctlopt_unflown(const char *prog, const struct jp_statefb *fb,
                    void (*command)(void *ctx, double t, struct jp_command *cmd), void *cc,
                    double duration, double dt)
{
    int used[4] = {0, 0, 0, 0}; /* roll, pitch, yaw rate, climb rate */
    for (int i = 0; i < fb->ns; i++)
        if (fb->cmd[i] >= 0 && fb->cmd[i] < 3)
            used[fb->cmd[i]] = 1;
    for (int k = 0; k < fb->nz; k++)
        used[3] |= fb->z_state[k] < 0;
    if (used[0] && used[1] && used[2] && used[3])
        return;
    static const char *const name[4] = {"roll", "pitch", "yaw-rate", "climb-rate"};
    static const char *const how[4] = {"no state commanded by roll", "no state commanded by pitch",
                                       "no state commanded by yaw_rate",
                                       "no integral of climb_rate"};
    struct jp_command c0, c;
    command(cc, 0.0, &c0);
    double step = fmin(dt, 0.01);
    if (duration / step > 1e6)
        step = duration / 1e6;
    double first[4] = {NAN, NAN, NAN, NAN};
    for (long j = 0;; j++) {
        const double t = fmin(j * step, duration);
        command(cc, t, &c);
        const double d[4] = {c.roll - c0.roll, c.pitch - c0.pitch, c.yaw_rate - c0.yaw_rate,
                             c.climb_rate - c0.climb_rate};
        for (int q = 0; q < 4; q++)
            if (!used[q] && isnan(first[q]) && fabs(d[q]) > 1e-12)
                first[q] = t;
        if (t >= duration)
            break;
    }
    for (int q = 0; q < 4; q++)
        if (!isnan(first[q]))
            fprintf(stderr, "%s: warning: the controller %s does not fly the %s command (%s): "
                            "its change from t = %.3f s is left out\n",
                    prog, fb->path, name[q], how[q], first[q]);
}
