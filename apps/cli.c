/* Shared app plumbing; see cli.h. */
#include "cli.h"
#include "numfmt.h"

#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <signal.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <time.h>
#include <unistd.h>

#include <gsl/gsl_errno.h>

static const char common_help[] =
    "Common options:\n"
    "  --aircraft NAME|PATH   aircraft file (default p11); a NAME is looked up as\n"
    "                         NAME.ini in these directories, in order:\n"
    "%s"
    "                         ($JETPACK_AIRCRAFT_PATH first when it is set)\n"
    "  --set SECTION.KEY=VAL  override one aircraft-file value (repeatable), e.g.\n"
    "                         --set duct.position=0,0.55,0.1 or --set duct.position.z=0.1\n"
    "                         (units as in the file: SI, angles in degrees)\n"
    "  --list-params          print the aircraft's parameters (after --aircraft and\n"
    "                         --set) that --set%s accept%s: name, unit, value\n"
    "                         and plausible range, in --format, and exit\n"
    "  --format table|csv|json  output format (default table)\n"
    "%s"
    "  -h, --help             this help\n"
    "  --version              the version of the jetpack toolkit\n"
    "\n"
    "Exit status: 0 all points done, 1 some point failed, 2 bad usage, bad input\n"
    "or an I/O error.  SIGINT, SIGTERM or SIGHUP ends a run by that signal (130,\n"
    "143, 129 in a shell), its unfinished outputs removed.\n";

const char cli_o_stdout[] =
    "  -o, --output FILE      write the output to FILE instead of stdout (a regular\n"
    "                         file atomically: nothing half-written on an error or\n"
    "                         when SIGINT, SIGTERM or SIGHUP stops the run; a device\n"
    "                         or FIFO in place)\n";

const char *cli_common_help_text(void)
{
    return cli_common_help_text_for(cli_o_stdout, "", "s");
}

const char *cli_common_help_text_for(const char *o_help, const char *name_opts, const char *verb_s)
{
    static char buf[8192];
    char dirs[4096], list[6144] = "";
    jp_aircraft_search_path(dirs, sizeof dirs);
    size_t used = 0;
    char *save = NULL;
    if (getenv("JETPACK_MAN")) /* the man page: where an installed app looks */
        snprintf(dirs, sizeof dirs, "PREFIX/share/jetpack/aircraft (the installed data directory)");
    for (char *d = strtok_r(dirs, ":", &save); d; d = strtok_r(NULL, ":", &save))
        if (d[0] && used < sizeof list)
            used += (size_t)snprintf(list + used, sizeof list - used, "                           %s\n", d);
    snprintf(buf, sizeof buf, common_help, list, name_opts, verb_s, o_help);
    return buf;
}

const char *const cli_xdot_names[JP_NX] = {
    "u_dot_mps2",    "v_dot_mps2",      "w_dot_mps2",    "p_dot_radps2", "q_dot_radps2",
    "r_dot_radps2",  "phi_dot_radps",   "theta_dot_radps", "psi_dot_radps", "xg_dot_mps",
    "yg_dot_mps",    "zg_dot_mps",      "Pe_dot_Wps"};

static const char *exit_prog = "jetpack";
const char **sets_held; /* the --set list lives as long as the process (reachable) */
/* the model too, until the app frees it: reachable at a cli_die however
 * the compiler keeps the app's own pointer (LeakSanitizer) */
struct jp_model *model_held;
/* The errno of each file's first failed write, taken right after the
 * fwrite that failed (lb_put_slow, lb_flush: most of what the apps write
 * goes through them), in the thread that made it: by the time the file is
 * closed errno may say something else (an isatty's ENOTTY; errno is per
 * thread, and jp-sim's history is written by a writer thread), and stdio
 * drops the buffer that failed, so the close itself may succeed.  A slot
 * is freed when its file is closed (forget_write_error). */
#define WERR_MAX 16
static struct {
    FILE *fp;
    int err;
} werr[WERR_MAX];
static pthread_mutex_t werr_mu = PTHREAD_MUTEX_INITIALIZER;

static void note_write_error(FILE *fp, int e)
{
    if (!e)
        e = EIO;
    pthread_mutex_lock(&werr_mu);
    int slot = -1;
    for (int i = 0; i < WERR_MAX; i++) {
        if (werr[i].fp == fp) {
            slot = -2; /* the first error stays */
            break;
        }
        if (!werr[i].fp && slot == -1)
            slot = i;
    }
    if (slot >= 0) {
        werr[slot].fp = fp;
        werr[slot].err = e;
    }
    pthread_mutex_unlock(&werr_mu);
}

/* fp's recorded error (0: none), its slot freed: before fp is closed */
static int forget_write_error(FILE *fp)
{
    int e = 0;
    pthread_mutex_lock(&werr_mu);
    for (int i = 0; i < WERR_MAX; i++)
        if (werr[i].fp == fp) {
            e = werr[i].err;
            werr[i].fp = NULL;
        }
    pthread_mutex_unlock(&werr_mu);
    return e;
}

/* The errno to report for a file that failed: the close's (or flush's)
 * own if that call failed and set one (e_call, errno right after it),
 * else the one recorded at the failed write, else errno as it was before
 * the close (e_before: a failed flush of this thread's, a fputs's, left
 * it), else EIO. */
static int write_errno(int call_failed, int e_call, int recorded, int e_before)
{
    if (call_failed && e_call)
        return e_call;
    return recorded ? recorded : e_before ? e_before : EIO;
}

/* At exit: the standard output was written in full, or one line says why
 * and the status is 2 (a full disk, a closed pipe). */
static void close_stdout(void)
{
    const int e_before = errno;
    errno = 0;
    const int flush_bad = fflush(stdout) != 0;
    const int e = errno;
    const int bad = flush_bad || ferror(stdout);
    const int recorded = forget_write_error(stdout);
    errno = 0;
    const int close_bad = fclose(stdout) != 0;
    const int e_close = errno;
    if (close_bad || bad) {
        fprintf(stderr, "%s: write error on standard output: %s\n", exit_prog,
                strerror(bad ? write_errno(flush_bad, e, recorded, e_before)
                             : write_errno(1, e_close, 0, 0)));
        fflush(stderr);
        _exit(2);
    }
}

/* OpenBLAS, the LAPACK of Debian machines with Octave (this one and CI:
 * see the README), starts a thread per core when it loads, and they spin
 * in sched_yield for about 0.1 s before they sleep; the apps' matrices
 * are at most 20 x 20, which it computes in the calling thread, so those
 * threads only take a core from the sweep's workers and from other
 * processes (jp-lin -o over 281 points: 0.30 s of CPU instead of 0.15).
 * One thread, and the pool stopped (OpenBLAS's own fork handler's call;
 * a later threaded call would start it again).  Weak: NULL with another
 * LAPACK.  OPENBLAS_NUM_THREADS, when set, is the user's choice. */
extern void openblas_set_num_threads(int) __attribute__((weak));
extern int blas_thread_shutdown_(void) __attribute__((weak));

void cli_init(struct cli *c, const char *prog)
{
    if (openblas_set_num_threads && blas_thread_shutdown_ && !getenv("OPENBLAS_NUM_THREADS")) {
        openblas_set_num_threads(1);
        blas_thread_shutdown_();
    }
    memset(c, 0, sizeof *c);
    const char *slash = strrchr(prog, '/');
    c->prog = slash ? slash + 1 : prog;
    exit_prog = c->prog;
    atexit(close_stdout);
    /* a file size limit (ulimit -f) makes a write fail with EFBIG, which
     * the output's checks report and clean up after, instead of a SIGXFSZ
     * that kills the process with its temporaries left (gnuplot, started
     * from here, inherits it: its cut image is caught by the plot check) */
    signal(SIGXFSZ, SIG_IGN);
    c->aircraft = "p11";
    c->format = FMT_TABLE;
    /* GSL's default handler aborts; the library checks return codes */
    gsl_set_error_handler_off();
}

void cli_die(const struct cli *c, const char *fmt, ...)
{
    va_list ap;
    fprintf(stderr, "%s: ", c->prog);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
    exit(2);
}

const char *cli_value(const struct cli *c, int argc, char **argv, int *i)
{
    const char *opt = argv[*i];
    if (*i + 1 >= argc)
        cli_die(c, "option %s needs a value (see --help)", opt);
    return argv[++*i];
}

static void list_params(const struct cli *c0, int argc, char **argv);

int cli_common(struct cli *c, int argc, char **argv, int *i)
{
    const char *a = argv[*i];
    if (!strcmp(a, "--aircraft")) {
        c->aircraft = cli_value(c, argc, argv, i);
    } else if (!strcmp(a, "--set")) {
        if (c->nsets == c->sets_cap) {
            c->sets_cap = c->sets_cap ? 2 * c->sets_cap : 16;
            sets_held = c->sets = realloc(c->sets, sizeof *c->sets * (size_t)c->sets_cap);
            if (!c->sets)
                cli_die(c, "out of memory for the --set options");
        }
        c->sets[c->nsets++] = cli_value(c, argc, argv, i);
    } else if (!strcmp(a, "--format")) {
        const char *v = cli_value(c, argc, argv, i);
        if (!strcmp(v, "table"))
            c->format = FMT_TABLE;
        else if (!strcmp(v, "csv"))
            c->format = FMT_CSV;
        else if (!strcmp(v, "json"))
            c->format = FMT_JSON;
        else
            cli_die(c, "--format %s: expected table, csv or json", v);
    } else if (!strcmp(a, "--version")) {
        printf("%s (jetpack) %s\n", c->prog, JP_VERSION);
        exit(0);
    } else if (!strcmp(a, "-o") || !strcmp(a, "--output")) {
        c->output = cli_value(c, argc, argv, i);
    } else if (!strcmp(a, "--list-params")) {
        list_params(c, argc, argv);
    } else {
        return 0;
    }
    return 1;
}

