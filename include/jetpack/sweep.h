/* Design sweeps: one or two parameters (by their aircraft-file names)
 * crossed with a trim set, a trim summary and a stability summary per
 * design point, on all cores.  The model is pure, so design points are
 * independent: each worker thread has its own model, each design point
 * trims its curve from the base aircraft's trim at its first point (one
 * start for every design; cold where that does not trim), each further
 * point from the last, and the results are the same, bit for bit, for
 * any number of threads and any sharding.  With cold set every trim is
 * cold: each design's numbers are then jp-trim --cold's bit for bit.
 */
#ifndef JETPACK_SWEEP_H
#define JETPACK_SWEEP_H

#include <stddef.h>

#include "jetpack/export.h"
#include "jetpack/model.h"
#include "jetpack/hq.h"
#include "jetpack/trim.h"

#ifdef __cplusplus
extern "C" {
#endif

#define JP_SWEEP_MAXAXES 2
#define JP_SWEEP_MAXMODES 8

struct jp_sweep_axis {
    const char *name;      /* parameter name, params.h (file units: SI, deg) */
    int n;
    const double *values;
};

struct jp_sweep_spec {
    int n_axes;                                 /* 1 or 2 */
    struct jp_sweep_axis axis[JP_SWEEP_MAXAXES];/* the first is the outer loop */
    struct jp_opspec trim;                      /* the trim set's operating point kind */
    int n_trim;
    const double *trim_values;                  /* theta (rad) for LEVEL_PITCH or GENERAL
                                                   with fix_pitch, else speeds (m/s) */
    int n_modes_at;
    const double *modes_at;                     /* speeds (m/s) for the stability summary */
    int hq_mode;                                /* 0, or a controller (control.h): the
                                                   handling-quality metrics of that closed
                                                   loop at each modes_at speed (hq.h) */
    int cold;                                   /* 1: every trim from the fixed cold guess */
    int summary_only;                           /* 1: the design points keep only their
                                                   summaries (trims NULL: no memory per
                                                   trim); 0: their trims too */
    int threads;                                /* 0: all online cores */
    int shard_k, shard_n;                       /* run designs d with d % n == k - 1 (1-based k) */
    /* called from one thread at a time, may be NULL; done and total
     * count the shard's design points, skip included */
    void (*progress)(void *ctx, int done, int total);
    void *progress_ctx;
    int skip;                                   /* the shard's first skip design points
                                                   are done (a resumed sweep): run the
                                                   rest */
};

struct jp_sweep_trim {
    struct jp_trim_result r;
    struct jp_trim_extras e;
};

struct jp_sweep_point {
    int design;                   /* 1-based index in the full grid */
    double value[JP_SWEEP_MAXAXES];
    int valid;                    /* 0: the parameters are not physical (reason says why) */
    char reason[256];             /* why not valid, or for a valid design why its level
                                   * trims failed where that is known (a lateral residual),
                                   * and how many trims carry a warning (n_warned) */
    /* trim summary (NaN where it does not exist) */
    int n_trimmed;
    double hover_throttle;        /* the climb control of a level trim at theta = 0 (a
                                   * 6-DOF trim at rest if the sweep's trims are 6-DOF) */
    double eta_max_abs;           /* rad, largest |eta| over the trimmed points */
    double eta_max_at;            /* rad, pitch-down attitude where it occurs */
    double eta_zero_cross;        /* rad, first pitch-down attitude where eta changes sign */
    double max_trimmable;         /* rad, largest pitch-down of the unbroken run of trims
                                     from the first point */
    double margin;                /* rad: max_deflection - eta_max_abs if every point trims,
                                     else -max_deflection * the share that does not */
    double airspeed_at_max;       /* m/s, at max_trimmable */
    int eta_max_index;            /* trim-set indices of eta_max_at and max_trimmable (-1) */
    int max_trimmable_index;
    /* stability summary, per modes_at speed (NaN / "" if no trim there) */
    double max_real[JP_SWEEP_MAXMODES];  /* 1/s */
    double t_double[JP_SWEEP_MAXMODES];  /* s, of the fastest divergence (inf if none) */
    char unstable[JP_SWEEP_MAXMODES][160]; /* names of unstable modes, "; "-separated */
    struct jp_hq_point hq[JP_SWEEP_MAXMODES]; /* with hq_mode; hq_ok says where computed */
    int hq_ok[JP_SWEEP_MAXMODES];
    /* with hq_mode where hq_ok: the closed loop's mid-term (jp_hq_midterm
     * of its modes as jp-lin --closed-loop names them; mode "none" when no
     * mode oscillates, wn and damping NaN then) */
    char midterm_mode[JP_SWEEP_MAXMODES][64];
    double midterm_wn[JP_SWEEP_MAXMODES], midterm_damping[JP_SWEEP_MAXMODES]; /* rad/s, - */
    int n_oscillatory[JP_SWEEP_MAXMODES];
    int n_warned;                 /* trims of the curve that converged with a warning
                                   * (jp_trim_result.warning: the vortex-ring range) */
    struct jp_sweep_trim *trims;  /* n_trim (all points' in one block, jp_sweep_free
                                   * frees it); NULL with spec.summary_only */
};

/* Checks the spec against the model (parameter names exist, at most 2
 * axes, no empty axis, a valid shard); on error returns JP_ENOTFOUND or
 * JP_EPARAM and writes why, with the closest valid names for an unknown
 * one. */
JP_API int jp_sweep_check(const struct jp_model *m, const struct jp_sweep_spec *spec,
                          char *err, size_t errlen);

/* Number of design points of the full grid, and of this shard. */
JP_API int jp_sweep_size(const struct jp_sweep_spec *spec, int *in_shard);

/* Runs the sweep: *out gets an array of the shard's design points in
 * design order (free with jp_sweep_free).  Returns JP_OK or an error from
 * jp_sweep_check / JP_ENOMEM. */
JP_API int jp_sweep_run(const struct jp_model *m, const struct jp_sweep_spec *spec,
                        struct jp_sweep_point **out, int *n_out, char *err, size_t errlen);

/* Runs the sweep in constant memory: emit(ctx, p) gets each of the
 * shard's design points (after spec.skip) in design order as soon as it
 * and those before it are done, from one thread at a time, while the
 * others go on with the next (a reorder window of a few points per
 * thread); p and its trims are valid during the call only.  A nonzero
 * return of emit stops the sweep: jp_sweep_stream then returns it.
 * Returns JP_OK or an error from jp_sweep_check / JP_ENOMEM. */
typedef int (*jp_sweep_emit_fn)(void *ctx, const struct jp_sweep_point *p);
JP_API int jp_sweep_stream(const struct jp_model *m, const struct jp_sweep_spec *spec,
                           jp_sweep_emit_fn emit, void *ctx, char *err, size_t errlen);

JP_API void jp_sweep_free(struct jp_sweep_point *p, int n);

/* The trim summary of one curve of n results, in order (the fields of p
 * from n_trimmed to airspeed_at_max, except hover_throttle); dmax is the
 * vane limit (rad). */
JP_API void jp_trim_summary(const struct jp_sweep_trim *t, int n, double dmax,
                            struct jp_sweep_point *p);

#ifdef __cplusplus
}
#endif

#endif
