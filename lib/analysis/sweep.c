/* Design sweeps on all cores; see sweep.h.  Composes the parameter
 * access, trim and envelope modules. */
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "jetpack/envelope.h"
#include "jetpack/sim.h"
#include "jetpack/params.h"
#include "jetpack/sweep.h"

#include "bigmem.h"
#include "envelope_modes.h"

int jp_sweep_size(const struct jp_sweep_spec *spec, int *in_shard)
{
    int n = 1;
    for (int a = 0; a < spec->n_axes; a++)
        n *= spec->axis[a].n;
    if (in_shard) {
        const int k = spec->shard_n > 0 ? spec->shard_k - 1 : 0, N = spec->shard_n > 0 ? spec->shard_n : 1;
        *in_shard = n > k ? (n - k + N - 1) / N : 0;
    }
    return n;
}

int jp_sweep_check(const struct jp_model *m, const struct jp_sweep_spec *spec, char *err,
                   size_t errlen)
{
    if (spec->n_axes < 1 || spec->n_axes > JP_SWEEP_MAXAXES) {
        snprintf(err, errlen, "expected 1 or 2 swept parameters, got %d", spec->n_axes);
        return JP_EPARAM;
    }
    for (int a = 0; a < spec->n_axes; a++) {
        double v;
        const char *name = spec->axis[a].name;
        if (jp_params_get(jp_model_params(m), name, &v) != JP_OK) {
            char near[256];
            jp_params_suggest(jp_model_params(m), name, near, sizeof near);
            snprintf(err, errlen, "unknown parameter '%s'; closest valid names: %s", name, near);
            return JP_ENOTFOUND;
        }
        if (spec->axis[a].n < 1) {
            snprintf(err, errlen, "parameter '%s' has no values", name);
            return JP_EPARAM;
        }
        for (int b = 0; b < a; b++)
            if (!strcmp(spec->axis[b].name, name)) {
                snprintf(err, errlen, "parameter '%s' is swept twice", name);
                return JP_EPARAM;
            }
    }
    if (spec->n_trim < 1) {
        snprintf(err, errlen, "the trim set is empty");
        return JP_EPARAM;
    }
    if (spec->n_modes_at > JP_SWEEP_MAXMODES) {
        snprintf(err, errlen, "at most %d --modes-at speeds", JP_SWEEP_MAXMODES);
        return JP_EPARAM;
    }
    if (spec->shard_n < 0 || (spec->shard_n > 0 && (spec->shard_k < 1 || spec->shard_k > spec->shard_n))) {
        snprintf(err, errlen, "shard %d/%d: expected K/N with 1 <= K <= N", spec->shard_k,
                 spec->shard_n);
        return JP_EPARAM;
    }
    return JP_OK;
}

void jp_trim_summary(const struct jp_sweep_trim *t, int n, double dmax, struct jp_sweep_point *p)
{
    p->n_trimmed = 0;
    p->eta_max_abs = p->eta_max_at = p->eta_zero_cross = NAN;
    p->max_trimmable = p->airspeed_at_max = NAN;
    p->eta_max_index = p->max_trimmable_index = -1;
    int unbroken = 1, prev = -1;
    for (int k = 0; k < n; k++) {
        const struct jp_trim_result *r = &t[k].r;
        if (r->status != JP_TRIM_CONVERGED) {
            unbroken = 0;
            continue;
        }
        p->n_trimmed++;
        const double eta = r->value[JP_TV_ETA], pd = -r->x[JP_THETA]; /* the pitch control */
        if (!(fabs(eta) <= p->eta_max_abs)) {
            p->eta_max_abs = fabs(eta);
            p->eta_max_at = pd;
            p->eta_max_index = k;
        }
        if (unbroken && !(pd <= p->max_trimmable)) {
            p->max_trimmable = pd;
            p->airspeed_at_max = t[k].e.airspeed;
            p->max_trimmable_index = k;
        }
        /* the first sign change, ignoring the zero of hover (|eta| < 1e-8 rad) */
        if (fabs(eta) > 1e-8) {
            if (prev >= 0 && isnan(p->eta_zero_cross)) {
                const double e0 = t[prev].r.value[JP_TV_ETA], p0 = -t[prev].r.x[JP_THETA];
                if ((e0 > 0.0) != (eta > 0.0))
                    p->eta_zero_cross = p0 + (pd - p0) * e0 / (e0 - eta);
            }
            prev = k;
        }
    }
    if (p->n_trimmed == n)
        p->margin = dmax - p->eta_max_abs;
    else
        p->margin = -dmax * (double)(n - p->n_trimmed) / n;
}

