/* The files jp-lin writes per operating point: A, B, C, D as CSV with
 * names and units, a JSON object and an Octave/MATLAB .m file. */
#include "linfiles.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "ctlopt.h"
#include "outfile.h"
#include "tables.h"

#define DEG (M_PI / 180.0)
#define CM(x) ((const double(*)[JP_LIN_MAXN])(x))
/* a mode-shape part below this fraction of the largest has no phase (rounding) */
#define JP_SHAPE_PHASE_MIN 1e-12

double linfiles_airspeed(const struct jp_model *m, const struct jp_trim_result *r)
{
    struct jp_trim_extras e;
    jp_trim_extras(m, r, &e);
    return e.airspeed;
}

/* The point's airspeed and pitch-down for its files: the grid value as
 * given where the point is one (linfiles.h), else the trim's */
static double point_airspeed(const struct linfiles *a, const struct jp_model *m,
                             const struct jp_envelope_point *P)
{
    return a->by_airspeed ? a->given : linfiles_airspeed(m, &P->trim);
}

static double point_pitch_down(const struct linfiles *a, const struct jp_envelope_point *P)
{
    return a->by_pitch ? a->given : -P->trim.x[JP_THETA] / DEG + 0.0;
}

/* The point's name for its files: V (airspeed, m/s) or pitch (pitch-down,
 * deg) and the specified value in its shortest exact form, '.' written
 * 'p' and '-' written 'm' ("V10", "V0p001", "pitchm5", "V1em05"): unique
 * for every point of a run and a valid MATLAB/Octave identifier, so
 * NAME.m runs as a script. */
static void point_label(const struct linfiles *a, const struct jp_envelope_point *P, char *out, size_t n);

void linfiles_label(const struct linfiles *a, const struct jp_envelope_point *P, char *out, size_t n)
{
    point_label(a, P, out, n);
}

static void point_label(const struct linfiles *a, const struct jp_envelope_point *P, char *out, size_t n)
{
    const double v = a->by_pitch ? -P->value / DEG : P->value;
    /* the value as the user gave it: pitch-down degrees come back from
     * radians, so take the shortest form that reads back as the value */
    char num[40];
    for (int prec = 15; prec <= 17; prec++) {
        snprintf(num, sizeof num, "%.*g", prec, v + 0.0);
        const double back = strtod(num, NULL);
        if (back == v || (a->by_pitch && fabs(back - v) <= 1e-12 * fmax(1.0, fabs(v))))
            break;
    }
    size_t k = (size_t)snprintf(out, n, "%s", a->by_pitch ? "pitch" : "V");
    for (const char *p = num; *p && k + 1 < n; p++) {
        if (*p == '+')
            continue;
        out[k++] = *p == '.' ? 'p' : (*p == '-' ? 'm' : *p);
    }
    out[k] = '\0';
}

static const char *point_path(const struct linfiles *a, char *path, size_t n, const char *label,
                              const char *suffix);

const char *linfiles_path(const struct linfiles *a, char *path, size_t n, const char *label,
                          const char *suffix)
{
    return point_path(a, path, n, label, suffix);
}

/* DIR/label+suffix into path (n bytes): cli_path's, an error where it
 * does not fit */
static const char *point_path(const struct linfiles *a, char *path, size_t n, const char *label,
                              const char *suffix)
{
    char name[128];
    cli_join(name, sizeof name, label, suffix, "");
    return cli_path(a->c, path, n, a->dir, "/", name);
}

/* "name [unit]" */
static void name_unit(struct lbuf *w, const char *name, const char *unit)
{
    lb_str(w, name);
    lb_str(w, " [");
    lb_str(w, unit);
    lb_put(w, "]", 1);
}

