/* Pilot commands for jp-sim: a CSV time series (time_s and per-axis
 * columns) and built-in shapes (step, doublet, ramp) added on top, read
 * into a command function for the simulation (sim.h). */
#ifndef JETPACK_APPS_SIMCMD_H
#define JETPACK_APPS_SIMCMD_H

#include <gsl/gsl_interp.h>

#include <stdio.h>

#include "jetpack/jetpack.h"

struct cli;

#define MAXSHAPES 16

enum axis { AX_ROLL, AX_PITCH, AX_YAW, AX_CLIMB, AX_N };

struct series {
    int n;
    double *t;
    double *v[AX_N];   /* a column per axis, used where has[axis] */
    int has[AX_N];
    gsl_interp_accel acc; /* the last interval found (all zero: none yet) */
};

struct shape {
    int kind; /* 0 step, 1 doublet, 2 ramp */
    int axis;
    double amp, t0, t1;
};

struct cmdctx {
    struct jp_command base; /* what an axis holds when nothing commands it */
    struct series s;
    struct shape sh[MAXSHAPES];
    int nsh;
};

/* The command at time t (a jp_sim_config command callback; ctx is a
 * struct cmdctx). */
void simcmd_command(void *ctx, double t, struct jp_command *cmd);

/* Reads a command file for controller mode; dies with file and line on any
 * problem (a bad number, a time that does not increase, an unknown or
 * mismatched column). */
void simcmd_read(const struct cli *c, const char *path, int mode, struct series *s);

/* The parser of simcmd_read on an open stream: 0, or -1 with one line in
 * err ("FILE:LINE: ..."); s may hold rows read so far (free it either way). */
int simcmd_parse(FILE *fp, const char *path, int mode, struct series *s, char *err,
                 size_t errlen);

/* Parses AXIS:AMP:T0 (kind 0), AXIS:AMP:T0:WIDTH (1) or AXIS:AMP:T0:T1 (2). */
void simcmd_shape(const struct cli *c, const char *opt, const char *v, int kind,
                  struct shape *sh);

void simcmd_free(struct series *s);

#endif