static void json_str(const char *s)
{
    putchar('"');
    for (const unsigned char *p = (const unsigned char *)s; *p; p++)
        if (*p == '"' || *p == '\\')
            printf("\\%c", *p);
        else if (*p < 0x20 || *p == 0x7f)
            printf("\\u%04x", *p);
        else
            putchar(*p);
    putchar('"');
}

/* --list-params: the parameters of the aircraft that --aircraft and --set
 * (wherever on the command line) give, from the loader's table
 * (jp_params_names, _unit, _range, _get), in --format; exits 0. */
static void list_params(const struct cli *c0, int argc, char **argv)
{
    static int listing;
    if (listing)
        return;
    listing = 1;
    struct cli c; /* the defaults of cli_init (which the app has run) */
    memset(&c, 0, sizeof c);
    c.prog = c0->prog;
    c.aircraft = "p11";
    c.format = FMT_TABLE;
    for (int i = 1; i < argc; i++)
        if (strcmp(argv[i], "--list-params") != 0)
            (void)cli_common(&c, argc, argv, &i); /* others (and their values) skipped */
    struct jp_model *m = cli_model(&c);
    const struct jp_params *p = jp_model_params(m);
    const int n = jp_params_names(p, NULL, 0, NULL, 0);
    const char **names = malloc(sizeof *names * (size_t)(n > 0 ? n : 1));
    char *buf = malloc((size_t)(n > 0 ? n : 1) * 128);
    if (!names || !buf)
        cli_die(&c, "--list-params: out of memory");
    jp_params_names(p, names, n, buf, (size_t)(n > 0 ? n : 1) * 128);
    int wn = 4, wu = 4;
    for (int k = 0; k < n; k++) {
        if (!names[k])
            cli_die(&c, "--list-params: out of memory");
        const char *u = jp_params_unit(names[k]);
        if ((int)strlen(names[k]) > wn)
            wn = (int)strlen(names[k]);
        if (u && (int)strlen(u) > wu)
            wu = (int)strlen(u);
    }
    if (c.format == FMT_CSV)
        printf("name,unit,value,min,max\n");
    else if (c.format == FMT_JSON)
        printf("[");
    else
        printf("%-*s  %-*s  %12s  %12s  %12s\n", wn, "name", wu, "unit", "value", "min", "max");
    for (int k = 0; k < n; k++) {
        const char *u = jp_params_unit(names[k]);
        if (!u || !*u)
            u = "-"; /* a boolean (0 or 1), as doc/aircraft-files.md has it */
        double v = NAN, lo = NAN, hi = NAN;
        (void)jp_params_get(p, names[k], &v);
        const int has_range = jp_params_range(names[k], &lo, &hi) == JP_OK;
        char sv[NUMFMT_MAX] = "", slo[NUMFMT_MAX] = "", shi[NUMFMT_MAX] = "";
        const int table = c.format == FMT_TABLE;
        const char *blank = table ? "-" : c.format == FMT_CSV ? "NaN" : "null";
        double vals[3] = {v, lo, hi};
        char *outs[3] = {sv, slo, shi};
        for (int j = 0; j < 3; j++) {
            if (!isfinite(vals[j]) || (j > 0 && !has_range))
                snprintf(outs[j], NUMFMT_MAX, "%s", blank);
            else if (table)
                numfmt_g(outs[j], vals[j], 6);
            else /* 15 digits: the file's decimal (an angle is held in radians,
                  * 30 deg reads back as 29.999999999999996) */
                numfmt_g(outs[j], vals[j], 15);
        }
        if (c.format == FMT_CSV) {
            printf("%s,%s,%s,%s,%s\n", names[k], u, sv, slo, shi);
        } else if (c.format == FMT_JSON) {
            printf("%s{\"name\":", k ? "," : "");
            json_str(names[k]);
            printf(",\"unit\":");
            json_str(u);
            printf(",\"value\":%s,\"min\":%s,\"max\":%s}", sv, slo, shi);
        } else {
            printf("%-*s  %-*s  %12s  %12s  %12s\n", wn, names[k], wu, u, sv, slo, shi);
        }
    }
    if (c.format == FMT_JSON)
        printf("]\n");
    free(names);
    free(buf);
    exit(0);
}

struct jp_model *cli_model(struct cli *c)
{
    char err[8192];
    if (jp_aircraft_find(c->aircraft, c->aircraft_path, sizeof c->aircraft_path, err,
                         sizeof err) != JP_OK)
        cli_die(c, "%s", err);
    struct jp_params p;
    if (jp_aircraft_load(c->aircraft_path, c->sets, c->nsets, &p, err, sizeof err) != JP_OK) {
        fprintf(stderr, "%s\n", err);
        fprintf(stderr, "%s: the aircraft file has errors (see above)\n", c->prog);
        exit(2);
    }
    struct jp_model *m = jp_model_new(&p, err, sizeof err);
    if (!m)
        cli_die(c, "%s: %s", c->aircraft_path, err);
    model_held = m;
    return m;
}

int cli_strtod(const char *s, char **end, double *v)
{
    /* a decimal number only: [+-]digits[.digits][e[+-]digits] (no hex, no
     * inf or nan, which strtod would take) */
    const char *p = s;
    while (*p == ' ' || *p == '\t')
        p++;
    const char *q = p;
    if (*q == '+' || *q == '-')
        q++;
    int digits = 0;
    while (*q >= '0' && *q <= '9') {
        q++;
        digits++;
    }
    if (*q == '.') {
        q++;
        while (*q >= '0' && *q <= '9') {
            q++;
            digits++;
        }
    }
    if (!digits || (q[0] == '0' && (q[1] == 'x' || q[1] == 'X'))) {
        *end = (char *)s;
        return -1;
    }
    if (p[0] == '0' && (p[1] == 'x' || p[1] == 'X')) {
        *end = (char *)s;
        return -1;
    }
    errno = 0;
    char *e;
    *v = strtod(p, &e);
    if (e == p || ((p[0] == '0' || p[1] == '0') && (strchr(p, 'x') || strchr(p, 'X')) && e > q)) {
        *end = (char *)s;
        return -1;
    }
    *end = e;
    /* an overflow is no number; an underflow to a subnormal is one */
    if (!isfinite(*v) || (errno == ERANGE && fabs(*v) > 1.0))
        return -1;
    return 0;
}

void cli_numbers(const struct cli *c, const char *opt, const char *s, double *out, int n)
{
    const char *p = s;
    for (int k = 0; k < n; k++) {
        char *e;
        if (cli_strtod(p, &e, &out[k]) != 0) {
            if (n == 1)
                cli_die(c, "%s '%s': not a number (expected a decimal number)", opt, s);
            cli_die(c, "%s '%s': value %d is not a number (expected %d comma-separated decimal "
                       "numbers)", opt, s, k + 1, n);
        }
        while (*e == ' ')
            e++;
        if (k < n - 1) {
            if (*e != ',')
                cli_die(c, "%s '%s': expected %d comma-separated numbers, got %d", opt, s, n, k + 1);
            p = e + 1;
        } else if (*e != '\0') {
            if (n == 1)
                cli_die(c, "%s '%s': expected one decimal number, got more", opt, s);
            cli_die(c, "%s '%s': expected %d comma-separated numbers, got more", opt, s, n);
        }
    }
}

int cli_parse_seq(const char *s, const char *seps, double *v)
{
    const size_t n = strlen(seps) + 1;
    const char *p = s;
    for (size_t k = 0; k < n; k++) {
        char *e;
        if (cli_strtod(p, &e, &v[k]) != 0)
            return -1;
        while (*e == ' ')
            e++;
        if (*e != (k + 1 < n ? seps[k] : '\0'))
            return -1;
        p = e + 1;
    }
    return 0;
}

double cli_number_in(const struct cli *c, const char *opt, const char *s, double lo, double hi,
                     const char *unit)
{
    double v;
    cli_numbers(c, opt, s, &v, 1);
    cli_check_range(c, opt, s, v, lo, hi, unit);
    return v;
}

void cli_check_range(const struct cli *c, const char *opt, const char *s, double v, double lo,
                     double hi, const char *unit)
{
    if (!(v >= lo && v <= hi))
        cli_die(c, "%s '%s': %g is out of range (expected %g to %g%s%s)", opt, s, v, lo, hi,
                unit[0] ? " " : "", unit);
}

/* The decimal literal s[0, len) as M 10^E with an integer M below 2^53
 * (the whole text: a number longer than any buffer is read to its end);
 * 0 on success. */