static void write_matrix_csv(const struct linfiles *a, const char *path, int rows, int cols,
                             const char *const *rnames, const char *const *runits,
                             const char *const *cnames, const char *const *cunits,
                             const double (*M)[JP_LIN_MAXN])
{
    struct out o;
    struct lbuf wb, *w = &wb;
    lb_init(w, out_open_path(&o, a->c, path));
    lb_str(w, "row");
    for (int j = 0; j < cols; j++) {
        lb_put(w, ",", 1);
        name_unit(w, cnames[j], cunits[j]);
    }
    lb_put(w, "\n", 1);
    for (int i = 0; i < rows; i++) {
        name_unit(w, rnames[i], runits[i]);
        for (int j = 0; j < cols; j++) {
            lb_put(w, ",", 1);
            lb_csv_number(w, M[i][j] + 0.0);
        }
        lb_put(w, "\n", 1);
    }
    lb_flush(w);
    if (out_commit(&o, a->c))
        exit(2);
}

/* an object member's start: '  "key": [' */
static void json_member(struct lbuf *w, const char *key)
{
    lb_str(w, "  \"");
    lb_str(w, key);
    lb_str(w, "\": [");
}

static void json_names(struct lbuf *w, const char *key, const char *const *names, int n)
{
    json_member(w, key);
    for (int i = 0; i < n; i++) {
        lb_str(w, i ? ", " : "");
        lb_json_string(w, names[i]);
    }
    lb_str(w, "],\n");
}

static void json_matrix(struct lbuf *w, const char *key, int rows, int cols,
                        const double (*M)[JP_LIN_MAXN], int last)
{
    json_member(w, key);
    for (int i = 0; i < rows; i++) {
        lb_str(w, i ? ",\n    [" : "\n    [");
        for (int j = 0; j < cols; j++) {
            if (isfinite(M[i][j])) {
                if (j)
                    lb_str(w, ", ");
                lb_number17(w, M[i][j]);
            } else {
                lb_str(w, j ? ", null" : "null");
            }
        }
        lb_put(w, "]", 1);
    }
    lb_str(w, last ? "]\n" : "],\n");
}

/* a JSON array of n numbers as %.17g (of v + 0.0 with plus_zero) */
static void json_g17(struct lbuf *w, const double *v, int n, int plus_zero)
{
    lb_put(w, "[", 1);
    for (int i = 0; i < n; i++) {
        lb_str(w, i ? ", " : "");
        lb_g(w, plus_zero ? v[i] + 0.0 : v[i], 17);
    }
    lb_put(w, "]", 1);
}

static void json_kinds(struct lbuf *w, const char *key, int rows, int cols,
                       const unsigned char (*K)[JP_LIN_MAXN])
{
    json_member(w, key);
    for (int i = 0; i < rows; i++) {
        lb_str(w, i ? ",\n    [" : "\n    [");
        for (int j = 0; j < cols; j++) {
            lb_str(w, j ? ", \"" : "\"");
            lb_str(w, jp_fd_kind_name(K[i][j]));
            lb_put(w, "\"", 1);
        }
        lb_put(w, "]", 1);
    }
    lb_str(w, "],\n");
}

static void m_matrix(struct lbuf *w, const char *name, int rows, int cols, const double (*M)[JP_LIN_MAXN])
{
    lb_str(w, name);
    lb_str(w, " = [\n");
    for (int i = 0; i < rows; i++) {
        for (int j = 0; j < cols; j++) {
            lb_put(w, " ", 1);
            lb_number17(w, M[i][j]);
        }
        lb_str(w, i + 1 < rows ? ";\n" : "\n");
    }
    lb_str(w, "];\n");
}

/* A matrix with its rows and columns scaled: M[i][j] * cs[j] / rs[i]. */
static void scaled(int rows, int cols, const double (*M)[JP_LIN_MAXN], const double *rs,
                   const double *cs, double (*out)[JP_LIN_MAXN])
{
    for (int i = 0; i < rows; i++)
        for (int j = 0; j < cols; j++)
            out[i][j] = M[i][j] * cs[j] / rs[i];
}

/* The index sets of the reduced models of a point's linearisation (0-based
 * into its states and inputs), with a closed loop's actuator states. */
struct sets {
    int nx[3], x[3][JP_LIN_MAXN], nu[3], u[3][JP_MAX_NU];
};

