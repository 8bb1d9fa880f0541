/* jp-design's outputs: the controller file (doc/outputs.md),
 * the JSON of the design and the printed report; see designfiles.c. */
#ifndef JETPACK_APPS_DESIGNFILES_H
#define JETPACK_APPS_DESIGNFILES_H

#include "cli.h"

#define MAXN JP_LQR_MAXN
#define MAXU JP_LQR_MAXU

/* The design model of the aircraft: its states and inputs (indices into
 * the model's), names and Bryson ranges, the weights Q, R (diagonal),
 * and the commanded states.  n counts the design's states: the model's ns
 * (xi), then nz integral states (0, or 1: climb_rate, dz/dt = command -
 * climb rate; its xi the model's state count, as jp-lin numbers a closed
 * loop's integrals). */
struct design {
    int n, ns, nz, m, xi[MAXN], ui[MAXU];
    const char *sname[MAXN], *uname[MAXU], *sunit[MAXN], *uunit[MAXU];
    char sbuf[MAXN][JP_NAME_LEN + 8];
    double srange[MAXN], urange[MAXU], qw[MAXN], rw[MAXU];
    int qgiven[MAXN], rgiven[MAXU];
    int ncmd, cmd_state[3];
    const char *cmd_name[3];
};

/* One point's design. */
struct point {
    int ok;                 /* designed */
    const char *status;     /* "ok", "no_trim", "no_design" */
    char reason[300];
    double V;               /* airspeed, m/s (NaN where a general trim failed) */
    double speed;           /* the point's --speed value, m/s */
    double A[MAXN * MAXN], B[MAXN * MAXU], Q[MAXN * MAXN], R[MAXU * MAXU];
    struct jp_lqr lqr;
    struct jp_modes modes;
    struct jp_margins mg[MAXU];
    int mg_ok[MAXU];
};

/* The controller file to -o (atomically; exits 2 if it cannot be
 * written): the points designed, each with its trim and K (a row of
 * zeros for a control outside the design model). */
void designfiles_controller(const struct cli *c, const struct jp_model *m, const struct design *d,
                            const struct jp_envelope_point *P, const struct point *pt, int np);

/* The JSON of every point (model: "rigid", "long" or "lat"). */
void designfiles_json(FILE *fp, const struct jp_model *m, const char *model,
                      const struct design *d, const struct point *pt, int np);

/* The tables: the weights, then per point K, the closed-loop modes and the
 * margins. */
void designfiles_report(FILE *fp, const struct jp_model *m, const struct design *d,
                        const struct point *pt, int np);

#endif
