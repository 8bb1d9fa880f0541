/* The controller options of the apps (jp-sim --controller, jp-lin
 * --closed-loop): the paper's controllers by name, or a controller file
 * (statefb.h) by its path.  One place for the parsing, the loading and
 * the names the outputs print. */
#ifndef JETPACK_APPS_CTLOPT_H
#define JETPACK_APPS_CTLOPT_H

#include "cli.h"

struct jp_statefb;
struct jp_sim_result;
struct jp_command;

struct ctlopt {
    const char *opt;        /* the option, for messages */
    int allow_none;         /* none is one of its names */
    int mode;               /* enum jp_ctl_mode; JP_CTL_STATEFB for a file */
    const char *path;       /* the controller file, or NULL */
    struct jp_statefb *fb;  /* read by ctlopt_load */
};

/* The help text's line for a path: "a value that is not a name is a
 * controller file (doc/controller-files.md)". */
extern const char ctlopt_help[];

/* Takes opt's value: none (if allow_none), rate, attitude, or else the
 * path of a controller file (read later, with the model: ctlopt_load);
 * an empty value dies. */
void ctlopt_parse(struct ctlopt *o, const struct cli *c, const char *opt, const char *value,
                  int allow_none);

/* Reads the controller file, if one is named, for the model m; dies with
 * the file's error (file and line) otherwise. */
void ctlopt_load(struct ctlopt *o, const struct cli *c, const struct jp_model *m);

/* The controller's name in the outputs: the mode's name, or the file's
 * path as given. */
const char *ctlopt_name(const struct ctlopt *o);

/* How the pilot's roll and pitch commands are read: the mode, or the
 * file's (jp_statefb_command_mode). */
int ctlopt_command_mode(const struct ctlopt *o);

/* On stderr once a run: the flight left the file's schedule. */
void ctlopt_report(const struct ctlopt *o, const struct cli *c, const struct jp_sim_result *R);

/* 1 if integral state k of fb belongs to the longitudinal model (the
 * climb rate's, or of u, w, q, theta, xg, zg or an engine), else 0 */
int ctlopt_integral_longitudinal(const struct jp_statefb *fb, int k);

/* A controller file flies only the commands it names (its commands'
 * states, an integral of the climb rate): a command (command(cc, t, ...),
 * e.g. simcmd_command of a command file) that moves on a channel fb does not fly is said once on
 * stderr, with the time it first moves (sampled at dt, at most 0.01 s,
 * over the duration). */
void ctlopt_unflown(const char *prog, const struct jp_statefb *fb,
                    void (*command)(void *ctx, double t, struct jp_command *cmd), void *cc,
                    double duration, double dt);

void ctlopt_free(struct ctlopt *o);

#endif
