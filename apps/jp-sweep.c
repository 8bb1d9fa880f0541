/* jp-sweep: sweeps one or two aircraft parameters, trims a curve at each
 * design point and summarises it, on all cores. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <sys/stat.h>
#include <unistd.h>

#include "hqcli.h"
#include "plot.h"
#include "trimcli.h"

#define DEG (M_PI / 180.0)

static const char usage[] =
    "Usage: jp-sweep --param NAME=SPEC [--param NAME=SPEC] [OPTIONS]\n"
    "\n"
    "Sweeps one or two aircraft parameters and, at every design point, trims a\n"
    "curve (--pitch or --speed, as jp-trim) and summarises it: the largest\n"
    "trimmed |eta| and at which point, where eta crosses zero (interpolated),\n"
    "the largest pitch-down the curve trims to without a gap within the vane\n"
    "limits (its last point when all of it trims: the limit may lie beyond)\n"
    "and the airspeed there, the control margin, the hover throttle, and with\n"
    "--modes-at the stability at chosen speeds.\n"
    "Design points run in parallel; the output is the same for any thread count.\n"
    "\n"
    "  --param NAME=SPEC   a parameter by its aircraft-file name (SI, angles in deg)\n"
    "                      and its values, A:B:STEP or v1,v2,...; e.g.\n"
    "                      --param duct.position.z=-0.4:0.4:0.02\n"
    "                      --param vane.pitch.area=0.03,0.06,0.09\n"
    "                      the first --param is the outer loop\n"
    "  --modes-at LIST     speeds (m/s) for the stability summary, e.g. 0,10,20:\n"
    "                      largest real part, unstable modes, time to double\n"
    "  --hq rate|attitude  also, at each --modes-at speed, that closed loop's\n"
    "                      handling-quality metrics (jp-lin --hq): least stable\n"
    "                      root, pitch and roll bandwidth, pitch phase delay, heave\n"
    "                      T and tau, and the mid-term columns (the least damped\n"
    "                      oscillatory mode: name, wn, damping, and how many\n"
    "                      modes oscillate)\n"
    "%s"
    "  --threads N         worker threads (default: all cores)\n"
    "  --shard K/N         run only design points K, K+N, K+2N, ... (1 <= K <= N);\n"
    "                      shard 1 alone prints the CSV header, so the shards' CSV\n"
    "                      files give the full result with\n"
    "                      cat shard*.csv | sort -s -t, -k1,1n\n"
    "  -o DIR              write DIR/summary.{csv,json}, DIR/trims.{csv,json}; a\n"
    "                      new DIR appears whole, or not at all on an error or when\n"
    "                      SIGINT, SIGTERM or SIGHUP stops the run (written in\n"
    "                      DIR.tmp.* beside it, then renamed)\n"
    "  --plot              with -o: draw the plots (gnuplot, PNG and SVG) into DIR:\n"
    "                      trim-curves (the pitch control, eta for the jetpack,\n"
    "                      and airspeed against pitch-down, one curve per\n"
    "                      value), summary (figures against the\n"
    "                      parameter), and for two parameters margin-map (the\n"
    "                      control margin with its zero contour); the script is\n"
    "                      kept as DIR/plots.gp.  The plots are written whole or\n"
    "                      not at all: one not written (gnuplot missing or failing,\n"
    "                      a full disk) makes the exit status 2, and a new DIR\n"
    "                      does not appear\n"
    "  --format table|csv|json  the summary on stdout\n"
    "\n"
    "%s"
    "  (default: --pitch 0:30:1)\n"
    "\n"
    "%s"
    "(for jp-sweep, -o names the directory above)\n"
    "\n"
    "The control margin is max_deflection - max |eta| (deg) when every point of\n"
    "the curve trims, and otherwise negative: -max_deflection times the share of\n"
    "the curve that does not, so that it is continuous across the zero contour.\n"
    "For an aircraft of another layout eta is its control commanding pitch and\n"
    "max_deflection that control's upper limit, in its units (the quad's dpitch:\n"
    "a fraction, limit 1; the columns drop _deg).\n"
    "A value that makes the aircraft non-physical is reported for its design\n"
    "point (status invalid) and the sweep goes on.\n"
    "\n"
    "Examples:\n"
    "  jp-sweep --param duct.position.z=-0.4:0.4:0.1\n"
    "  jp-sweep --param duct.position.z=-0.4:0.4:0.02 --param vane.pitch.area=0.03:0.12:0.005 -o map --plot\n";

struct app {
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
static void pitch_words(struct app *a, const struct jp_model *m, int c)
{
    const struct jp_layout *l = jp_model_layout(m);
    const struct jp_control_def *d = &l->control[c];
    snprintf(a->pitch, sizeof a->pitch, "%s", d->name);
    a->pitch_angle = d->is_angle;
    a->pitch_scale = d->is_angle ? DEG : 1.0;
    a->pitch_max = d->hi / a->pitch_scale;
    snprintf(a->pitch_unit, sizeof a->pitch_unit, "%s", d->is_angle ? "deg" : "-");
    int vanes, engines;
    jp_layout_control_drives(l, c, &vanes, &engines);
    a->pitch_vanes = vanes > 0 && engines == 0;
    snprintf(a->pitch_label, sizeof a->pitch_label, "%s %s [%s]",
             a->pitch_vanes ? "Pitch-vane deflection" : "Pitch control", d->name, a->pitch_unit);
}

static char *unit_suffix(const char *name)
{
    const char *u = jp_params_unit(name);
    static const char *const map[][2] = {
        {"m", "m"}, {"m^2", "m2"}, {"kg", "kg"}, {"kg m^2", "kgm2"}, {"W", "W"}, {"s", "s"},
        {"deg", "deg"}, {"rad/s", "radps"}, {"m/s", "mps"}, {"N/m", "Npm"}, {"N s/m", "Nspm"},
        {"kg/m^3", "kgpm3"}, {"m/s^2", "mps2"}, {"s/m", "spm"}, {"1/s", "1ps"}, {"deg/s", "degps"}};
    char buf[160];
    const char *suf = "";
    for (size_t i = 0; u && i < sizeof map / sizeof map[0]; i++)
        if (!strcmp(u, map[i][0]))
            suf = map[i][1];
    snprintf(buf, sizeof buf, "%s%s%s", name, suf[0] ? "_" : "", suf);
    return strdup(buf);
}

/* the design points done, on a terminal's stderr: at each multiple of 16
 * passed (with several threads a count a later one overtook is never
 * reported, so a multiple itself may not be) and at the last */
static void progress(void *ctx, int done, int total)
{
    static int shown;
    (void)ctx;
    if (done == total || done / 16 > shown / 16) {
        fprintf(stderr, "\rjp-sweep: %d/%d design points", done, total);
        shown = done;
    }
    if (done == total)
        fputc('\n', stderr);
}