static int decimal(const char *s, size_t len, long long *M, int *E)
{
    long long m = 0;
    int e = 0, sign = 1, nd = 0;
    const char *p = s, *end = s + len;
    while (p < end && *p == ' ')
        p++;
    if (p < end && (*p == '+' || *p == '-'))
        sign = *p++ == '-' ? -1 : 1;
    int seen_point = 0;
    for (; p < end; p++) {
        if (*p >= '0' && *p <= '9') {
            if (m > 900719925474099LL) /* 2^53 / 10 */
                return -1;
            m = m * 10 + (*p - '0');
            nd++;
            if (seen_point)
                e--;
        } else if (*p == '.' && !seen_point) {
            seen_point = 1;
        } else {
            break;
        }
    }
    if (!nd)
        return -1;
    if (p < end && (*p == 'e' || *p == 'E')) {
        p++;
        int esign = 1;
        if (p < end && (*p == '+' || *p == '-'))
            esign = *p++ == '-' ? -1 : 1;
        long x = 0;
        int ed = 0;
        for (; p < end && *p >= '0' && *p <= '9'; p++, ed++)
            if ((x = x * 10 + (*p - '0')) > 100000)
                return -1;
        if (!ed || x > 300)
            return -1;
        e += (int)(esign * x);
    }
    while (p < end && *p == ' ')
        p++;
    if (p != end)
        return -1;
    *M = sign * m;
    *E = e;
    return 0;
}

static const double pow10_exact[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10,
                                     1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19,
                                     1e20, 1e21, 1e22};

/* Rescales M 10^E to the exponent E0 <= E; 0 if it stays below 2^53. */
static int rescale(long long *M, int E, int E0)
{
    for (int k = E; k > E0; k--) {
        if (*M > 900719925474099LL || *M < -900719925474099LL)
            return -1;
        *M *= 10;
    }
    return 0;
}

int cli_parse_range(const char *s, double **out, char *err, size_t errlen)
{
    double a, b, step;
    char *e;
    *out = NULL;
    if (cli_strtod(s, &e, &a) != 0) {
        snprintf(err, errlen, "not a number (expected A:B:STEP, e.g. 0:30:1, or a single value)");
        return -1;
    }
    while (*e == ' ')
        e++;
    if (*e == '\0') {
        *out = malloc(sizeof(double));
        if (!*out) {
            snprintf(err, errlen, "out of memory");
            return -1;
        }
        (*out)[0] = a;
        return 1;
    }
    const char *p = e + 1, *pa = s, *pb = p, *ps = NULL;
    if (*e != ':' || cli_strtod(p, &e, &b) != 0 || *e != ':'
        || (p = e + 1, ps = p, cli_strtod(p, &e, &step) != 0) || *e != '\0') {
        snprintf(err, errlen, "not a range (expected A:B:STEP with three decimal numbers, e.g. "
                              "0:30:1)");
        return -1;
    }
    if (step == 0.0) {
        snprintf(err, errlen, "the step is 0 (expected A:B:STEP with STEP != 0)");
        return -1;
    }
    if (b != a && (b - a > 0.0) != (step > 0.0)) {
        snprintf(err, errlen, "the step has the wrong sign to go from %g to %g", a, b);
        return -1;
    }
    const double nf = floor((b - a) / step + 1e-9) + 1.0;
    if (!(nf <= 1e6)) {
        snprintf(err, errlen, "more than a million points");
        return -1;
    }
    const int n = (int)nf;
    /* the values as written: with A, B, STEP decimal, A + k STEP in exact
     * integer arithmetic, one rounding at the end (0.4:-0.4:... passes 0
     * exactly, 24 prints as 24); else A + k (B - A) / (n - 1) when STEP
     * divides B - A, or A + k STEP */
    long long MA, MB, MS;
    int EA, EB, ES;
    int exact = decimal(pa, (size_t)(strchr(pa, ':') - pa), &MA, &EA) == 0
        && decimal(pb, (size_t)(strchr(pb, ':') - pb), &MB, &EB) == 0
        && decimal(ps, strlen(ps), &MS, &ES) == 0;
    int E0 = 0;
    if (exact) {
        E0 = EA < EB ? EA : EB;
        E0 = ES < E0 ? ES : E0;
        exact = E0 >= -22 && E0 <= 22 && rescale(&MA, EA, E0) == 0 && rescale(&MB, EB, E0) == 0
            && rescale(&MS, ES, E0) == 0
            && fabs((double)MA) + fabs((double)MS) * (double)n < 9007199254740992.0;
    }
    const double span = (b - a) / step;
    const int divides = fabs(span - nearbyint(span)) <= 1e-9 * fmax(1.0, fabs(span));
    *out = malloc(sizeof(double) * (size_t)n);
    if (!*out) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    for (int k = 0; k < n; k++) {
        double v;
        if (exact) {
            const long long Mk = MA + (long long)k * MS;
            v = E0 < 0 ? (double)Mk / pow10_exact[-E0] : (double)Mk * pow10_exact[E0];
        } else if (divides && n > 1) {
            v = a + (b - a) * k / (n - 1);
        } else {
            v = a + k * step;
        }
        if (!isfinite(v) || (k > 0 && v == (*out)[k - 1])) {
            snprintf(err, errlen, "the step %g is below the resolution of the values near %g (two "
                                  "points would be the same number)", step, v);
            free(*out);
            *out = NULL;
            return -1;
        }
        (*out)[k] = v;
    }
    return n;
}

int cli_range(const struct cli *c, const char *opt, const char *s, double **out)
{
    char err[256];
    const int n = cli_parse_range(s, out, err, sizeof err);
    if (n < 0)
        cli_die(c, "%s '%s': %s", opt, s, err);
    return n;
}

int cli_parse_list(const char *s, double **out, char *err, size_t errlen)
{
    if (strchr(s, ':'))
        return cli_parse_range(s, out, err, errlen);
    int n = 1;
    for (const char *q = s; *q; q++)
        n += *q == ',';
    *out = malloc(sizeof(double) * (size_t)n);
    if (!*out) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    const char *q = s;
    for (int k = 0; k < n; k++) {
        char *e;
        /* a value that is no number is an error, not a blank to skip (it
         * was: "0.1, ,0.2" gave three values, the second never written) */
        const int bad = cli_strtod(q, &e, &(*out)[k]) != 0;
        while (!bad && *e == ' ')
            e++;
        if (bad || (*e != ',' && *e != '\0')) {
            snprintf(err, errlen, "value %d is not a number (expected A:B:STEP or v1,v2,...)",
                     k + 1);
            free(*out);
            *out = NULL;
            return -1;
        }
        q = e + 1;
    }
    return n;
}

int cli_list(const struct cli *c, const char *opt, const char *s, double **out)
{
    char err[256];
    const int n = cli_parse_list(s, out, err, sizeof err);
    if (n < 0)
        cli_die(c, "%s '%s': %s", opt, s, err);
    return n;
}

int cli_parse_fields(const char *s, double *v, int cap, int *bad_field)
{
    int n = 0;
    const char *p = s;
    for (;;) {
        char *e;
        double x;
        if (cli_strtod(p, &e, &x) != 0) {
            *bad_field = n + 1;
            return -1;
        }
        while (*e == ' ' || *e == '\t' || *e == '\r' || *e == '\n')
            e++;
        if (n < cap)
            v[n] = x;
        n++;
        if (*e == '\0')
            return n;
        if (*e != ',') {
            *bad_field = n;
            return -1;
        }
        p = e + 1;
    }
}

/* tables ---------------------------------------------------------------- */

struct table {
    int ncol, nrow, cap;
    char **names;
    int *is_text;
    double *num;   /* nrow x ncol */
    char **text;   /* nrow x ncol, NULL for number cells */
};

struct table *table_new(int ncol, const char *const *names, const int *is_text)
{
    struct table *t = calloc(1, sizeof *t);
    t->ncol = ncol;
    t->names = calloc((size_t)ncol, sizeof(char *));
    t->is_text = calloc((size_t)ncol, sizeof(int));
    for (int i = 0; i < ncol; i++) {
        t->names[i] = strdup(names[i]);
        t->is_text[i] = is_text ? is_text[i] : 0;
    }
    return t;
}

void table_free(struct table *t)
{
    if (!t)
        return;
    for (int i = 0; i < t->ncol; i++)
        free(t->names[i]);
    for (long i = 0; i < (long)t->nrow * t->ncol; i++)
        free(t->text[i]);
    free(t->names);
    free(t->is_text);
    free(t->num);
    free(t->text);
    free(t);
}

void table_row(struct table *t, const double *values, const char *const *texts)
{
    if (t->nrow == t->cap) {
        t->cap = t->cap ? 2 * t->cap : 64;
        t->num = realloc(t->num, sizeof(double) * (size_t)t->cap * (size_t)t->ncol);
        t->text = realloc(t->text, sizeof(char *) * (size_t)t->cap * (size_t)t->ncol);
        if (!t->num || !t->text) {
            fprintf(stderr, "out of memory\n");
            exit(2);
        }
    }
    const long base = (long)t->nrow * t->ncol;
    for (int i = 0; i < t->ncol; i++) {
        t->num[base + i] = values ? values[i] : 0.0;
        t->text[base + i] = t->is_text[i] && texts && texts[i] ? strdup(texts[i]) : NULL;
    }
    t->nrow++;
}

int table_rows(const struct table *t) { return t->nrow; }

void cli_json_string(FILE *out, const char *s)
{
    struct lbuf l;
    lb_init(&l, out);
    lb_json_string(&l, s);
    lb_flush(&l);
}

static void json_number(struct lbuf *l, double v);