static void index_sets(const struct linfiles *a, const struct jp_model *m,
                       const struct jp_linear *L, struct sets *S)
{
    static const enum jp_reduced which[3] = {JP_RED_RIGID9, JP_RED_LONG, JP_RED_LAT};
    const int nxm = jp_model_nx(m);
    for (int k = 0; k < 3; k++) {
        int ui[JP_MAX_NU], nu;
        S->nx[k] = jp_reduced_indices(L, which[k], S->x[k], ui, &nu);
        for (int j = nxm; j < L->nx; j++) {
            const int vane = JP_XI + j - nxm; /* xi, eta, zeta actuators of a closed loop */
            const int zi = j - jp_sim_nstates(m); /* then a controller file's integrals */
            const int lon = zi >= 0 ? ctlopt_integral_longitudinal(a->fb, zi) : vane == JP_ETA;
            if (k == 0 || (k == 1 && lon) || (k == 2 && !lon))
                S->x[k][S->nx[k]++] = j;
        }
        if (a->closed) {
            /* commands: roll, pitch, yaw rate, climb rate */
            static const int cl[3][4] = {{0, 1, 2, 3}, {1, 3, -1, -1}, {0, 2, -1, -1}};
            S->nu[k] = k == 0 ? 4 : 2;
            for (int q = 0; q < S->nu[k]; q++)
                S->u[k][q] = cl[k][q];
        } else {
            S->nu[k] = nu;
            memcpy(S->u[k], ui, sizeof(int) * (size_t)nu);
        }
    }
}

static void m_names(struct lbuf *w, const char *var, const char *const *names,
                    const char *const *units, int n)
{
    lb_str(w, var);
    lb_str(w, " = {");
    for (int i = 0; i < n; i++) {
        lb_str(w, i ? ", '" : "'");
        lb_octave_text(w, names[i], 1); /* names from the file: safe as text */
        if (units) {
            lb_str(w, " [");
            lb_octave_text(w, units[i], 1);
            lb_put(w, "]", 1);
        }
        lb_put(w, "'", 1);
    }
    lb_str(w, "};\n");
}

static void m_vector(struct lbuf *w, const char *var, const int *v, int n, int one_based)
{
    lb_str(w, var);
    lb_str(w, " = [");
    for (int i = 0; i < n; i++) {
        lb_str(w, i ? " " : "");
        lb_g(w, v[i] + one_based, 17);
    }
    lb_str(w, "];\n");
}

static void json_ints(struct lbuf *w, const int *v, int n) /* n <= JP_LIN_MAXN */
{
    double d[JP_LIN_MAXN];
    for (int i = 0; i < n; i++)
        d[i] = v[i];
    json_g17(w, d, n, 0);
}

