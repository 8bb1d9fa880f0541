/* Pilot commands for jp-sim; see simcmd.h. */
#include "simcmd.h"
#include "datafile.h"
#include "cli.h"
#include "args.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <gsl/gsl_interp.h>

#define DEG (M_PI / 180.0)

static const char *const axis_names[AX_N] = {"roll", "pitch", "yaw_rate", "climb_rate"};

static double interp(struct series *s, int ax, double t, double fallback)
{
    if (!s->has[ax] || s->n == 0)
        return fallback;
    if (t <= s->t[0])
        return s->v[ax][0];
    if (t >= s->t[s->n - 1])
        return s->v[ax][s->n - 1];
    /* t[lo] <= t < t[lo + 1] (the times increase): the interval of the
     * last call, or GSL's bisection from it */
    const int lo = (int)gsl_interp_accel_find(&s->acc, s->t, (size_t)s->n, t), hi = lo + 1;
    const double f = (t - s->t[lo]) / (s->t[hi] - s->t[lo]);
    return (1.0 - f) * s->v[ax][lo] + f * s->v[ax][hi];
}

void simcmd_command(void *vctx, double t, struct jp_command *cmd)
{
    struct cmdctx *c = vctx;
    double v[AX_N] = {c->base.roll, c->base.pitch, c->base.yaw_rate, c->base.climb_rate};
    for (int a = 0; a < AX_N; a++)
        v[a] = interp(&c->s, a, t, v[a]);
    for (int k = 0; k < c->nsh; k++) {
        const struct shape *s = &c->sh[k];
        double add = 0.0;
        if (s->kind == 0)
            add = t >= s->t0 ? s->amp : 0.0;
        else if (s->kind == 1)
            add = t >= s->t0 && t < s->t0 + s->t1 ? s->amp
                : (t >= s->t0 + s->t1 && t < s->t0 + 2 * s->t1 ? -s->amp : 0.0);
        else
            add = t <= s->t0 ? 0.0 : (t >= s->t1 ? s->amp : s->amp * (t - s->t0) / (s->t1 - s->t0));
        v[s->axis] += add;
    }
    cmd->roll = v[AX_ROLL];
    cmd->pitch = v[AX_PITCH];
    cmd->yaw_rate = v[AX_YAW];
    cmd->climb_rate = v[AX_CLIMB];
}

/* Reads a command file; dies with file and line on any problem. */
/* The largest command a pilot may give on each axis, in the file's units
 * (deg, deg/s, m/s): an attitude within +-90 deg, a rate within +-1000
 * deg/s, a climb rate within +-100 m/s. */
static double axis_limit(int ax, double scale)
{
    if (ax == AX_CLIMB)
        return 100.0;
    if (ax == AX_YAW)
        return 1000.0;
    return scale == DEG && ax <= AX_PITCH ? 90.0 : 1000.0;
}