void cli_json_number(FILE *out, double v)
{
    struct lbuf l;
    lb_init(&l, out);
    json_number(&l, v);
    lb_flush(&l);
}

void lb_init(struct lbuf *l, FILE *out)
{
    l->out = out;
    l->n = 0;
}

/* n bytes of b to out, a failure's errno recorded for out */
static void lb_write(FILE *out, const char *b, size_t n)
{
    if (n && fwrite(b, 1, n, out) != n)
        note_write_error(out, errno);
}

void lb_put_slow(struct lbuf *l, const char *s, size_t len)
{
    lb_write(l->out, l->b, l->n);
    l->n = 0;
    if (len > sizeof l->b) {
        lb_write(l->out, s, len);
        return;
    }
    memcpy(l->b, s, len);
    l->n = len;
}

void lb_flush(struct lbuf *l)
{
    lb_write(l->out, l->b, l->n);
    l->n = 0;
}


/* The length of the valid UTF-8 sequence at s (1 to 4 bytes: no overlong
 * form, no surrogate, nothing above U+10FFFF), 0 if it is not one. */
static int utf8_len(const unsigned char *s)
{
    const unsigned c = s[0];
    if (c < 0x80)
        return 1;
    int n;
    unsigned lo = 0x80, hi = 0xBF; /* the second byte's range */
    if (c >= 0xC2 && c <= 0xDF)
        n = 2;
    else if (c >= 0xE0 && c <= 0xEF) {
        n = 3;
        lo = c == 0xE0 ? 0xA0 : 0x80;
        hi = c == 0xED ? 0x9F : 0xBF;
    } else if (c >= 0xF0 && c <= 0xF4) {
        n = 4;
        lo = c == 0xF0 ? 0x90 : 0x80;
        hi = c == 0xF4 ? 0x8F : 0xBF;
    } else {
        return 0;
    }
    if (s[1] < lo || s[1] > hi)
        return 0;
    for (int k = 2; k < n; k++)
        if (s[k] < 0x80 || s[k] > 0xBF)
            return 0;
    return n;
}

void lb_json_string(struct lbuf *l, const char *s)
{
    lb_put(l, "\"", 1);
    for (;;) {
        /* a run that needs no escape at once (a JSON table's keys, once a
         * row): printable ASCII but the quote and the backslash */
        const char *p = s;
        while (*p && *p != '"' && *p != '\\' && (unsigned char)*p >= 0x20
               && (unsigned char)*p < 0x7f)
            p++;
        lb_put(l, s, (size_t)(p - s));
        if (!*p)
            break;
        const unsigned char c = (unsigned char)*p;
        int len = 1;
        char e[8];
        if (c == '"' || c == '\\') {
            e[0] = '\\';
            e[1] = (char)c;
            lb_put(l, e, 2);
        } else if (c < 0x20 || c == 0x7f) { /* a control byte, escaped */
            lb_put(l, e, (size_t)snprintf(e, sizeof e, "\\u%04x", (unsigned)c));
        } else if ((len = utf8_len((const unsigned char *)p)) > 0) {
            lb_put(l, p, (size_t)len); /* UTF-8 as it is */
        } else { /* a byte of no UTF-8 character: the replacement character */
            lb_put(l, "\\ufffd", 6);
            len = 1;
        }
        s = p + len;
    }
    lb_put(l, "\"", 1);
}

void lb_octave_text(struct lbuf *l, const char *s, int quoted)
{
    for (;;) {
        const char *p = s;
        while (*p && !(quoted && *p == '\'') && (unsigned char)*p >= 0x20
               && (unsigned char)*p < 0x7f)
            p++;
        lb_put(l, s, (size_t)(p - s));
        if (!*p)
            break;
        const unsigned char c = (unsigned char)*p;
        int len = 1;
        if (c == '\'')
            lb_put(l, "''", 2); /* doubled in a single-quoted string */
        else if (c >= 0x80 && (len = utf8_len((const unsigned char *)p)) > 0)
            lb_put(l, p, (size_t)len);
        else { /* a control byte (a CR would end a comment), no UTF-8: U+FFFD */
            lb_put(l, "\xef\xbf\xbd", 3);
            len = 1;
        }
        s = p + len;
    }
}

static void lb_spaces(struct lbuf *l, int k)
{
    static const char sp[32] = "                                ";
    for (; k > 0; k -= 32)
        lb_put(l, sp, (size_t)(k < 32 ? k : 32));
}

/* s as a CSV field: quoted, its quotes doubled, where it holds a comma, a
 * quote or a line break */
static void csv_text(struct lbuf *l, const char *s)
{
    if (strpbrk(s, ",\"\n")) {
        lb_put(l, "\"", 1);
        for (const char *q; (q = strchr(s, '"')) != NULL; s = q + 1) {
            lb_put(l, s, (size_t)(q - s + 1)); /* through the quote */
            lb_put(l, "\"", 1);                /* doubled */
        }
        lb_str(l, s);
        lb_put(l, "\"", 1);
    } else {
        lb_str(l, s);
    }
}



int cli_join(char *out, size_t n, const char *a, const char *b, const char *c)
{
    const char *part[3] = {a, b, c};
    size_t used = 0, total = 0;
    for (int k = 0; k < 3; k++) {
        const size_t len = strlen(part[k]);
        total += len;
        if (n > 0 && used < n - 1) {
            const size_t room = n - 1 - used, take = len < room ? len : room;
            memcpy(out + used, part[k], take);
            used += take;
        }
    }
    if (n > 0)
        out[used] = '\0';
    return (int)total;
}

const char *cli_path(const struct cli *c, char *out, size_t n, const char *a, const char *b,
                     const char *d)
{
    const size_t len = (size_t)cli_join(out, n, a, b, d);
    if (len >= n)
        cli_die(c, "%s%s%s: the path is too long (%zu bytes; at most %zu here)", a, b, d, len,
                n - 1);
    return out;
}

/* cli_number17's and cli_g's text into b (NUMFMT_MAX bytes), its length */
static int number17_text(char *b, double v)
{
    if (v == 0.0) {
        b[0] = '0';
        b[1] = '\0';
        return 1;
    }
    return numfmt_g(b, v, 17);
}

static int g_text(char *b, double v, int prec)
{
    if (isfinite(v))
        return numfmt_g(b, v, prec);
    return snprintf(b, NUMFMT_MAX, "%.*g", prec, v); /* inf, -inf, nan, -nan */
}

void cli_number17(FILE *out, double v)
{
    char b[NUMFMT_MAX];
    fwrite(b, 1, (size_t)number17_text(b, v), out);
}

void cli_g(FILE *out, double v, int prec)
{
    char b[NUMFMT_MAX];
    fwrite(b, 1, (size_t)g_text(b, v, prec), out);
}

void lb_number17(struct lbuf *l, double v)
{
    char b[NUMFMT_MAX];
    lb_put(l, b, (size_t)number17_text(b, v));
}

void lb_g(struct lbuf *l, double v, int prec)
{
    char b[NUMFMT_MAX];
    lb_put(l, b, (size_t)g_text(b, v, prec));
}

/* A CSV number into b (NUMFMT_MAX bytes), its length: the shortest exact
 * form, Inf or -Inf (a period of a real root), NaN (a blank: NaN for
 * pandas and Octave alike) */
static int csv_cell(char *b, double v)
{
    if (isfinite(v))
        return numfmt_exact(b, v);
    const char *s = isinf(v) ? (v > 0 ? "Inf" : "-Inf") : "NaN";
    const size_t n = strlen(s);
    memcpy(b, s, n + 1);
    return (int)n;
}

void cli_csv_number(FILE *out, double v)
{
    char b[NUMFMT_MAX];
    fwrite(b, 1, (size_t)csv_cell(b, v), out);
}

void lb_csv_number(struct lbuf *l, double v)
{
    char b[NUMFMT_MAX];
    lb_put(l, b, (size_t)csv_cell(b, v));
}

void lb_printf(struct lbuf *l, const char *fmt, ...)
{
    char t[1024];
    va_list ap;
    va_start(ap, fmt);
    const int n = vsnprintf(t, sizeof t, fmt, ap);
    va_end(ap);
    if (n < 0)
        return;
    if ((size_t)n < sizeof t) {
        lb_put(l, t, (size_t)n);
        return;
    }
    lb_flush(l); /* longer than the buffer here: printf's own */
    va_start(ap, fmt);
    vfprintf(l->out, fmt, ap);
    va_end(ap);
}

/* A JSON number: the shortest exact form, null for NaN or an infinity */
static void json_number(struct lbuf *l, double v)
{
    if (isfinite(v)) {
        char b[NUMFMT_MAX];
        lb_put(l, b, (size_t)numfmt_exact(b, v));
    } else {
        lb_put(l, "null", 4);
    }
}

void lb_json_key(struct lbuf *l, int not_first, const char *key)
{
    if (not_first)
        lb_put(l, ", ", 2);
    lb_json_string(l, key);
    lb_put(l, ": ", 2);
}

/* A number for the aligned table: 6 significant digits, "-" for a blank. */
static int fmt_cell(char *cell, size_t n, double v)
{
    if (isinf(v))
        return snprintf(cell, n, v > 0 ? "inf" : "-inf");
    if (!isfinite(v))
        return snprintf(cell, n, "-");
    if (n >= NUMFMT_MAX)
        return numfmt_g(cell, v + 0.0, 6);
    return snprintf(cell, n, "%.6g", v + 0.0);
}

