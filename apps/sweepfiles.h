/* jp-sweep's files: the summary's columns and rows, the tables written
 * into -o DIR, and --plot's data files, DIR/plots.gp and the figures
 * (the style apps/plots/sweep-maps.gp, plot.h); see sweepfiles.c. */
#ifndef JETPACK_APPS_SWEEPFILES_H
#define JETPACK_APPS_SWEEPFILES_H

#include "cli.h"
#include "hqcli.h"
#include "tables.h"
#include "trimcli.h"
#include "outfile.h"

/* the most summary columns: 12 of the curve, per --modes-at speed 3 and
 * with --hq 10 and a Level per criterion, a source per criterion, reason */
#define SUMMARY_MAXCOLS (13 + JP_SWEEP_MAXMODES * (13 + JP_HQC_MAX) + JP_HQC_MAX)

struct sweep_app {
    struct cli c;
    struct trimcli t;
    int n_axes;
    char *names[2];
    double *vals[2];
    int nvals[2];
    double *modes_at;
    int n_modes_at;
    int threads, shard_k, shard_n, plot;
    int hq; /* 0 or the controller of --hq */
    struct hqcli hqc; /* --hq-criteria FILE: its Level columns */
    const char *dir;      /* where the files go: DIR, or its staging directory */
    const char *dir_name; /* DIR as given (plots.gp's default dir) */
    const struct jp_model *model; /* the base aircraft, for names in the plots */
    char pitch[JP_NAME_LEN];      /* the control commanding pitch: "eta" for the jetpack */
    int pitch_angle;              /* 1: an angle (columns in deg), 0: a fraction */
    double pitch_scale;           /* rad per deg for an angle, 1 for a fraction */
    double pitch_max;             /* its upper limit in those units: the margin's reference */
    char pitch_label[JP_NAME_LEN + 48]; /* "Pitch-vane deflection eta [deg]" */
    char pitch_unit[8];           /* "deg" or "-" */
    int pitch_vanes;              /* 1: it drives vanes only */
};

/* The pitch control's words for the plots: "Pitch-vane deflection eta
 * [deg]" when its mixer column drives vanes only, "Pitch control dpitch
 * [-]" otherwise; its upper limit is the margin's reference. */
void sweep_pitch_words(struct sweep_app *a, const struct jp_model *m, int c);

/* The summary's columns (names strdup'ed, is_text) and the number of them. */
int sweep_summary_columns(const struct sweep_app *a, char **names, int *is_text);

/* Design point p's summary row: numbers into v, texts into tx. */
void sweep_summary_row(const struct sweep_app *a, const struct jp_sweep_point *p, double *v,
                       const char **tx);

/* --plot, streamed: sweep_plot_begin opens the data files written as the
 * design points come (trim-curves.dat, margin-grid.dat), sweep_plot_point
 * adds one (in design order; it keeps a record of 72 bytes for the
 * summary curves and the figures' ranges), and sweep_plot_finish writes
 * summary-curve.dat, plots.gp (kept, for the user to draw again) and the
 * plots drawn by gnuplot, each written whole (plot.h); a plot that is not
 * written is an error: status 2, and a new DIR does not appear. */
struct sweep_plot_pt {
    double value[2];
    double eta_max_abs, margin, eta_zero_cross, max_trimmable, hover_throttle, airspeed_at_max;
    int any_trim; /* some trim of the design converged */
};
struct sweep_plot {
    struct out tc, mg;
    char path_tc[1200], path_mg[1200];
    char *c1, *c2;
    struct sweep_plot_pt *pts;
    int n, cap, most;
    double pd_lo, pd_hi, pc_lo, pc_hi, sp_lo, sp_hi;
};
void sweep_plot_begin(const struct sweep_app *a, struct sweep_plot *P);
void sweep_plot_point(const struct sweep_app *a, struct sweep_plot *P,
                      const struct jp_sweep_point *p, int n_trim);
void sweep_plot_finish(const struct sweep_app *a, struct sweep_plot *P);

#endif