struct shared {
    const struct jp_model *base;
    const struct jp_sweep_spec *spec;
    /* the base aircraft's trims at the curve's first point and at hover:
     * every design starts its own from them (one start for all, so the
     * results do not depend on the threads or the shards); NULL: cold */
    struct jp_trim_result first, hover;
    const struct jp_trim_result *first_start, *hover_start;
    /* the reorder window: the shard's point i is computed into slot
     * i % W (its trims at trims + (i % W) * n_trim) once the points before
     * i - W + 1 are emitted, and emitted in order as they are done: at
     * most W points live at a time, whatever the number of designs */
    struct jp_sweep_point *slot;
    struct jp_sweep_trim *trims;
    unsigned char *ready;
    int W;
    int n;             /* points of this shard */
    int next;          /* next point to take (under lock) */
    int emitted;       /* points before it emitted (under lock) */
    int emitting;      /* 1: a thread is emitting (the lock released) */
    int stop;          /* emit failed, or a worker found no memory */
    int emit_status;
    int done;
    jp_sweep_emit_fn emit;
    void *emit_ctx;
    pthread_mutex_t lock;
    pthread_cond_t freed;  /* a slot became free, or stop */
    int last_reported;
};

/* The design index (0-based) of the shard's i-th point. */
static int design_of(const struct jp_sweep_spec *s, int i)
{
    const int k = s->shard_n > 0 ? s->shard_k - 1 : 0, N = s->shard_n > 0 ? s->shard_n : 1;
    return k + i * N;
}

/* Whether two operating points are the same trim problem: every field
 * equal, a zero attitude of either sign */
static int same_spec(const struct jp_opspec *a, const struct jp_opspec *b)
{
    int same = a->kind == b->kind && a->theta == b->theta && a->speed == b->speed
        && a->fix_pitch == b->fix_pitch && a->climb == b->climb && a->track == b->track
        && a->heading == b->heading && a->turn_rate == b->turn_rate
        && a->altitude == b->altitude;
    for (int v = 0; v < JP_TV_N; v++)
        same &= a->lo[v] == b->lo[v] && a->hi[v] == b->hi[v];
    return same;
}

/* The hover trim's operating point of a sweep: level, or 6-DOF (with the
 * sweep's climb, wind and turn) when the sweep's trims are (an aircraft
 * that is not laterally symmetric). */
static void hover_spec(const struct jp_model *m, const struct jp_sweep_spec *s, struct jp_opspec *h)
{
    if (s->trim.kind == JP_TRIM_GENERAL) {
        *h = s->trim;
        h->fix_pitch = 0;
        h->speed = 0.0;
    } else {
        jp_opspec_init(h, m, JP_TRIM_LEVEL_PITCH);
    }
}

/* trims: the design's n_trim trims (its own, or the worker's when the
 * sweep keeps only the summaries) */
