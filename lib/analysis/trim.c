/* Trim: steady flight by search (NLopt) and Newton polish, through jp_f
 * only.  See trim.h.
 *
 * The free variables are scaled to [0, 1] by their bounds.  The search
 * minimises the sum of squared residual accelerations with NLopt's BOBYQA:
 * derivative-free (a finite-difference gradient would cost n + 1
 * evaluations of f per step), bound-constrained (vanes and throttle have
 * hard limits that a saturated trim sits on), and it builds a quadratic
 * model of the objective, which for a least-squares problem with a smooth
 * residual converges in few evaluations.  Newton steps on the square
 * residual system (forward-difference Jacobian, GSL's LU) then polish the
 * answer to the 1e-9 tolerance that BOBYQA alone reaches slowly.  A warm
 * start (the neighbouring point of a curve) tries Newton first, which is
 * enough when the start is close; the search runs when it is not.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_linalg.h>
#include <nlopt.h>

#include "jetpack/duct.h"
#include "jetpack/trim.h"

#include "trim_solve.h"

#define DEG (M_PI / 180.0)

static const char *const var_names[JP_TV_N] = {"airspeed", "theta", "phi", "xi",
                                               "eta", "zeta", "throttle"};

const char *jp_trim_var_name(int v) { return v >= 0 && v < JP_TV_N ? var_names[v] : "?"; }

const char *jp_trim_status_string(int status)
{
    switch (status) {
    case JP_TRIM_CONVERGED: return "converged";
    case JP_TRIM_SATURATED: return "saturated";
    case JP_TRIM_INFEASIBLE: return "infeasible";
    case JP_TRIM_NOT_CONVERGED: return "not converged";
    default: return "invalid";
    }
}

void jp_opspec_init(struct jp_opspec *spec, const struct jp_model *m, enum jp_trim_kind kind)
{
    memset(spec, 0, sizeof *spec);
    const struct jp_layout *L = jp_model_layout(m);
    int ctl[4]; /* jp_trim refuses a layout without them, with the reason */
    jp_model_axis_controls(m, ctl, NULL, 0);
    spec->kind = kind;
    spec->altitude = 100.0;
    spec->lo[JP_TV_SPEED] = -80.0;
    spec->hi[JP_TV_SPEED] = 80.0;
    spec->lo[JP_TV_THETA] = -80.0 * DEG;
    spec->hi[JP_TV_THETA] = 80.0 * DEG;
    spec->lo[JP_TV_PHI] = -60.0 * DEG;
    spec->hi[JP_TV_PHI] = 60.0 * DEG;
    for (int v = JP_TV_XI; v <= JP_TV_ZETA; v++) {
        spec->lo[v] = L->control[ctl[v - JP_TV_XI]].lo;
        spec->hi[v] = L->control[ctl[v - JP_TV_XI]].hi;
    }
    spec->lo[JP_TV_THR] = L->control[ctl[3]].lo;
    spec->hi[JP_TV_THR] = L->control[ctl[3]].hi;
}

int jp_trim_level(const struct jp_model *m, enum jp_trim_kind kind, double value, int *general,
                  const struct jp_trim_result *start, struct jp_trim_result *result)
{
    struct jp_opspec s;
    if (kind != JP_TRIM_LEVEL_PITCH && kind != JP_TRIM_LEVEL_SPEED) {
        memset(result, 0, sizeof *result);
        result->status = JP_TRIM_EINVAL;
        result->residual = NAN;
        result->saturated_var = -1;
        snprintf(result->reason, sizeof result->reason,
                 "jp_trim_level: kind %d is not a level trim", (int)kind);
        return result->status;
    }
    if (!(general && *general)) {
        jp_opspec_init(&s, m, kind);
        jp_opspec_set_value(&s, value);
        if (jp_trim(m, &s, start, result) == JP_TRIM_CONVERGED || !result->lateral) {
            if (general)
                *general = 0;
            return result->status;
        }
        start = NULL; /* a level trim is no start for the 6-DOF one */
    }
    jp_opspec_init(&s, m, JP_TRIM_GENERAL);
    s.fix_pitch = kind == JP_TRIM_LEVEL_PITCH;
    jp_opspec_set_value(&s, value);
    if (general)
        *general = 1;
    return jp_trim(m, &s, start, result);
}

