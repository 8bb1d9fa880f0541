/* apps/common/plot.c, as plot.h promises: plot_string's text is, for
 * gnuplot, the string itself (quotes, line breaks, control bytes, | < `
 * ~ -, checked by gnuplot's own print), plot_path's names are those very
 * files (gnuplot's stats reads each, never a pipe, standard input or a
 * home directory), plot_source and plot_output refuse what cannot be read
 * back or renamed over, and plot_style searches $JETPACK_PLOT_PATH first
 * (':'-separated, empty entries and non-files skipped), then the source
 * tree's apps/plots for a program of the build tree, else the installed
 * DATADIR/jetpack/plots found from the program's own place (this test
 * copied out of the build tree), dying with the directories searched.
 * Everything under a mkdtemp directory removed at the end. */
#define _GNU_SOURCE
#include <errno.h>
#include <ftw.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "check.h"
#include "childrun.h"

#include "cli.h"
#include "plot.h"

static struct cli c;
static char top[4096];

#define CHECK_STR(got, want, what) \
    CHECK(!strcmp((got), (want)), "%s: '%s', expected '%s'", what, (got), (want))

/* what f writes for s, as a string */
static const char *written(void (*f)(FILE *, const char *), const char *s)
{
    static char out[4][1024];
    static int k;
    char *buf = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&buf, &len);
    f(fp, s);
    fclose(fp);
    char *o = out[k++ % 4];
    snprintf(o, 1024, "%s", buf);
    free(buf);
    return o;
}

static void put_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    if (!f || fputs(text, f) < 0 || fclose(f) != 0) {
        perror(path);
        exit(99);
    }
}

static char *slurp(const char *path)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return strdup("(missing)");
    char *b = calloc(1, 65536);
    const size_t n = fread(b, 1, 65535, f);
    b[n] = '\0';
    fclose(f);
    return b;
}

/* gnuplot run in dir on script: its standard output; -1 if it fails */
static int gnuplot(const char *dir, const char *script, char **out)
{
    char sp[4400], op[4400], cmd[13400];
    snprintf(sp, sizeof sp, "%s/script.gp", top);
    snprintf(op, sizeof op, "%s/gnuplot.out", top);
    put_file(sp, script);
    snprintf(cmd, sizeof cmd, "cd '%s' && gnuplot < '%s' > '%s' 2>&1", dir, sp, op);
    const int rc = system(cmd);
    *out = slurp(op);
    return rc == 0 ? 0 : -1;
}

static const char *const hostile[] = {
    "plain",      "",           "a'b",       "''",          "new\nline",  "\n",
    "tab\there",  "cr\r",       "del\x7f",   "|echo 1",     "<echo 1",    "`echo 1`",
    "-",          "~",          "~root/x",   "$data",       "+",          "\"dq\"",
    "back\\slash", "\\012",     "x'.\"\\012\".'y", "'lead",     "'",          "a\n'b",
    "''x''",      "a''''b",     "'''",
};
#define NHOSTILE (sizeof hostile / sizeof hostile[0])

static void test_string(void)
{
    CHECK_STR(written(plot_string, ""), "''", "empty");
    CHECK_STR(written(plot_string, "a'b"), "'a''b'", "a quote doubled");
    CHECK_STR(written(plot_string, "a\nb"), "'a'.\"\\012\".'b'", "a line break");
    CHECK_STR(written(plot_string, "\n"), "\"\\012\"", "a line break alone");
    CHECK_STR(written(plot_string, "a\x01\x7f"), "'a'.\"\\001\".\"\\177\"", "control bytes, DEL");
    CHECK_STR(written(plot_string, "`cmd` |x <y"), "'`cmd` |x <y'", "no substitution in single quotes");
    /* a quote that starts a piece or follows a quote: gnuplot 5.4 reads
     * '''' as '' and a stray quote, so it is an escape of its own ("\047") */
    CHECK_STR(written(plot_string, "'q"), "\"\\047\".'q'", "a leading quote");
    CHECK_STR(written(plot_string, "a\n'b"), "'a'.\"\\012\".\"\\047\".'b'", "a quote after a line break");
    CHECK_STR(written(plot_string, "a''"), "'a'''.\"\\047\"", "a quote after a quote");
    /* gnuplot's own reading: print of each expression gives the string */
    char *script = calloc(1, 65536), *want = calloc(1, 65536);
    strcat(script, "set print '-'\n");
    for (size_t k = 0; k < NHOSTILE; k++) {
        strcat(script, "print '<<'.");
        strcat(script, written(plot_string, hostile[k]));
        strcat(script, ".'>>'\n");
        strcat(want, "<<");
        strcat(want, hostile[k]);
        strcat(want, ">>\n");
    }
    char *out;
    const int rc = gnuplot(top, script, &out);
    CHECK(rc == 0 && !strcmp(out, want), "gnuplot's print of plot_string: status %d\n--- got\n%s"
          "--- expected\n%s", rc, out, want);
    free(out);
    free(script);
    free(want);
}

