/* jp-sweep: sweeps one or two aircraft parameters, trims a curve at each
 * design point and summarises it, on all cores. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "hqcli.h"
#include "plot.h"
#include "trimcli.h"
#include "cli.h"
#include "args.h"
#include "tables.h"
#include "outfile.h"
#include "sweepfiles.h"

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
    "                      (its style: sweep-maps.gp; restyled by a copy in $JETPACK_PLOT_PATH)\n"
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

static void parse(struct sweep_app *a, int argc, char **argv)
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
    if (a->plot) { /* the figures' style there before any work */
        char style[8400];
        plot_style_find(&a->c, "--plot", "sweep-maps.gp", style, sizeof style);
    }
    if (a->hq && a->n_modes_at == 0)
        cli_die(&a->c, "--hq needs --modes-at LIST: the speeds of the metrics");
    trimcli_finish(&a->t, &a->c, "0:30:1", "0:28:2");
    hqcli_load(&a->hqc, &a->c, a->hq, "--hq rate|attitude");
}

/* the outputs a sweep streams to */
struct run {
    struct sweep_app *a;
    const struct jp_sweep_spec *s;
    char *snames[SUMMARY_MAXCOLS];
    int stext[SUMMARY_MAXCOLS];
    int nsc, off;
    struct table *ts, *tt;     /* the columns of the summary and the trims */
    struct tstream *out;       /* stdout */
    struct tstream *fs[4];     /* DIR/summary.csv, summary.json, trims.csv, trims.json */
    struct out o[4];
    char path[4][1200];
    struct sweep_plot P;
    int n, invalid, lateral, warned;
    long warned_trims;
};

/* jp_sweep_stream's emit: design point p's rows, in design order */
static int emit_point(void *ctx, const struct jp_sweep_point *p)
{
    struct run *R = ctx;
    const struct sweep_app *a = R->a;
    double v[SUMMARY_MAXCOLS];
    const char *tx[SUMMARY_MAXCOLS];
    memset(tx, 0, sizeof tx);
    sweep_summary_row(a, p, v, tx);
    tstream_row(R->out, v, tx);
    R->n++;
    R->invalid += !p->valid;
    /* the reason of a valid design: a lateral residual (sweep.c's
     * words), trims with a warning (n_warned), or both */
    R->lateral += p->valid && strstr(p->reason, "leave a lateral residual") != NULL;
    R->warned += p->valid && p->n_warned > 0;
    R->warned_trims += p->valid ? p->n_warned : 0;
    if (!a->dir)
        return 0;
    tstream_row(R->fs[0], v, tx);
    tstream_row(R->fs[1], v, tx);
    for (int k = 0; k < R->s->n_trim; k++) {
        double rv[32];
        const char *rt[32] = {0};
        rv[0] = p->design;
        for (int q = 0; q < a->n_axes; q++)
            rv[1 + q] = p->value[q];
        trimcli_row_values(a->model, a->t.general, a->t.values[k], a->t.have_pitch,
                           a->t.have_speed && !a->t.general, &p->trims[k].r, &p->trims[k].e,
                           rv + R->off, rt + R->off);
        tstream_row(R->fs[2], rv, rt);
        tstream_row(R->fs[3], rv, rt);
    }
    if (a->plot)
        sweep_plot_point(a, &R->P, p, R->s->n_trim);
    return 0;
}

int main(int argc, char **argv)
{
    struct sweep_app a;
    memset(&a, 0, sizeof a);
    parse(&a, argc, argv);
    struct cli *c = &a.c;
    struct jp_model *m = cli_model(c);
    a.model = m;
    char why[256];
    int ctl[4];
    if (!jp_model_axis_controls(m, ctl, why, sizeof why))
        cli_die(c, "cannot sweep this aircraft: %s", why);
    sweep_pitch_words(&a, m, ctl[JP_AXIS_PITCH]);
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

    /* the design points streamed to the outputs in design order as they
     * are done (jp_sweep_stream): nothing per design point stays in
     * memory (but --plot's small record) */
    struct run R;
    memset(&R, 0, sizeof R);
    R.a = &a;
    R.s = &s;
    R.nsc = sweep_summary_columns(&a, R.snames, R.stext);
    R.ts = table_new(R.nsc, (const char *const *)R.snames, R.stext);
    const int header = s.shard_n <= 1 || s.shard_k == 1;
    if (a.dir) {
        const char *tnames[32];
        int ttext[32];
        tnames[0] = "design";
        ttext[0] = 0;
        for (int k = 0; k < a.n_axes; k++) {
            tnames[1 + k] = R.snames[1 + k];
            ttext[1 + k] = 0;
        }
        R.off = 1 + a.n_axes;
        const int ntc = trimcli_columns(m, a.t.general, tnames + R.off, ttext + R.off);
        R.tt = table_new(R.off + ntc, tnames, ttext);
        static const char *const file[4] = {"summary.csv", "summary.json", "trims.csv", "trims.json"};
        for (int f = 0; f < 4; f++) {
            cli_path(c, R.path[f], sizeof R.path[f], a.dir, "/", file[f]);
            FILE *fp = out_open_path(&R.o[f], c, R.path[f]);
            out_unlock(&R.o[f]); /* the sweep's threads write it (one at a time) */
            R.fs[f] = tstream_open(f < 2 ? R.ts : R.tt, f % 2 ? FMT_JSON : FMT_CSV, fp,
                                   f % 2 || header, 0);
        }
        if (a.plot)
            sweep_plot_begin(&a, &R.P);
    }
    R.out = tstream_open(R.ts, c->format, stdout,
                         !(c->format == FMT_CSV && s.shard_n > 1 && s.shard_k > 1), 0);
    if (!R.out || (a.dir && (!R.fs[0] || !R.fs[1] || !R.fs[2] || !R.fs[3])))
        cli_die(c, "out of memory");
    if (jp_sweep_stream(m, &s, emit_point, &R, err, sizeof err) != JP_OK)
        cli_die(c, "%s", err);
    const int n = R.n, invalid = R.invalid, lateral = R.lateral, warned = R.warned;
    const long warned_trims = R.warned_trims;
    if (a.dir) {
        for (int f = 0; f < 4; f++) {
            tstream_close(R.fs[f], 1);
            if (out_commit(&R.o[f], c))
                exit(2);
        }
        if (a.plot)
            sweep_plot_finish(&a, &R.P);
        if (cli_stage_commit(c) != 0) /* also a DIR that was there: its end */
            exit(2);
    }
    tstream_close(R.out, 1);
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
    table_free(R.ts);
    table_free(R.tt);
    for (int k = 0; k < R.nsc; k++)
        free(R.snames[k]);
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