void jp_opspec_set_value(struct jp_opspec *spec, double v)
{
    if (spec->kind == JP_TRIM_LEVEL_PITCH || (spec->kind == JP_TRIM_GENERAL && spec->fix_pitch))
        spec->theta = v;
    else
        spec->speed = v;
}

/* A trim variable's name in messages: a control by the aircraft's name
 * (the climb control "thr" as "throttle"). */
static const char *var_label(const struct problem *P, int v)
{
    if (v < JP_TV_XI || v > JP_TV_THR)
        return var_names[v];
    const char *n = jp_model_control_name(P->m, P->ctl[v - JP_TV_XI]);
    return v == JP_TV_THR && !strcmp(n, "thr") ? var_names[v] : n;
}

static int setup(struct problem *P, const struct jp_model *m, const struct jp_opspec *s)
{
    memset(P, 0, sizeof *P);
    P->m = m;
    P->s = s;
    P->nx = jp_model_nx(m);
    P->nu = jp_model_nu(m);
    if (!jp_model_axis_controls(m, P->ctl, NULL, 0))
        return -1;
    static const int lvl_pitch[3] = {JP_TV_SPEED, JP_TV_ETA, JP_TV_THR};
    static const int lvl_speed[3] = {JP_TV_THETA, JP_TV_ETA, JP_TV_THR};
    static const int lvl_res[3] = {JP_U, JP_W, JP_Q};
    const int *vars;
    switch (s->kind) {
    case JP_TRIM_LEVEL_PITCH:
        P->n = 3;
        vars = lvl_pitch;
        memcpy(P->res, lvl_res, sizeof lvl_res);
        break;
    case JP_TRIM_LEVEL_SPEED:
        P->n = 3;
        vars = lvl_speed;
        memcpy(P->res, lvl_res, sizeof lvl_res);
        break;
    case JP_TRIM_GENERAL: {
        static const int gp[6] = {JP_TV_SPEED, JP_TV_PHI, JP_TV_XI, JP_TV_ETA, JP_TV_ZETA, JP_TV_THR};
        static const int gs[6] = {JP_TV_THETA, JP_TV_PHI, JP_TV_XI, JP_TV_ETA, JP_TV_ZETA, JP_TV_THR};
        P->n = 6;
        vars = s->fix_pitch ? gp : gs;
        for (int i = 0; i < 6; i++)
            P->res[i] = JP_U + i;
        break;
    }
    default:
        return -1;
    }
    for (int i = 0; i < P->n; i++) {
        const int v = vars[i];
        P->var[i] = v;
        P->lo[i] = s->lo[v];
        P->hi[i] = s->hi[v];
        if (s->kind == JP_TRIM_LEVEL_PITCH && v == JP_TV_SPEED) {
            if (s->theta <= 0.0)
                P->lo[i] = fmax(P->lo[i], 0.0);
            else
                P->hi[i] = fmin(P->hi[i], 0.0);
        }
        if (!(P->hi[i] > P->lo[i]) || !isfinite(P->lo[i]) || !isfinite(P->hi[i]))
            return -2 - i;
    }
    return 0;
}

/* The fixed first guess of a cold start: mid-range vanes, throttle near
 * hover, attitude level, a modest speed on the side the attitude flies. */
static void default_guess(const struct problem *P, double *z)
{
    for (int i = 0; i < P->n; i++) {
        double g;
        switch (P->var[i]) {
        case JP_TV_SPEED:
            g = P->s->kind == JP_TRIM_LEVEL_PITCH ? (P->s->theta <= 0.0 ? 10.0 : -10.0)
                                                  : P->s->speed;
            break;
        case JP_TV_THR:
            g = 0.75;
            break;
        default:
            g = 0.0;
            break;
        }
        z[i] = fmin(fmax(g, P->lo[i]), P->hi[i]);
    }
}

/* One attempt from z: Newton first if warm, the search, then Newton. */
static double attempt(struct problem *P, double *z, int warm, int *iters)
{
    double rinf = INFINITY;
    if (warm) {
        /* Newton from a neighbour's trim, or the cold search (the
         * caller's): a search from the warm point would only make the
         * answer depend on the start */
        *iters += trim_newton(P, z, &rinf, 12);
        return rinf;
    }
    *iters += trim_search(P, z);
    *iters += trim_newton(P, z, &rinf, 30);
    return rinf;
}