static void parse(struct app *a, int argc, char **argv)
{
    cli_init(&a->c, argv[0]);
    trimcli_init(&a->t);
    for (int i = 1; i < argc; i++) {
        const char *s = argv[i];
        if (cli_common(&a->c, argc, argv, &i) || trimcli_option(&a->t, &a->c, argc, argv, &i)
            || hqcli_option(&a->hqc, &a->c, argc, argv, &i))
            continue;
        if (!strcmp(s, "-h") || !strcmp(s, "--help")) {
            printf(usage, hqcli_help, trimcli_help, cli_common_help_text_for(
                "  -o, --output DIR       the directory of summary and trim files above (the\n"
                "                         summary still goes to stdout; DIR created, not its\n"
                "                         parents, and written whole: nothing half-written on an\n"
                "                         error or when SIGINT, SIGTERM or SIGHUP stops the run)\n",
                " and --param", ""));
            exit(0);
        } else if (!strcmp(s, "--param")) {
            const char *v = cli_value(&a->c, argc, argv, &i);
            const char *eq = strchr(v, '=');
            if (!eq || eq == v || !eq[1])
                cli_die(&a->c, "--param %s: expected NAME=A:B:STEP or NAME=v1,v2,...", v);
            if (a->n_axes == 2)
                cli_die(&a->c, "at most two --param options");
            a->names[a->n_axes] = strndup(v, (size_t)(eq - v));
            char opt[160]; /* errors name the parameter: "--param duct.position.z" */
            snprintf(opt, sizeof opt, "--param %s", a->names[a->n_axes]);
            a->nvals[a->n_axes] = cli_list(&a->c, opt, eq + 1, &a->vals[a->n_axes]);
            a->n_axes++;
        } else if (!strcmp(s, "--modes-at")) {
            const char *v = cli_value(&a->c, argc, argv, &i);
            a->n_modes_at = cli_list(&a->c, s, v, &a->modes_at);
            for (int k = 0; k < a->n_modes_at; k++) /* speeds, as --speed's */
                cli_check_range(&a->c, s, v, a->modes_at[k], 0.0, 1000.0, "m/s");
        } else if (!strcmp(s, "--hq")) {
            const char *v = cli_value(&a->c, argc, argv, &i);
            a->hq = jp_ctl_mode_parse(v);
            if (a->hq != JP_CTL_RATE && a->hq != JP_CTL_ATTITUDE)
                cli_die(&a->c, "--hq %s: expected rate or attitude (the closed loop whose metrics "
                               "go into the summary)", v);
        } else if (!strcmp(s, "--threads")) {
            double v;
            cli_numbers(&a->c, s, cli_value(&a->c, argc, argv, &i), &v, 1);
            if (v < 1 || v != floor(v) || v > 1024)
                cli_die(&a->c, "--threads %g: expected a whole number from 1 to 1024", v);
            a->threads = (int)v;
        } else if (!strcmp(s, "--shard")) {
            const char *v = cli_value(&a->c, argc, argv, &i);
            /* K and N read whole: digits only (sscanf took " 1/2" and refused
             * "1/2 "), at most 9 of them */
            const size_t lk = strspn(v, "0123456789");
            const size_t ln = v[lk] == '/' ? strspn(v + lk + 1, "0123456789") : 0;
            a->shard_k = a->shard_n = 0;
            if (lk >= 1 && lk <= 9 && ln >= 1 && ln <= 9 && v[lk + 1 + ln] == '\0') {
                a->shard_k = atoi(v);
                a->shard_n = atoi(v + lk + 1);
            }
            if (a->shard_n < 1 || a->shard_k < 1 || a->shard_k > a->shard_n)
                cli_die(&a->c, "--shard '%s': expected K/N with 1 <= K <= N (whole numbers, "
                               "no spaces), e.g. 2/3", v);
        } else if (!strcmp(s, "--plot")) {
            a->plot = 1;
        } else {
            cli_die(&a->c, "unknown option '%s' (see --help)", s);
        }
    }
    if (a->n_axes == 0)
        cli_die(&a->c, "give at least one --param NAME=SPEC (see --help)");
    /* -o names a directory here; stdout stays the summary's */
    a->dir = a->c.output;
    a->c.output = NULL;
    if (a->plot && !a->dir)
        cli_die(&a->c, "--plot needs -o DIR");
    if (a->hq && a->n_modes_at == 0)
        cli_die(&a->c, "--hq needs --modes-at LIST: the speeds of the metrics");
    trimcli_finish(&a->t, &a->c, "0:30:1", "0:28:2");
    hqcli_load(&a->hqc, &a->c, a->hq, "--hq rate|attitude");
}

/* the most summary columns: 12 of the curve, per --modes-at speed 3 and
 * with --hq 10 and a Level per criterion, a source per criterion, reason */
#define SUMMARY_MAXCOLS (13 + JP_SWEEP_MAXMODES * (13 + JP_HQC_MAX) + JP_HQC_MAX)

/* summary columns */
static int summary_columns(const struct app *a, char **names, int *is_text)
{
    int n = 0;
#define COL(s, t) (names[n] = strdup(s), is_text[n++] = (t))
    COL("design", 0);
    for (int k = 0; k < a->n_axes; k++) {
        names[n] = unit_suffix(a->names[k]);
        is_text[n++] = 0;
    }
    COL("status", 1);
    COL("n_trimmed", 0);
    COL("hover_throttle", 0);
    /* the pitch control's columns by its name (eta_... for the jetpack),
     * in deg for an angle */
    char cb[JP_NAME_LEN + 48];
    const char *du = a->pitch_angle ? "_deg" : "";
    snprintf(cb, sizeof cb, "%s_max_abs%s", a->pitch, du);
    COL(cb, 0);
    snprintf(cb, sizeof cb, "%s_max_at_pitch_down_deg", a->pitch);
    COL(cb, 0);
    snprintf(cb, sizeof cb, "%s_zero_cross_pitch_down_deg", a->pitch);
    COL(cb, 0);
    COL("max_trimmable_pitch_down_deg", 0);
    snprintf(cb, sizeof cb, "control_margin%s", du);
    COL(cb, 0);
    COL("airspeed_at_max_trimmable_mps", 0);
    char buf[96];
    for (int k = 0; k < a->n_modes_at; k++) {
        snprintf(buf, sizeof buf, "max_real_%gmps_1ps", a->modes_at[k]);
        COL(buf, 0);
        snprintf(buf, sizeof buf, "unstable_modes_%gmps", a->modes_at[k]);
        COL(buf, 1);
        snprintf(buf, sizeof buf, "t_double_%gmps_s", a->modes_at[k]);
        COL(buf, 0);
        if (a->hq) {
            static const char *const hqc[] = {"cl_max_real_%gmps_1ps", "pitch_bw_%gmps_radps",
                                              "roll_bw_%gmps_radps", "pitch_tau_p_%gmps_s",
                                              "heave_T_%gmps_s", "heave_tau_%gmps_s"};
            for (int q = 0; q < 6; q++) {
                snprintf(buf, sizeof buf, hqc[q], a->modes_at[k]);
                COL(buf, 0);
            }
            /* jp-lin --hq's mid-term columns, named as these */
            static const char *const mtc[] = {"midterm_mode_%gmps", "midterm_wn_%gmps_radps",
                                              "midterm_damping_%gmps", "oscillatory_modes_%gmps"};
            for (int q = 0; q < 4; q++) {
                snprintf(buf, sizeof buf, mtc[q], a->modes_at[k]);
                COL(buf, q == 0);
            }
            for (int q = 0; q < hqcli_n(&a->hqc); q++) {
                snprintf(buf, sizeof buf, "%s_%gmps", a->hqc.level[q], a->modes_at[k]);
                COL(buf, 0);
            }
        }
    }
    for (int q = 0; q < hqcli_n(&a->hqc); q++)
        COL(a->hqc.source[q], 1);
    COL("reason", 1);
#undef COL
    return n;
}