/* A cell: two spaces before all but the first (col 0), s right-aligned in
 * w columns, left-aligned in -w (printf's "%*s") */
static void padded(struct lbuf *l, int col, int w, const char *s)
{
    if (col)
        lb_put(l, "  ", 2);
    const int len = (int)strlen(s), pad = (w < 0 ? -w : w) - len;
    if (w > 0)
        lb_spaces(l, pad);
    lb_put(l, s, (size_t)len);
    if (w < 0)
        lb_spaces(l, pad);
}

void table_print(const struct table *t, enum cli_format f, FILE *out)
{
    const int nc = t->ncol;
    if (f == FMT_CSV) {
        struct lbuf l;
        lb_init(&l, out);
        for (int i = 0; i < nc; i++) {
            if (i)
                lb_put(&l, ",", 1);
            lb_str(&l, t->names[i]);
        }
        lb_put(&l, "\n", 1);
        for (int r = 0; r < t->nrow; r++) {
            for (int i = 0; i < nc; i++) {
                const long k = (long)r * nc + i;
                if (i)
                    lb_put(&l, ",", 1);
                if (t->is_text[i]) {
                    csv_text(&l, t->text[k] ? t->text[k] : "");
                } else {
                    char b[NUMFMT_MAX];
                    lb_put(&l, b, (size_t)csv_cell(b, t->num[k]));
                }
            }
            lb_put(&l, "\n", 1);
        }
        lb_flush(&l);
    } else if (f == FMT_JSON) {
        struct lbuf l;
        lb_init(&l, out);
        lb_str(&l, "[\n");
        for (int r = 0; r < t->nrow; r++) {
            lb_str(&l, "  {");
            for (int i = 0; i < nc; i++) {
                const long k = (long)r * nc + i;
                lb_json_key(&l, i, t->names[i]);
                if (t->is_text[i])
                    lb_json_string(&l, t->text[k] ? t->text[k] : "");
                else
                    json_number(&l, t->num[k]);
            }
            lb_str(&l, r + 1 < t->nrow ? "},\n" : "}\n");
        }
        lb_str(&l, "]\n");
        lb_flush(&l);
    } else {
        /* aligned: numbers %.6g, each column as wide as its widest cell */
        int *w = calloc((size_t)nc, sizeof(int));
        char cell[64];
        for (int i = 0; i < nc; i++)
            w[i] = (int)strlen(t->names[i]);
        for (int r = 0; r < t->nrow; r++)
            for (int i = 0; i < nc; i++) {
                const long k = (long)r * nc + i;
                int l;
                if (t->is_text[i])
                    l = (int)strlen(t->text[k] ? t->text[k] : "");
                else
                    l = fmt_cell(cell, sizeof cell, t->num[k]);
                if (l > w[i])
                    w[i] = l;
            }
        struct lbuf l;
        lb_init(&l, out);
        for (int i = 0; i < nc; i++)
            padded(&l, i, t->is_text[i] ? -w[i] : w[i], t->names[i]);
        lb_put(&l, "\n", 1);
        for (int r = 0; r < t->nrow; r++) {
            for (int i = 0; i < nc; i++) {
                const long k = (long)r * nc + i;
                if (t->is_text[i]) {
                    padded(&l, i, -w[i], t->text[k] ? t->text[k] : "");
                } else {
                    fmt_cell(cell, sizeof cell, t->num[k]);
                    padded(&l, i, w[i], cell);
                }
            }
            lb_put(&l, "\n", 1);
        }
        lb_flush(&l);
        free(w);
    }
}

/* streamed tables ------------------------------------------------------ */

void stream_begin(struct stream *st, FILE *fp, enum cli_format f, int ncol,
                  const char *const *names)
{
    st->fp = fp;
    st->format = f == FMT_JSON ? FMT_JSON : FMT_CSV;
    st->ncol = ncol;
    st->names = names;
    st->nrow = 0;
    st->async = NULL;
    if (st->format == FMT_CSV) {
        for (int i = 0; i < ncol; i++) {
            if (i)
                fputc(',', fp);
            fputs(names[i], fp);
        }
        fputc('\n', fp);
    } else {
        fputs("[\n", fp);
    }
}

/* row number `index` (from 0) of the table, written to st->fp */
static void put_row(const struct stream *st, long index, const double *v)
{
    FILE *fp = st->fp;
    if (st->format == FMT_CSV) {
        /* the row in one stdio call (a history has 35 columns and
         * thousands of rows) */
        struct lbuf l;
        lb_init(&l, fp);
        for (int i = 0; i < st->ncol; i++) {
            char b[NUMFMT_MAX];
            if (i)
                lb_put(&l, ",", 1);
            lb_put(&l, b, (size_t)csv_cell(b, v[i]));
        }
        lb_put(&l, "\n", 1);
        lb_flush(&l);
    } else {
        struct lbuf l;
        lb_init(&l, fp);
        lb_str(&l, index ? ",\n  {" : "  {");
        for (int i = 0; i < st->ncol; i++) {
            lb_json_key(&l, i, st->names[i]);
            json_number(&l, v[i]);
        }
        lb_put(&l, "}", 1);
        lb_flush(&l);
    }
}

/* The writer thread's queue: NBLOCK blocks of BLOCK_ROWS rows.  The
 * caller fills block cur = (head + queued) % NBLOCK, taken when it last
 * submitted, which is never one the writer is on while queued < NBLOCK
 * (the writer takes only queued blocks); it waits when all are queued. */
#define BLOCK_ROWS 128
#define NBLOCK 4
struct stream_async {
    pthread_t thread;
    pthread_mutex_t mu;
    pthread_cond_t cv; /* on every change of queued or done */
    double *rows;      /* NBLOCK * BLOCK_ROWS * ncol */
    int nrows[NBLOCK];
    int head, queued;  /* under mu */
    int cur, fill;     /* the caller's: its block, the rows in it */
    int done;          /* under mu: no more blocks */
    atomic_int failed; /* the writer's ferror so far */
};

static double *block_rows(const struct stream *st, int b)
{
    return st->async->rows + (size_t)b * BLOCK_ROWS * (size_t)st->ncol;
}

static void *writer(void *arg)
{
    struct stream *st = arg;
    struct stream_async *a = st->async;
    long index = 0;
    for (;;) {
        pthread_mutex_lock(&a->mu);
        while (a->queued == 0 && !a->done)
            pthread_cond_wait(&a->cv, &a->mu);
        if (a->queued == 0) {
            pthread_mutex_unlock(&a->mu);
            break;
        }
        const int b = a->head, n = a->nrows[b];
        pthread_mutex_unlock(&a->mu);
        const double *v = block_rows(st, b);
        for (int r = 0; r < n; r++, index++)
            put_row(st, index, v + (size_t)r * (size_t)st->ncol);
        if (ferror(st->fp))
            atomic_store(&a->failed, 1);
        pthread_mutex_lock(&a->mu);
        a->head = (a->head + 1) % NBLOCK;
        a->queued--;
        pthread_cond_broadcast(&a->cv);
        pthread_mutex_unlock(&a->mu);
    }
    return NULL;
}

void stream_async(struct stream *st)
{
    if (st->async || st->nrow > 0)
        return;
    struct stream_async *a = calloc(1, sizeof *a);
    double *rows = calloc((size_t)NBLOCK * BLOCK_ROWS, (size_t)(st->ncol > 0 ? st->ncol : 1) * sizeof *rows);
    const int mu = a && rows && pthread_mutex_init(&a->mu, NULL) == 0;
    const int cv = mu && pthread_cond_init(&a->cv, NULL) == 0;
    if (cv) {
        a->rows = rows;
        atomic_init(&a->failed, 0);
        st->async = a;
        if (pthread_create(&a->thread, NULL, writer, st) == 0)
            return;
        st->async = NULL;
    }
    /* no thread: the stream stays synchronous */
    if (cv)
        pthread_cond_destroy(&a->cv);
    if (mu)
        pthread_mutex_destroy(&a->mu);
    free(rows);
    free(a);
}

/* the caller's filled block to the writer; waits for a free one */
static void submit(struct stream *st)
{
    struct stream_async *a = st->async;
    pthread_mutex_lock(&a->mu);
    a->nrows[(a->head + a->queued) % NBLOCK] = a->fill;
    a->queued++;
    pthread_cond_broadcast(&a->cv);
    while (a->queued == NBLOCK)
        pthread_cond_wait(&a->cv, &a->mu);
    a->cur = (a->head + a->queued) % NBLOCK;
    pthread_mutex_unlock(&a->mu);
    a->fill = 0;
}

void stream_row(struct stream *st, const double *v)
{
    struct stream_async *a = st->async;
    if (!a) {
        put_row(st, st->nrow, v);
    } else {
        memcpy(block_rows(st, a->cur) + (size_t)a->fill * (size_t)st->ncol, v,
               (size_t)st->ncol * sizeof *v);
        if (++a->fill == BLOCK_ROWS)
            submit(st);
    }
    st->nrow++;
}

int stream_failed(const struct stream *st)
{
    return st->async ? atomic_load(&st->async->failed) : ferror(st->fp) != 0;
}