static void finish(struct problem *P, const double *z, struct jp_trim_result *R)
{
    double x[JP_MAX_NX] = {0}, u[JP_MAX_NU] = {0}, r[NMAX]; /* nothing undefined past nx, nu */
    trim_build(P, z, x, u);
    memcpy(R->x, x, sizeof x);
    memcpy(R->u, u, sizeof u);
    struct jp_breakdown b; /* for the vortex-ring check of a converged trim */
    const int fok = trim_residual_bd(P, z, r, R->xdot, &b) == 0;
    R->n_free = P->n;
    for (int i = 0; i < P->n; i++) {
        R->free_var[i] = P->var[i];
    }
    R->value[JP_TV_SPEED] = P->s->kind == JP_TRIM_GENERAL || P->s->kind == JP_TRIM_LEVEL_SPEED
        ? P->s->speed : 0.0;
    R->value[JP_TV_THETA] = x[JP_THETA];
    R->value[JP_TV_PHI] = x[JP_PHI];
    for (int k = 0; k < 4; k++)
        R->value[JP_TV_XI + k] = u[P->ctl[k]];
    for (int i = 0; i < P->n; i++)
        R->value[P->var[i]] = z[i];

    R->saturated_var = -1;
    R->saturated_side = 0;
    R->lateral = 0;
    R->warning[0] = '\0';
    if (!fok) {
        /* f has no value here: no residual, so never a trim */
        char msg[200];
        jp_f_explain(P->m, x, u, NULL, msg, sizeof msg);
        for (int i = 0; i < P->nx; i++)
            R->xdot[i] = NAN;
        R->residual = NAN;
        R->status = JP_TRIM_EINVAL;
        snprintf(R->reason, sizeof R->reason, "invalid: f cannot be evaluated at the point: %s",
                 msg);
        return;
    }
    /* every residual acceleration, the lateral ones of a level trim too,
     * and the engine */
    double worst = 0.0;
    int wi = JP_U;
    for (int i = JP_U; i <= JP_R; i++)
        if (fabs(R->xdot[i]) > worst) {
            worst = fabs(R->xdot[i]);
            wi = i;
        }
    for (int i = JP_PE; i < P->nx; i++)
        if (fabs(R->xdot[i]) > worst) {
            worst = fabs(R->xdot[i]);
            wi = i;
        }
    R->residual = worst;
    /* an engine beyond full or zero throttle (several engines through a
     * mixer: the climb control within its bounds does not keep each one
     * within its own) */
    const struct jp_layout *L = jp_model_layout(P->m);
    double thr[JP_MAX_ENGINES];
    jp_model_throttles(P->m, u, thr);
    for (int e = 0; e < L->n_engines && worst <= TOL; e++)
        if (thr[e] > 1.0 + 1e-12 || thr[e] < -1e-12) {
            R->status = JP_TRIM_INFEASIBLE;
            snprintf(R->reason, sizeof R->reason, "infeasible: engine %s would need throttle "
                     "%.4g (outside [0, 1]) for this trim", L->engine[e].name, thr[e]);
            return;
        }
    if (worst <= TOL) {
        R->status = JP_TRIM_CONVERGED;
        snprintf(R->reason, sizeof R->reason, "converged: largest residual %.2g (%s_dot)", worst,
                 jp_model_state_name(P->m, wi));
        jp_vortex_ring(P->m, &b, R->warning, sizeof R->warning); /* f's own, above */
        return;
    }
    /* a level trim of an aircraft that is not laterally symmetric: its
     * three unknowns balance u, w, q, and the lateral residual is left */
    if (P->s->kind != JP_TRIM_GENERAL && (wi == JP_V || wi == JP_P || wi == JP_R)
        && fabs(R->xdot[JP_U]) <= TOL && fabs(R->xdot[JP_W]) <= TOL
        && fabs(R->xdot[JP_Q]) <= TOL) {
        R->status = JP_TRIM_NOT_CONVERGED;
        R->lateral = 1;
        snprintf(R->reason, sizeof R->reason,
                 "not converged: the level trim balances u, w, q (pitch, %s, %s) and leaves "
                 "%.3g in %s_dot: the aircraft is not laterally symmetric; trim it in 6 DOF "
                 "(the general trim: --climb 0)", var_label(P, JP_TV_ETA),
                 var_label(P, JP_TV_THR), worst, jp_model_state_name(P->m, wi));
        return;
    }
    if (P->bad && worst >= 1e5) {
        R->status = JP_TRIM_NOT_CONVERGED;
        snprintf(R->reason, sizeof R->reason,
                 "not converged: the search met points where f cannot be evaluated; largest "
                 "residual %.3g (%s_dot)", worst, jp_model_state_name(P->m, wi));
        return;
    }
    int side;
    const int at = trim_at_bound(P, z, &side);
    if (at < 0) {
        R->status = JP_TRIM_NOT_CONVERGED;
        snprintf(R->reason, sizeof R->reason,
                 "not converged: the search stopped away from every bound with residual "
                 "%.3g (%s_dot)", worst, jp_model_state_name(P->m, wi));
        return;
    }
    const int v = P->var[at];
    R->saturated_var = v;
    R->saturated_side = side;
    const char *bound = side > 0 ? "upper" : "lower";
    /* the bound in the file's units: m/s, deg for an angle, nothing for a fraction */
    const int angle = v == JP_TV_THETA || v == JP_TV_PHI
        || (v >= JP_TV_XI && v <= JP_TV_THR
            && jp_model_layout(P->m)->control[P->ctl[v - JP_TV_XI]].is_angle);
    const double isdeg = angle ? 1.0 / DEG : 1.0;
    const char *unit = v == JP_TV_SPEED ? " m/s" : (angle ? " deg" : "");
    if (v == JP_TV_THR && side > 0) {
        R->status = JP_TRIM_INFEASIBLE;
        snprintf(R->reason, sizeof R->reason,
                 "infeasible: needs more power than the engine has (throttle at 100 %%, "
                 "residual %.3g m/s^2 in %s_dot)", worst, jp_model_state_name(P->m, wi));
    } else if (v == JP_TV_THR) {
        R->status = JP_TRIM_INFEASIBLE;
        snprintf(R->reason, sizeof R->reason,
                 "infeasible: needs less than zero thrust (throttle at 0, residual %.3g in "
                 "%s_dot)", worst, jp_model_state_name(P->m, wi));
    } else if (v >= JP_TV_XI && v <= JP_TV_ZETA) {
        R->status = JP_TRIM_SATURATED;
        snprintf(R->reason, sizeof R->reason,
                 "saturated: %s at its %s bound %.4g%s, residual %.3g left in %s_dot",
                 var_label(P, v), bound, (side > 0 ? P->hi[at] : P->lo[at]) * isdeg, unit,
                 worst, jp_model_state_name(P->m, wi));
    } else {
        R->status = JP_TRIM_INFEASIBLE;
        snprintf(R->reason, sizeof R->reason,
                 "infeasible: no trim with %s within [%.4g, %.4g]%s (at the %s bound, "
                 "residual %.3g in %s_dot)", var_label(P, v), P->lo[at] * isdeg, P->hi[at] * isdeg,
                 unit, bound, worst, jp_model_state_name(P->m, wi));
    }
}

