/* jp-lin: trims across the speed envelope (or attitudes, or one general
 * operating point), linearises, and prints the modes and the stability and
 * control derivatives; -o DIR writes A, B, C, D per point. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "trimcli.h"

#define DEG (M_PI / 180.0)

static const char usage[] =
    "Usage: jp-lin [OPTIONS]\n"
    "\n"
    "Trims the jetpack at each operating point, linearises it by central finite\n"
    "differences (A = df/dx, B = df/du, 4-point stencil, error estimate per entry)\n"
    "and prints for each point the modes of the 9-state rigid body (u v w p q r phi\n"
    "theta Pe) and, across the points, the stability and control derivatives.\n"
    "Mode names follow each mode from point to point by eigenvector matching\n"
    "through intermediate points (--track-step); 'class' is what the rules call it\n"
    "at that point.\n"
    "\n"
    "%s"
    "  (default: --speed 0:28:2)\n"
    "\n"
    "Linearisation:\n"
    "  --model rigid|long|lat  the reduced model for the modes (default rigid: 9\n"
    "                      states; long: u w q theta Pe; lat: v p r phi)\n"
    "  --stencil 2|4       finite-difference stencil (default 4)\n"
    "  --outputs LIST      outputs for C and D, comma-separated: state names or\n"
    "                      airspeed, altitude, climb_rate, thrust, nz\n"
    "  --duct-local-velocity  use the airspeed at each duct (omega x l), which adds\n"
    "                      the rate damping the paper's CG formulation lacks\n"
    "  --track-step S      largest step between tracking points (m/s or deg,\n"
    "                      default 0.1; 0 = only the given points)\n"
    "  --closed-loop rate|attitude  linearise the aircraft with its controller\n"
    "                      ([controller] gains, trim feed-forward): the modes of\n"
    "                      the closed loop; B is then over the commands (roll,\n"
    "                      pitch, yaw rate, climb rate) and the control\n"
    "                      derivatives are left out\n"
    "  --print modes|derivatives|both  what goes to stdout (default both)\n"
    "  -o DIR              also write, per point, A, B, C, D as CSV (NAME_A.csv, ...),\n"
    "                      a JSON file (NAME.json: airspeed_mps, pitch_down_deg,\n"
    "                      states, inputs, A, B, C, D, errors, the trim, the modes)\n"
    "                      and an Octave/MATLAB file (NAME.m); plus modes.csv,\n"
    "                      derivatives.csv and their JSON\n"
    "\n"
    "%s"
    "\n"
    "Units: eigenvalues in 1/s (rad/s), frequencies rad/s, times s; derivatives\n"
    "as their unit column says (L, N are the primed ones when Ixz != 0).\n"
    "\n"
    "Examples:\n"
    "  jp-lin                               modes and derivatives, 0..28 m/s\n"
    "  jp-lin --speed 10 -o lin10           one point, matrices to lin10/\n"
    "  jp-lin --duct-local-velocity --print derivatives --format csv\n";

struct app {
    struct cli c;
    struct trimcli t;
    enum jp_reduced which;
    enum jp_stencil stencil;
    const char *outputs[JP_LIN_MAXY];
    char outbuf[512];
    int ny;
    int local_velocity;
    double track_step;
    int print_modes, print_derivs;
    int closed; /* 0 or the controller mode */
    const char *dir;
};