void stream_end(struct stream *st)
{
    struct stream_async *a = st->async;
    if (a) {
        if (a->fill > 0)
            submit(st);
        pthread_mutex_lock(&a->mu);
        a->done = 1;
        pthread_cond_broadcast(&a->cv);
        pthread_mutex_unlock(&a->mu);
        pthread_join(a->thread, NULL);
        pthread_cond_destroy(&a->cv);
        pthread_mutex_destroy(&a->mu);
        free(a->rows);
        free(a);
        st->async = NULL;
    }
    if (st->format == FMT_JSON)
        fputs(st->nrow ? "\n]\n" : "]\n", st->fp);
}

void cli_mkdir(const struct cli *c, const char *dir)
{
    /* DIR only: a missing parent is an error, not a chain to create */
    if (mkdir(dir, 0777) != 0 && errno != EEXIST)
        cli_die(c, "-o %s: cannot create the directory: %s", dir, strerror(errno));
    struct stat st;
    if (stat(dir, &st) != 0 || !S_ISDIR(st.st_mode))
        cli_die(c, "-o %s: exists and is not a directory", dir);
}

/* atomic output ------------------------------------------------------- */

/* The file a path names after following every symbolic link (the link
 * itself stays a link: we write to what it points to), into out; 0 on
 * success, with *exists and *st (of what out names: lstat of a file that
 * is not a link is its stat).  A dangling link resolves to the missing
 * file it names. */
static int follow_links(const char *path, char *out, size_t n, int *exists, struct stat *st)
{
    char cur[4096], link[4096];
    if ((size_t)cli_join(cur, sizeof cur, path, "", "") >= sizeof cur) {
        errno = ENAMETOOLONG;
        return -1;
    }
    for (int depth = 0; depth < 40; depth++) {
        *exists = lstat(cur, st) == 0;
        if (!*exists || !S_ISLNK(st->st_mode)) {
            if ((size_t)cli_join(out, n, cur, "", "") >= n) {
                errno = ENAMETOOLONG;
                return -1;
            }
            return 0;
        }
        const ssize_t l = readlink(cur, link, sizeof link - 1);
        if (l < 0)
            return -1;
        link[l] = '\0';
        if (link[0] == '/') {
            snprintf(cur, sizeof cur, "%s", link);
        } else {
            char *slash = strrchr(cur, '/');
            const size_t head = slash ? (size_t)(slash + 1 - cur) : 0;
            if (head + (size_t)l + 1 > sizeof cur) {
                errno = ENAMETOOLONG;
                return -1;
            }
            memcpy(cur + head, link, (size_t)l + 1);
        }
    }
    errno = ELOOP;
    return -1;
}

#define OUT_BUFSIZE 65536

/* real.tmp.XXXXXX into tmp (n bytes), six random letters and digits,
 * new ones each call; -1 (ENAMETOOLONG) where it does not fit.  The
 * letters come from a generator seeded once from the clock, the process
 * id and the address space (the names only need not to collide; O_EXCL
 * and mkdir make them safe). */
static int tmp_name(char *tmp, size_t n, const char *real)
{
    static const char az[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
    static uint64_t state;
    if (!state) {
        struct timespec ts;
        clock_gettime(CLOCK_REALTIME, &ts);
        state = ((uint64_t)ts.tv_sec << 30) ^ (uint64_t)ts.tv_nsec ^ ((uint64_t)getpid() << 20)
            ^ (uint64_t)(uintptr_t)&ts;
    }
    uint64_t z = (state += 0x9e3779b97f4a7c15ULL); /* splitmix64 */
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    char sfx[7];
    for (int k = 0; k < 6; k++, z /= 62)
        sfx[k] = az[z % 62];
    sfx[6] = '\0';
    if ((size_t)cli_join(tmp, n, real, ".tmp.", sfx) >= n) {
        errno = ENAMETOOLONG;
        return -1;
    }
    return 0;
}

/* A new file beside o->real, tmp_name's, opened for writing with O_CREAT
 * | O_EXCL (fopen's "x") and O_CLOEXEC ("e"), each name published in o's
 * live slot (live_reserve) before it is created; another name where one
 * exists; NULL and errno if none can be made. */
static void live_publish(struct out *o);
static FILE *open_exclusive(struct out *o)
{
    for (int attempt = 0; attempt < 100; attempt++) {
        if (tmp_name(o->tmp, sizeof o->tmp, o->real) != 0)
            return NULL;
        live_publish(o);
        FILE *fp = fopen(o->tmp, "wxe");
        if (fp || errno != EEXIST)
            return fp;
    }
    errno = EEXIST;
    return NULL;
}

/* What an unfinished run leaves behind: the temporaries of the files it
 * has open (out_open's, until out_commit renames or out_abort removes
 * them) and the staged directory (cli_stage_dir, until cli_stage_commit
 * puts it in place).  Both are removed at exit, and on a signal that
 * would end the process (SIGINT, SIGTERM, SIGHUP, SIGPIPE; one the
 * parent has set to be ignored stays ignored), which then ends it as
 * the signal would have.  The handler only uses async-signal-safe calls
 * (unlink, getdents64, unlinkat, rmdir, write) on names and a directory
 * descriptor kept ready in static storage; a slot's first byte is set
 * last and cleared first, so that the handler never reads half a name. */
#define LIVE_MAX 16
static struct {
    char tmp[4200];
    char target[4096];
    const char *opt; /* the option named in the message: "-o", "--plot" */
} live[LIVE_MAX];
/* a child writing some of the temporaries (gnuplot), 0: none */
static volatile pid_t live_child;
/* The outputs the run will write and has not finished (cli_pending):
 * named on a stop signal, each once (one whose temporary is in live says
 * so with it); in use while target[0] is set, published as live's are */
#define PENDING_MAX 4
static struct {
    char target[4096];
    char note[200]; /* after the signal's name, or "" */
} pending[PENDING_MAX];
/* the staged directory, a descriptor of it, and its target */
static char staged_dir[4200], staged_target[4096];
static int staged_fd = -1;

/* Removes every entry of the directory fd (a flat directory: this run's
 * files), async-signal-safe on Linux (the getdents64 system call; the
 * entries are read again until a pass finds none, as removing entries
 * while reading may skip some). */
static void clear_dir(int fd)
{
#if defined(__linux__) && defined(SYS_getdents64)
    for (int pass = 0; pass < 64; pass++) {
        if (lseek(fd, 0, SEEK_SET) != 0)
            return;
        int found = 0;
        _Alignas(8) char buf[8192];
        long n;
        while ((n = syscall(SYS_getdents64, fd, buf, sizeof buf)) > 0)
            for (long off = 0; off < n;) {
                /* struct linux_dirent64: ino (8), off (8), reclen (2), type (1), name */
                unsigned short reclen;
                memcpy(&reclen, buf + off + 16, sizeof reclen);
                const char *name = buf + off + 19;
                if (strcmp(name, ".") && strcmp(name, "..") && unlinkat(fd, name, 0) == 0)
                    found = 1;
                off += reclen;
            }
        if (!found)
            return;
    }
#else
    /* elsewhere at exit only (opendir allocates: not in a signal handler) */
    DIR *d = fdopendir(dup(fd));
    if (!d)
        return;
    for (struct dirent *e; (e = readdir(d));)
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, ".."))
            unlinkat(fd, e->d_name, 0);
    closedir(d);
#endif
}

/* s appended to b (n bytes, NUL-terminated) at *at; async-signal-safe */
static void put(char *b, size_t n, size_t *at, const char *s)
{
    while (*s && *at + 1 < n)
        b[(*at)++] = *s++;
    b[*at] = '\0';
}

/* "PROG: OPT TARGET: not written (WHY)\n" on stderr (OPT: -o, --plot);
 * async-signal-safe */
static void not_written(const char *opt, const char *target, const char *why)
{
    char b[4400];
    size_t at = 0;
    put(b, sizeof b, &at, exit_prog);
    put(b, sizeof b, &at, ": ");
    put(b, sizeof b, &at, opt);
    put(b, sizeof b, &at, " ");
    put(b, sizeof b, &at, target);
    put(b, sizeof b, &at, ": not written (");
    put(b, sizeof b, &at, why);
    put(b, sizeof b, &at, ")\n");
    if (write(STDERR_FILENO, b, at) < 0)
        return; /* nothing more to say */
}

/* The staged directory and its files removed, and its target named
 * with why (n bytes, len of them used); async-signal-safe. */
static void unstage(char *why, size_t n, size_t len)
{
    clear_dir(staged_fd);
    rmdir(staged_dir);
    staged_dir[0] = '\0';
    put(why, n, &len, "; the files written so far are removed with the staging directory");
    not_written("-o", staged_target, why);
}

/* The leftovers removed, each target named with why (sig: the signal
 * that stops the run, or 0 at exit). */