static void summary_row(const struct app *a, const struct jp_sweep_point *p, double *v,
                        const char **tx)
{
    int n = 0;
    v[n++] = p->design;
    for (int k = 0; k < a->n_axes; k++)
        v[n++] = p->value[k];
    tx[n++] = p->valid ? "ok" : "invalid";
    v[n++] = p->n_trimmed;
    v[n++] = p->hover_throttle;
    const double cs = a->pitch_angle ? DEG : 1.0; /* the pitch control in the file's units */
    v[n++] = p->eta_max_abs / cs;
    /* the attitudes of trim-set points as given (exact), when by attitude */
    v[n++] = a->t.have_pitch && p->eta_max_index >= 0 && !isnan(p->eta_max_at)
        ? a->t.values[p->eta_max_index] : p->eta_max_at / DEG;
    v[n++] = p->eta_zero_cross / DEG;
    v[n++] = a->t.have_pitch && p->max_trimmable_index >= 0 && !isnan(p->max_trimmable)
        ? a->t.values[p->max_trimmable_index] : p->max_trimmable / DEG;
    v[n++] = p->margin / cs;
    /* a level trim at a grid airspeed flies it exactly: the value as given
     * (|V0b| differs by a rounding: 27.999999999999996 for 28) */
    v[n++] = a->t.have_speed && !a->t.general && p->max_trimmable_index >= 0
            && !isnan(p->airspeed_at_max)
        ? a->t.values[p->max_trimmable_index] : p->airspeed_at_max;
    for (int k = 0; k < a->n_modes_at; k++) {
        v[n++] = p->max_real[k];
        tx[n++] = p->unstable[k];
        v[n++] = p->t_double[k];
        if (a->hq) {
            const int ok = p->hq_ok[k];
            const struct jp_hq_point *h = &p->hq[k];
            v[n++] = ok ? h->max_real : NAN;
            v[n++] = ok ? h->pitch.w_bw : NAN;
            v[n++] = ok ? h->roll.w_bw : NAN;
            v[n++] = ok ? h->pitch.tau_p : NAN;
            v[n++] = ok && h->heave_ok ? h->heave.T : NAN;
            v[n++] = ok && h->heave_ok ? h->heave.tau : NAN;
            const struct jp_hq_midterm mt = {p->midterm_mode[k], p->midterm_wn[k],
                                             p->midterm_damping[k], p->n_oscillatory[k]};
            tx[n++] = ok ? p->midterm_mode[k] : "";
            v[n++] = ok ? mt.wn : NAN;
            v[n++] = ok ? mt.damping : NAN;
            v[n++] = ok ? mt.n_oscillatory : NAN;
            n += hqcli_levels(&a->hqc, ok ? h : NULL, ok ? &mt : NULL, v + n);
        }
    }
    n += hqcli_sources(&a->hqc, tx + n);
    tx[n++] = p->reason;
}

static void write_table(const struct app *a, struct table *t, const char *file, enum cli_format f)
{
    char path[1200];
    cli_path(&a->c, path, sizeof path, a->dir, "/", file);
    struct out o;
    table_print(t, f, out_open_path(&o, &a->c, path));
    if (out_commit(&o, &a->c))
        exit(2);
}

/* prints a CSV table without its header line (for shards after the first) */
static void csv_no_header(const struct table *t, FILE *fp)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *mem = open_memstream(&buf, &len);
    table_print(t, FMT_CSV, mem);
    fclose(mem);
    const char *nl = strchr(buf, '\n');
    fputs(nl ? nl + 1 : "", fp);
    free(buf);
}

/* A parameter's name in words with its unit: "duct position z [m]". */
static void label_of(const char *name, char *out, size_t n)
{
    const char *unit = jp_params_unit(name);
    size_t k = 0;
    for (const char *p = name; *p && k + 1 < n; p++)
        out[k++] = *p == '.' || *p == '_' ? ' ' : *p;
    out[k] = '\0';
    if (unit && unit[0] && strcmp(unit, "-"))
        snprintf(out + k, n - k, " [%s]", unit);
}

/* summary-curve.dat's column col (2-7) of design point p, as written */
static double summary_value(const struct app *a, const struct jp_sweep_point *p, int col)
{
    switch (col) {
    case 2: return p->eta_max_abs / a->pitch_scale;
    case 3: return p->margin / a->pitch_scale;
    case 4: return p->eta_zero_cross / DEG;
    case 5: return p->max_trimmable / DEG;
    case 6: return p->hover_throttle;
    default: return p->airspeed_at_max;
    }
}

/* A number of the plots' data files, printf's %.10g (a space before all
 * but the first of a line) */
static void dat(FILE *fp, int first, double v)
{
    if (!first)
        fputc(' ', fp);
    cli_g(fp, v, 10);
}

/* Data files for gnuplot beside the CSV: reading the full trims.csv once
 * per curve is slow for big sweeps, so the curves to draw get their own
 * blocks (one gnuplot index each): every design point's trim curve (with
 * its parameter values), and the summary per design point. */