static void one_design(struct jp_model *m, const struct jp_sweep_spec *s, const struct shared *S,
                       struct jp_sweep_point *p, struct jp_sweep_trim *trims)
{
    p->valid = 1;
    /* the curve: its first point from the base aircraft's, then each from
     * the last (a start that does not trim there falls back to the cold
     * search: the answer does not depend on it) */
    struct jp_opspec spec = s->trim;
    const struct jp_trim_result *last = S->first_start;
    for (int k = 0; k < s->n_trim; k++) {
        jp_opspec_set_value(&spec, s->trim_values[k]);
        struct jp_sweep_trim *t = &trims[k];
        jp_trim(m, &spec, s->cold ? NULL : last, &t->r);
        jp_trim_extras(m, &t->r, &t->e);
        if (jp_trim_can_start(&t->r))
            last = &t->r;
    }
    int ctl[4];
    jp_model_axis_controls(m, ctl, NULL, 0);
    jp_trim_summary(trims, s->n_trim, jp_model_layout(m)->control[ctl[JP_AXIS_PITCH]].hi, p);
    /* level trims that leave a lateral residual: the design is not
     * laterally symmetric, and its 6-DOF trims are the ones to sweep */
    int lateral = 0;
    for (int k = 0; k < s->n_trim; k++)
        lateral += trims[k].r.lateral;
    size_t used = 0;
    if (lateral)
        used = (size_t)snprintf(p->reason, sizeof p->reason,
                                "%d of %d level trims leave a lateral residual: the aircraft is "
                                "not laterally symmetric; sweep its 6-DOF trims (--climb 0)",
                                lateral, s->n_trim);
    /* converged trims outside the model's validity (their warning) */
    p->n_warned = 0;
    for (int k = 0; k < s->n_trim; k++)
        p->n_warned += trims[k].r.status == JP_TRIM_CONVERGED && trims[k].r.warning[0];
    if (p->n_warned && used < sizeof p->reason)
        snprintf(p->reason + used, sizeof p->reason - used,
                 "%s%d of %d trims in the vortex-ring range -2 <= V1/v_h < 0, where momentum "
                 "theory is not valid (the trims' warning)", used ? "; " : "", p->n_warned,
                 s->n_trim);
    /* hover, and below the stability at the chosen speeds: level trims,
     * or 6-DOF ones (with the sweep's climb, wind and turn) when the
     * sweep's trims are (an aircraft that is not laterally symmetric) */
    const int general = s->trim.kind == JP_TRIM_GENERAL;
    struct jp_opspec h;
    hover_spec(m, s, &h);
    /* when the curve's first point is the hover trim (a curve from pitch 0
     * or speed 0, from the same start), its throttle is the hover
     * throttle (the same value: only the sign of a zero attitude can
     * differ) */
    struct jp_opspec first = s->trim;
    if (s->n_trim > 0)
        jp_opspec_set_value(&first, s->trim_values[0]);
    struct jp_trim_result hr;
    const struct jp_trim_result *hp = &hr;
    if (s->n_trim > 0 && same_spec(&first, &h) && S->hover_start == S->first_start)
        hp = &trims[0].r;
    else
        jp_trim(m, &h, S->hover_start, &hr);
    p->hover_throttle = hp->status == JP_TRIM_CONVERGED ? hp->value[JP_TV_THR] : NAN;
    if (s->n_modes_at > 0) {
        struct jp_opspec ls;
        if (general) {
            ls = s->trim;
            ls.fix_pitch = 0;
        } else {
            jp_opspec_init(&ls, m, JP_TRIM_LEVEL_SPEED);
        }
        struct jp_envelope_point *E = malloc(sizeof *E * (size_t)s->n_modes_at);
        if (!E) {
            p->valid = 0;
            snprintf(p->reason, sizeof p->reason, "out of memory");
            return;
        }
        jp_envelope(m, &ls, s->modes_at, s->n_modes_at, 0.0, JP_RED_RIGID9, E);
        for (int k = 0; k < s->n_modes_at; k++) {
            p->unstable[k][0] = '\0';
            if (!E[k].ok) {
                p->max_real[k] = p->t_double[k] = NAN;
                snprintf(p->unstable[k], sizeof p->unstable[k], "(no trim)");
                continue;
            }
            double mr = -INFINITY;
            size_t used = 0;
            for (int i = 0; i < E[k].modes.n_modes; i++) {
                const struct jp_mode *md = &E[k].modes.mode[i];
                mr = fmax(mr, md->re);
                if (md->re > 0.0 && used < sizeof p->unstable[k])
                    used += (size_t)snprintf(p->unstable[k] + used, sizeof p->unstable[k] - used,
                                             "%s%s", used ? "; " : "", md->rule);
            }
            p->max_real[k] = mr;
            p->t_double[k] = mr > 0.0 ? M_LN2 / mr : INFINITY;
            p->hq_ok[k] = 0;
            p->midterm_mode[k][0] = '\0';
            p->midterm_wn[k] = p->midterm_damping[k] = NAN;
            p->n_oscillatory[k] = 0;
            if (s->hq_mode) {
                struct jp_linear cl;
                p->hq_ok[k] = jp_linearise_closed_loop(m, s->hq_mode, E[k].trim.x, E[k].trim.u,
                                                       &cl) == JP_OK
                              && jp_hq_point(&cl, s->hq_mode, 200, 0.01, 100.0, &p->hq[k]) == 0;
                /* the mid-term of the closed loop's modes, named as jp-lin
                 * --closed-loop names them (the same function) */
                struct jp_modes cm;
                struct jp_hq_midterm mt;
                if (p->hq_ok[k] && jp_envelope_modes(m, &cl, JP_RED_RIGID9, s->hq_mode, NULL, &cm, NULL) == 0) {
                    jp_hq_midterm(&cm, &mt);
                    snprintf(p->midterm_mode[k], sizeof p->midterm_mode[k], "%s",
                             mt.mode ? mt.mode : "none");
                    p->midterm_wn[k] = mt.wn;
                    p->midterm_damping[k] = mt.damping;
                    p->n_oscillatory[k] = mt.n_oscillatory;
                }
            }
        }
        free(E);
    }
}