static void remove_leftovers(int sig)
{
    const char *name = sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM"
                     : sig == SIGHUP ? "SIGHUP" : sig == SIGPIPE ? "SIGPIPE" : NULL;
    char why[200];
    size_t at = 0;
    why[0] = '\0';
    if (name) {
        put(why, sizeof why, &at, "stopped by ");
        put(why, sizeof why, &at, name);
    } else {
        put(why, sizeof why, &at, "the run did not finish");
    }
    /* a child that writes temporaries stopped first: it would make them again */
    const pid_t child = live_child;
    if (child > 0) {
        kill(child, SIGKILL);
        while (waitpid(child, NULL, 0) < 0 && errno == EINTR)
            continue;
        live_child = 0;
    }
    /* a temporary that is gone was renamed into place (or not created
     * yet): its file is written, or its pending entry below names it */
    for (int i = 0; i < LIVE_MAX; i++)
        if (live[i].tmp[0]) {
            const int gone = unlink(live[i].tmp) != 0 && errno == ENOENT;
            live[i].tmp[0] = '\0';
            int named = 0; /* by its pending entry, below */
            for (int k = 0; k < PENDING_MAX && name; k++)
                named |= pending[k].target[0] && !strcmp(pending[k].target, live[i].target);
            if (!gone && !named)
                not_written(live[i].opt, live[i].target, why);
        }
    /* an output the signal stops before it is written (its temporary
     * removed above, not begun yet, or written in place) */
    for (int i = 0; i < PENDING_MAX && name; i++) {
        if (!pending[i].target[0])
            continue;
        char w[sizeof why + sizeof pending[i].note];
        size_t n = 0;
        put(w, sizeof w, &n, why);
        put(w, sizeof w, &n, pending[i].note);
        not_written("-o", pending[i].target, w);
        pending[i].target[0] = '\0';
    }
    /* the same for the staged directory: if its name no longer names
     * what staged_fd is, it was put in place, and its files are kept */
    struct stat a, b;
    if (staged_dir[0] && fstat(staged_fd, &a) == 0 && lstat(staged_dir, &b) == 0
        && a.st_dev == b.st_dev && a.st_ino == b.st_ino)
        unstage(why, sizeof why, at);
}

static void at_exit_leftovers(void) { remove_leftovers(0); }

static void on_stop_signal(int sig)
{
    const int e = errno;
    remove_leftovers(sig);
    errno = e;
    raise(sig); /* blocked until this returns; then, reset, the signal's own end */
}

/* the removal at exit and on the stop signals, registered once */
static void guard_leftovers(const struct cli *c)
{
    static int done;
    if (done)
        return;
    done = 1;
    if (atexit(at_exit_leftovers) != 0)
        cli_die(c, "cannot register the removal of unfinished outputs at exit");
    static const int sigs[] = {SIGINT, SIGTERM, SIGHUP, SIGPIPE};
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_stop_signal;
    sa.sa_flags = SA_RESETHAND; /* the second of a signal ends the run as it would */
    sigemptyset(&sa.sa_mask);
    for (size_t k = 0; k < sizeof sigs / sizeof sigs[0]; k++)
        sigaddset(&sa.sa_mask, sigs[k]); /* one handler at a time */
    for (size_t k = 0; k < sizeof sigs / sizeof sigs[0]; k++) {
        struct sigaction old;
        if (sigaction(sigs[k], NULL, &old) == 0 && old.sa_handler != SIG_IGN)
            sigaction(sigs[k], &sa, NULL);
    }
}

/* src copied into dst for the handler: its first byte last (NUL-terminated
 * before the handler can see it) */
static void publish(char *dst, const char *src)
{
    memcpy(dst + 1, src + 1, strlen(src)); /* with the NUL */
    atomic_signal_fence(memory_order_seq_cst);
    dst[0] = src[0];
}

void cli_pending(const struct cli *c, const char *target, const char *note)
{
    if (!target || !target[0] || !strcmp(target, "-"))
        return;
    /* published before the handler is installed: a signal that finds the
     * handler finds the entry (the other order left a window in which a
     * stop named nothing) */
    for (int i = 0; i < PENDING_MAX; i++)
        if (!pending[i].target[0]) {
            snprintf(pending[i].note, sizeof pending[i].note, "%s", note ? note : "");
            char t[sizeof pending[i].target];
            snprintf(t, sizeof t, "%s", target);
            publish(pending[i].target, t);
            break;
        }
    guard_leftovers(c);
}

/* target's pending entry (cli_pending) dropped: its output is finished */
static void pending_drop(const char *target)
{
    if (!target)
        return;
    for (int i = 0; i < PENDING_MAX; i++)
        if (pending[i].target[0] && !strcmp(pending[i].target, target))
            pending[i].target[0] = '\0';
    atomic_signal_fence(memory_order_seq_cst);
}

/* A slot of live for o's temporary, taken before the temporary exists
 * (o->live; its tmp published by live_publish before each attempt to
 * create it), so that a stop signal between the creation and its record
 * cannot leave it behind; until live_drop */
static void live_reserve(struct out *o, const struct cli *c)
{
    guard_leftovers(c);
    for (int i = 0; i < LIVE_MAX; i++)
        if (!live[i].tmp[0] && !live[i].target[0]) {
            snprintf(live[i].target, sizeof live[i].target, "%s", o->target);
            live[i].opt = o->opt;
            o->live = i;
            return;
        }
    cli_die(c, "%s %s: more than %d output files open at once", o->opt, o->target, LIVE_MAX);
}

/* the name about to be created, o->tmp, in o's slot (the handler may
 * find it not created yet: nothing to remove then) */
static void live_publish(struct out *o)
{
    live[o->live].tmp[0] = '\0';
    atomic_signal_fence(memory_order_seq_cst);
    publish(live[o->live].tmp, o->tmp);
}

static void live_drop(struct out *o)
{
    if (o->live >= 0) {
        live[o->live].tmp[0] = '\0';
        atomic_signal_fence(memory_order_seq_cst);
        live[o->live].target[0] = '\0';
    }
    atomic_signal_fence(memory_order_seq_cst);
    o->live = -1;
}

void cli_live_child(const struct cli *c, pid_t pid)
{
    guard_leftovers(c);
    atomic_signal_fence(memory_order_seq_cst);
    live_child = pid;
    atomic_signal_fence(memory_order_seq_cst);
}