static void write_plot_data(const struct app *a, const struct jp_sweep_point *pts, int n,
                            int n_trim)
{
    char path[1200];
    struct out o;
    cli_path(&a->c, path, sizeof path, a->dir, "/trim-curves.dat", "");
    FILE *fp = out_open_path(&o, &a->c, path);
    const char *du = a->pitch_angle ? "_deg" : ""; /* as the CSV's columns */
    /* the swept parameters' columns named as summary.csv names them */
    char *c1 = unit_suffix(a->names[0]), *c2 = a->n_axes == 2 ? unit_suffix(a->names[1]) : NULL;
    if (!c1 || (a->n_axes == 2 && !c2))
        cli_die(&a->c, "out of memory");
    fprintf(fp, "# pitch_down_deg %s%s airspeed_mps %s%s%s, one block per design point\n",
            a->pitch, du, c1, c2 ? " " : "", c2 ? c2 : "");
    for (int i = 0; i < n; i++) {
        fprintf(fp, "# design %d\n", pts[i].design);
        int any = 0;
        for (int k = 0; k < n_trim; k++) {
            const struct jp_trim_result *r = &pts[i].trims[k].r;
            if (r->status != JP_TRIM_CONVERGED)
                continue;
            dat(fp, 1, -r->x[JP_THETA] / DEG);
            dat(fp, 0, r->value[JP_TV_ETA] / a->pitch_scale);
            dat(fp, 0, pts[i].trims[k].e.airspeed);
            dat(fp, 0, pts[i].value[0]);
            if (a->n_axes == 2)
                dat(fp, 0, pts[i].value[1]);
            fputc('\n', fp);
            any = 1;
        }
        if (!any) /* an empty block would end the index count: a point off the plot */
            fputs("NaN NaN NaN NaN NaN\n", fp);
        fputs("\n\n", fp);
    }
    if (out_commit(&o, &a->c))
        exit(2);
    cli_path(&a->c, path, sizeof path, a->dir, "/summary-curve.dat", "");
    fp = out_open_path(&o, &a->c, path);
    fprintf(fp, "# %s %s_max_abs%s control_margin%s %s_zero_cross_pitch_down_deg "
            "max_trimmable_pitch_down_deg hover_throttle airspeed_at_max_trimmable_mps%s%s%s%s\n",
            c1, a->pitch, du, du, a->pitch, c2 ? " " : "", c2 ? c2 : "",
            c2 ? "; one block per " : "", c2 ? c2 : "");
    /* one block per value of the second parameter (in the order met), its
     * design points in the order of the first */
    for (int j = 0; j < (a->n_axes == 2 ? n : 1); j++) {
        int first = 1;
        for (int q = 0; q < j && a->n_axes == 2; q++)
            first &= pts[q].value[1] != pts[j].value[1];
        if (!first)
            continue;
        for (int i = 0; i < n; i++) {
            const struct jp_sweep_point *p = &pts[i];
            if (a->n_axes == 2 && p->value[1] != pts[j].value[1])
                continue;
            dat(fp, 1, p->value[0]);
            for (int col = 2; col <= 7; col++)
                dat(fp, 0, summary_value(a, p, col));
            if (a->n_axes == 2)
                dat(fp, 0, p->value[1]);
            fputc('\n', fp);
        }
        fputs("\n\n", fp);
    }
    if (out_commit(&o, &a->c))
        exit(2);
    if (a->n_axes == 2) {
        cli_path(&a->c, path, sizeof path, a->dir, "/margin-grid.dat", "");
        fp = out_open_path(&o, &a->c, path);
        fprintf(fp, "# %s %s control_margin%s %s_max_abs%s, blank lines between rows of %s\n", c1, c2,
                du, a->pitch, du, c1);
        for (int i = 0; i < n; i++) {
            if (i > 0 && pts[i].value[0] != pts[i - 1].value[0])
                fputc('\n', fp);
            dat(fp, 1, pts[i].value[0]);
            dat(fp, 0, pts[i].value[1]);
            dat(fp, 0, pts[i].margin / a->pitch_scale);
            dat(fp, 0, summary_value(a, &pts[i], 2));
            fputc('\n', fp);
        }
        if (out_commit(&o, &a->c))
            exit(2);
    }
    free(c1);
    free(c2);
}

/* one curve of a summary panel: its column, on the y2 axis or not, its
 * point style and title (NULL: a line per value of the second parameter,
 * coloured by it) */
struct curve {
    int col, y2;
    const char *style, *title;
};

/* A summary panel of the curves that have a number: a curve with none (a
 * zero crossing no design has; nothing trims) is left out, an axis whose
 * curves are flat gets a range around them, and a panel with no curve says
 * that no design point trims, where gnuplot would stop at "all points
 * undefined". */
static void summary_panel(FILE *gp, const struct app *a, const struct jp_sweep_point *pts, int n,
                          const struct curve *c, int nc, const char *ylabel, const char *y2label,
                          double xlo, double xhi)
{
    double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
    int use[8] = {0}, used = 0;
    for (int k = 0; k < nc; k++)
        for (int i = 0; i < n; i++) {
            const double v = summary_value(a, &pts[i], c[k].col);
            if (isfinite(v)) {
                use[k] = 1;
                lo[c[k].y2] = fmin(lo[c[k].y2], v);
                hi[c[k].y2] = fmax(hi[c[k].y2], v);
            }
        }
    int on_y2 = 0; /* an axis of no curve is not drawn */
    for (int k = 0; k < nc; k++) {
        used += use[k];
        on_y2 |= use[k] && c[k].y2;
    }
    if (!on_y2)
        y2label = NULL;
    fprintf(gp, "  set ylabel %s\n", ylabel);
    if (y2label)
        fprintf(gp, "  set y2label %s\n  set y2tics\n  set ytics nomirror\n", y2label);
    for (int y = 0; y < (y2label ? 2 : 1); y++)
        if (isfinite(lo[y]) && !(hi[y] - lo[y] > 1e-3)) {
            const double d = fmax(0.01, 0.01 * fabs(lo[y]));
            fprintf(gp, "  set %srange [%.10g:%.10g]\n", y ? "y2" : "y", lo[y] - d, hi[y] + d);
        } else if (!isfinite(lo[y])) {
            fprintf(gp, "  set %srange [0:1]\n", y ? "y2" : "y");
        }
    if (!used) {
        fprintf(gp, "  set xrange [%.10g:%.10g]\n"
                    "  set label 2 'no design point trims' at graph 0.5, 0.5 center front\n"
                    "  plot NaN notitle\n  unset label 2\n", xlo, xhi);
    } else {
        /* the end points' markers and a curve at a range's end (the
         * largest trimmable attitude at 30 deg) clear of the borders */
        fputs("  set autoscale xfix\n  set offsets graph 0.02, graph 0.02, graph 0.05, graph 0.05\n", gp);
        const char *sep = "  plot dir.'/summary-curve.dat'";
        for (int k = 0; k < nc; k++) {
            if (!use[k])
                continue;
            if (c[k].title)
                fprintf(gp, "%s using 1:%d%s with linespoints %s title %s", sep, c[k].col,
                        c[k].y2 ? " axes x1y2" : "", c[k].style, c[k].title);
            else
                fprintf(gp, "%s using 1:%d:8 with lines lw 1 lc palette notitle", sep, c[k].col);
            sep = ", \\\n    ''";
        }
        fputc('\n', gp);
    }
    if (y2label)
        fputs("  unset y2tics\n  unset y2label\n  set ytics mirror\n", gp);
    fputs("  set offsets 0, 0, 0, 0\n  set autoscale xy\n  set autoscale y2\n", gp);
}

