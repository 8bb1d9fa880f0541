/* jp-eval: evaluates the model xdot = f(x, u) at one point or at many
 * points read from stdin, optionally with the per-component breakdown. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "datafile.h"
#include "args.h"
#include "tables.h"
#include "outfile.h"

static const char usage[] =
    "Usage: jp-eval [OPTIONS] --state X --control U\n"
    "       jp-eval [OPTIONS] --hover [ALT]\n"
    "       jp-eval [OPTIONS] < points.csv\n"
    "\n"
    "Evaluates the model xdot = f(x, u) of the aircraft and prints its state\n"
    "derivatives (SI units: m/s^2, rad/s^2, rad/s, m/s, W/s).  The jetpack has 13\n"
    "states and 4 controls; an aircraft with an explicit layout has 12 + one\n"
    "power per engine and its own controls (--list prints them).\n"
    "\n"
    "  --state X      the states, comma-separated, in the order of doc/model.md 1:\n"
    "                 u,v,w [m/s], p,q,r [rad/s], phi,theta,psi [rad],\n"
    "                 xg,yg,zg [m, earth axes, z down], then each engine's Pe [W]\n"
    "  --control U    the controls (the jetpack's: xi,eta,zeta [rad],thr [0..1];\n"
    "                 default all 0)\n"
    "  --list         print the aircraft's states and controls (name, unit, and for\n"
    "                 a control the axis it commands and its range), its ducts,\n"
    "                 engines and vanes (\"# N ducts\" and a line each), and exit\n"
    "  --hover [ALT]  the closed-form hover point at ALT m above ground (0 to 1e5,\n"
    "                 default 10): at rest, level, throttle for hover, vanes at\n"
    "                 zero; its derivatives are ~0 for an aircraft symmetric about\n"
    "                 the CG (a warning names the acceleration left otherwise)\n"
    "  --breakdown    also print the force and moment of every component\n"
    "                 (body axes, N and N m about the CG); they sum to 'total'.\n"
    "                 With --format csv or json one long table: point, part\n"
    "                 (xdot, a force source or a duct), quantity (with its unit)\n"
    "                 and value\n"
    "Without --state or --hover, lines of comma-separated values (the states, then\n"
    "the controls: 17 for the jetpack) are read from stdin; blank lines and lines starting with\n"
    "'#' are skipped, any other malformed line is an error naming its number.\n"
    "\n"
    "%s"
    "\n"
    "Examples:\n"
    "  jp-eval --hover\n"
    "  jp-eval --state 10,0,0,0,0,0,0,-0.1,0,0,0,-10,100000 --control 0,0.05,0,0.7 --breakdown\n"
    "  jp-eval --format csv < studies/examples/points.csv > xdot.csv\n";

static const char *const load_cols[] = {"point", "component", "Fx_N", "Fy_N", "Fz_N",
                                        "Mx_Nm", "My_Nm", "Mz_Nm"};
static const int load_text[] = {0, 1, 0, 0, 0, 0, 0, 0};

static void add_load(struct table *t, double point, const char *name, const struct jp_load *L)
{
    const double v[8] = {point, 0, L->F[0], L->F[1], L->F[2], L->M[0], L->M[1], L->M[2]};
    const char *tx[8] = {NULL, name};
    table_row(t, v, tx);
}

/* Every load of a breakdown with its component name, in the order of the
 * tables: each duct's thrust, momentum drag, CP moment (rotor torque) and
 * vanes, the body, each gear point, the gyro, the total. */