static void *worker(void *arg)
{
    struct shared *S = arg;
    const struct jp_sweep_spec *s = S->spec;
    struct jp_model *m = jp_model_clone(S->base);
    if (!m)
        return NULL;
    const struct jp_params base = *jp_model_params(S->base);
    /* the trims of a design whose trims the sweep does not keep */
    struct jp_sweep_trim *scratch = NULL;
    if (s->summary_only && s->n_trim > 0) {
        scratch = malloc(sizeof *scratch * (size_t)s->n_trim);
        if (!scratch) {
            jp_model_free(m);
            return NULL;
        }
    }
    for (;;) {
        pthread_mutex_lock(&S->lock);
        const int i = S->next;
        if (i >= S->n || S->stop) {
            pthread_mutex_unlock(&S->lock);
            break;
        }
        S->next++;
        while (i - S->emitted >= S->W && !S->stop)
            pthread_cond_wait(&S->freed, &S->lock);
        const int stop = S->stop;
        pthread_mutex_unlock(&S->lock);
        if (stop)
            break;
        struct jp_sweep_point *p = &S->slot[i % S->W];
        memset(p, 0, sizeof *p);
        p->trims = s->summary_only ? NULL : S->trims + (size_t)(i % S->W) * (size_t)s->n_trim;
        struct jp_sweep_trim *trims = s->summary_only ? scratch : p->trims;
        /* a slot's trims as new (an invalid design sets only some fields;
         * nothing of the slot's last design may show) */
        if (!s->summary_only)
            memset(trims, 0, sizeof *trims * (size_t)s->n_trim);
        const int d = design_of(s, s->skip + i);
        p->design = d + 1;
        /* the axis values: the first axis is the outer loop */
        int rem = d;
        int idx[JP_SWEEP_MAXAXES] = {0};
        for (int a = s->n_axes - 1; a >= 0; a--) {
            idx[a] = rem % s->axis[a].n;
            rem /= s->axis[a].n;
        }
        struct jp_params q = base;
        char msg[256] = "";
        int ok = 1;
        for (int a = 0; a < s->n_axes && ok; a++) {
            p->value[a] = s->axis[a].values[idx[a]];
            ok = jp_params_set(&q, s->axis[a].name, p->value[a], msg, sizeof msg) == JP_OK;
        }
        if (ok)
            ok = jp_model_set_params(m, &q, msg, sizeof msg) == JP_OK;
        if (!ok) {
            p->valid = 0;
            snprintf(p->reason, sizeof p->reason, "not a physical aircraft: %s", msg);
            p->n_trimmed = 0;
            p->hover_throttle = p->eta_max_abs = p->eta_max_at = p->eta_zero_cross = NAN;
            p->max_trimmable = p->margin = p->airspeed_at_max = NAN;
            p->eta_max_index = p->max_trimmable_index = -1; /* no trim: none */
            p->n_warned = 0;
            for (int k = 0; k < s->n_modes_at; k++) {
                p->max_real[k] = p->t_double[k] = NAN;
                p->unstable[k][0] = '\0';
            }
            for (int k = 0; k < s->n_trim && !s->summary_only; k++) {
                trims[k].r.status = JP_TRIM_EINVAL;
                snprintf(trims[k].r.reason, sizeof trims[k].r.reason, "%s", p->reason);
                trims[k].e.airspeed = NAN;
            }
        } else {
            one_design(m, s, S, p, trims);
        }
        /* done: emit it and every done point after it, in order, unless
         * another thread is emitting (that one takes it) */
        pthread_mutex_lock(&S->lock);
        S->ready[i % S->W] = 1;
        if (!S->emitting) {
            S->emitting = 1;
            while (!S->stop && S->emitted < S->n && S->ready[S->emitted % S->W]) {
                const int e = S->emitted;
                pthread_mutex_unlock(&S->lock);
                const int st = S->emit(S->emit_ctx, &S->slot[e % S->W]);
                pthread_mutex_lock(&S->lock);
                S->ready[e % S->W] = 0;
                S->emitted++;
                S->done++;
                if (st) {
                    S->stop = 1;
                    S->emit_status = st;
                }
                if (s->progress && S->done > S->last_reported) {
                    S->last_reported = S->done;
                    s->progress(s->progress_ctx, s->skip + S->done, s->skip + S->n);
                }
                pthread_cond_broadcast(&S->freed);
            }
            S->emitting = 0;
        }
        pthread_mutex_unlock(&S->lock);
    }
    free(scratch);
    jp_model_free(m);
    return NULL;
}