static void test_path(void)
{
    CHECK_STR(written(plot_path, "/abs/x.csv"), "'/abs/x.csv'", "an absolute path");
    CHECK_STR(written(plot_path, "rel.csv"), "'rel.csv'", "a relative path of a letter");
    CHECK_STR(written(plot_path, "./x"), "'./x'", "./x");
    CHECK_STR(written(plot_path, "-"), "'./-'", "'-' (standard input for gnuplot)");
    CHECK_STR(written(plot_path, "-x"), "'./-x'", "a leading '-'");
    CHECK_STR(written(plot_path, "~/x"), "'./~/x'", "a leading '~' (a home directory)");
    CHECK_STR(written(plot_path, "<cat x"), "'./<cat x'", "a leading '<' (a pipe)");
    CHECK_STR(written(plot_path, "|x"), "'./|x'", "a leading '|'");
    CHECK_STR(written(plot_path, "+"), "'./+'", "'+'");
    CHECK_STR(written(plot_path, "$d"), "'./$d'", "a datablock's name");
    CHECK_STR(written(plot_path, "'q"), "'./''q'", "a leading quote");
    CHECK_STR(written(plot_path, "\nx"), "'./'.\"\\012\".'x'", "a leading line break");
    CHECK_STR(written(plot_path, ""), "'./'", "no name");
    /* gnuplot opens each as that very file: a file of 3 records each */
    char dir[4200];
    snprintf(dir, sizeof dir, "%s/data", top);
    mkdir(dir, 0777);
    char *script = calloc(1, 65536), *want = calloc(1, 65536);
    strcat(script, "set print '-'\n");
    int n = 0;
    for (size_t k = 0; k < NHOSTILE; k++) {
        if (!hostile[k][0] || !strcmp(hostile[k], "''") || strchr(hostile[k], '/'))
            continue;
        char p[4400];
        snprintf(p, sizeof p, "%s/%s", dir, hostile[k]);
        char rows[64];
        snprintf(rows, sizeof rows, "1\n2\n%d\n", 100 + (int)k);
        put_file(p, rows);
        strcat(script, "stats ");
        strcat(script, written(plot_path, hostile[k]));
        strcat(script, " using 1 nooutput\nprint STATS_records, int(STATS_max)\n");
        char line[64];
        snprintf(line, sizeof line, "3 %d\n", 100 + (int)k);
        strcat(want, line);
        n++;
    }
    /* gnuplot's print separates with a space: "3 1xx" */
    char *out;
    const int rc = gnuplot(dir, script, &out);
    CHECK(rc == 0 && !strcmp(out, want), "gnuplot's stats of plot_path's %d names: status %d\n"
          "--- got\n%s--- expected\n%s", n, rc, out, want);
    free(out);
    free(script);
    free(want);
}