enum { MAX_ITEMS = 5 * JP_MAX_DUCTS + JP_MAX_VANES + JP_MAX_GEAR + 3 };
static int breakdown_items(const struct jp_model *m, const struct jp_breakdown *b,
                           char (*names)[JP_NAME_LEN + 32], const struct jp_load **loads)
{
    const struct jp_layout *L = jp_model_layout(m);
    const size_t nl = JP_NAME_LEN + 32;
    int k = 0;
    for (int d = 0; d < b->n_ducts; d++) {
        const char *dn = L->duct[d].name;
        snprintf(names[k], nl, "duct_%s_thrust", dn);
        loads[k++] = &b->thrust[d];
        snprintf(names[k], nl, "duct_%s_momentum_drag", dn);
        loads[k++] = &b->momentum_drag[d];
        snprintf(names[k], nl, "duct_%s_cp_moment", dn);
        loads[k++] = &b->cp[d];
        if (L->duct[d].reaction_torque) {
            snprintf(names[k], nl, "duct_%s_rotor_torque", dn);
            loads[k++] = &b->torque[d];
        }
        for (int v = 0; v < b->n_vanes; v++) {
            if (L->vane[v].duct != d)
                continue;
            snprintf(names[k], nl, "vane_%s", L->vane[v].name);
            loads[k++] = &b->vane[v];
        }
    }
    snprintf(names[k], nl, "body_drag");
    loads[k++] = &b->body;
    for (int i = 0; i < b->n_gear; i++) {
        snprintf(names[k], nl, "gear_%d", i + 1);
        loads[k++] = &b->gear[i];
    }
    snprintf(names[k], nl, "gyro");
    loads[k++] = &b->gyro;
    snprintf(names[k], nl, "total");
    loads[k++] = &b->total;
    return k;
}

static void add_breakdown(struct table *t, double point, const struct jp_model *m,
                          const struct jp_breakdown *b)
{
    char names[MAX_ITEMS][JP_NAME_LEN + 32];
    const struct jp_load *loads[MAX_ITEMS];
    const int n = breakdown_items(m, b, names, loads);
    for (int i = 0; i < n; i++)
        add_load(t, point, names[i], loads[i]);
}

/* The long table of --breakdown in CSV and JSON: one stream, one table,
 * a row per point, part and quantity. */
static const char *const long_cols[] = {"point", "part", "quantity", "value"};
static const int long_text[] = {0, 1, 1, 0};

static void long_row(struct table *t, double point, const char *part, const char *q, double v)
{
    const double vals[4] = {point, 0, 0, v};
    const char *tx[4] = {NULL, part, q};
    table_row(t, vals, tx);
}

/* every row of the three tables (xdot, loads, ducts) of one point, long */
static void add_long(struct table *t, double point, const struct jp_model *m,
                     const char *const *xdot_names, const double *xdot,
                     const struct jp_breakdown *b)
{
    const struct jp_layout *L = jp_model_layout(m);
    for (int i = 0; i < jp_model_nx(m); i++)
        long_row(t, point, "xdot", xdot_names[i], xdot[i]);
    static const char *const lq[6] = {"Fx_N", "Fy_N", "Fz_N", "Mx_Nm", "My_Nm", "Mz_Nm"};
    char names[MAX_ITEMS][JP_NAME_LEN + 32];
    const struct jp_load *loads[MAX_ITEMS];
    const int n = breakdown_items(m, b, names, loads);
    for (int i = 0; i < n; i++)
        for (int q = 0; q < 3; q++) {
            long_row(t, point, names[i], lq[q], loads[i]->F[q]);
            long_row(t, point, names[i], lq[3 + q], loads[i]->M[q]);
        }
    char name[JP_NAME_LEN + 32];
    static const char *const dq[7] = {"V1_mps", "thrust_N", "Vr_mps", "V4_mps",
                                      "mass_flow_kgps", "cp_height_x_m", "cp_height_y_m"};
    for (int d = 0; d < b->n_ducts; d++) {
        const struct jp_duct_info *di = &b->duct[d];
        const double v[7] = {di->flow.V1, di->flow.Td, di->flow.Vr, di->flow.V4,
                             di->flow.mdot, di->cp_height[0], di->cp_height[1]};
        snprintf(name, sizeof name, "duct_%s", L->duct[d].name);
        for (int q = 0; q < 7; q++)
            long_row(t, point, name, dq[q], v[q]);
    }
}