/* Where the script draws NAME (trim-curves, summary, margin-map): in the
 * kept plots.gp DIR/NAME.png and .svg (dir.'/NAME.'.fmt); in the app's
 * own run (run) the temporaries of DIR/NAME.png and .svg. */
static void gp_output(FILE *gp, const struct app *a, struct plot *run, const char *name)
{
    if (!run) {
        fprintf(gp, "  set output dir.'/%s.'.fmt\n", name);
        return;
    }
    char stem[1200], img[2][1200];
    cli_path(&a->c, stem, sizeof stem, a->dir, "/", name);
    cli_path(&a->c, img[0], sizeof img[0], stem, ".png", "");
    cli_path(&a->c, img[1], sizeof img[1], stem, ".svg", "");
    fputs("  set output (fmt eq 'png' ? ", gp);
    plot_output(run, img[0]);
    fputs(" : ", gp);
    plot_output(run, img[1]);
    fputs(")\n", gp);
}

/* The plots' script into gp: plots.gp (run NULL: dir the one -o names,
 * or set by the user), or the same commands for the app's own run (dir
 * where the files are, the outputs gnuplot writes to their temporaries,
 * kept in run). */
static void plot_script(FILE *gp, struct plot *run, const struct app *a,
                        const struct jp_sweep_point *pts, int n, int n_trim)
{
    char contour[1200];
    const char *acname = jp_model_params(a->model)->name;
    char l1[160], l2[160] = "";
    label_of(a->names[0], l1, sizeof l1);
    if (a->n_axes == 2)
        label_of(a->names[1], l2, sizeof l2);
    double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
    for (int i = 0; i < n; i++) {
        for (int k = 0; k < a->n_axes; k++) {
            lo[k] = fmin(lo[k], pts[i].value[k]);
            hi[k] = fmax(hi[k], pts[i].value[k]);
        }
    }
    for (int k = 0; k < a->n_axes; k++)
        if (!(hi[k] > lo[k])) { /* one value: a range around it */
            const double d = fmax(fabs(lo[k]) * 0.05, 1e-3);
            lo[k] -= d;
            hi[k] += d;
        }
    /* the trims' extent: the ranges of a trim-curve panel with no trim in it */
    double pd_lo = INFINITY, pd_hi = -INFINITY, pc_lo = INFINITY, pc_hi = -INFINITY,
           sp_lo = INFINITY, sp_hi = -INFINITY;
    int most = 0; /* the most trims of one design point: 1 draws points, not lines */
    for (int i = 0; i < n; i++) {
        int got = 0;
        for (int k = 0; k < n_trim; k++) {
            const struct jp_sweep_trim *t = &pts[i].trims[k];
            if (t->r.status != JP_TRIM_CONVERGED)
                continue;
            got++;
            pd_lo = fmin(pd_lo, -t->r.x[JP_THETA] / DEG);
            pd_hi = fmax(pd_hi, -t->r.x[JP_THETA] / DEG);
            pc_lo = fmin(pc_lo, t->r.value[JP_TV_ETA] / a->pitch_scale);
            pc_hi = fmax(pc_hi, t->r.value[JP_TV_ETA] / a->pitch_scale);
            sp_lo = fmin(sp_lo, t->e.airspeed);
            sp_hi = fmax(sp_hi, t->e.airspeed);
        }
        most = got > most ? got : most;
    }
    const int any_trim = most > 0;
    const char *curve = most > 1 ? "with lines lw 1.5 lc palette" : "with points pt 7 ps 1 lc palette";
    /* an axis over which every trim has one value (a hover point, one
     * attitude) gets a range around it; gnuplot would warn */
    char xr[96] = "", pr[96] = "", sr[96] = "";
    if (any_trim && !(pd_hi - pd_lo > 1e-6))
        snprintf(xr, sizeof xr, "  set xrange [%.10g:%.10g]\n", pd_lo - 1.0, pd_hi + 1.0);
    if (any_trim && !(pc_hi - pc_lo > 1e-9 * a->pitch_max))
        snprintf(pr, sizeof pr, "  set yrange [%.10g:%.10g]\n", pc_lo - 0.1 * a->pitch_max,
                 pc_hi + 0.1 * a->pitch_max);
    if (any_trim && !(sp_hi - sp_lo > 1e-6))
        snprintf(sr, sizeof sr, "  set yrange [%.10g:%.10g]\n", sp_lo - 1.0, sp_hi + 1.0);
    char empty[256]; /* what a panel with no trim shows */
    snprintf(empty, sizeof empty,
             "  set xrange [%.10g:%.10g]\n  set yrange [%.10g:%.10g]\n"
             "  set label 2 'no design point trims here' at graph 0.5, 0.5 center front\n",
             any_trim ? pd_lo : 0.0, any_trim && pd_hi > pd_lo ? pd_hi : (any_trim ? pd_lo + 1.0 : 30.0),
             -a->pitch_max, a->pitch_max);
    if (!run) {
        fputs("# jp-sweep plots: gnuplot plots.gp (from this directory or with dir set)\n", gp);
        fputs("if (!exists('dir')) dir = ", gp);
        plot_path(gp, a->dir_name);
    } else {
        fputs("dir = ", gp);
        plot_path(gp, a->dir);
    }
    fputs("\nset termoption noenhanced\nset grid\n", gp);
    /* a sequential colour map that prints in grey: dark to light */
    fputs("set palette defined (0 '#08306b', 0.35 '#2171b5', 0.7 '#6baed6', 1 '#c6dbef')\n", gp);
    fputs("l1 = ", gp);
    plot_string(gp, l1);
    fputs("\nl2 = ", gp);
    plot_string(gp, l2);
    fputs("\nac = ", gp);
    plot_string(gp, acname);
    /* the pitch control: its name, unit, words and upper limit (the margin's reference) */
    fputs("\npn = ", gp);
    plot_string(gp, a->pitch);
    fputs("\npu = ", gp);
    plot_string(gp, a->pitch_unit);
    fputs("\npc = ", gp);
    plot_string(gp, a->pitch_label);
    fputs("\npk = ", gp);
    plot_string(gp, a->pitch_vanes ? "pitch-vane" : "pitch-control");
    fprintf(gp, "\npmax = %.10g\npm = sprintf('%%g%%s', pmax, pu eq '-' ? '' : ' '.pu)", a->pitch_max);
    /* what the trims are: level flight, or a steady climb or turn */
    char kind[96] = "level-flight";
    if (a->t.general && (a->t.climb != 0.0 || a->t.turn_rate != 0.0))
        snprintf(kind, sizeof kind, "steady-flight (climb %g m/s, turn %g deg/s)", a->t.climb,
                 a->t.turn_rate);
    fputs("\nkind = ", gp);
    plot_string(gp, kind);
    fprintf(gp, "\nset cbrange [%.10g:%.10g]\n", lo[a->n_axes == 2 ? 1 : 0],
            hi[a->n_axes == 2 ? 1 : 0]);
    fputs("do for [fmt in 'png svg'] {\n"
          "  if (fmt eq 'png') { set terminal pngcairo size 1300,560 font 'Sans,11' } "
          "else { set terminal svg size 1300,560 font 'Sans,11' }\n"
          "  set termoption noenhanced\n", gp);
    /* trim curves, coloured by the (first) parameter */
    gp_output(gp, a, run, "trim-curves");
    if (a->n_axes == 1) {
        fprintf(gp, "  set cbrange [%.10g:%.10g]\n", lo[0], hi[0]);
        fputs("  set multiplot layout 1,2 margins 0.06,0.91,0.12,0.9 spacing 0.19 title ac.': '.kind.' trim curves, one per '.l1.' (colour)'\n"
              "  set cblabel l1\n  set xlabel 'Pitch-down attitude [deg]'\n"
              "  set ylabel pc\n", gp);
        if (!any_trim)
            fputs(empty, gp);
        fprintf(gp, "%s%s  plot dir.'/trim-curves.dat' using 1:2:4 %s notitle\n", xr, pr, curve);
        fputs("  set ylabel 'Airspeed [m/s]'\n  set autoscale y\n", gp);
        if (!any_trim)
            fputs("  set yrange [0:1]\n", gp);
        fprintf(gp, "%s  plot dir.'/trim-curves.dat' using 1:3:4 %s notitle\n", sr, curve);
        fputs("  unset multiplot\n  unset label 2\n  set autoscale xy\n", gp);
    } else {
        /* small multiples: eta curves against attitude at six values of the second
         * parameter (every design of the first in each panel); the margin map
         * shows every value */
        fprintf(gp, "  set cbrange [%.10g:%.10g]\n", lo[0], hi[0]);
        fputs("  set multiplot layout 2,3 title ac.': '.pk.' trim curves (colour: '.l1.'), one panel per '.l2.' (the margin map shows every value)'\n"
              "  set cblabel l1\n  set xlabel 'Pitch-down attitude [deg]'\n"
              "  set ylabel pn.' ['.pu.']'\n", gp);
        double vals[6];
        for (int q = 0; q < 6; q++) {
            /* the value of the second parameter nearest to an even spread */
            const double want = lo[1] + (hi[1] - lo[1]) * q / 5.0;
            double best = pts[0].value[1];
            for (int i = 0; i < n; i++)
                if (fabs(pts[i].value[1] - want) < fabs(best - want))
                    best = pts[i].value[1];
            vals[q] = best;
        }
        for (int q = 0; q < 6; q++) {
            int some = 0;
            for (int i = 0; i < n && !some; i++)
                for (int k = 0; k < n_trim && pts[i].value[1] == vals[q]; k++)
                    some |= pts[i].trims[k].r.status == JP_TRIM_CONVERGED;
            fputs(some ? "  unset label 2\n  set autoscale xy\n" : empty, gp);
            if (some)
                fprintf(gp, "%s%s", xr, pr);
            fprintf(gp, "  set title sprintf('%%s = %%g', l2, %.10g)\n", vals[q]);
            fprintf(gp, "  plot dir.'/trim-curves.dat' using 1:($5 == %.10g ? $2 : NaN):4 %s notitle\n",
                    vals[q], most > 1 ? "with lines lw 1 lc palette" : curve);
        }
        fputs("  unset title\n  unset multiplot\n  unset label 2\n  set autoscale xy\n", gp);
    }
    /* the summary against the first parameter; every value of the second as a colour */
    gp_output(gp, a, run, "summary");
    /* the keys in each panel's top margin (below the title, clear of the
     * curves), the tick labels level and inside the canvas */
    fputs("  set multiplot layout 1,2 title ac.': design summary against '.l1.(l2 eq '' ? '' : "
          "' (left: colour '.l2.'; right: a map over both)').\"\\n\"\n"
          "  set xlabel l1\n  set key tmargin center horizontal maxrows 2 width 2 font ',10'\n", gp);
    if (a->n_axes == 1) {
        const int y2 = !a->pitch_angle; /* a fraction beside attitudes in deg: two axes */
        const struct curve c1[] = {
            {2, 0, "pt 7 ps 0.6 dt 1", "'largest |'.pn.'|'"},
            {3, 0, "pt 5 ps 0.6 dt 2", "'control margin'"},
            {4, y2, "pt 9 ps 0.6 dt 3", "pn.' zero crossing (pitch-down)'"},
            {5, y2, "pt 13 ps 0.6 dt 4", "'largest trimmable pitch-down'"}};
        summary_panel(gp, a, pts, n, c1, 4, y2 ? "pn.' ['.pu.']'" : "'Angle [deg]'",
                      y2 ? "'Pitch-down attitude [deg]'" : NULL, lo[0], hi[0]);
        const struct curve c2[] = {
            {6, 0, "pt 7 ps 0.6", "'hover throttle'"},
            {7, 1, "pt 5 ps 0.6 dt 2", "'airspeed at the largest trimmable pitch-down'"}};
        summary_panel(gp, a, pts, n, c2, 2, "'Hover throttle [-]'", "'Airspeed [m/s]'", lo[0],
                      hi[0]);
    } else {
        fputs("  set cblabel l2\n", gp);
        fprintf(gp, "  set cbrange [%.10g:%.10g]\n", lo[1], hi[1]);
        const struct curve c1[] = {{3, 0, NULL, NULL}};
        summary_panel(gp, a, pts, n, c1, 1, "'Control margin ['.pu.']'", NULL, lo[0], hi[0]);
        /* the largest |eta| as a map over both parameters (as lines, one
         * per value of the second, they tangled where the curves stop
         * short of the vane limit) */
        int any_eta = 0;
        for (int i = 0; i < n; i++)
            any_eta |= isfinite(summary_value(a, &pts[i], 2));
        fputs("  set ylabel l2\n", gp);
        if (!any_eta) {
            fprintf(gp, "  set xrange [%.10g:%.10g]\n  set yrange [%.10g:%.10g]\n"
                        "  set label 2 'no design point trims' at graph 0.5, 0.5 center front\n"
                        "  plot NaN notitle\n  unset label 2\n  set autoscale xy\n",
                    lo[0], hi[0], lo[1], hi[1]);
        } else {
            fputs("  set view map\n  set pm3d map\n  set cblabel 'Largest |'.pn.'| ['.pu.']'\n"
                  "  set cbrange [0:pmax]\n  unset key\n"
                  "  splot dir.'/margin-grid.dat' using 1:2:4 with pm3d notitle\n"
                  "  unset view\n  unset pm3d\n  set autoscale xy\n", gp);
        }
    }
    fputs("  unset multiplot\n  unset key\n", gp);
    /* the zero-margin line exists where the margin changes sign */
    double mg_lo = INFINITY, mg_hi = -INFINITY;
    for (int i = 0; i < n; i++)
        if (isfinite(pts[i].margin)) {
            mg_lo = fmin(mg_lo, pts[i].margin);
            mg_hi = fmax(mg_hi, pts[i].margin);
        }
    const int boundary = mg_lo < 0.0 && mg_hi >= 0.0;
    /* the zero-margin contour: a table gnuplot writes and reads back */
    int ci = -1;
    if (a->n_axes == 2 && boundary) {
        fputs("  set contour base\n  set cntrparam levels discrete 0\n  unset surface\n"
              "  set table ", gp);
        if (run) {
            cli_path(&a->c, contour, sizeof contour, a->dir, "/margin-contour.dat", "");
            ci = plot_output(run, contour);
        } else {
            fputs("dir.'/margin-contour.dat'", gp);
        }
        fputs("\n  splot dir.'/margin-grid.dat' using 1:2:3 with lines notitle\n"
              "  unset table\n  unset contour\n  set surface\n", gp);
    }
    if (a->n_axes == 2) {
        gp_output(gp, a, run, "margin-map");
        fputs("  set view map\n  set pm3d map\n", gp);
        fputs("  set xlabel l1\n  set ylabel l2\n  set cblabel 'Control margin ['.pu.']'\n", gp);
        fputs("  set title ac.': control margin over '.l1.' and '.l2.\"\\n\"."
              "'('.pm.' less the largest |'.pn.'|; negative: the share of 0-'.pm.' that does not trim)'\n", gp);
        fprintf(gp, "  set cbrange [%.10g:%.10g]\n  set zrange [%.10g:%.10g]\n"
                    "  set palette defined (%.10g '#67001f', %.10g '#f4a582', 0 '#d1e5f0', %.10g '#053061')\n"
                    "  unset key\n", -a->pitch_max, a->pitch_max, -a->pitch_max, a->pitch_max, -a->pitch_max,
                -a->pitch_max / 3000.0, a->pitch_max);
        /* the contour's label beside it: at the middle value of the second
         * parameter, just right of the lowest design with a margin >= 0 */
        double mid = pts[0].value[1], zl = NAN;
        const double want = 0.5 * (lo[1] + hi[1]);
        for (int i = 0; i < n; i++)
            if (fabs(pts[i].value[1] - want) < fabs(mid - want))
                mid = pts[i].value[1];
        for (int i = 0; i < n; i++)
            if (pts[i].value[1] == mid && pts[i].margin >= 0.0 && !(pts[i].value[0] >= zl))
                zl = pts[i].value[0];
        /* a middle row on the map's edge (two values of the second
         * parameter) would put the label on the title: then it goes
         * halfway up, beside the mean of the two edge rows' lowest
         * trimmable designs (the contour runs between them) */
        double ly = mid;
        if (isfinite(zl) && hi[1] > lo[1] && (mid == lo[1] || mid == hi[1])) {
            const double other = mid == lo[1] ? hi[1] : lo[1];
            double zo = NAN;
            for (int i = 0; i < n; i++)
                if (pts[i].value[1] == other && pts[i].margin >= 0.0 && !(pts[i].value[0] >= zo))
                    zo = pts[i].value[0];
            if (isfinite(zo))
                zl = 0.5 * (zl + zo);
            ly = want;
        }
        if (boundary && isfinite(zl))
            fprintf(gp, "  set label 1 'zero margin: the lowest trimmable design' at %.10g, %.10g "
                        "left offset 1,0 front tc rgb 'black'\n", zl + 0.02 * (hi[0] - lo[0]), ly);
        fputs("  splot dir.'/margin-grid.dat' using 1:2:3 with pm3d notitle", gp);
        if (boundary) {
            fputs(", \\\n    ", gp);
            if (run)
                plot_ref(run, ci);
            else
                fputs("dir.'/margin-contour.dat'", gp);
            fputs(" using 1:2:(0) with lines lw 3 lc rgb 'black' notitle\n", gp);
        } else {
            fputc('\n', gp);
        }
        fputs("  unset label 1\n  unset view\n  unset pm3d\n  unset title\n  set autoscale z\n"
              "  set palette defined (0 '#08306b', 0.35 '#2171b5', 0.7 '#6baed6', 1 '#c6dbef')\n", gp);
    }
    fputs("  unset output\n}\n", gp);
}