static void parse(struct app *a, int argc, char **argv)
{
    cli_init(&a->c, argv[0]);
    trimcli_init(&a->t);
    a->which = JP_RED_RIGID9;
    a->stencil = JP_STENCIL_4;
    a->track_step = 0.1;
    a->print_modes = a->print_derivs = 1;
    for (int i = 1; i < argc; i++) {
        const char *s = argv[i];
        if (!strcmp(s, "-o") || !strcmp(s, "--output")) {
            a->dir = cli_value(&a->c, argc, argv, &i);
            continue;
        }
        if (cli_common(&a->c, argc, argv, &i) || trimcli_option(&a->t, &a->c, argc, argv, &i))
            continue;
        if (!strcmp(s, "-h") || !strcmp(s, "--help")) {
            printf(usage, trimcli_help, cli_common_help);
            exit(0);
        } else if (!strcmp(s, "--model")) {
            const char *v = cli_value(&a->c, argc, argv, &i);
            if (!strcmp(v, "rigid"))
                a->which = JP_RED_RIGID9;
            else if (!strcmp(v, "long"))
                a->which = JP_RED_LONG;
            else if (!strcmp(v, "lat"))
                a->which = JP_RED_LAT;
            else
                cli_die(&a->c, "--model %s: expected rigid, long or lat", v);
        } else if (!strcmp(s, "--stencil")) {
            const char *v = cli_value(&a->c, argc, argv, &i);
            if (!strcmp(v, "2"))
                a->stencil = JP_STENCIL_2;
            else if (!strcmp(v, "4"))
                a->stencil = JP_STENCIL_4;
            else
                cli_die(&a->c, "--stencil %s: expected 2 or 4", v);
        } else if (!strcmp(s, "--outputs")) {
            const char *v = cli_value(&a->c, argc, argv, &i);
            snprintf(a->outbuf, sizeof a->outbuf, "%s", v);
            char *save = NULL;
            for (char *tok = strtok_r(a->outbuf, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
                if (!jp_output_valid(tok))
                    cli_die(&a->c, "--outputs: unknown output '%s' (expected a state name: u v w p "
                                   "q r phi theta psi xg yg zg Pe, or airspeed, altitude, "
                                   "climb_rate, thrust, nz)", tok);
                if (a->ny >= JP_LIN_MAXY)
                    cli_die(&a->c, "--outputs: at most %d outputs", JP_LIN_MAXY);
                a->outputs[a->ny++] = tok;
            }
        } else if (!strcmp(s, "--duct-local-velocity")) {
            a->local_velocity = 1;
        } else if (!strcmp(s, "--track-step")) {
            cli_numbers(&a->c, s, cli_value(&a->c, argc, argv, &i), &a->track_step, 1);
            if (a->track_step < 0)
                cli_die(&a->c, "--track-step %g: expected a step >= 0", a->track_step);
        } else if (!strcmp(s, "--closed-loop")) {
            const char *v = cli_value(&a->c, argc, argv, &i);
            a->closed = jp_ctl_mode_parse(v);
            if (a->closed != JP_CTL_RATE && a->closed != JP_CTL_ATTITUDE)
                cli_die(&a->c, "--closed-loop %s: expected rate or attitude", v);
        } else if (!strcmp(s, "--print")) {
            const char *v = cli_value(&a->c, argc, argv, &i);
            a->print_modes = !strcmp(v, "modes") || !strcmp(v, "both");
            a->print_derivs = !strcmp(v, "derivatives") || !strcmp(v, "both");
            if (!a->print_modes && !a->print_derivs)
                cli_die(&a->c, "--print %s: expected modes, derivatives or both", v);
        } else {
            cli_die(&a->c, "unknown option '%s' (see --help)", s);
        }
    }
    if (a->c.output && a->dir == NULL)
        a->dir = a->c.output;
    a->c.output = NULL;
    trimcli_finish(&a->t, &a->c, NULL, "0:28:2");
}

static const char *const mode_cols[] = {
    "airspeed_mps", "pitch_down_deg", "mode", "class", "re_1ps", "im_radps", "damping",
    "wn_radps", "wd_radps", "period_s", "tau_s", "t_half_s", "t_double_s", "dominant"};
static const int mode_text[] = {0, 0, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1};

static double airspeed_of(const struct jp_model *m, const struct jp_trim_result *r)
{
    struct jp_trim_extras e;
    jp_trim_extras(m, r, &e);
    return e.airspeed;
}

static void mode_rows(struct table *t, const struct jp_model *m, const struct jp_envelope_point *P)
{
    const double V = airspeed_of(m, &P->trim), pd = -P->trim.x[JP_THETA] / DEG;
    for (int k = 0; k < P->modes.n_modes; k++) {
        const struct jp_mode *md = &P->modes.mode[k];
        char dom[96] = "";
        size_t used = 0;
        for (int q = 0; q < md->n_dominant && used < sizeof dom; q++)
            used += (size_t)snprintf(dom + used, sizeof dom - used, "%s%s(%.2f)", q ? " " : "",
                                     jp_state_name(P->modes.state[md->dominant[q]]),
                                     md->participation[md->dominant[q]]);
        const double v[14] = {V, pd, 0, 0, md->re, md->im, md->d.damping, md->d.wn, md->d.wd,
                              md->d.period, md->d.tau, md->d.t_half, md->d.t_double, 0};
        const char *tx[14] = {NULL, NULL, md->name, md->rule, NULL, NULL, NULL, NULL,
                              NULL, NULL, NULL, NULL, NULL, dom};
        table_row(t, v, tx);
    }
}

static void point_label(const struct app *a, const struct jp_envelope_point *P, char *out, size_t n)
{
    if (a->t.have_pitch)
        snprintf(out, n, "pitch%.2f", -P->value / DEG);
    else
        snprintf(out, n, "V%.2f", P->value);
}

static void write_matrix_csv(const struct app *a, const char *path, int rows, int cols,
                             const char *const *rnames, const char *const *runits,
                             const char *const *cnames, const char *const *cunits,
                             const double (*M)[JP_LIN_MAXN])
{
    struct out o;
    FILE *fp = out_open_path(&o, &a->c, path);
    fputs("row", fp);
    for (int j = 0; j < cols; j++)
        fprintf(fp, ",%s [%s]", cnames[j], cunits[j]);
    fputc('\n', fp);
    for (int i = 0; i < rows; i++) {
        fprintf(fp, "%s [%s]", rnames[i], runits[i]);
        for (int j = 0; j < cols; j++)
            fprintf(fp, ",%.17g", M[i][j] + 0.0);
        fputc('\n', fp);
    }
    if (out_commit(&o, &a->c))
        exit(2);
}

static void json_names(FILE *fp, const char *key, const char *const *names, int n)
{
    fprintf(fp, "  \"%s\": [", key);
    for (int i = 0; i < n; i++)
        fprintf(fp, "%s\"%s\"", i ? ", " : "", names[i]);
    fputs("],\n", fp);
}

static void json_matrix(FILE *fp, const char *key, int rows, int cols,
                        const double (*M)[JP_LIN_MAXN], int last)
{
    fprintf(fp, "  \"%s\": [", key);
    for (int i = 0; i < rows; i++) {
        fputs(i ? ",\n    [" : "\n    [", fp);
        for (int j = 0; j < cols; j++) {
            if (isfinite(M[i][j]))
                fprintf(fp, "%s%.17g", j ? ", " : "", M[i][j] + 0.0);
            else
                fprintf(fp, "%snull", j ? ", " : "");
        }
        fputc(']', fp);
    }
    fprintf(fp, "]%s\n", last ? "" : ",");
}

static void m_matrix(FILE *fp, const char *name, int rows, int cols, const double (*M)[JP_LIN_MAXN])
{
    fprintf(fp, "%s = [\n", name);
    for (int i = 0; i < rows; i++) {
        for (int j = 0; j < cols; j++)
            fprintf(fp, " %.17g", M[i][j] + 0.0);
        fputs(i + 1 < rows ? ";\n" : "\n", fp);
    }
    fputs("];\n", fp);
}

static void write_point(const struct app *a, const struct jp_model *m,
                        const struct jp_envelope_point *P)
{
    const char *sn[JP_NX], *su[JP_NX], *un[JP_NU], *uu[JP_NU], *yu[JP_LIN_MAXY];
    char rn[JP_NX][24];
    const char *rnames[JP_NX], *runits[JP_NX];
    static const char *const rowunit[JP_NX] = {"m/s^2", "m/s^2", "m/s^2", "rad/s^2", "rad/s^2",
                                               "rad/s^2", "rad/s", "rad/s", "rad/s", "m/s", "m/s",
                                               "m/s", "W/s"};
    for (int i = 0; i < JP_NX; i++) {
        sn[i] = jp_state_name(i);
        su[i] = jp_state_unit(i);
        snprintf(rn[i], sizeof rn[i], "%s_dot", sn[i]);
        rnames[i] = rn[i];
        runits[i] = rowunit[i];
    }
    static const char *const cmd_names[4] = {"cmd_roll", "cmd_pitch", "cmd_yaw_rate",
                                             "cmd_climb_rate"};
    static const char *const cmd_units_att[4] = {"rad", "rad", "rad/s", "m/s"};
    static const char *const cmd_units_rate[4] = {"rad/s", "rad/s", "rad/s", "m/s"};
    for (int i = 0; i < JP_NU; i++) {
        un[i] = a->closed ? cmd_names[i] : jp_control_name(i);
        uu[i] = a->closed ? (a->closed == JP_CTL_ATTITUDE ? cmd_units_att[i] : cmd_units_rate[i])
                          : jp_control_unit(i);
    }
    for (int k = 0; k < a->ny; k++)
        yu[k] = jp_output_unit(a->outputs[k]);
    char label[64], path[1400];
    point_label(a, P, label, sizeof label);
    const struct jp_linear *L = &P->lin;
#define PATH(suffix) (snprintf(path, sizeof path, "%s/%s%s", a->dir, label, suffix), path)
    write_matrix_csv(a, PATH("_A.csv"), JP_NX, JP_NX, rnames, runits, sn, su, L->A);
    write_matrix_csv(a, PATH("_B.csv"), JP_NX, JP_NU, rnames, runits, un, uu, L->B);
    if (a->ny) {
        write_matrix_csv(a, PATH("_C.csv"), a->ny, JP_NX, a->outputs, yu, sn, su, L->C);
        write_matrix_csv(a, PATH("_D.csv"), a->ny, JP_NU, a->outputs, yu, un, uu, L->D);
    }
    /* JSON */
    struct out o;
    FILE *fp = out_open_path(&o, &a->c, PATH(".json"));
    fprintf(fp, "{\n  \"aircraft\": \"%s\",\n", jp_model_params(m)->name);
    fprintf(fp, "  \"airspeed_mps\": %.17g,\n  \"pitch_down_deg\": %.17g,\n",
            airspeed_of(m, &P->trim), -P->trim.x[JP_THETA] / DEG + 0.0);
    json_names(fp, "states", sn, JP_NX);
    json_names(fp, "state_units", su, JP_NX);
    json_names(fp, "inputs", un, JP_NU);
    json_names(fp, "input_units", uu, JP_NU);
    json_names(fp, "outputs", a->outputs, a->ny);
    json_names(fp, "output_units", yu, a->ny);
    fputs("  \"trim\": {\"status\": \"", fp);
    fputs(jp_trim_status_string(P->trim.status), fp);
    fprintf(fp, "\", \"residual\": %.17g, \"x\": [", P->trim.residual);
    for (int i = 0; i < JP_NX; i++)
        fprintf(fp, "%s%.17g", i ? ", " : "", P->trim.x[i] + 0.0);
    fputs("], \"u\": [", fp);
    for (int i = 0; i < JP_NU; i++)
        fprintf(fp, "%s%.17g", i ? ", " : "", P->trim.u[i] + 0.0);
    fputs("]},\n", fp);
    fprintf(fp, "  \"stencil\": %d,\n  \"steps_x\": [", (int)a->stencil);
    for (int i = 0; i < JP_NX; i++)
        fprintf(fp, "%s%.17g", i ? ", " : "", L->hx[i]);
    fputs("],\n  \"steps_u\": [", fp);
    for (int i = 0; i < JP_NU; i++)
        fprintf(fp, "%s%.17g", i ? ", " : "", L->hu[i]);
    fputs("],\n", fp);
    fputs("  \"modes\": [", fp);
    for (int k = 0; k < P->modes.n_modes; k++) {
        const struct jp_mode *md = &P->modes.mode[k];
        fprintf(fp, "%s\n    {\"name\": \"%s\", \"class\": \"%s\", \"re\": %.17g, \"im\": %.17g, "
                    "\"damping\": %.17g, \"wn_radps\": %.17g, \"participation\": {",
                k ? "," : "", md->name, md->rule, md->re, md->im, md->d.damping, md->d.wn);
        for (int q = 0; q < P->modes.n; q++)
            fprintf(fp, "%s\"%s\": %.6g", q ? ", " : "", jp_state_name(P->modes.state[q]),
                    md->participation[q]);
        fputs("}}", fp);
    }
    fputs("],\n", fp);
    json_matrix(fp, "A", JP_NX, JP_NX, L->A, 0);
    json_matrix(fp, "B", JP_NX, JP_NU, L->B, 0);
    json_matrix(fp, "errA", JP_NX, JP_NX, L->errA, 0);
    json_matrix(fp, "errB", JP_NX, JP_NU, L->errB, 0);
    json_matrix(fp, "C", a->ny, JP_NX, L->C, 0);
    json_matrix(fp, "D", a->ny, JP_NU, L->D, 1);
    fputs("}\n", fp);
    if (out_commit(&o, &a->c))
        exit(2);
    /* Octave / MATLAB */
    fp = out_open_path(&o, &a->c, PATH(".m"));
    fprintf(fp, "%% jp-lin: %s linearised at airspeed %.6g m/s, pitch-down %.6g deg\n",
            jp_model_params(m)->name, airspeed_of(m, &P->trim), -P->trim.x[JP_THETA] / DEG);
    fputs("% xdot = A x + B u, y = C x + D u; SI units, radians\n", fp);
    fputs("states = {", fp);
    for (int i = 0; i < JP_NX; i++)
        fprintf(fp, "%s'%s'", i ? ", " : "", sn[i]);
    fputs("};\ninputs = {", fp);
    for (int i = 0; i < JP_NU; i++)
        fprintf(fp, "%s'%s'", i ? ", " : "", un[i]);
    fputs("};\noutputs = {", fp);
    for (int i = 0; i < a->ny; i++)
        fprintf(fp, "%s'%s'", i ? ", " : "", a->outputs[i]);
    fputs("};\n", fp);
    m_matrix(fp, "A", JP_NX, JP_NX, L->A);
    m_matrix(fp, "B", JP_NX, JP_NU, L->B);
    if (a->ny) {
        m_matrix(fp, "C", a->ny, JP_NX, L->C);
        m_matrix(fp, "D", a->ny, JP_NU, L->D);
    } else {
        fputs("C = zeros(0, 13);\nD = zeros(0, 4);\n", fp);
    }
    fputs("x0 = [", fp);
    for (int i = 0; i < JP_NX; i++)
        fprintf(fp, " %.17g", P->trim.x[i] + 0.0);
    fputs("]';\nu0 = [", fp);
    for (int i = 0; i < JP_NU; i++)
        fprintf(fp, " %.17g", P->trim.u[i] + 0.0);
    fputs("]';\n", fp);
    if (out_commit(&o, &a->c))
        exit(2);
#undef PATH
}

int main(int argc, char **argv)
{
    struct app a;
    memset(&a, 0, sizeof a);
    parse(&a, argc, argv);
    struct cli *c = &a.c;
    struct jp_model *m = cli_model(c);
    trimcli_apply(&a.t, c, m);
    char err[512];
    if (a.local_velocity && jp_param_set(m, "duct.local_velocity", 1.0, err, sizeof err))
        cli_die(c, "%s", err);

    struct jp_opspec base;
    trimcli_spec(&a.t, m, 0, &base);
    const int n = a.t.n;
    double *values = malloc(sizeof(double) * (size_t)n);
    for (int k = 0; k < n; k++)
        values[k] = a.t.have_pitch ? -a.t.values[k] * DEG : a.t.values[k];
    struct jp_envelope_point *P = calloc((size_t)n, sizeof *P);
    const double step = a.t.have_pitch ? a.track_step * DEG : a.track_step;
    const int nok = jp_envelope_closed(m, &base, values, n, step, a.which, a.closed, P);

    if (a.dir)
        cli_mkdir(c, a.dir);
    for (int k = 0; k < n; k++) {
        if (!P[k].ok) {
            fprintf(stderr, "%s: %s %g: no linearisation: %s\n", c->prog,
                    a.t.have_pitch ? "pitch-down" : "speed", a.t.values[k], P[k].trim.reason);
            continue;
        }
        if (!P[k].lin.trimmed)
            fprintf(stderr, "%s: warning: %s %g is not trimmed: largest residual %.3g in %s_dot\n",
                    c->prog, a.t.have_pitch ? "pitch-down" : "speed", a.t.values[k],
                    P[k].lin.max_residual, jp_state_name(P[k].lin.max_residual_state));
        if (a.dir)
            write_point(&a, m, &P[k]);
    }

    /* the modal table */
    struct table *tm = table_new(14, mode_cols, mode_text);
    for (int k = 0; k < n; k++)
        if (P[k].ok)
            mode_rows(tm, m, &P[k]);
    /* the derivative table: rows derivatives, columns points */
    int nd;
    const struct jp_derivative *D = jp_derivatives(&nd);
    const char **dcols = calloc((size_t)(n + 2), sizeof(char *));
    int *dtext = calloc((size_t)(n + 2), sizeof(int));
    char (*lab)[32] = calloc((size_t)n, sizeof *lab);
    dcols[0] = "derivative";
    dcols[1] = "unit";
    dtext[0] = dtext[1] = 1;
    int nc = 2;
    int *col_of = calloc((size_t)n, sizeof(int));
    for (int k = 0; k < n; k++) {
        if (!P[k].ok)
            continue;
        if (a.t.have_pitch)
            snprintf(lab[k], sizeof lab[k], "pitch_down_%gdeg", a.t.values[k]);
        else
            snprintf(lab[k], sizeof lab[k], "V_%gmps", a.t.values[k]);
        col_of[k] = nc;
        dcols[nc++] = lab[k];
    }
    struct table *td = table_new(nc, dcols, dtext);
    double *row = calloc((size_t)nc, sizeof(double));
    for (int d = 0; d < nd; d++) {
        const char *tx[2] = {D[d].name, D[d].unit};
        const char **txa = calloc((size_t)nc, sizeof(char *));
        txa[0] = tx[0];
        txa[1] = tx[1];
        if (a.closed && D[d].is_control) {
            free(txa);
            continue; /* B is over the commands in a closed loop */
        }
        for (int k = 0; k < n; k++)
            if (P[k].ok)
                row[col_of[k]] = jp_derivative_value(&P[k].lin, &D[d]);
        table_row(td, row, txa);
        free(txa);
    }

    if (a.dir) {
        char path[1400];
        struct out o;
        struct cli cc = *c;
        static const char *const ext[2] = {"csv", "json"};
        for (int f = 0; f < 2; f++) {
            snprintf(path, sizeof path, "%s/modes.%s", a.dir, ext[f]);
            table_print(tm, f ? FMT_JSON : FMT_CSV, out_open_path(&o, &cc, path));
            if (out_commit(&o, &cc))
                return 2;
            snprintf(path, sizeof path, "%s/derivatives.%s", a.dir, ext[f]);
            table_print(td, f ? FMT_JSON : FMT_CSV, out_open_path(&o, &cc, path));
            if (out_commit(&o, &cc))
                return 2;
        }
    }

    FILE *fp = stdout;
    if (c->format == FMT_TABLE) {
        if (a.print_modes) {
            for (int k = 0; k < n; k++) {
                if (!P[k].ok)
                    continue;
                double l2l, l2t;
                jp_coupling(&P[k].lin, &l2l, &l2t);
                fprintf(fp, "== %s%s%s: airspeed %.4g m/s, pitch-down %.4g deg, throttle %.4f "
                            "(longitudinal-lateral coupling: lat->long %.3g, long->lat %.3g)\n",
                        jp_model_params(m)->name, a.closed ? ", closed loop, controller " : "",
                        a.closed ? jp_ctl_mode_name(a.closed) : "", airspeed_of(m, &P[k].trim),
                        -P[k].trim.x[JP_THETA] / DEG, P[k].trim.u[JP_THR], l2l, l2t);
                struct table *one = table_new(14, mode_cols, mode_text);
                mode_rows(one, m, &P[k]);
                table_print(one, FMT_TABLE, fp);
                table_free(one);
                fputc('\n', fp);
            }
        }
        if (a.print_derivs) {
            fputs("== stability and control derivatives (per unit mass or inertia)\n", fp);
            table_print(td, FMT_TABLE, fp);
        }
    } else if (c->format == FMT_CSV) {
        if (a.print_modes)
            table_print(tm, FMT_CSV, fp);
        if (a.print_modes && a.print_derivs)
            fputc('\n', fp);
        if (a.print_derivs)
            table_print(td, FMT_CSV, fp);
    } else {
        fputs("{", fp);
        if (a.print_modes) {
            fputs("\"modes\":\n", fp);
            table_print(tm, FMT_JSON, fp);
        }
        if (a.print_derivs) {
            fputs(a.print_modes ? ",\"derivatives\":\n" : "\"derivatives\":\n", fp);
            table_print(td, FMT_JSON, fp);
        }
        fputs("}\n", fp);
    }
    fflush(fp);
    const int failed = n - nok;
    table_free(tm);
    table_free(td);
    free(row);
    free(col_of);
    free(lab);
    free(dtext);
    free(dcols);
    free(P);
    free(values);
    free(a.t.values);
    jp_model_free(m);
    if (failed)
        fprintf(stderr, "%s: %d of %d points could not be linearised\n", c->prog, failed, n);
    return failed && !a.t.keep_going ? 1 : 0;
}