static const char *const duct_cols[] = {"point", "duct", "V1_mps", "thrust_N", "Vr_mps",
                                        "V4_mps", "mass_flow_kgps", "cp_height_x_m",
                                        "cp_height_y_m"};
static const int duct_text[] = {0, 1, 0, 0, 0, 0, 0, 0, 0};

static void add_ducts(struct table *t, double point, const struct jp_model *m,
                      const struct jp_breakdown *b)
{
    const struct jp_layout *L = jp_model_layout(m);
    for (int d = 0; d < b->n_ducts; d++) {
        const struct jp_duct_info *di = &b->duct[d];
        const double v[9] = {point, 0, di->flow.V1, di->flow.Td, di->flow.Vr, di->flow.V4,
                             di->flow.mdot, di->cp_height[0], di->cp_height[1]};
        const char *tx[9] = {NULL, L->duct[d].name};
        table_row(t, v, tx);
    }
}

/* --list: the aircraft's states and controls, then its ducts, engines
 * and vanes */
static void list_vars(const struct jp_model *m, FILE *fp)
{
    const struct jp_layout *L = jp_model_layout(m);
    fprintf(fp, "# %d states\n", jp_model_nx(m));
    for (int i = 0; i < jp_model_nx(m); i++)
        fprintf(fp, "state %-10s %s\n", jp_model_state_name(m, i), jp_model_state_unit(m, i));
    fprintf(fp, "# %d controls\n", jp_model_nu(m));
    for (int i = 0; i < jp_model_nu(m); i++) {
        const struct jp_control_def *C = &L->control[i];
        const double k = C->is_angle ? 180.0 / M_PI : 1.0;
        fprintf(fp, "control %-10s %-3s axis %-5s range %g..%g %s\n", C->name,
                jp_model_control_unit(m, i), jp_control_axis_name(C->axis), C->lo * k, C->hi * k,
                C->is_angle ? "deg" : "-");
    }
    fprintf(fp, "# %d ducts\n", L->n_ducts);
    for (int d = 0; d < L->n_ducts; d++) {
        const struct jp_duct_def *D = &L->duct[d];
        fprintf(fp, "duct %-10s engine %s position %g,%g,%g m axis %g,%g,%g spin %g diameter %g m\n",
                D->name, L->engine[D->engine].name, D->position[0], D->position[1],
                D->position[2], D->axis[0], D->axis[1], D->axis[2], D->spin, D->rotor_diameter);
    }
    fprintf(fp, "# %d engines\n", L->n_engines);
    for (int e = 0; e < L->n_engines; e++)
        fprintf(fp, "engine %-10s power_max %g W time_constant %g s\n", L->engine[e].name,
                L->engine[e].power_max, L->engine[e].time_constant);
    fprintf(fp, "# %d vanes\n", L->n_vanes);
    for (int v = 0; v < L->n_vanes; v++) {
        const struct jp_vane_def *V = &L->vane[v];
        fprintf(fp, "vane %-10s duct %s area %g m^2 lift %g,%g,%g\n", V->name,
                L->duct[V->duct].name, V->area, V->lift[0], V->lift[1], V->lift[2]);
    }
}

/* The xdot column names: the jetpack's, or NAME_dot_UNIT of each state
 * of the aircraft. */
static void xdot_names(const struct jp_model *m, char (*buf)[JP_NAME_LEN + 16],
                       const char **names)
{
    static const char *const unit[JP_NRIGID] = {"mps2", "mps2", "mps2", "radps2", "radps2",
        "radps2", "radps", "radps", "radps", "mps", "mps", "mps"};
    for (int i = 0; i < jp_model_nx(m); i++) {
        if (i < JP_NX && jp_model_nx(m) == JP_NX) {
            names[i] = cli_xdot_names[i];
            continue;
        }
        snprintf(buf[i], JP_NAME_LEN + 16, "%s_dot_%s", jp_model_state_name(m, i),
                 i < JP_NRIGID ? unit[i] : "Wps");
        names[i] = buf[i];
    }
}