static void test_refusals(void)
{
    char fifo[4200], reg[4200], want[9000];
    snprintf(fifo, sizeof fifo, "%s/fifo", top);
    snprintf(reg, sizeof reg, "%s/h.csv", top);
    mkfifo(fifo, 0600);
    put_file(reg, "t\n1\n");
    struct child ch;
    IN_CHILD(&ch, plot_source(&c, "--plot", "-"));
    CHECK_STR(ch.err, "jp-test: --plot draws from the file -o names: it cannot go with -o - "
              "(standard output); give -o FILE\n", "plot_source of -");
    CHECK(child_code(&ch) == 2, "plot_source of -: status %d", child_code(&ch));
    IN_CHILD(&ch, plot_source(&c, "--plot", NULL));
    CHECK(child_code(&ch) == 2, "plot_source of stdout: status %d", child_code(&ch));
    IN_CHILD(&ch, plot_source(&c, "--plot", fifo));
    snprintf(want, sizeof want, "jp-test: --plot: -o %s is not a regular file (a FIFO, a device or "
             "a directory): gnuplot reads the data back from the file; give -o FILE\n", fifo);
    CHECK(child_code(&ch) == 2 && !strcmp(ch.err, want), "plot_source of a FIFO: %d '%s'",
          child_code(&ch), ch.err);
    IN_CHILD(&ch, plot_source(&c, "--plot", "/dev/null"));
    CHECK(child_code(&ch) == 2, "plot_source of a device: status %d '%s'", child_code(&ch), ch.err);
    IN_CHILD(&ch, plot_source(&c, "--plot", top));
    CHECK(child_code(&ch) == 2, "plot_source of a directory: status %d '%s'", child_code(&ch), ch.err);
    IN_CHILD(&ch, plot_source(&c, "--plot", reg); plot_source(&c, "--plot", "/nonexistent/new.csv"));
    CHECK(child_code(&ch) == 0 && !ch.err[0], "plot_source of a file, a missing one: %d '%s'",
          child_code(&ch), ch.err);
    /* plot_output: a FIFO is refused; a file gets a temporary, in the script */
    IN_CHILD(&ch, {
        struct plot p;
        plot_begin(&p, &c, "--hq");
        plot_output(&p, fifo);
    });
    snprintf(want, sizeof want, "jp-test: --hq %s: exists and is not a regular file (a plot is "
             "drawn into a temporary beside it and renamed over it)\n", fifo);
    CHECK(child_code(&ch) == 2 && !strcmp(ch.err, want), "plot_output of a FIFO: %d '%s'",
          child_code(&ch), ch.err);
}

/* plot_style's load line for name, or its message (status 2) */
static void style(const char *env, const char *name, char *load, size_t n, int *status, char *err,
                  size_t errn)
{
    struct child ch;
    IN_CHILD(&ch, {
        if (env)
            setenv("JETPACK_PLOT_PATH", env, 1);
        else
            unsetenv("JETPACK_PLOT_PATH");
        struct plot p;
        plot_begin(&p, &c, "--plot");
        plot_style(&p, name);
        fclose(p.fp);
        fputs(p.text, stderr); /* the script, where the test reads it */
        free(p.text);
    });
    *status = child_code(&ch);
    snprintf(*status == 0 ? load : err, *status == 0 ? n : errn, "%s", ch.err);
}