void linfiles_write_point(const struct linfiles *a, const struct jp_model *m,
                          const struct jp_envelope_point *P)
{
    const struct jp_linear *L = &P->lin;
    const int nx = L->nx; /* the model's (13 for the jetpack), or 16 with the vane actuators
                           * of a closed loop */
    const int nu = L->nu;
    const int nxm = jp_model_nx(m);
    const char *sn[JP_LIN_MAXN], *su[JP_LIN_MAXN], *un[JP_MAX_NU], *uu[JP_MAX_NU],
        *yu[JP_LIN_MAXY];
    char rn[JP_LIN_MAXN][JP_NAME_LEN + 12], runit[JP_LIN_MAXN][24], sb[JP_LIN_MAXN][JP_NAME_LEN + 8];
    const char *rnames[JP_LIN_MAXN], *runits[JP_LIN_MAXN];
    /* the scale of each state (SI per file unit): engine powers in kW with --scale */
    double xs[JP_LIN_MAXN], us[JP_MAX_NU], ys[JP_LIN_MAXY];
    for (int i = 0; i < nx; i++) {
        const int engine = i >= JP_PE && i < nxm;
        const char *unit;
        sn[i] = jp_sim_state_label_fb(m, a->fb, i, sb[i], sizeof sb[i], &unit);
        xs[i] = a->scale && engine ? 1000.0 : 1.0;
        su[i] = a->scale && engine ? "kW" : unit;
        cli_join(rn[i], sizeof rn[i], sn[i], "_dot", "");
        /* the rate of the state's unit */
        static const char *const rowunit[JP_NRIGID] = {
            "m/s^2", "m/s^2", "m/s^2", "rad/s^2", "rad/s^2", "rad/s^2", "rad/s", "rad/s",
            "rad/s", "m/s", "m/s", "m/s"};
        if (i < JP_NRIGID || engine)
            cli_join(runit[i], sizeof runit[i], i < JP_NRIGID ? rowunit[i] : a->scale ? "kW/s" : "W/s",
                     "", "");
        else /* an actuator: its control's unit per second */
            cli_join(runit[i], sizeof runit[i], strcmp(unit, "-") ? unit : "1", "/s", "");
        rnames[i] = rn[i];
        runits[i] = runit[i];
    }
    static const char *const cmd_names[4] = {"cmd_roll", "cmd_pitch", "cmd_yaw_rate",
                                             "cmd_climb_rate"};
    static const char *const cmd_units_att[4] = {"rad", "rad", "rad/s", "m/s"};
    static const char *const cmd_units_rate[4] = {"rad/s", "rad/s", "rad/s", "m/s"};
    for (int i = 0; i < nu; i++) {
        un[i] = a->closed ? cmd_names[i] : jp_model_control_name(m, i);
        uu[i] = a->closed ? ((a->fb ? jp_statefb_command_mode(a->fb) : a->closed) == JP_CTL_ATTITUDE
                                 ? cmd_units_att[i] : cmd_units_rate[i])
                          : jp_model_control_unit(m, i);
        us[i] = 1.0;
    }
    for (int k = 0; k < a->ny; k++) {
        const int pe = !strcmp(a->outputs[k], "Pe"); /* the jetpack's engine */
        yu[k] = a->scale && pe ? "kW" : jp_output_unit(a->outputs[k]);
        ys[k] = a->scale && pe ? 1000.0 : 1.0;
    }
    static double A[JP_LIN_MAXN][JP_LIN_MAXN], B[JP_LIN_MAXN][JP_LIN_MAXN],
        C[JP_LIN_MAXY][JP_LIN_MAXN], D[JP_LIN_MAXY][JP_LIN_MAXN], eA[JP_LIN_MAXN][JP_LIN_MAXN],
        eB[JP_LIN_MAXN][JP_LIN_MAXN], eC[JP_LIN_MAXY][JP_LIN_MAXN], eD[JP_LIN_MAXY][JP_LIN_MAXN];
    scaled(nx, nx, L->A, xs, xs, A);
    scaled(nx, nu, L->B, xs, us, B);
    scaled(nx, nx, L->errA, xs, xs, eA);
    scaled(nx, nu, L->errB, xs, us, eB);
    scaled(a->ny, nx, L->C, ys, xs, C);
    scaled(a->ny, nu, L->D, ys, us, D);
    scaled(a->ny, nx, L->errC, ys, xs, eC);
    scaled(a->ny, nu, L->errD, ys, us, eD);
    double x0[JP_LIN_MAXN];
    for (int i = 0; i < nx; i++)
        x0[i] = L->x0[i] / xs[i];
    struct sets S;
    index_sets(a, m, L, &S);
    static const char *const set_names[3] = {"rigid", "long", "lat"};

    char label[64], path[1400];
    point_label(a, P, label, sizeof label);
#define PATH(suffix) point_path(a, path, sizeof path, label, suffix)
    write_matrix_csv(a, PATH("_A.csv"), nx, nx, rnames, runits, sn, su, CM(A));
    write_matrix_csv(a, PATH("_B.csv"), nx, nu, rnames, runits, un, uu, CM(B));
    if (a->ny) {
        write_matrix_csv(a, PATH("_C.csv"), a->ny, nx, a->outputs, yu, sn, su, CM(C));
        write_matrix_csv(a, PATH("_D.csv"), a->ny, nu, a->outputs, yu, un, uu, CM(D));
    }
    /* JSON */
    struct out o;
    struct lbuf wb, *w = &wb;
    lb_init(w, out_open_path(&o, a->c, PATH(".json")));
    lb_str(w, "{\n  \"aircraft\": ");
    lb_json_string(w, jp_model_params(m)->name);
    lb_str(w, ",\n");
    /* a grid value as given: its shortest exact form (0.1, not the 17
     * digits' 0.10000000000000001); the trim's own with 17 digits */
    lb_str(w, "  \"airspeed_mps\": ");
    if (a->by_airspeed)
        lb_csv_number(w, a->given + 0.0);
    else
        lb_g(w, linfiles_airspeed(m, &P->trim), 17);
    lb_str(w, ",\n  \"pitch_down_deg\": ");
    if (a->by_pitch)
        lb_csv_number(w, a->given + 0.0);
    else
        lb_g(w, -P->trim.x[JP_THETA] / DEG + 0.0, 17);
    lb_str(w, ",\n");
    json_names(w, "states", sn, nx);
    json_names(w, "state_units", su, nx);
    json_names(w, "inputs", un, nu);
    json_names(w, "input_units", uu, nu);
    json_names(w, "outputs", a->outputs, a->ny);
    json_names(w, "output_units", yu, a->ny);
    lb_str(w, "  \"scale_x\": ");
    json_g17(w, xs, nx, 0);
    lb_str(w, ",\n  \"index\": {");
    for (int k = 0; k < 3; k++) {
        lb_printf(w, "%s\"%s\": {\"states\": ", k ? ", " : "", set_names[k]);
        json_ints(w, S.x[k], S.nx[k]);
        lb_str(w, ", \"inputs\": ");
        json_ints(w, S.u[k], S.nu[k]);
        lb_put(w, "}", 1);
    }
    lb_str(w, "},\n");
    const char *ms[JP_LIN_MAXN];
    for (int q = 0; q < P->modes.n; q++)
        ms[q] = P->modes.label[q];
    json_names(w, "modal_states", ms, P->modes.n);
    lb_str(w, "  \"trim\": {\"status\": \"");
    lb_str(w, jp_trim_status_string(P->trim.status));
    lb_str(w, "\", \"warning\": ");
    lb_json_string(w, P->trim.warning);
    lb_str(w, ", \"residual\": ");
    lb_g(w, isfinite(P->trim.residual) ? P->trim.residual : 0.0, 17);
    lb_str(w, ", \"x\": ");
    json_g17(w, x0, nx, 1);
    lb_str(w, ", \"u\": ");
    json_g17(w, L->u0, nu, 1);
    lb_str(w, "},\n");
    lb_printf(w, "  \"stencil\": %d,\n  \"steps_x\": ", L->stencil);
    json_g17(w, L->hx, nx, 0);
    lb_str(w, ",\n  \"steps_u\": ");
    json_g17(w, L->hu, nu, 0);
    lb_str(w, ",\n");
    lb_str(w, "  \"modes\": [");
    for (int k = 0; k < P->modes.n_modes; k++) {
        const struct jp_mode *md = &P->modes.mode[k];
        lb_str(w, k ? ",\n    {\"name\": " : "\n    {\"name\": ");
        lb_json_string(w, md->name);
        lb_str(w, ", \"kind\": \"");
        lb_str(w, jp_mode_kind(md->re, md->im));
        lb_str(w, "\", \"track\": ");
        lb_g(w, md->id, 17);
        lb_str(w, ", \"re\": ");
        lb_g(w, md->re, 17);
        lb_str(w, ", \"im\": ");
        lb_g(w, md->im, 17);
        lb_str(w, ", \"err_1ps\": ");
        lb_g(w, md->err, 17);
        lb_str(w, ", \"damping\": ");
        lb_g(w, md->d.damping, 17);
        lb_str(w, ", \"wn_radps\": ");
        lb_g(w, md->d.wn, 17);
        lb_str(w, ", \"participation\": {");
        for (int q = 0; q < P->modes.n; q++) {
            lb_json_key(w, q, ms[q]);
            lb_g(w, md->participation[q], 6);
        }
        /* the mode shape: the right eigenvector in the states'
         * characteristic sizes, unit norm, phase from its largest part.
         * A part at the rounding of the largest (exactly zero where the
         * blocks decouple) has no phase: null, not the angle of the sign
         * of a zero or of rounding noise. */
        int big = 0;
        for (int q = 1; q < P->modes.n; q++)
            if (hypot(md->vre[q], md->vim[q]) > hypot(md->vre[big], md->vim[big]))
                big = q;
        const double ph0 = atan2(md->vim[big], md->vre[big]);
        const double mag0 = hypot(md->vre[big], md->vim[big]);
        lb_str(w, "}, \"shape\": {");
        for (int q = 0; q < P->modes.n; q++) {
            const double mag = hypot(md->vre[q], md->vim[q]);
            lb_json_key(w, q, ms[q]);
            lb_str(w, "{\"magnitude\": ");
            lb_g(w, mag, 6);
            lb_str(w, ", \"phase_deg\": ");
            if (mag > JP_SHAPE_PHASE_MIN * mag0) {
                double ph = (atan2(md->vim[q], md->vre[q]) - ph0) / DEG;
                while (ph > 180.0)
                    ph -= 360.0;
                while (ph <= -180.0)
                    ph += 360.0;
                lb_g(w, ph, 6);
            } else {
                lb_str(w, "null");
            }
            lb_put(w, "}", 1);
        }
        lb_str(w, "}}");
    }
    lb_str(w, "],\n");
    json_matrix(w, "A", nx, nx, CM(A), 0);
    json_matrix(w, "B", nx, nu, CM(B), 0);
    json_matrix(w, "errA", nx, nx, CM(eA), 0);
    json_matrix(w, "errB", nx, nu, CM(eB), 0);
    json_matrix(w, "errC", a->ny, nx, CM(eC), 0);
    json_matrix(w, "errD", a->ny, nu, CM(eD), 0);
    json_kinds(w, "kindA", nx, nx, L->kindA);
    json_kinds(w, "kindB", nx, nu, L->kindB);
    json_kinds(w, "kindC", a->ny, nx, L->kindC);
    json_kinds(w, "kindD", a->ny, nu, L->kindD);
    json_matrix(w, "C", a->ny, nx, CM(C), 0);
    json_matrix(w, "D", a->ny, nu, CM(D), 1);
    lb_str(w, "}\n");
    lb_flush(w);
    if (out_commit(&o, a->c))
        exit(2);

    /* Octave / MATLAB: one run line to a system (MATLAB syntax only) */
    lb_init(w, out_open_path(&o, a->c, PATH(".m")));
    lb_str(w, "% jp-lin: ");
    lb_octave_text(w, jp_model_params(m)->name, 0); /* no control byte ends the comment */
    lb_printf(w, "%s linearised at airspeed %.6g m/s, pitch-down %.6g deg\n",
              a->closed ? " (closed loop)" : "", point_airspeed(a, m, P),
              point_pitch_down(a, P));
    lb_str(w, "% d/dt dx = A dx + B du, dy = C dx + D du: dx, du, dy are perturbations from the\n"
          "% trim xtrim, utrim.  SI units and radians");
    lb_str(w, a->scale ? ", Pe in kW (scale_x: SI per unit of each state).\n" : ".\n");
    lb_str(w, "% With the control package loaded (Octave: pkg load control), sys is the\n"
          "% state-space system; sys_rigid, sys_long, sys_lat the reduced models\n"
          "% (indices rigid, long, lat; their outputs are their states).\n");
    m_names(w, "states", sn, su, nx);
    m_names(w, "inputs", un, uu, nu);
    if (a->ny)
        m_names(w, "outputs", a->outputs, yu, a->ny);
    else
        lb_str(w, "outputs = states;\n");
    m_matrix(w, "A", nx, nx, CM(A));
    m_matrix(w, "B", nx, nu, CM(B));
    if (a->ny) {
        m_matrix(w, "C", a->ny, nx, CM(C));
        m_matrix(w, "D", a->ny, nu, CM(D));
    } else {
        lb_printf(w, "C = eye(%d);\nD = zeros(%d, %d);\n", nx, nx, nu);
    }
    lb_str(w, "scale_x = [");
    for (int i = 0; i < nx; i++) {
        lb_str(w, i ? " " : "");
        lb_g(w, xs[i], 17);
    }
    lb_str(w, "]';\n");
    for (int k = 0; k < 3; k++) {
        char var[32];
        m_vector(w, set_names[k], S.x[k], S.nx[k], 1);
        snprintf(var, sizeof var, "%s_inputs", set_names[k]);
        m_vector(w, var, S.u[k], S.nu[k], 1);
    }
    lb_str(w, "xtrim = [");
    for (int i = 0; i < nx; i++) {
        lb_put(w, " ", 1);
        lb_g(w, x0[i] + 0.0, 17);
    }
    lb_str(w, "]';\nutrim = [");
    for (int i = 0; i < nu; i++) {
        lb_put(w, " ", 1);
        lb_g(w, L->u0[i] + 0.0, 17);
    }
    lb_str(w, "]';\n");
    lb_str(w, "if exist('ss')\n"
          "  sys = ss(A, B, C, D, 'StateName', states, 'InputName', inputs, 'OutputName', outputs);\n");
    for (int k = 0; k < 3; k++)
        lb_printf(w, "  sys_%s = ss(A(%s, %s), B(%s, %s_inputs), eye(numel(%s)), "
                    "zeros(numel(%s), numel(%s_inputs)), 'StateName', states(%s), 'InputName', "
                    "inputs(%s_inputs), 'OutputName', states(%s));\n",
                set_names[k], set_names[k], set_names[k], set_names[k], set_names[k],
                set_names[k], set_names[k], set_names[k], set_names[k], set_names[k],
                set_names[k]);
    lb_str(w, "end\n");
    lb_flush(w);
    if (out_commit(&o, a->c))
        exit(2);
#undef PATH
}