int simcmd_parse(FILE *fp, const char *path, int mode, struct series *s, char *err,
                 size_t errlen)
{
    struct df_reader rd;
#define FAIL(...)                                   \
    do {                                            \
        snprintf(err, errlen, __VA_ARGS__);         \
        df_free(&rd);                               \
        return -1;                                  \
    } while (0)
    int col_axis[16], ncol = 0;
    double col_scale[16];
    int cap_rows = 0;
    memset(s, 0, sizeof *s);
    if (df_init(&rd, fp, path, err, errlen) != 0)
        return -1;
    int got;
    while ((got = df_next(&rd, err, errlen)) > 0) {
        const long lineno = rd.lineno;
        char *p = rd.line; /* without its end of line and a byte-order mark */
        while (*p == ' ' || *p == '\t')
            p++;
        if (*p == '#' || *p == '\0')
            continue;
        if (ncol == 0) {
            /* the header (split at every comma: an empty name is an error) */
            for (char *tok = p, *next; tok; tok = next) {
                next = strchr(tok, ',');
                if (next)
                    *next++ = '\0';
                while (*tok == ' ')
                    tok++;
                char *e = tok + strlen(tok);
                while (e > tok && e[-1] == ' ')
                    *--e = '\0';
                if (ncol >= 16)
                    FAIL("%s:%ld: too many columns", path, lineno);
                if (!*tok)
                    FAIL("%s:%ld: column %d of the header has no name", path, lineno,
                            ncol + 1);
                int ax = -2;
                double sc = 1.0;
                if (!strcmp(tok, "time_s"))
                    ax = -1;
                else if (!strcmp(tok, "roll_deg") || !strcmp(tok, "pitch_deg")) {
                    if (mode != JP_CTL_ATTITUDE)
                        FAIL("%s:%ld: column '%s' commands an attitude: it needs "
                                   "--controller attitude", path, lineno, tok);
                    ax = tok[0] == 'r' ? AX_ROLL : AX_PITCH;
                    sc = DEG;
                } else if (!strcmp(tok, "roll_rate_degps") || !strcmp(tok, "pitch_rate_degps")) {
                    if (mode != JP_CTL_RATE)
                        FAIL("%s:%ld: column '%s' commands a rate: it needs "
                                   "--controller rate", path, lineno, tok);
                    ax = tok[0] == 'r' ? AX_ROLL : AX_PITCH;
                    sc = DEG;
                } else if (!strcmp(tok, "yaw_rate_degps")) {
                    ax = AX_YAW;
                    sc = DEG;
                } else if (!strcmp(tok, "climb_rate_mps")) {
                    ax = AX_CLIMB;
                } else {
                    FAIL("%s:%ld: unknown column '%s': expected time_s and any of roll_deg, "
                               "pitch_deg, roll_rate_degps, pitch_rate_degps, yaw_rate_degps, "
                               "climb_rate_mps", path, lineno, tok);
                }
                for (int k = 0; k < ncol; k++)
                    if (col_axis[k] == ax)
                        FAIL("%s:%ld: column '%s' given twice (or with its rate/attitude "
                                   "twin)", path, lineno, tok);
                col_axis[ncol] = ax;
                col_scale[ncol] = sc;
                ncol++;
            }
            if (ncol < 2 || col_axis[0] != -1)
                FAIL("%s:%ld: expected a header starting with time_s and at least one "
                           "command column", path, lineno);
            for (int k = 1; k < ncol; k++)
                s->has[col_axis[k]] = 1;
            continue;
        }
        if (s->n == cap_rows) {
            cap_rows = cap_rows ? 2 * cap_rows : 256;
            double *nt = realloc(s->t, sizeof(double) * (size_t)cap_rows);
            if (!nt)
                FAIL("%s:%ld: out of memory", path, lineno);
            s->t = nt;
            for (int a = 0; a < AX_N; a++) {
                double *nv = realloc(s->v[a], sizeof(double) * (size_t)cap_rows);
                if (!nv)
                    FAIL("%s:%ld: out of memory", path, lineno);
                s->v[a] = nv;
            }
        }
        char *q = p;
        for (int k = 0; k < ncol; k++) {
            char *e;
            double v;
            if (cli_strtod(q, &e, &v) != 0)
                FAIL("%s:%ld: field %d (%s) is not a number", path, lineno, k + 1,
                        k == 0 ? "time_s" : axis_names[col_axis[k]]);
            if (k == 0 && !(fabs(v) <= 1e6))
                FAIL("%s:%ld: time %g s: expected at most 1e6 s", path, lineno, v);
            if (k > 0 && !(fabs(v) <= axis_limit(col_axis[k], col_scale[k])))
                FAIL("%s:%ld: field %d (%s) is %g: expected a command within +-%g", path,
                        lineno, k + 1, axis_names[col_axis[k]], v,
                        axis_limit(col_axis[k], col_scale[k]));
            while (*e == ' ')
                e++;
            if (k < ncol - 1 && *e != ',')
                FAIL("%s:%ld: expected %d comma-separated numbers, got %d", path, lineno,
                        ncol, k + 1);
            if (k == ncol - 1 && *e != '\0')
                FAIL("%s:%ld: expected %d comma-separated numbers, got more", path, lineno,
                        ncol);
            if (k == 0)
                s->t[s->n] = v;
            else
                s->v[col_axis[k]][s->n] = v * col_scale[k];
            q = e + 1;
        }
        if (s->n > 0 && !(s->t[s->n] > s->t[s->n - 1]))
            FAIL("%s:%ld: time %g s does not increase (previous row %g s)", path, lineno,
                    s->t[s->n], s->t[s->n - 1]);
        s->n++;
    }
    if (got < 0) {
        df_free(&rd);
        return -1;
    }
    if (ncol == 0 || s->n == 0)
        FAIL("--command %s: no commands (expected a header and rows)", path);
    df_free(&rd);
    return 0;
#undef FAIL
}


