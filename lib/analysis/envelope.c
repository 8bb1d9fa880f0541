/* The envelope: trim, linearise and name modes along a curve; see
 * envelope.h.  Composes the trim, linear and modes modules. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "jetpack/envelope.h"
#include "jetpack/sim.h"
#include "jetpack/statefb.h"

#include "bigmem.h"
#include "eig.h"
#include "envelope_modes.h"

void jp_envelope_options_init(struct jp_envelope_options *o)
{
    memset(o, 0, sizeof *o);
    o->max_step = 0.1;
    o->which = JP_RED_RIGID9;
    o->mode = JP_CTL_NONE;
    o->stencil = JP_STENCIL_4;
}

struct jp_envelope_point *jp_envelope_points_new(int n)
{
    return n < 1 ? NULL : jp_big_calloc((size_t)n, sizeof(struct jp_envelope_point));
}

void jp_envelope_points_free(struct jp_envelope_point *p)
{
    jp_big_free(p);
}

/* The modes of a point's linearisation (its reduced model `which`, and a
 * closed loop's actuator states): as jp-lin names them; with cp, an open
 * loop's 9-state modes also give its coupling shift.  0, or -1 if the
 * eigenvalue solver failed. */
int jp_envelope_modes(const struct jp_model *m, const struct jp_linear *lin, enum jp_reduced which,
                      int mode, const struct jp_statefb *fb, struct jp_modes *ms,
                      struct jp_envelope_point *cp)
{
    double A[JP_LIN_MAXN * JP_LIN_MAXN], E[JP_LIN_MAXN * JP_LIN_MAXN],
        Ec[JP_LIN_MAXN * JP_LIN_MAXN], xs[JP_MAX_NX], us[JP_MAX_NU], size[JP_LIN_MAXN];
    int xi[JP_LIN_MAXN], ui[JP_MAX_NU], nu;
    const int nxm = jp_model_nx(m);
    int n = jp_reduced_indices(lin, which, xi, ui, &nu);
    for (int j = nxm; j < lin->nx; j++)
        xi[n++] = j; /* actuator states of a closed loop */
    jp_linear_sizes(m, xs, us);
    const char *labels[JP_LIN_MAXN];
    char lab[JP_LIN_MAXN][JP_NAME_LEN + 8];
    for (int i = 0; i < n; i++) {
        size[i] = xi[i] < nxm ? xs[xi[i]] : 0.1;
        labels[i] = jp_sim_state_label_fb(m, fb, xi[i], lab[i], sizeof lab[i], NULL);
        for (int j = 0; j < n; j++) {
            A[i * n + j] = lin->A[xi[i]][xi[j]];
            E[i * n + j] = lin->errA[xi[i]][xi[j]];
        }
    }
    /* the coupling shift's roots are the 9-state modes' own (this A is
     * jp_reduce's 9-state one: an open loop has no actuator states) */
    const int coupled = cp && mode == JP_CTL_NONE && which == JP_RED_RIGID9;
    if (coupled)
        jp_coupling_errors(lin, n, xi, Ec);
    double wr[JP_LIN_MAXN], wi[JP_LIN_MAXN], bc[JP_LIN_MAXN];
    if (jp_modes_compute_full(n, A, E, coupled ? Ec : NULL, xi, labels,
                              jp_model_layout(m)->n_engines, size, ms, wr, wi, bc) != 0)
        return -1;
    if (coupled)
        cp->has_coupling = jp_coupling_shift_roots(n, xi, A, wr, wi, bc, &cp->coupling_shift,
                                                   &cp->coupling_re, &cp->coupling_im) == 0;
    return 0;
}

/* One operating point: trim (warm from *last if have), linearise, modes.
 * Returns 1 if all went, else 0 with the reason in why. */