/* The derivative table's note on the controls that drive engines only:
 * they act through the engine lag, so their force derivatives are zero
 * by construction (the jetpack's throttle; the quad's four controls). */
void linfiles_engine_only_note(const struct jp_model *m, FILE *fp)
{
    const struct jp_layout *L = jp_model_layout(m);
    char names[256] = "";
    size_t used = 0;
    int count = 0, thr = 0;
    for (int c = 0; c < L->n_controls; c++) {
        int vanes, engines;
        jp_layout_control_drives(L, c, &vanes, &engines);
        if (engines == 0 || vanes > 0)
            continue;
        count++;
        thr = !strcmp(L->control[c].name, "thr");
        if (used < sizeof names)
            used += (size_t)cli_join(names + used, sizeof names - used, count > 1 ? ", " : "",
                                     L->control[c].name, "");
    }
    if (count == 1 && thr && L->n_engines == 1)
        fputs("the throttle acts only through the engine\n"
              "   lag (its force derivatives are zero by construction: see X_Pe, Z_Pe, M_Pe and "
              "B's Pe_dot/thr).\n", fp);
    else if (count > 0)
        fprintf(fp, "the controls that drive engines only\n"
                    "   (%s) act through the engine lag (their force derivatives are zero by\n"
                    "   construction: see the %s rows and B's engine-power rows).\n", names,
                L->n_engines == 1 ? "X_Pe, Z_Pe, M_Pe" : "X_Pe_NAME, Z_Pe_NAME, M_Pe_NAME");
    else
        fputs("no control drives engines only.\n", fp);
}

void linfiles_progress(void *ctx, const struct jp_envelope_point *P, int done, int total)
{
    struct linfiles_progress *lp = ctx;
    lp->failed += !P[done - 1].ok;
    if (done % 16 == 0 || done == total)
        fprintf(stderr, "\rjp-lin: %d/%d points, %d failed", done, total, lp->failed);
    if (done == total)
        fputc('\n', stderr);
}