void simcmd_read(const struct cli *c, const char *path, int mode, struct series *s)
{
    struct stat st;
    if (stat(path, &st) == 0 && S_ISDIR(st.st_mode))
        cli_die(c, "--command %s: is a directory (expected a CSV file)", path);
    FILE *fp = fopen(path, "r");
    if (!fp)
        cli_die(c, "--command %s: %s", path, strerror(errno));
    char err[512];
    const int st2 = simcmd_parse(fp, path, mode, s, err, sizeof err);
    fclose(fp);
    if (st2 != 0)
        cli_die(c, "%s", err);
    /* before its first row a file commands what that row does (the times
     * are interpolated, and held beyond the ends): said, not silent */
    if (s->t[0] > 0.0)
        fprintf(stderr, "%s: note: --command %s starts at t = %g s: its first row's commands are "
                        "held from t = 0\n", c->prog, path, s->t[0]);
}

void simcmd_shape(const struct cli *c, const char *opt, const char *v, int kind,
                  struct shape *sh)
{
    char ax[32];
    double a, t0, t1 = 0.0, num[3];
    const char *colon = strchr(v, ':');
    const size_t al = colon ? (size_t)(colon - v) : 0;
    if (!colon || al == 0 || al >= sizeof ax || strspn(v, "abcdefghijklmnopqrstuvwxyz_") != al
        || cli_parse_seq(colon + 1, kind == 0 ? ":" : "::", num) != 0)
        cli_die(c, "%s %s: expected %s (decimal numbers)", opt, v,
                kind == 0 ? "AXIS:AMP:T0" : (kind == 1 ? "AXIS:AMP:T0:WIDTH" : "AXIS:AMP:T0:T1"));
    memcpy(ax, v, al);
    ax[al] = '\0';
    a = num[0];
    t0 = num[1];
    if (kind != 0)
        t1 = num[2];
    sh->kind = kind;
    sh->axis = -1;
    for (int k = 0; k < AX_N; k++)
        if (!strcmp(ax, axis_names[k]))
            sh->axis = k;
    if (sh->axis < 0)
        cli_die(c, "%s %s: unknown axis '%s' (expected roll, pitch, yaw_rate or climb_rate)", opt,
                v, ax);
    if (!isfinite(a) || !isfinite(t0) || !isfinite(t1) || fabs(t0) > 1e6 || fabs(t1) > 1e6)
        cli_die(c, "%s %s: expected finite numbers (times within 1e6 s)", opt, v);
    const double lim = axis_limit(sh->axis, sh->axis == AX_CLIMB ? 1.0 : DEG);
    if (!(fabs(a) <= lim))
        cli_die(c, "%s %s: the amplitude %g is beyond +-%g %s", opt, v, a, lim,
                sh->axis == AX_CLIMB ? "m/s" : (sh->axis == AX_YAW ? "deg/s" : "deg or deg/s"));
    sh->amp = sh->axis == AX_CLIMB ? a : a * DEG;
    sh->t0 = t0;
    sh->t1 = t1;
    if (kind == 1 && !(t1 > 0))
        cli_die(c, "%s %s: the width must be > 0", opt, v);
    if (kind == 2 && !(t1 > t0))
        cli_die(c, "%s %s: expected T1 > T0", opt, v);
}


void simcmd_free(struct series *s)
{
    free(s->t);
    for (int a = 0; a < AX_N; a++)
        free(s->v[a]);
}