/* --plot: the data files, plots.gp (kept, for the user to draw again), and
 * the plots drawn by gnuplot, each written whole (plot.h); a plot that is
 * not written is an error: status 2, and a new DIR does not appear. */
static void write_plots(const struct app *a, const struct jp_sweep_point *pts, int n,
                        int n_trim)
{
    write_plot_data(a, pts, n, n_trim);
    char path[1200];
    struct out o;
    cli_path(&a->c, path, sizeof path, a->dir, "/plots.gp", "");
    plot_script(out_open_path(&o, &a->c, path), NULL, a, pts, n, n_trim);
    if (out_commit(&o, &a->c))
        exit(2);
    struct plot P;
    plot_begin(&P, &a->c, "--plot");
    plot_script(P.fp, &P, a, pts, n, n_trim);
    if (plot_run(&P) != 0) {
        if (a->dir != a->dir_name)
            fprintf(stderr, "%s: --plot: the plots are not drawn: -o %s is not made\n", a->c.prog,
                    a->dir_name);
        else
            fprintf(stderr, "%s: --plot: the plots are not drawn; the data files in %s are "
                            "written\n", a->c.prog, a->dir_name);
        exit(2);
    }
}

int main(int argc, char **argv)
{
    struct app a;
    memset(&a, 0, sizeof a);
    parse(&a, argc, argv);
    struct cli *c = &a.c;
    struct jp_model *m = cli_model(c);
    a.model = m;
    char why[256];
    int ctl[4];
    if (!jp_model_axis_controls(m, ctl, why, sizeof why))
        cli_die(c, "cannot sweep this aircraft: %s", why);
    pitch_words(&a, m, ctl[JP_AXIS_PITCH]);
    trimcli_apply(&a.t, c, m);

    struct jp_sweep_spec s;
    memset(&s, 0, sizeof s);
    s.n_axes = a.n_axes;
    for (int k = 0; k < a.n_axes; k++) {
        s.axis[k].name = a.names[k];
        s.axis[k].n = a.nvals[k];
        s.axis[k].values = a.vals[k];
    }
    trimcli_spec(&a.t, m, 0, &s.trim);
    double *tv = malloc(sizeof(double) * (size_t)a.t.n);
    for (int k = 0; k < a.t.n; k++)
        tv[k] = a.t.have_pitch ? -a.t.values[k] * DEG : a.t.values[k];
    s.n_trim = a.t.n;
    s.trim_values = tv;
    s.n_modes_at = a.n_modes_at;
    s.modes_at = a.modes_at;
    s.threads = a.threads;
    s.cold = a.t.cold;
    s.summary_only = a.dir == NULL; /* trims.csv and the plots need the trims */
    s.hq_mode = a.hq;
    s.shard_k = a.shard_k;
    s.shard_n = a.shard_n;
    if (isatty(STDERR_FILENO))
        s.progress = progress;
    char err[1024];
    if (jp_sweep_check(m, &s, err, sizeof err) != JP_OK)
        cli_die(c, "%s", err);
    /* a DIR this run creates is written whole: the files go to a staging
     * directory beside it, put in place at the end (cli_stage_dir); made
     * before the sweep, so that a DIR that cannot be fails at once */
    a.dir_name = a.dir;
    const char *stage = a.dir ? cli_stage_dir(c, a.dir) : NULL;
    if (stage)
        a.dir = stage;

    struct jp_sweep_point *pts;
    int n;
    if (jp_sweep_run(m, &s, &pts, &n, err, sizeof err) != JP_OK)
        cli_die(c, "%s", err);

    char *snames[SUMMARY_MAXCOLS];
    int stext[SUMMARY_MAXCOLS];
    const int nsc = summary_columns(&a, snames, stext);
    struct table *ts = table_new(nsc, (const char *const *)snames, stext);
    double v[SUMMARY_MAXCOLS];
    const char *tx[SUMMARY_MAXCOLS];
    int invalid = 0, lateral = 0, warned = 0;
    long warned_trims = 0;
    for (int i = 0; i < n; i++) {
        memset(tx, 0, sizeof tx);
        summary_row(&a, &pts[i], v, tx);
        table_row(ts, v, tx);
        invalid += !pts[i].valid;
        /* the reason of a valid design: a lateral residual (sweep.c's
         * words), trims with a warning (n_warned), or both */
        lateral += pts[i].valid && strstr(pts[i].reason, "leave a lateral residual") != NULL;
        warned += pts[i].valid && pts[i].n_warned > 0;
        warned_trims += pts[i].valid ? pts[i].n_warned : 0;
    }
    /* per-trim rows */
    struct table *tt = NULL;
    if (a.dir) {
        const char *tnames[32];
        int ttext[32];
        tnames[0] = "design";
        ttext[0] = 0;
        for (int k = 0; k < a.n_axes; k++) {
            tnames[1 + k] = snames[1 + k];
            ttext[1 + k] = 0;
        }
        const int off = 1 + a.n_axes;
        const int ntc = trimcli_columns(m, a.t.general, tnames + off, ttext + off);
        tt = table_new(off + ntc, tnames, ttext);
        for (int i = 0; i < n; i++)
            for (int k = 0; k < s.n_trim; k++) {
                double rv[32];
                const char *rt[32] = {0};
                rv[0] = pts[i].design;
                for (int q = 0; q < a.n_axes; q++)
                    rv[1 + q] = pts[i].value[q];
                trimcli_row_values(m, a.t.general, a.t.values[k], a.t.have_pitch,
                                   a.t.have_speed && !a.t.general, &pts[i].trims[k].r,
                                   &pts[i].trims[k].e, rv + off, rt + off);
                table_row(tt, rv, rt);
            }
        const int header = s.shard_n <= 1 || s.shard_k == 1;
        if (header) {
            write_table(&a, ts, "summary.csv", FMT_CSV);
            write_table(&a, tt, "trims.csv", FMT_CSV);
        } else {
            char path[1200];
            struct out o;
            cli_path(c, path, sizeof path, a.dir, "/summary.csv", "");
            csv_no_header(ts, out_open_path(&o, c, path));
            if (out_commit(&o, c))
                exit(2);
            cli_path(c, path, sizeof path, a.dir, "/trims.csv", "");
            csv_no_header(tt, out_open_path(&o, c, path));
            if (out_commit(&o, c))
                exit(2);
        }
        write_table(&a, ts, "summary.json", FMT_JSON);
        write_table(&a, tt, "trims.json", FMT_JSON);
        if (a.plot)
            write_plots(&a, pts, n, s.n_trim);
        if (cli_stage_commit(c) != 0) /* also a DIR that was there: its end */
            exit(2);
    }
    if (c->format == FMT_CSV && s.shard_n > 1 && s.shard_k > 1)
        csv_no_header(ts, stdout);
    else
        table_print(ts, c->format, stdout);
    if (invalid)
        fprintf(stderr, "%s: %d of %d design points are not physical aircraft (status invalid)\n",
                c->prog, invalid, n);
    if (lateral)
        fprintf(stderr, "%s: warning: at %d of %d design points level trims leave a lateral "
                        "residual (the aircraft is not laterally symmetric; see the reason "
                        "column): sweep its 6-DOF trims with --climb 0\n", c->prog, lateral, n);
    if (warned)
        fprintf(stderr, "%s: warning: at %d of %d design points trims are outside the model's "
                        "validity (%ld trims in all): axial descent in the vortex-ring range "
                        "-2 <= V1/v_h < 0, where momentum theory is not valid (the reason "
                        "column; with -o DIR, trims.csv's warning column)\n",
                c->prog, warned, n, warned_trims);
    table_free(ts);
    table_free(tt);
    for (int k = 0; k < nsc; k++)
        free(snames[k]);
    jp_sweep_free(pts, n);
    free(tv);
    for (int k = 0; k < a.n_axes; k++) {
        free(a.names[k]);
        free(a.vals[k]);
    }
    free(a.modes_at);
    hqcli_free(&a.hqc);
    free(a.t.values);
    jp_model_free(m);
    return 0;
}