static int point(const struct jp_model *m, struct jp_opspec *s, double v,
                 const struct jp_envelope_options *o, struct jp_trim_result *last, int *have,
                 struct jp_trim_result *tr, struct jp_linear *lin, struct jp_modes *ms,
                 struct jp_envelope_point *cp, char *why, size_t nwhy)
{
    jp_opspec_set_value(s, v);
    jp_trim(m, s, *have ? last : NULL, tr);
    if (tr->status != JP_TRIM_CONVERGED) {
        snprintf(why, nwhy, "%s", tr->reason);
        memset(lin, 0, sizeof *lin);
        memset(ms, 0, sizeof *ms);
        return 0;
    }
    *last = *tr;
    *have = 1;
    int st;
    if (o->mode == JP_CTL_NONE) {
        st = jp_linearise(m, tr->x, tr->u, o->stencil, o->outputs, o->ny, lin);
    } else if (o->mode == JP_CTL_STATEFB) {
        /* the closed loop with a controller file: its trim check is the
         * closed loop's own residual (the controller's trims are the file's) */
        st = jp_linearise_closed_loop_fb(m, o->statefb, tr->x, o->stencil, o->outputs, o->ny, lin);
        if (st == JP_OK)
            jp_linear_trim_check(lin->xdot0, lin);
    } else {
        /* the closed loop (its A may carry the vane actuator states too);
         * the trim check is the open-loop one, from the trim's own f */
        st = jp_linearise_closed_loop_ex(m, o->mode, tr->x, tr->u, o->stencil, o->outputs, o->ny,
                                         lin);
        if (st == JP_OK)
            jp_linear_trim_check(tr->xdot, lin);
    }
    if (st != JP_OK) {
        snprintf(why, nwhy, "the trim converged, but the linearisation failed: %s",
                 lin->fail_reason[0] ? lin->fail_reason : jp_status_string(st));
        memset(ms, 0, sizeof *ms);
        return 0;
    }
    if (jp_envelope_modes(m, lin, o->which, o->mode, o->mode == JP_CTL_STATEFB ? o->statefb : NULL, ms, cp) != 0) {
        snprintf(why, nwhy, "the eigenvalue solver (LAPACK dgeevx) failed");
        return 0;
    }
    return 1;
}

int jp_envelope(const struct jp_model *m, const struct jp_opspec *base, const double *values,
                int n, double max_step, enum jp_reduced which, struct jp_envelope_point *out)
{
    struct jp_envelope_options o;
    jp_envelope_options_init(&o);
    o.max_step = max_step;
    o.which = which;
    return jp_envelope_run(m, base, values, n, &o, out);
}

int jp_envelope_closed(const struct jp_model *m, const struct jp_opspec *base,
                       const double *values, int n, double max_step, enum jp_reduced which,
                       int mode, struct jp_envelope_point *out)
{
    struct jp_envelope_options o;
    jp_envelope_options_init(&o);
    o.max_step = max_step;
    o.which = which;
    o.mode = mode;
    return jp_envelope_run(m, base, values, n, &o, out);
}

int jp_envelope_run(const struct jp_model *m, const struct jp_opspec *base, const double *values,
                    int n, const struct jp_envelope_options *o, struct jp_envelope_point *out)
{
    struct jp_opspec s = *base;
    struct jp_trim_result last, tr;
    struct jp_linear lin;
    struct jp_modes ms, prev;
    char why[256];
    int have = 0, have_prev = 0, next_id = 0, nok = 0;
    for (int k = 0; k < n; k++) {
        /* intermediate points from the previous value, for tracking only */
        if (k > 0 && have_prev && o->max_step > 0.0) {
            const double a = values[k - 1], b = values[k];
            const int nsub = (int)ceil(fabs(b - a) / o->max_step - 1e-9);
            for (int j = 1; j < nsub; j++) {
                const double v = a + (b - a) * j / nsub;
                if (!point(m, &s, v, o, &last, &have, &tr, &lin, &ms, NULL, why, sizeof why)) {
                    have_prev = 0;
                    break;
                }
                jp_modes_track(&prev, &ms, &next_id);
                prev = ms;
            }
        }
        /* every part of the point is written: the trim, the linearisation
         * and the modes by their modules from zero (zeroed by point() where
         * it stops before them), the rest here; zeroing the whole point
         * first wrote 55 KB twice */
        struct jp_envelope_point *P = &out[k];
        memset(P->reason, 0, sizeof P->reason);
        P->value = values[k];
        P->has_coupling = 0;
        P->coupling_shift = P->coupling_re = P->coupling_im = 0.0;
        P->ok = point(m, &s, values[k], o, &last, &have, &P->trim, &P->lin, &P->modes, P, P->reason,
                      sizeof P->reason);
        if (P->ok) {
            snprintf(P->reason, sizeof P->reason, "ok");
            if (have_prev) {
                jp_modes_track(&prev, &P->modes, &next_id);
            } else {
                for (int i = 0; i < P->modes.n_modes; i++)
                    P->modes.mode[i].id = next_id++;
            }
            prev = P->modes;
            nok++;
        }
        have_prev = P->ok;
        if (o->progress)
            o->progress(o->progress_ctx, out, k + 1, n);
    }
    return nok;
}
