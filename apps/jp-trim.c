/* jp-trim: steady-flight trims along a curve of pitch attitudes or speeds,
 * or general steady flight (climb, wind, turn, sideslip). */
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "trimcli.h"
#include "cli.h"
#include "tables.h"
#include "outfile.h"

static const char usage[] =
    "Usage: jp-trim [OPTIONS]\n"
    "\n"
    "Trims the jetpack in steady flight: finds the controls and attitude for which\n"
    "every acceleration is zero (at most 1e-9 m/s^2, rad/s^2).  Along a curve each\n"
    "point starts from the last.  A point without a trim is printed with its status\n"
    "(saturated: a vane at its limit; infeasible: e.g. more power than the engine\n"
    "has; not converged; invalid: f cannot be evaluated there, e.g. pitch at +-90\n"
    "deg) and the reason, and no trim numbers.  Without --pitch or --speed the\n"
    "points are --pitch 0:30:1 (the paper's Figure 12), or with a general option\n"
    "(--climb, --wind ...) one point at --speed 0.  The controls are the vanes xi\n"
    "(roll), eta (pitch) and zeta (yaw), in deg in the columns, and the throttle\n"
    "(0..1).\n"
    "\n"
    "%s"
    "\n"
    "%s"
    "\n"
    "Columns: pitch_down_deg, airspeed_mps (of the CG relative to the air), eta_deg,\n"
    "throttle (0..1), thrust_per_duct_N, engine_power_kW, mass_flow_kgps (per duct),\n"
    "cp_height_m (duct CP above its quarter chord, x axis), residual (largest\n"
    "acceleration left, m/s^2 or rad/s^2), status (converged, saturated,\n"
    "infeasible, not converged, invalid), and for general trims phi_deg, xi_deg,\n"
    "zeta_deg; then reason (why a point did not trim) and warning (a converged\n"
    "trim outside the model's validity, e.g. momentum theory in the vortex-ring\n"
    "range of a descent).  The given attitude or speed is printed as given; a\n"
    "blank is NaN in CSV, null in JSON.\n"
    "\n"
    "Examples:\n"
    "  jp-trim                                 # Figure 12: pitch-down 0..30 deg, p11\n"
    "  jp-trim --aircraft p11-original --keep-going\n"
    "  jp-trim --speed 0:28:2 --format csv -o envelope.csv\n"
    "  jp-trim --wind 0,-5,0                   # hover in a 5 m/s wind from the right\n"
    "  jp-trim --speed 10 --turn-rate 10       # a level right turn at 10 m/s\n";

int main(int argc, char **argv)
{
    struct cli c;
    struct trimcli t;
    cli_init(&c, argv[0]);
    trimcli_init(&t);
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (cli_common(&c, argc, argv, &i) || trimcli_option(&t, &c, argc, argv, &i))
            continue;
        if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
            printf(usage, trimcli_help, cli_common_help_text());
            return 0;
        }
        cli_die(&c, "unknown option '%s' (see --help)", a);
    }
    trimcli_finish(&t, &c, "0:30:1", "0:28:2");
    cli_pending(&c, c.output, NULL); /* a stop before it is written names it */
    struct jp_model *m = cli_model(&c);
    trimcli_apply(&t, &c, m);

    const char *names[16];
    int is_text[16];
    const int ncol = trimcli_columns(m, t.general, names, is_text);
    struct table *tab = table_new(ncol, names, is_text);
    struct jp_trim_result r, last;
    int have_last = 0, failed = 0;
    const int progress = isatty(STDERR_FILENO) && t.n > 100;
    for (int k = 0; k < t.n; k++) {
        struct jp_opspec s;
        trimcli_spec(&t, m, k, &s);
        jp_trim(m, &s, have_last && !t.cold ? &last : NULL, &r);
        /* the next point starts from this one, also from a saturated one
         * (its bound is then tried first) */
        if (jp_trim_can_start(&r)) {
            last = r;
            have_last = 1;
        }
        failed += r.status != JP_TRIM_CONVERGED;
        double v[16];
        const char *tx[16] = {0};
        trimcli_row(m, t.general, t.values[k], &t, &r, v, tx);
        table_row(tab, v, tx);
        if (progress && (k % 50 == 0 || k + 1 == t.n))
            fprintf(stderr, "\rjp-trim: %d/%d points, %d failed", k + 1, t.n, failed);
    }
    if (progress)
        fputc('\n', stderr);
    struct out o;
    FILE *fp = out_open(&o, &c);
    table_print(tab, c.format, fp);
    const int rc = out_commit(&o, &c);
    if (failed)
        fprintf(stderr, "%s: %d of %d points did not trim (see status and reason)\n", c.prog,
                failed, t.n);
    table_free(tab);
    free(t.values);
    jp_model_free(m);
    if (rc != 0)
        return 2;
    return failed && !t.keep_going ? 1 : 0;
}