static void test_style(int installed)
{
    char a[4200], b[4200], cdir[4200], env[13000], load[9000], err[9000], want[13000];
    snprintf(a, sizeof a, "%s/styles-a", top);
    snprintf(b, sizeof b, "%s/styles-b", top);
    snprintf(cdir, sizeof cdir, "%s/styles-c", top);
    if (!installed) {
        mkdir(a, 0777), mkdir(b, 0777), mkdir(cdir, 0777);
        char p[4400];
        snprintf(p, sizeof p, "%s/both.gp", a), put_file(p, "# a\n");
        snprintf(p, sizeof p, "%s/both.gp", b), put_file(p, "# b\n");
        snprintf(p, sizeof p, "%s/b-only.gp", b), put_file(p, "# b\n");
        snprintf(p, sizeof p, "%s/b-only.gp", a), mkdir(p, 0777); /* not a file: skipped */
    }
    int st;
    /* $JETPACK_PLOT_PATH in order, empty entries skipped */
    snprintf(env, sizeof env, ":%s::%s:", a, b);
    style(env, "both.gp", load, sizeof load, &st, err, sizeof err);
    snprintf(want, sizeof want, "load '%s/both.gp'\n", a);
    CHECK(st == 0 && !strcmp(load, want), "both.gp from a first: %d '%s' '%s'", st, load, err);
    snprintf(env, sizeof env, "%s:%s", b, a);
    style(env, "both.gp", load, sizeof load, &st, err, sizeof err);
    snprintf(want, sizeof want, "load '%s/both.gp'\n", b);
    CHECK(st == 0 && !strcmp(load, want), "both.gp from b first: %d '%s' '%s'", st, load, err);
    snprintf(env, sizeof env, "%s:%s", a, b);
    style(env, "b-only.gp", load, sizeof load, &st, err, sizeof err);
    snprintf(want, sizeof want, "load '%s/b-only.gp'\n", b);
    CHECK(st == 0 && !strcmp(load, want), "a directory of the name skipped: %d '%s' '%s'", st, load, err);
    /* the default directories after them: the source tree's for a program
     * of the build tree, the installed one found from the program's place */
    char def[9000];
    if (installed) {
        char exe[4096];
        const ssize_t l = readlink("/proc/self/exe", exe, sizeof exe - 1);
        exe[l > 0 ? l : 0] = '\0';
        *strrchr(exe, '/') = '\0';
        char rel[8400];
        snprintf(rel, sizeof rel, "%s/%s", exe, JP_TEST_PLOTS_REL_DIR);
        if (!realpath(rel, def))
            snprintf(def, sizeof def, "(no %s)", rel);
        style(cdir, "installed.gp", load, sizeof load, &st, err, sizeof err);
        snprintf(want, sizeof want, "load '%s/installed.gp'\n", def);
        CHECK(st == 0 && !strcmp(load, want), "installed.gp from the installed place: %d '%s' '%s'",
              st, load, err);
        snprintf(def + strlen(def), sizeof def - strlen(def), ":%s", JP_TEST_PLOTS_INSTALL_DIR);
    } else {
        snprintf(def, sizeof def, "%s", JP_TEST_PLOTS_SRC_DIR);
    }
    snprintf(env, sizeof env, "%s:%s", a, cdir);
    style(env, "nosuch.gp", load, sizeof load, &st, err, sizeof err);
    snprintf(want, sizeof want, "jp-test: --plot: the figure's style nosuch.gp is in none of the "
             "directories searched (%s:%s:%s; $JETPACK_PLOT_PATH first): is the installation "
             "whole?\n", a, cdir, def);
    CHECK(st == 2 && !strcmp(err, want), "no style: %d\n'%s'\nexpected\n'%s'", st, err, want);
    style(NULL, "nosuch.gp", load, sizeof load, &st, err, sizeof err);
    snprintf(want, sizeof want, "jp-test: --plot: the figure's style nosuch.gp is in none of the "
             "directories searched (%s; $JETPACK_PLOT_PATH first): is the installation whole?\n", def);
    CHECK(st == 2 && !strcmp(err, want), "no style, no $JETPACK_PLOT_PATH: %d\n'%s'\nexpected\n'%s'",
          st, err, want);
}

/* the test copied out of the build tree, with an installed style beside it */
static void test_installed(void)
{
    char bin[4400], share[9000], self[4096], cmd[20000];
    snprintf(bin, sizeof bin, "%s/inst/bin", top);
    snprintf(cmd, sizeof cmd, "mkdir -p '%s' && cd '%s' && mkdir -p '%s' && cp /proc/%d/exe '%s/test_plot'",
             bin, bin, JP_TEST_PLOTS_REL_DIR, (int)getpid(), bin);
    CHECK(system(cmd) == 0, "%s", cmd);
    snprintf(share, sizeof share, "%s/%s/installed.gp", bin, JP_TEST_PLOTS_REL_DIR);
    put_file(share, "# installed\n");
    (void)self;
    snprintf(cmd, sizeof cmd, "'%s/test_plot' --installed '%s'", bin, top);
    fflush(stdout);
    CHECK(system(cmd) == 0, "the installed copy's checks failed (above)");
}

static int rm_one(const char *p, const struct stat *s, int flag, struct FTW *f)
{
    (void)s, (void)flag, (void)f;
    return remove(p);
}

int main(int argc, char **argv)
{
    c.prog = "jp-test";
    cli_exit_prog = "jp-test";
    if (argc == 3 && !strcmp(argv[1], "--installed")) { /* test_installed's copy */
        snprintf(top, sizeof top, "%s", argv[2]);
        test_style(1);
        return check_done("plot (installed copy)");
    }
    const char *base = getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp";
    snprintf(top, sizeof top, "%s/jp-test-plot.XXXXXX", base);
    if (!mkdtemp(top)) {
        perror("mkdtemp");
        return 99;
    }
    test_string();
    test_path();
    test_refusals();
    test_style(0);
    test_installed();
    nftw(top, rm_one, 16, FTW_DEPTH | FTW_PHYS);
    return check_done("plot");
}