static int run(const struct jp_model *m, const struct jp_opspec *spec, const double *z0,
               int warm, int start_sat, int start_side, struct jp_trim_result *R)
{
    {
        char why[240];
        int ctl[4];
        if (!jp_model_axis_controls(m, ctl, why, sizeof why)) {
            memset(R, 0, sizeof *R);
            R->status = JP_TRIM_EINVAL;
            R->residual = NAN;
            snprintf(R->reason, sizeof R->reason, "cannot trim: %s", why);
            return R->status;
        }
    }
    memset(R, 0, sizeof *R);
    struct problem P;
    const int st = setup(&P, m, spec);
    if (st != 0) {
        R->status = JP_TRIM_EINVAL;
        R->saturated_var = -1;
        if (st == -1)
            snprintf(R->reason, sizeof R->reason, "invalid trim kind %d", (int)spec->kind);
        else
            snprintf(R->reason, sizeof R->reason, "invalid bounds of %s: expected lo < hi",
                     var_label(&P, P.var[-2 - st]));
        return R->status;
    }
    double z[NMAX] = {0}, best[NMAX];
    int iters = 0;
    for (int i = 0; i < P.n; i++)
        z[i] = z0 ? fmin(fmax(z0[i], P.lo[i]), P.hi[i]) : 0.0;
    if (!z0)
        default_guess(&P, z);
    double rinf = INFINITY;
    int done = 0;
    /* a warm start from a point that sat on a bound: if Newton finds no
     * trim nearby, try that bound first (cheap along a saturated curve) */
    if (warm && start_sat >= 0) {
        iters += trim_newton(&P, z, &rinf, 12);
        if (rinf <= TOL) {
            done = 1;
        } else {
            for (int i = 0; i < P.n; i++)
                if (P.var[i] == start_sat) {
                    double zs[NMAX];
                    memcpy(zs, z, sizeof zs);
                    if (trim_pinned(&P, zs, i, start_side, &iters)) {
                        memcpy(z, zs, sizeof zs);
                        rinf = INFINITY;
                        done = 2;
                    }
                }
        }
    }
    if (!done)
        rinf = attempt(&P, z, warm, &iters);
    memcpy(best, z, sizeof z);
    double rbest = rinf;
    if (!done && rinf > TOL && z0) {
        /* not found from the given start: the answer must not depend on
         * it, so also try the fixed cold guess and keep the better */
        default_guess(&P, z);
        rinf = attempt(&P, z, 0, &iters);
        if (rinf < rbest) {
            rbest = rinf;
            memcpy(best, z, sizeof z);
        }
    }
    if (done != 2 && rbest > TOL) {
        /* no trim: report the point on the active bound, with every other
         * residual balanced, so that the failure does not depend on where
         * the search stopped */
        int side;
        const int at = trim_at_bound(&P, best, &side);
        if (at >= 0)
            trim_pinned(&P, best, at, side, &iters);
    }
    finish(&P, best, R);
    R->iterations = iters;
    R->fevals = P.fevals;
    return R->status;
}

