/* jp-design: an LQR state-feedback design at each airspeed of a schedule,
 * from the trims and linearisations jp-lin makes (envelope.h), the
 * Riccati equation solved by SLICOT (lqr.h); writes the controller file
 * (doc/outputs.md) and, with --json or --format json, every
 * point's A, B, Q, R, K, closed-loop roots and margins. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "args.h"
#include "cli.h"
#include "designfiles.h"
#include "outfile.h"
#include "tables.h"
#include "trimcli.h"


static const char usage[] =
    "Usage: jp-design [OPTIONS] [-o FILE]\n"
    "\n"
    "Designs a linear-quadratic regulator at each airspeed: trims and linearises\n"
    "the aircraft as jp-lin does (the same trims, steps and matrices, bit for bit),\n"
    "solves the continuous algebraic Riccati equation A'X + XA - XBR^-1B'X + Q = 0\n"
    "over the design model's states with SLICOT (SB02OD), and takes the gain\n"
    "K = R^-1 B'X: u = u_trim - K (x - x_trim).  Prints per point the gain\n"
    "matrix, the closed loop's modes (named as jp-lin names them) and each\n"
    "control channel's gain and phase margins with the loop broken at the plant\n"
    "input (that loop open, the others closed; crossings searched from 1e-4 to\n"
    "1e4 rad/s; Inf where there is none).  A point that does not trim, or whose\n"
    "design fails (no stabilising solution, SLICOT's INFO), is printed with its\n"
    "reason and left out of the controller file.\n"
    "\n"
    "%s"
    "  (default: --speed 0:28:2; the speeds strictly increasing: the schedule)\n"
    "\n"
    "Design:\n"
    "  --model rigid|long|lat  the design model (jp-lin's names; default rigid:\n"
    "                      u v w p q r phi theta Pe and the four controls; long:\n"
    "                      u w q theta Pe with the pitch and climb controls; lat:\n"
    "                      v p r phi with the roll and yaw controls; the other\n"
    "                      controls' rows of K are 0)\n"
    "  --q NAME=W,...      the weight of state NAME in Q (diagonal, 1/unit^2, 0 to\n"
    "                      1e30); repeatable, each state at most once\n"
    "  --r NAME=W,...      the weight of control NAME in R (diagonal, 1/unit^2,\n"
    "                      above 0 up to 1e30: a zero weight has no optimal gain)\n"
    "  Default weights by Bryson's rule, 1/range^2, from these ranges: u v w 1 m/s,\n"
    "  p q r 0.1 rad/s, phi theta 0.1 rad, an engine's power 10 %% of its P_max;\n"
    "  a control half its range (the limit of a symmetric vane, 0.5 for a\n"
    "  throttle from 0 to 1).  Every weight is printed.\n"
    "  --commands LIST     the commanded states of the controller file,\n"
    "                      STATE:COMMAND pairs (COMMAND roll, pitch or yaw_rate,\n"
    "                      each at most once), or none (default: those of\n"
    "                      phi:roll, theta:pitch, r:yaw_rate in the model)\n"
    "  --integrals climb_rate|none  climb_rate: a climb-rate channel, the design\n"
    "                      model augmented by the integral of (climb-rate command\n"
    "                      - climb rate), the state int_climb_rate (m): dz/dt =\n"
    "                      cmd - C x, C the linearisation's row of the output\n"
    "                      climb_rate; Bryson range 0.1 m of altitude error\n"
    "                      (weight 100; --q int_climb_rate=W); the file's\n"
    "                      integrals = climb_rate and a last gain in each K row\n"
    "                      (default none; not with --model lat: no climb rate\n"
    "                      among its states)\n"
    "  --json FILE         also write the design as JSON (per point airspeed_mps,\n"
    "                      speed_mps (the --speed value), states, inputs, A, B,\n"
    "                      Q, R, K, the closed-loop eigenvalues and modes, the\n"
    "                      margins, status and reason; null for an infinite\n"
    "                      margin and its frequency, and for the airspeed of a\n"
    "                      general trim that failed)\n"
    "\n"
    "%s"
    "\n"
    "Without -o the design is only printed; --format json prints the JSON\n"
    "instead of the tables.  Exit status 1 if a point has no design (0 with\n"
    "--keep-going, as long as one has).\n"
    "\n"
    "Examples:\n"
    "  jp-design --speed 0:28:2 -o p11-lqr.ini\n"
    "  jp-design --aircraft quad --climb 0 --speed 0:20:2 -o quad-lqr.ini\n"
    "  jp-design --speed 0:28:2 --integrals climb_rate -o p11-lqr-climb.ini\n"
    "  jp-design --speed 10 --q theta=400,phi=400 --r thr=10 --json d.json -o d.ini\n";

static const char o_help[] =
    "  -o, --output FILE      the controller file (INI, doc/outputs.md: jp-design),\n"
    "                         written whole or not at all\n";

struct weight {
    char name[JP_NAME_LEN + 8];
    double w;
};

struct app {
    struct cli c;
    struct trimcli t;
    enum jp_reduced which;
    struct weight q[MAXN], r[MAXU];
    int nq, nr;
    const char *json, *commands;
    int integrals; /* 1: --integrals climb_rate */
};

