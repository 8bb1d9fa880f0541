/* Shared app plumbing; see cli.h. */
#include "cli.h"
#include "numfmt.h"
#include "writeerr.h"
#include "tables.h"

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

const char *cli_exit_prog = "jetpack";

const char **sets_held; /* the --set list lives as long as the process (reachable) */
/* the model too, until the app frees it: reachable at a cli_die however
 * the compiler keeps the app's own pointer (LeakSanitizer) */
struct jp_model *model_held;
/* At exit: the standard output was written in full, or one line says why
 * and the status is 2 (a full disk, a closed pipe). */
static void close_stdout(void)
{
    const int e_before = errno;
    errno = 0;
    const int flush_bad = fflush(stdout) != 0;
    const int e = errno;
    const int bad = flush_bad || ferror(stdout);
    const int recorded = cli_forget_write_error(stdout);
    errno = 0;
    const int close_bad = fclose(stdout) != 0;
    const int e_close = errno;
    if (close_bad || bad) {
        fprintf(stderr, "%s: write error on standard output: %s\n", cli_exit_prog,
                strerror(bad ? cli_write_errno(flush_bad, e, recorded, e_before)
                             : cli_write_errno(1, e_close, 0, 0)));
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
    cli_exit_prog = c->prog;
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