int jp_trim_can_start(const struct jp_trim_result *r)
{
    return r->status == JP_TRIM_CONVERGED || r->status == JP_TRIM_SATURATED
        || r->status == JP_TRIM_INFEASIBLE;
}

int jp_trim(const struct jp_model *m, const struct jp_opspec *spec,
            const struct jp_trim_result *start, struct jp_trim_result *result)
{
    if (!start)
        return run(m, spec, NULL, 0, -1, 0, result);
    struct problem P;
    double z0[NMAX] = {0};
    if (setup(&P, m, spec) != 0)
        return run(m, spec, NULL, 0, -1, 0, result);
    for (int i = 0; i < P.n; i++)
        z0[i] = start->value[P.var[i]];
    const int sat = start->status == JP_TRIM_SATURATED || start->status == JP_TRIM_INFEASIBLE
        ? start->saturated_var : -1;
    return run(m, spec, z0, 1, sat, start->saturated_side, result);
}

int jp_trim_from(const struct jp_model *m, const struct jp_opspec *spec,
                 const double guess[JP_TV_N], struct jp_trim_result *result)
{
    struct problem P;
    double z0[NMAX] = {0};
    if (setup(&P, m, spec) != 0)
        return run(m, spec, NULL, 0, -1, 0, result);
    for (int i = 0; i < P.n; i++)
        z0[i] = guess[P.var[i]];
    return run(m, spec, z0, 0, -1, 0, result);
}

void jp_trim_extras(const struct jp_model *m, const struct jp_trim_result *r,
                    struct jp_trim_extras *e)
{
    struct jp_breakdown b;
    double xd[JP_MAX_NX];
    if (r->status != JP_TRIM_CONVERGED || jp_f(m, r->x, r->u, xd, &b) != JP_OK) {
        e->airspeed = e->thrust = e->mdot = e->cp_height = NAN; /* no trim, no numbers */
        return;
    }
    e->airspeed = b.airspeed;
    /* per duct: the mean over the ducts (the jetpack's two are equal in
     * level flight); the CP height of the first duct */
    double T = 0.0, md = 0.0;
    for (int d = 0; d < b.n_ducts; d++) {
        T += b.duct[d].flow.Td;
        md += b.duct[d].flow.mdot;
    }
    e->thrust = T / b.n_ducts;
    e->mdot = md / b.n_ducts;
    e->cp_height = b.duct[0].cp_height[0];
}