int main(int argc, char **argv)
{
    struct cli c;
    cli_init(&c, argv[0]);
    double x[JP_MAX_NX] = {0}, u[JP_MAX_NU] = {0};
    const char *state_arg = NULL, *control_arg = NULL;
    int have_state = 0, have_control = 0, hover = 0, breakdown = 0, list = 0;
    double alt = 10.0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (cli_common(&c, argc, argv, &i))
            continue;
        if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
            printf(usage, cli_common_help_text());
            return 0;
        } else if (!strcmp(a, "--state")) {
            state_arg = cli_value(&c, argc, argv, &i);
            have_state = 1;
        } else if (!strcmp(a, "--control")) {
            control_arg = cli_value(&c, argc, argv, &i);
            have_control = 1;
        } else if (!strcmp(a, "--list")) {
            list = 1;
        } else if (!strcmp(a, "--hover")) {
            hover = 1;
            /* the altitude is the next argument unless that is an option: a
             * number (a negative one too, refused below) is the value */
            char *e;
            double v;
            if (i + 1 < argc && (argv[i + 1][0] != '-' || argv[i + 1][1] == '\0'
                                 || (cli_strtod(argv[i + 1], &e, &v) == 0 && !*e))) {
                if (cli_strtod(argv[++i], &e, &alt) != 0 || *e)
                    cli_die(&c, "--hover '%s': expected an altitude in m (a decimal number)",
                            argv[i]);
                cli_check_range(&c, "--hover", argv[i], alt, 0.0, 1e5, "m above the ground");
            }
        } else if (!strcmp(a, "--breakdown")) {
            breakdown = 1;
        } else {
            cli_die(&c, "unknown option '%s' (see --help)", a);
        }
    }
    if (hover && (have_state || have_control))
        cli_die(&c, "--hover sets the state and controls: do not combine it with --state or "
                    "--control");
    if (have_control && !have_state)
        cli_die(&c, "--control needs --state");
    cli_pending(&c, c.output, NULL); /* a stop before it is written names it */
    struct jp_model *m = cli_model(&c);
    const int nx = jp_model_nx(m), nu = jp_model_nu(m), nv = nx + nu;
    if (list) {
        list_vars(m, stdout);
        jp_model_free(m);
        return 0;
    }
    /* the states and controls this aircraft has (their counts are its own) */
    if (state_arg)
        cli_numbers(&c, "--state", state_arg, x, nx);
    if (control_arg)
        cli_numbers(&c, "--control", control_arg, u, nu);
    if (hover && jp_hover_point(m, alt, x, u) != JP_OK) {
        if (nu == JP_NU && nx == JP_NX)
            fprintf(stderr, "%s: warning: this aircraft cannot hover (throttle %.4f needed)\n",
                    c.prog, u[JP_THR]);
        else
            fprintf(stderr, "%s: warning: this aircraft cannot hover (an engine above full "
                            "throttle, or no controls give the throttles with the vanes at "
                            "zero)\n", c.prog);
    }

    char namebuf[JP_MAX_NX][JP_NAME_LEN + 16];
    const char *xn[JP_MAX_NX];
    xdot_names(m, namebuf, xn);
    const char *cols[JP_MAX_NX + 1];
    cols[0] = "point";
    for (int i = 0; i < nx; i++)
        cols[i + 1] = xn[i];
    struct table *tx = table_new(nx + 1, cols, NULL);
    struct table *tb = breakdown ? table_new(8, load_cols, load_text) : NULL;
    struct table *td = breakdown ? table_new(9, duct_cols, duct_text) : NULL;
    /* CSV and JSON hold one table: with --breakdown, the long one */
    struct table *tl = breakdown && c.format != FMT_TABLE ? table_new(4, long_cols, long_text) : NULL;
    struct jp_breakdown b;
    char msg[256];
    double row[JP_MAX_NX + 1];

    if (have_state || hover) {
        const int st = jp_f(m, x, u, row + 1, breakdown ? &b : NULL);
        if (st != JP_OK) {
            jp_f_explain(m, x, u, NULL, msg, sizeof msg);
            cli_die(&c, "cannot evaluate: %s", msg);
        }
        row[0] = 1;
        table_row(tx, row, NULL);
        /* the closed form balances the jetpack and layouts symmetric about
         * the CG; another (a rotor torque, a duct off centre) is left with
         * an acceleration, which is said, not hidden */
        if (hover) {
            int wi = JP_U;
            for (int i = JP_U; i <= JP_R; i++)
                if (fabs(row[1 + i]) > fabs(row[1 + wi]))
                    wi = i;
            if (fabs(row[1 + wi]) > 1e-6)
                fprintf(stderr, "%s: warning: the closed-form hover point does not balance this "
                        "aircraft (%s_dot = %.3g: its layout is not symmetric about the CG); "
                        "jp-trim --speed 0 --climb 0 trims it\n", c.prog,
                        jp_model_state_name(m, wi), row[1 + wi]);
        }
        if (breakdown) {
            add_breakdown(tb, 1, m, &b);
            add_ducts(td, 1, m, &b);
            if (tl)
                add_long(tl, 1, m, xn, row + 1, &b);
        }
    } else {
        if (isatty(STDIN_FILENO))
            cli_die(&c, "give --state, --hover, or points on stdin (see --help)");
        struct df_reader rd;
        char err[512];
        if (df_init(&rd, stdin, "stdin", err, sizeof err) != 0)
            cli_die(&c, "%s", err);
        int got;
        while ((got = df_next(&rd, err, sizeof err)) > 0) {
            const long lineno = rd.lineno;
            char *s = rd.line; /* without its end of line and a byte-order mark */
            while (*s == ' ' || *s == '\t')
                s++;
            if (*s == '\0' || *s == '#')
                continue;
            double v[JP_MAX_NX + JP_MAX_NU];
            int bad = 0;
            const int n = cli_parse_fields(s, v, nv, &bad);
            if (n < 0)
                cli_die(&c, "stdin:%ld: field %d is not a number (expected %d comma-separated "
                            "numbers: %d states, %d controls)", lineno, bad, nv, nx, nu);
            if (n != nv)
                cli_die(&c, "stdin:%ld: expected %d comma-separated numbers (%d states, %d "
                            "controls), got %d", lineno, nv, nx, nu, n);
            const int st = jp_f(m, v, v + nx, row + 1, breakdown ? &b : NULL);
            if (st != JP_OK) {
                jp_f_explain(m, v, v + nx, NULL, msg, sizeof msg);
                cli_die(&c, "stdin:%ld: %s", lineno, msg);
            }
            row[0] = (double)lineno;
            table_row(tx, row, NULL);
            if (breakdown) {
                add_breakdown(tb, (double)lineno, m, &b);
                add_ducts(td, (double)lineno, m, &b);
                if (tl)
                    add_long(tl, (double)lineno, m, xn, row + 1, &b);
            }
        }
        if (got < 0)
            cli_die(&c, "%s", err);
        df_free(&rd);
        if (table_rows(tx) == 0)
            cli_die(&c, "stdin: no points (expected lines of %d comma-separated numbers)", nv);
    }

    struct out o;
    FILE *fp = out_open(&o, &c);
    if (tl) {
        table_print(tl, c.format, fp);
    } else {
        table_print(tx, c.format, fp);
        if (breakdown) {
            fputc('\n', fp);
            table_print(tb, c.format, fp);
            fputc('\n', fp);
            table_print(td, c.format, fp);
        }
    }
    const int rc = out_commit(&o, &c);
    table_free(tx);
    table_free(tb);
    table_free(td);
    table_free(tl);
    jp_model_free(m);
    return rc == 0 ? 0 : 2;
}
