/* jp-lin's per-point files; see linfiles.c. */
#ifndef JETPACK_APPS_LINFILES_H
#define JETPACK_APPS_LINFILES_H

#include <stddef.h>

#include "jetpack/jetpack.h"

struct cli;

struct linfiles {
    const struct cli *c;
    const char *dir;              /* where the files go: -o DIR, or its staging directory */
    const char *const *outputs;   /* C, D output names */
    int ny;
    int closed;                   /* 0 or the controller mode of a closed loop */
    int stencil;
    int by_pitch;                 /* points named by pitch-down attitude, else by speed */
    int scale;                    /* --scale: Pe in kW in the files (scale_x says so) */
    /* the point's grid value as given (--speed or --pitch), printed for
     * its airspeed (by_airspeed: a level trim, which flies the given
     * airspeed exactly) or its pitch-down (by_pitch) instead of the
     * trim's, which differs by a rounding (23.999999999999996 for 24) */
    int by_airspeed;
    double given;
    const struct jp_statefb *fb;  /* a closed loop's controller file (statefb.h), or NULL */
    const char *controller;       /* the controller's name in the outputs (ctlopt_name) */
};

/* The point's name for its files ("V10", "pitchm5"), into out (n bytes). */
void linfiles_label(const struct linfiles *a, const struct jp_envelope_point *P, char *out,
                    size_t n);

/* DIR/label+suffix into path (n bytes), as cli_path: an error where it
 * does not fit; returns path. */
const char *linfiles_path(const struct linfiles *a, char *path, size_t n, const char *label,
                          const char *suffix);

/* The airspeed of a trim (m/s). */
double linfiles_airspeed(const struct jp_model *m, const struct jp_trim_result *r);

/* Writes DIR/NAME_A.csv, _B.csv (_C, _D with outputs), NAME.json and
 * NAME.m for one point, NAME being V10 or pitch10 (see linfiles.c); each file
 * atomically; dies on a write error. */
void linfiles_write_point(const struct linfiles *f, const struct jp_model *m,
                          const struct jp_envelope_point *P);

/* linbode.c: */
/* Dies (status 2) unless the Bode plots' style, lin-bode.gp, is found
 * (plot.h: plot_style). */
void linfiles_bode_style(const struct cli *c);

/* With --hq: DIR/NAME_bode.csv and .json (frequency_radps and, per axis,
 * the magnitude in dB and the unwrapped phase in deg: pitch, roll attitude
 * and heading to their commands, the climb rate to its command), drawn by
 * gnuplot as NAME_bode.png and .svg (plot.h; none, with a note once a
 * run, when gnuplot is not installed); returns 0, or -1 if the plots are
 * not written (said on stderr; the data are written). */
int linfiles_write_bode(const struct linfiles *f, const struct jp_envelope_point *P, int nw,
                        double w0, double w1);

/* The derivative table's note on the controls that drive engines only:
 * they act through the engine lag, so their force derivatives are zero
 * by construction (the jetpack's throttle; the quad's four controls). */
void linfiles_engine_only_note(const struct jp_model *m, FILE *fp);

/* The points done, on a terminal's stderr: every 16 and the last
 * (jp_envelope's progress; ctx a struct linfiles_progress) */
struct linfiles_progress {
    int failed;
};
void linfiles_progress(void *ctx, const struct jp_envelope_point *P, int done, int total);

#endif