static void weights(struct app *a, const char *opt, const char *v, struct weight *w, int *nw,
                    int cap, int is_r)
{
    char buf[1024];
    if (strlen(v) >= sizeof buf)
        cli_die(&a->c, "%s: the list is too long", opt);
    strcpy(buf, v);
    char *save = NULL;
    for (char *tok = strtok_r(buf, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
        char *eq = strchr(tok, '='), *end;
        if (!eq || eq == tok)
            cli_die(&a->c, "%s %s: '%s' is not NAME=WEIGHT", opt, v, tok);
        *eq = '\0';
        double x;
        if (cli_strtod(eq + 1, &end, &x) != 0 || *end || end == eq + 1)
            cli_die(&a->c, "%s %s: the weight of %s, '%s', is not a number", opt, v, tok, eq + 1);
        if (is_r ? !(x > 0.0 && x <= 1e30) : !(x >= 0.0 && x <= 1e30))
            cli_die(&a->c, "%s %s: the weight of %s is %g: expected %s", opt, v, tok, x,
                    is_r ? "above 0 (R positive definite: a control with no weight has no "
                           "optimal gain) up to 1e30" : "0 to 1e30 (Q positive semidefinite)");
        for (int k = 0; k < *nw; k++)
            if (!strcmp(w[k].name, tok))
                cli_die(&a->c, "%s: %s is given twice", opt, tok);
        if (*nw >= cap || strlen(tok) >= sizeof w->name)
            cli_die(&a->c, "%s: too many weights, or the name '%s' is too long", opt, tok);
        strcpy(w[*nw].name, tok);
        w[(*nw)++].w = x;
    }
    if (!*nw)
        cli_die(&a->c, "%s '%s': expected NAME=WEIGHT,...", opt, v);
}

/* s without the entry of option opt (its line and the more indented ones
 * after it) and with its first "table|csv|json" as "table|json": the
 * shared help texts, as jp-design takes them (no --pitch: it schedules
 * on airspeed; no CSV) */
static char *own_help(const char *s, const char *opt)
{
    char *out = malloc(strlen(s) + 1), *w = out;
    if (!out)
        return NULL;
    for (int skip = 0; *s;) {
        const char *e = strchr(s, '\n');
        const size_t n = e ? (size_t)(e - s) + 1 : strlen(s);
        if (!strncmp(s, opt, strlen(opt)))
            skip = 1;
        else if (strncmp(s, "                      ", 22))
            skip = 0; /* the next entry or heading */
        if (!skip) {
            memcpy(w, s, n);
            w += n;
        }
        s += n;
    }
    *w = '\0';
    char *f = strstr(out, "table|csv|json");
    if (f)
        memmove(f + 5, f + 9, strlen(f + 9) + 1); /* "table|" + "json..." */
    return out;
}

static void parse(struct app *a, int argc, char **argv)
{
    cli_init(&a->c, argv[0]);
    trimcli_init(&a->t);
    a->which = JP_RED_RIGID9;
    for (int i = 1; i < argc; i++) {
        const char *s = argv[i];
        if (cli_common(&a->c, argc, argv, &i) || trimcli_option(&a->t, &a->c, argc, argv, &i))
            continue;
        if (!strcmp(s, "-h") || !strcmp(s, "--help")) {
            char *t = own_help(trimcli_help, "  --pitch "),
                 *h = own_help(cli_common_help_text_for(o_help, "", "s"), "  --pitch ");
            printf(usage, t ? t : trimcli_help, h ? h : "");
            free(t);
            free(h);
            exit(0);
        } else if (!strcmp(s, "--model")) {
            a->which = trimcli_model(&a->c, cli_value(&a->c, argc, argv, &i));
        } else if (!strcmp(s, "--q")) {
            weights(a, s, cli_value(&a->c, argc, argv, &i), a->q, &a->nq, MAXN, 0);
        } else if (!strcmp(s, "--r")) {
            weights(a, s, cli_value(&a->c, argc, argv, &i), a->r, &a->nr, MAXU, 1);
        } else if (!strcmp(s, "--json")) {
            a->json = cli_value(&a->c, argc, argv, &i);
        } else if (!strcmp(s, "--commands")) {
            a->commands = cli_value(&a->c, argc, argv, &i);
        } else if (!strcmp(s, "--integrals")) {
            const char *v = cli_value(&a->c, argc, argv, &i);
            if (!strcmp(v, "climb_rate"))
                a->integrals = 1;
            else if (!strcmp(v, "none"))
                a->integrals = 0;
            else
                cli_die(&a->c, "--integrals %s: expected climb_rate or none", v);
        } else {
            cli_die(&a->c, "unknown option '%s' (see --help)", s);
        }
    }
    if (a->t.have_pitch)
        cli_die(&a->c, "--pitch: jp-design schedules on airspeed; give --speed");
    if (a->c.format == FMT_CSV)
        cli_die(&a->c, "--format csv: jp-design prints tables or JSON (--format json)");
    trimcli_finish(&a->t, &a->c, NULL, "0:28:2");
    for (int k = 1; k < a->t.n; k++)
        if (!(a->t.values[k] > a->t.values[k - 1]))
            cli_die(&a->c, "--speed: the speeds must be strictly increasing (a schedule): %g "
                           "after %g", a->t.values[k], a->t.values[k - 1]);
    if (a->integrals && a->which == JP_RED_LAT)
        cli_die(&a->c, "--integrals climb_rate: the lat model has no climb rate (v p r phi: at "
                       "a level trim its C row of climb_rate is 0, the integral unreachable); "
                       "use --model rigid or long");
    if (a->json && a->c.output && !strcmp(a->json, a->c.output))
        cli_die(&a->c, "--json %s: the same file as -o (standard output holds one of them)",
                a->json);
}

static int find_name(const char *const *names, int n, const char *s)
{
    for (int k = 0; k < n; k++)
        if (!strcmp(names[k], s))
            return k;
    return -1;
}

static void names_list(const char *const *names, int n, char *out, size_t len)
{
    size_t used = 0;
    out[0] = '\0';
    for (int k = 0; k < n && used < len; k++)
        used += (size_t)cli_join(out + used, len - used, k ? " " : "", names[k], "");
}

static void design_setup(struct app *a, const struct jp_model *m, const struct jp_linear *L,
                         struct design *d)
{
    const struct jp_layout *lay = jp_model_layout(m);
    d->n = d->ns = jp_reduced_indices(L, a->which, d->xi, d->ui, &d->m);
    d->nz = a->integrals;
    for (int i = 0; i < d->ns; i++) {
        const int s = d->xi[i];
        d->sname[i] = jp_sim_state_label(m, s, d->sbuf[i], sizeof d->sbuf[i], &d->sunit[i]);
        d->srange[i] = s <= JP_W ? 1.0 : s < JP_PSI ? 0.1
                       : 0.1 * lay->engine[s - JP_PE].power_max; /* u v w; p q r phi theta; Pe */
        d->qw[i] = (1.0 / d->srange[i]) * (1.0 / d->srange[i]); /* 100 for 0.1 */
    }
    if (d->nz) { /* the integral of (climb-rate command - climb rate), in m: an altitude
                  * error of 0.1 m (1 m leaves p11 grazing its gear, tipped over by it:
                  * doc/outputs.md) */
        const int i = d->n++;
        d->xi[i] = jp_model_nx(m);
        snprintf(d->sbuf[i], sizeof d->sbuf[i], "int_climb_rate");
        d->sname[i] = d->sbuf[i];
        d->sunit[i] = "m";
        d->srange[i] = 0.1;
        d->qw[i] = (1.0 / d->srange[i]) * (1.0 / d->srange[i]);
    }
    for (int j = 0; j < d->m; j++) {
        const struct jp_control_def *cd = &lay->control[d->ui[j]];
        d->uname[j] = jp_model_control_name(m, d->ui[j]);
        d->uunit[j] = jp_model_control_unit(m, d->ui[j]);
        d->urange[j] = 0.5 * (cd->hi - cd->lo);
        d->rw[j] = (1.0 / d->urange[j]) * (1.0 / d->urange[j]);
    }
    char list[512];
    for (int k = 0; k < a->nq; k++) {
        const int i = find_name(d->sname, d->n, a->q[k].name);
        names_list(d->sname, d->n, list, sizeof list);
        if (i < 0)
            cli_die(&a->c, "--q: '%s' is not a state of the design model (%s)", a->q[k].name, list);
        d->qw[i] = a->q[k].w;
        d->qgiven[i] = 1;
    }
    for (int k = 0; k < a->nr; k++) {
        const int j = find_name(d->uname, d->m, a->r[k].name);
        names_list(d->uname, d->m, list, sizeof list);
        if (j < 0)
            cli_die(&a->c, "--r: '%s' is not a control of the design model (%s)", a->r[k].name,
                    list);
        d->rw[j] = a->r[k].w;
        d->rgiven[j] = 1;
    }
    /* the commanded states */
    static const char *const cmds[3] = {"roll", "pitch", "yaw_rate"};
    static const char *const dflt[3] = {"phi", "theta", "r"};
    d->ncmd = 0;
    if (!a->commands) {
        for (int k = 0; k < 3; k++) {
            const int i = find_name(d->sname, d->ns, dflt[k]);
            if (i >= 0) {
                d->cmd_state[d->ncmd] = i;
                d->cmd_name[d->ncmd++] = cmds[k];
            }
        }
    } else if (strcmp(a->commands, "none")) {
        char buf[256];
        snprintf(buf, sizeof buf, "%s", a->commands);
        char *save = NULL;
        for (char *tok = strtok_r(buf, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
            while (*tok == ' ')
                tok++;
            char *colon = strchr(tok, ':');
            if (!colon)
                cli_die(&a->c, "--commands %s: '%s' is not STATE:COMMAND", a->commands, tok);
            *colon = '\0';
            const int i = find_name(d->sname, d->ns, tok);
            int k = 0;
            while (k < 3 && strcmp(colon + 1, cmds[k]))
                k++;
            if (i < 0 || k == 3)
                cli_die(&a->c, "--commands %s: '%s:%s': expected a state of the design model "
                               "and roll, pitch or yaw_rate", a->commands, tok, colon + 1);
            for (int q = 0; q < d->ncmd; q++)
                if (d->cmd_name[q] == cmds[k] || d->cmd_state[q] == i)
                    cli_die(&a->c, "--commands %s: %s or %s given twice", a->commands, tok,
                            cmds[k]);
            d->cmd_state[d->ncmd] = i;
            d->cmd_name[d->ncmd++] = cmds[k];
        }
    }
}

static void design_point(const struct jp_model *m, const struct design *d,
                         const struct jp_envelope_point *P, struct point *o)
{
    const int n = d->n, ns = d->ns, nu = d->m;
    const struct jp_linear *L = &P->lin;
    memset(o->A, 0, sizeof o->A);
    memset(o->B, 0, sizeof o->B);
    memset(o->Q, 0, sizeof o->Q);
    memset(o->R, 0, sizeof o->R);
    for (int i = 0; i < ns; i++) {
        for (int j = 0; j < ns; j++)
            o->A[i * n + j] = L->A[d->xi[i]][d->xi[j]];
        for (int j = 0; j < nu; j++)
            o->B[i * nu + j] = L->B[d->xi[i]][d->ui[j]];
    }
    /* the integral's row: dz/dt = cmd - climb_rate, so -C (output 0, the
     * climb rate) over the model's states, 0 in its own column and in B */
    for (int i = ns; i < n; i++)
        for (int j = 0; j < ns; j++)
            o->A[i * n + j] = 0.0 - L->C[i - ns][d->xi[j]];
    for (int i = 0; i < n; i++)
        o->Q[i * n + i] = d->qw[i];
    for (int j = 0; j < nu; j++)
        o->R[j * nu + j] = d->rw[j];
    if (jp_lqr(n, nu, o->A, o->B, o->Q, o->R, &o->lqr) != JP_LQR_OK) {
        o->status = "no_design";
        snprintf(o->reason, sizeof o->reason, "%s", o->lqr.reason);
        return;
    }
    double Acl[MAXN * MAXN], xs[JP_MAX_NX], us[JP_MAX_NU], size[MAXN];
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            double acc = o->A[i * n + j];
            for (int k = 0; k < nu; k++)
                acc -= o->B[i * nu + k] * o->lqr.K[k * n + j];
            Acl[i * n + j] = acc;
        }
    jp_linear_sizes(m, xs, us);
    for (int i = 0; i < n; i++)
        size[i] = i < ns ? xs[d->xi[i]] : 0.1; /* an integral's: as jp-lin's closed loop */
    if (jp_modes_compute_ex(n, Acl, d->xi, d->sname, jp_model_layout(m)->n_engines, size,
                            &o->modes) != 0) {
        o->status = "no_design";
        snprintf(o->reason, sizeof o->reason, "the closed loop's eigenvalue solver failed");
        return;
    }
    for (int j = 0; j < nu; j++)
        o->mg_ok[j] = jp_lqr_margins(n, nu, o->A, o->B, o->lqr.K, j, &o->mg[j]) == 0;
    o->ok = 1;
    o->status = "ok";
    snprintf(o->reason, sizeof o->reason, "ok");
}

int main(int argc, char **argv)
{
    struct app a;
    memset(&a, 0, sizeof a);
    parse(&a, argc, argv);
    struct cli *c = &a.c;
    cli_pending(c, c->output, NULL);
    if (a.json)
        cli_pending(c, a.json, NULL);
    struct jp_model *m = cli_model(c);
    trimcli_apply(&a.t, c, m);
    struct jp_opspec base;
    trimcli_spec(&a.t, m, 0, &base);
    const int n = a.t.n;
    struct jp_envelope_point *P = jp_envelope_points_new(n);
    struct point *pt = calloc((size_t)n, sizeof *pt);
    if (!P || !pt)
        cli_die(c, "out of memory for %d operating points", n);
    /* jp-lin's defaults: the same trims (warm-started through the same
     * tracking points), stencil and linearisations */
    struct jp_envelope_options eo;
    jp_envelope_options_init(&eo);
    eo.which = a.which;
    static const char *const climb[1] = {"climb_rate"};
    if (a.integrals) { /* C of the climb rate (A and B as without: the same perturbations) */
        eo.outputs = climb;
        eo.ny = 1;
    }
    jp_envelope_run(m, &base, a.t.values, n, &eo, P);
    static struct design d;
    int have_design = 0, nok = 0;
    for (int k = 0; k < n; k++) {
        /* a level trim flies the given airspeed (as jp-lin prints it); a
         * general one's is the trim's */
        struct jp_trim_extras e;
        jp_trim_extras(m, &P[k].trim, &e);
        pt[k].V = a.t.have_speed && !a.t.general ? a.t.values[k] : e.airspeed;
        pt[k].speed = a.t.values[k];
        if (!P[k].ok) {
            pt[k].status = "no_trim";
            snprintf(pt[k].reason, sizeof pt[k].reason, "no linearisation: %s", P[k].reason);
            fprintf(stderr, "%s: speed %g: %s\n", c->prog, a.t.values[k], pt[k].reason);
            continue;
        }
        if (!have_design) {
            design_setup(&a, m, &P[k].lin, &d);
            have_design = 1;
        }
        design_point(m, &d, &P[k], &pt[k]);
        if (!pt[k].ok)
            fprintf(stderr, "%s: speed %g: no design: %s\n", c->prog, a.t.values[k],
                    pt[k].reason);
        else if (!(pt[k].lqr.residual <= 1e-8))
            fprintf(stderr, "%s: warning: speed %g: the Riccati solution is loose: its residual "
                            "is %.2g of its terms (rcond %.2g), K as far off; the weights span "
                            "too many orders of magnitude\n", c->prog, a.t.values[k],
                    pt[k].lqr.residual, pt[k].lqr.rcond);
        nok += pt[k].ok;
    }
    if (!have_design) { /* as jp-lin's failed points: status 1, not an input error */
        fprintf(stderr, "%s: no point trims: nothing designed, nothing written\n", c->prog);
        return 1;
    }
    double lastV = -1.0;
    for (int k = 0; k < n; k++)
        if (pt[k].ok) {
            if (!(pt[k].V > lastV))
                cli_die(c, "the designed points' airspeeds are not strictly increasing (%g m/s "
                           "after %g m/s): no schedule", pt[k].V, lastV);
            lastV = pt[k].V;
        }
    const char *model_name = a.which == JP_RED_RIGID9 ? "rigid"
                             : a.which == JP_RED_LONG ? "long" : "lat";
    if (c->output && nok)
        designfiles_controller(c, m, &d, P, pt, n);
    else if (c->output)
        fprintf(stderr, "%s: no point has a design: -o %s not written\n", c->prog, c->output);
    if (a.json) {
        struct out o;
        designfiles_json(out_open_as(&o, c, a.json, "--json"), m, model_name, &d, pt, n);
        if (out_commit(&o, c))
            exit(2);
    }
    const int to_stdout = (c->output && !strcmp(c->output, "-"))
                          || (a.json && !strcmp(a.json, "-"));
    if (!to_stdout) {
        if (c->format == FMT_JSON)
            designfiles_json(stdout, m, model_name, &d, pt, n);
        else
            designfiles_report(stdout, m, &d, pt, n);
    }
    fflush(stdout);
    if (nok < n)
        fprintf(stderr, "%s: %d of %d points have no design\n", c->prog, n - nok, n);
    jp_envelope_points_free(P);
    free(pt);
    free(a.t.values);
    jp_model_free(m);
    return nok == 0 || (nok < n && !a.t.keep_going) ? 1 : 0;
}