/* a size for a message: "52 MB", "1636 GB" */
static void bytes_text(char *b, size_t n, double bytes)
{
    if (bytes >= 1e10)
        snprintf(b, n, "%.0f GB", bytes / 1e9);
    else
        snprintf(b, n, "%.0f MB", fmax(bytes / 1e6, 1.0));
}

/* the window's points per thread, and the most memory it takes (a
 * design of many trims gets fewer slots, at least one) */
#define WINDOW_PER_THREAD 8
#define WINDOW_BYTES (64.0 * 1024 * 1024)

int jp_sweep_stream(const struct jp_model *m, const struct jp_sweep_spec *spec,
                    jp_sweep_emit_fn emit, void *ctx, char *err, size_t errlen)
{
    int st = jp_sweep_check(m, spec, err, errlen);
    if (st != JP_OK)
        return st;
    int n;
    jp_sweep_size(spec, &n);
    if (spec->skip < 0 || spec->skip > n) {
        snprintf(err, errlen, "%d design points done of the shard's %d", spec->skip, n);
        return JP_EPARAM;
    }
    n -= spec->skip;
    int nt = spec->threads > 0 ? spec->threads : (int)sysconf(_SC_NPROCESSORS_ONLN);
    if (nt < 1)
        nt = 1;
    if (nt > n)
        nt = n > 0 ? n : 1;
    const size_t per_trims = spec->summary_only ? 0 : (size_t)spec->n_trim * sizeof(struct jp_sweep_trim);
    const double per = (double)sizeof(struct jp_sweep_point) + (double)per_trims;
    double w = fmin((double)WINDOW_PER_THREAD * nt, floor(WINDOW_BYTES / per));
    w = fmin(fmax(w, 1.0), (double)(n > 0 ? n : 1));
    struct shared S;
    memset(&S, 0, sizeof S);
    S.W = (int)w;
    S.slot = malloc(sizeof *S.slot * (size_t)S.W);
    S.ready = calloc((size_t)S.W, 1);
    S.trims = per_trims ? malloc(per_trims * (size_t)S.W) : NULL;
    if (!S.slot || !S.ready || (per_trims && !S.trims)) {
        free(S.slot);
        free(S.ready);
        free(S.trims);
        char size[32];
        bytes_text(size, sizeof size, per * S.W);
        snprintf(err, errlen, "out of memory for the sweep's %d design points in progress (%s, "
                 "%d trims each)", S.W, size, spec->n_trim);
        return JP_ENOMEM;
    }
    S.base = m;
    S.spec = spec;
    S.first_start = S.hover_start = NULL;
    if (spec->n_trim > 0 && !spec->cold) {
        struct jp_opspec f = spec->trim, h;
        jp_opspec_set_value(&f, spec->trim_values[0]);
        jp_trim(m, &f, NULL, &S.first);
        if (jp_trim_can_start(&S.first))
            S.first_start = &S.first;
        hover_spec(m, spec, &h);
        if (same_spec(&f, &h)) {
            S.hover_start = S.first_start;
        } else {
            jp_trim(m, &h, NULL, &S.hover);
            if (jp_trim_can_start(&S.hover))
                S.hover_start = &S.hover;
        }
    }
    S.n = n;
    S.emit = emit;
    S.emit_ctx = ctx;
    pthread_mutex_init(&S.lock, NULL);
    pthread_cond_init(&S.freed, NULL);
    pthread_t *th = malloc(sizeof *th * (size_t)nt);
    int started = 0;
    for (int t = 1; t < nt && th; t++)
        if (pthread_create(&th[t], NULL, worker, &S) == 0)
            started = t;
        else
            break;
    worker(&S); /* this thread works too */
    for (int t = 1; t <= started; t++)
        pthread_join(th[t], NULL);
    free(th);
    pthread_cond_destroy(&S.freed);
    pthread_mutex_destroy(&S.lock);
    free(S.slot);
    free(S.ready);
    free(S.trims);
    if (S.emit_status) {
        snprintf(err, errlen, "the output of design point %d failed", spec->skip + S.done);
        return S.emit_status;
    }
    /* a worker that could not get its model or buffer takes no points:
     * where none could, points are left undone, not reported as results */
    if (S.done < n) {
        snprintf(err, errlen, "out of memory for the sweep's workers (%d of %d design points done)",
                 S.done, n);
        return JP_ENOMEM;
    }
    return JP_OK;
}