const char *cli_stage_dir(const struct cli *c, const char *dir)
{
    struct stat st;
    if (!dir[0] || lstat(dir, &st) == 0 || errno != ENOENT) {
        cli_mkdir(c, dir); /* there (or no name): its checks, or its error */
        /* its files are replaced one by one: a stop names it, until
         * cli_stage_commit */
        cli_pending(c, dir, "; the files written so far are in it, the others as they were");
        snprintf(staged_target, sizeof staged_target, "%s", dir); /* for cli_stage_commit */
        return NULL;
    }
    /* the target without its trailing slashes ("out/" is out, and its
     * staging directory out.tmp.XXXXXX beside it) */
    size_t len = strlen(dir);
    while (len > 1 && dir[len - 1] == '/')
        len--;
    char target[sizeof staged_target];
    if (len >= sizeof target)
        cli_die(c, "-o %s: the path is too long", dir);
    memcpy(target, dir, len);
    target[len] = '\0';
    guard_leftovers(c);
    char name[sizeof staged_dir];
    if (tmp_name(name, sizeof name, target) != 0)
        cli_die(c, "-o %s: the path is too long", dir);
    /* 0777 less the umask, as mkdir makes DIR */
    for (int attempt = 1; mkdir(name, 0777) != 0; attempt++)
        if (errno != EEXIST || attempt == 100 || tmp_name(name, sizeof name, target) != 0)
            cli_die(c, "-o %s: cannot create the directory: %s", dir, strerror(errno));
    memcpy(staged_target, target, len + 1);
    staged_fd = open(name, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (staged_fd < 0) {
        const int e = errno;
        rmdir(name);
        cli_die(c, "-o %s: cannot open the staging directory %s: %s", dir, name, strerror(e));
    }
    publish(staged_dir, name);
    return staged_dir;
}

int cli_stage_commit(const struct cli *c)
{
    if (!staged_dir[0]) { /* a DIR that was there: written in place */
        pending_drop(staged_target);
        return 0;
    }
    if (rename(staged_dir, staged_target) != 0) {
        const int e = errno;
        fprintf(stderr, "%s: -o %s: cannot put the written directory in place: %s%s\n", c->prog,
                staged_target, strerror(e),
                e == ENOTEMPTY || e == EEXIST || e == ENOTDIR
                    ? " (it was made by another while this run wrote it)" : "");
        char why[200] = "";
        size_t at = 0;
        put(why, sizeof why, &at, "it could not be put in place");
        unstage(why, sizeof why, at);
        return -1;
    }
    staged_dir[0] = '\0';
    atomic_signal_fence(memory_order_seq_cst);
    close(staged_fd);
    staged_fd = -1;
    return 0;
}

/* out's file with our own buffer (stdio would fstat the file to size
 * one, and most files then go in one write), and its lock: the file is
 * this thread's alone, its lock taken once, and the thousands of stdio
 * calls that write it only count it (each takes and releases it with
 * atomic operations otherwise) */
static FILE *buffered(struct out *o)
{
    o->buf = malloc(OUT_BUFSIZE);
    if (o->buf)
        setvbuf(o->fp, o->buf, _IOFBF, OUT_BUFSIZE);
    flockfile(o->fp);
    o->locked = 1;
    return o->fp;
}

/* o for target, nothing opened yet; opt names it in messages */
static void out_reset(struct out *o, const char *target, const char *opt)
{
    o->target = target;
    o->opt = opt;
    o->tmp[0] = '\0';
    o->direct = 0;
    o->buf = NULL;
    o->locked = 0;
    o->staged = 0;
    o->live = -1;
}

/* a new file for o->real: its temporary created exclusively (O_EXCL:
 * never through a link, never over another's file) as 0666 less the
 * umask, like any program's output, in one open (mkstemp, fchmod and
 * fdopen's fcntl were three system calls a file) */
static FILE *create_new(struct out *o, const struct cli *c, const char *name)
{
    live_reserve(o, c);
    o->fp = open_exclusive(o);
    if (!o->fp) {
        const int e = errno;
        live_drop(o);
        cli_die(c, "%s %s: cannot create a temporary file beside it: %s", o->opt, name,
                strerror(e));
    }
    return buffered(o);
}

/* out_open for path, named opt in messages */
static FILE *open_target(struct out *o, const struct cli *c, const char *path, const char *opt)
{
    out_reset(o, path, opt);
    if (!path || !strcmp(path, "-")) {
        o->fp = stdout;
        o->target = NULL;
        return o->fp;
    }
    struct stat st;
    int exists;
    if (follow_links(path, o->real, sizeof o->real, &exists, &st) != 0)
        cli_die(c, "%s %s: cannot resolve the path (following its links): %s", opt, path,
                strerror(errno));
    if (exists && S_ISDIR(st.st_mode))
        cli_die(c, "%s %s: is a directory (expected a file)", opt, path);
    if (exists && !S_ISREG(st.st_mode)) {
        /* a device, a FIFO, a socket: write to it as it is, never rename over it */
        o->fp = fopen(o->real, "w");
        if (!o->fp)
            cli_die(c, "%s %s: cannot open it for writing: %s", opt, path, strerror(errno));
        o->direct = 1;
        return o->fp;
    }
    if (!exists)
        return create_new(o, c, path);
    /* a replaced file keeps its mode */
    live_reserve(o, c);
    o->fp = open_exclusive(o);
    if (!o->fp) {
        const int e = errno;
        live_drop(o);
        cli_die(c, "%s %s: cannot create a temporary file beside it: %s", opt, path, strerror(e));
    }
    if (fchmod(fileno(o->fp), st.st_mode & 07777) != 0) { /* before anything is written */
        const int e = errno;
        fclose(o->fp);
        unlink(o->tmp);
        live_drop(o);
        cli_die(c, "%s %s: cannot set the file mode: %s", opt, path, strerror(e));
    }
    return buffered(o);
}

FILE *out_open(struct out *o, const struct cli *c)
{
    return open_target(o, c, c->output, "-o");
}

/* a file of the staging directory, under its own name: no temporary to
 * rename (the directory is the temporary; nothing but this run's own
 * files can be in it) and no name to resolve, two system calls a file
 * fewer than out_open's; a file that fails is removed (out_commit) */
static FILE *out_open_staged(struct out *o, const struct cli *c, const char *path,
                             const char *opt)
{
    out_reset(o, path, opt);
    o->staged = 1;
    /* created exclusively (never through a link), 0666 less the umask;
     * a file of the same name can only be this run's own: replaced */
    o->fp = fopen(path, "wxe");
    if (!o->fp && errno == EEXIST && unlink(path) == 0)
        o->fp = fopen(path, "wxe");
    if (!o->fp)
        cli_die(c, "%s %s: cannot create it: %s", opt, path, strerror(errno));
    return buffered(o);
}

FILE *out_open_as(struct out *o, const struct cli *c, const char *path, const char *opt)
{
    const size_t n = strlen(staged_dir);
    if (n && !strncmp(path, staged_dir, n) && path[n] == '/')
        return out_open_staged(o, c, path, opt);
    return open_target(o, c, path, opt);
}

FILE *out_open_path(struct out *o, const struct cli *c, const char *path)
{
    return out_open_as(o, c, path, "-o");
}

void out_detach(struct out *o)
{
    if (!o->target || !o->fp)
        return;
    out_unlock(o);
    fclose(o->fp); /* nothing written: nothing to fail */
    o->fp = NULL;
    free(o->buf);
    o->buf = NULL;
}

const char *out_name(const struct out *o)
{
    return o->direct || o->staged ? o->target : o->tmp;
}

void out_unlock(struct out *o)
{
    if (o->locked)
        funlockfile(o->fp);
    o->locked = 0;
}

/* The files this run wrote into a directory (cli_track_dir): the part of
 * each committed target after "WDIR/", and those noted (cli_track_note) */
static char track_prefix[4200];
static size_t track_len;
static char **track_names;
static size_t track_n, track_cap;

void cli_track_dir(const char *wdir)
{
    track_len = (size_t)cli_join(track_prefix, sizeof track_prefix, wdir, "/", "");
    if (track_len >= sizeof track_prefix)
        track_len = 0; /* cli_path refuses such paths anyway */
}

void cli_track_note(const char *name)
{
    if (track_n == track_cap) {
        track_cap = track_cap ? 2 * track_cap : 256;
        char **t = realloc(track_names, track_cap * sizeof *t);
        if (!t) {
            fprintf(stderr, "%s: out of memory\n", exit_prog);
            exit(2);
        }
        track_names = t;
    }
    if (!(track_names[track_n++] = strdup(name))) {
        fprintf(stderr, "%s: out of memory\n", exit_prog);
        exit(2);
    }
}

static void track_target(const char *target)
{
    if (track_len && target && !strncmp(target, track_prefix, track_len)
        && !strchr(target + track_len, '/'))
        cli_track_note(target + track_len);
}

static int cmp_str(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

int cli_track_finish(const struct cli *c, const char *wdir, const char *manifest, int existed)
{
    qsort(track_names, track_n, sizeof *track_names, cmp_str);
    char path[4400];
    cli_path(c, path, sizeof path, wdir, "/", manifest);
    int rc = 0;
    FILE *in = existed ? fopen(path, "re") : NULL;
    if (in) {
        char line[4200];
        while (fgets(line, sizeof line, in)) {
            const size_t len = strcspn(line, "\n");
            if (line[len] != '\n' && !feof(in)) { /* longer than any name of ours */
                int ch;
                while ((ch = fgetc(in)) != EOF && ch != '\n')
                    ;
                continue;
            }
            line[len] = '\0';
            const char *key = line;
            /* only a plain name of this directory, never the list itself */
            if (!line[0] || line[0] == '#' || strchr(line, '/') || !strcmp(line, ".")
                || !strcmp(line, "..") || !strcmp(line, manifest)
                || (track_n && bsearch(&key, track_names, track_n, sizeof *track_names, cmp_str)))
                continue;
            char old[4400];
            struct stat st;
            if ((size_t)cli_join(old, sizeof old, wdir, "/", line) >= sizeof old
                || lstat(old, &st) != 0 || !S_ISREG(st.st_mode))
                continue; /* gone already, or no file of ours (a directory, a link) */
            if (unlink(old) != 0) {
                fprintf(stderr, "%s: -o %s: cannot remove %s, a file of an earlier run that "
                                "this one does not write: %s\n", c->prog, wdir, line,
                        strerror(errno));
                rc = -1;
            }
        }
        fclose(in);
    }
    /* the new list: this run's files */
    struct out o;
    FILE *fp = out_open_path(&o, c, path);
    fprintf(fp, "# the files %s wrote here; a later %s -o into this directory removes those "
                "of them it does not write (and never another file)\n", c->prog, c->prog);
    for (size_t i = 0; i < track_n; i++)
        if (!i || strcmp(track_names[i], track_names[i - 1]))
            fprintf(fp, "%s\n", track_names[i]);
    if (out_commit(&o, c) != 0)
        rc = -1;
    for (size_t i = 0; i < track_n; i++)
        free(track_names[i]);
    free(track_names);
    track_names = NULL;
    track_n = track_cap = 0;
    track_len = 0;
    return rc;
}

int out_commit(struct out *o, const struct cli *c)
{
    pending_drop(o->target);
    if (!o->target) { /* reported at exit (close_stdout) */
        if (fflush(stdout) != 0)
            note_write_error(stdout, errno);
        return ferror(stdout) ? -1 : 0;
    }
    out_unlock(o);
    /* a detached file (out_detach) is written by another: nothing to close */
    const int e_before = errno;
    int bad = 0, e0 = e_before;
    if (o->fp) {
        const int had = ferror(o->fp) != 0;
        const int recorded = forget_write_error(o->fp);
        errno = 0;
        const int close_bad = fclose(o->fp) != 0;
        bad = had || close_bad;
        e0 = write_errno(close_bad, errno, recorded, e_before);
    }
    o->fp = NULL;
    free(o->buf);
    o->buf = NULL;
    if (o->direct || o->staged) {
        if (bad) {
            if (o->staged)
                unlink(o->target); /* nothing half-written */
            fprintf(stderr, "%s: %s %s: write error: %s\n", c->prog, o->opt, o->target,
                    strerror(e0));
            return -1;
        }
        track_target(o->target);
        return 0;
    }
    if (bad || rename(o->tmp, o->real) != 0) {
        const int e = bad ? e0 : errno;
        unlink(o->tmp);
        live_drop(o);
        fprintf(stderr, "%s: %s %s: cannot write: %s\n", c->prog, o->opt, o->target, strerror(e));
        return -1;
    }
    live_drop(o);
    track_target(o->target);
    return 0;
}

void out_abort(struct out *o)
{
    if (!o->target)
        return;
    pending_drop(o->target);
    if (o->fp) {
        out_unlock(o);
        forget_write_error(o->fp);
        fclose(o->fp);
    }
    o->fp = NULL;
    free(o->buf);
    o->buf = NULL;
    if (o->staged)
        unlink(o->target);
    else if (!o->direct)
        unlink(o->tmp);
    live_drop(o);
}