/* jp_sweep_run's emit: the point and its trims copied into the array */
struct collect {
    struct jp_sweep_point *pts;
    int n_trim, k;
};

static int collect_point(void *ctx, const struct jp_sweep_point *p)
{
    struct collect *C = ctx;
    struct jp_sweep_point *q = &C->pts[C->k++];
    struct jp_sweep_trim *keep = q->trims;
    *q = *p;
    q->trims = keep;
    if (keep && p->trims)
        memcpy(keep, p->trims, sizeof *keep * (size_t)C->n_trim);
    return 0;
}

int jp_sweep_run(const struct jp_model *m, const struct jp_sweep_spec *spec,
                 struct jp_sweep_point **out, int *n_out, char *err, size_t errlen)
{
    *out = NULL;
    *n_out = 0;
    int st = jp_sweep_check(m, spec, err, errlen);
    if (st != JP_OK)
        return st;
    int n;
    jp_sweep_size(spec, &n);
    n -= spec->skip > 0 && spec->skip <= n ? spec->skip : 0;
    /* the points, and every point's trims in one block after them (on
     * huge pages: 52 MB for the 41 x 41 x 31 sweep, bigmem.c) */
    struct jp_sweep_point *pts = jp_big_calloc((size_t)(n > 0 ? n : 1), sizeof *pts);
    if (!pts) {
        char size[32];
        bytes_text(size, sizeof size, (double)n * (double)sizeof *pts);
        snprintf(err, errlen, "out of memory for %d design points (%s for their results; "
                 "--shard K/N splits the sweep)", n, size);
        return JP_ENOMEM;
    }
    if (n > 0 && spec->n_trim > 0 && !spec->summary_only) {
        struct jp_sweep_trim *all = jp_big_calloc((size_t)n * (size_t)spec->n_trim, sizeof *all);
        if (!all) {
            jp_sweep_free(pts, n);
            char size[32];
            bytes_text(size, sizeof size, (double)n * (double)spec->n_trim * (double)sizeof *all);
            snprintf(err, errlen, "out of memory for %d design points' %d trims each (%s for "
                     "the trims that -o writes; --shard K/N splits the sweep)", n, spec->n_trim, size);
            return JP_ENOMEM;
        }
        for (int i = 0; i < n; i++)
            pts[i].trims = all + (size_t)i * (size_t)spec->n_trim;
    }
    struct collect C = {pts, spec->n_trim, 0};
    st = jp_sweep_stream(m, spec, collect_point, &C, err, errlen);
    if (st != JP_OK) {
        jp_sweep_free(pts, n);
        return st;
    }
    *out = pts;
    *n_out = n;
    return JP_OK;
}

void jp_sweep_free(struct jp_sweep_point *p, int n)
{
    if (!p)
        return;
    if (n > 0)
        jp_big_free(p[0].trims); /* the block of every point's trims */
    jp_big_free(p);
}
