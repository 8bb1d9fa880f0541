/* The apps' gnuplot driver; see plot.h. */
#include "plot.h"
#include "cli.h"
#include "outfile.h"

#include <errno.h>
#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <spawn.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

extern char **environ;

static int control(unsigned char ch) { return ch < 0x20 || ch == 0x7f; }

void plot_string(FILE *fp, const char *s)
{
    if (!*s) {
        fputs("''", fp);
        return;
    }
    for (int first = 1; *s; first = 0) {
        if (!first)
            fputc('.', fp);
        if (control((unsigned char)*s) || *s == '\'') {
            /* gnuplot's double-quoted escapes: octal, three digits (no
             * backquote can be in it: gnuplot substitutes `cmd` in
             * double-quoted strings, never in single-quoted ones); so is
             * a quote that would start a piece or follow a quote: gnuplot
             * 5.4 reads a doubled quote only after another character
             * ('''a' is '' and a stray 'a'; 'a''''b' is a' and a stray) */
            fprintf(fp, "\"\\%03o\"", (unsigned char)*s++);
            continue;
        }
        fputc('\'', fp);
        for (int quote = 0; *s && !control((unsigned char)*s) && !(quote && *s == '\''); s++) {
            if ((quote = *s == '\''))
                fputc('\'', fp);
            fputc(*s, fp);
        }
        fputc('\'', fp);
    }
}

void plot_path(FILE *fp, const char *path)
{
    const unsigned char h = (unsigned char)path[0];
    const int plain = h == '/' || h == '.' || h == '_' || (h >= '0' && h <= '9')
                      || (h >= 'a' && h <= 'z') || (h >= 'A' && h <= 'Z');
    if (plain) {
        plot_string(fp, path);
        return;
    }
    char *s = malloc(strlen(path) + 3);
    if (!s) {
        fputs("'./'", fp); /* no file: gnuplot fails, the outputs are not written */
        return;
    }
    memcpy(s, "./", 2);
    memcpy(s + 2, path, strlen(path) + 1);
    plot_string(fp, s);
    free(s);
}

void plot_source(const struct cli *c, const char *opt, const char *path)
{
    struct stat st;
    if (!path || !strcmp(path, "-"))
        cli_die(c, "%s draws from the file -o names: it cannot go with -o - (standard output); "
                   "give -o FILE", opt);
    if (stat(path, &st) == 0 && !S_ISREG(st.st_mode))
        cli_die(c, "%s: -o %s is not a regular file (a FIFO, a device or a directory): gnuplot "
                   "reads the data back from the file; give -o FILE", opt, path);
}

#ifndef JP_PLOTS_SRC_DIR
#define JP_PLOTS_SRC_DIR ""
#endif
#ifndef JP_PLOTS_INSTALL_DIR
#define JP_PLOTS_INSTALL_DIR ""
#endif
#ifndef JP_PLOTS_REL_DIR
#define JP_PLOTS_REL_DIR ""
#endif
#ifndef JP_BUILD_ROOT
#define JP_BUILD_ROOT ""
#endif

void plot_style_path(char *out, size_t n)
{
    const char *env = getenv("JETPACK_PLOT_PATH");
    char exe[4096], rel[4600] = "";
    const ssize_t l = readlink("/proc/self/exe", exe, sizeof exe - 1);
    int in_build = 0;
    if (l > 0) {
        exe[l] = '\0';
        const size_t lb = strlen(JP_BUILD_ROOT);
        in_build = lb > 0 && !strncmp(exe, JP_BUILD_ROOT, lb) && exe[lb] == '/';
        char *slash = strrchr(exe, '/');
        if (slash && JP_PLOTS_REL_DIR[0]) {
            *slash = '\0';
            snprintf(rel, sizeof rel, "%s/%s", exe, JP_PLOTS_REL_DIR);
            char canon[4096];
            if (realpath(rel, canon))
                snprintf(rel, sizeof rel, "%s", canon);
        }
    }
    const int e = env && *env;
    if (in_build)
        snprintf(out, n, "%s%s%s", e ? env : "", e ? ":" : "", JP_PLOTS_SRC_DIR);
    else
        snprintf(out, n, "%s%s%s:%s", e ? env : "", e ? ":" : "", rel, JP_PLOTS_INSTALL_DIR);
}

void plot_style_find(const struct cli *c, const char *opt, const char *name, char *out,
                     size_t n)
{
    char path[8192];
    plot_style_path(path, sizeof path);
    for (char *dir = path, *end; dir; dir = end ? end + 1 : NULL) {
        end = strchr(dir, ':');
        if (end)
            *end = '\0';
        if (!*dir)
            continue;
        struct stat st;
        snprintf(out, n, "%s/%s", dir, name);
        if (stat(out, &st) == 0 && S_ISREG(st.st_mode))
            return;
    }
    plot_style_path(path, sizeof path);
    cli_die(c, "%s: the figure's style %s is in none of the directories searched (%s; "
               "$JETPACK_PLOT_PATH first): is the installation whole?", opt, name, path);
}

void plot_style(struct plot *p, const char *name)
{
    char file[8400];
    plot_style_find(p->c, p->opt, name, file, sizeof file);
    fputs("load ", p->fp);
    plot_path(p->fp, file);
    fputc('\n', p->fp);
}

void plot_style_copy(FILE *fp, const struct cli *c, const char *opt, const char *name)
{
    char file[8400];
    plot_style_find(c, opt, name, file, sizeof file);
    FILE *in = fopen(file, "rbe");
    if (!in)
        cli_die(c, "%s: cannot read the figure's style %s: %s", opt, file, strerror(errno));
    fprintf(fp, "# the figures' style: a copy of %s (edit it here to restyle)\n", name);
    char b[8192];
    size_t k;
    while ((k = fread(b, 1, sizeof b, in)) > 0)
        fwrite(b, 1, k, fp);
    const int bad = ferror(in);
    fclose(in);
    if (bad)
        cli_die(c, "%s: cannot read the figure's style %s", opt, file);
}

void plot_var(struct plot *p, const char *name, const char *value)
{
    fprintf(p->fp, "%s = ", name);
    plot_string(p->fp, value);
    fputc('\n', p->fp);
}

void plot_num(struct plot *p, const char *name, double value)
{
    if (value != value)
        fprintf(p->fp, "%s = NaN\n", name);
    else
        fprintf(p->fp, "%s = %.17g\n", name, value);
}

void plot_begin(struct plot *p, const struct cli *c, const char *opt)
{
    p->c = c;
    p->opt = opt;
    p->optional = 0;
    p->n = 0;
    p->text = NULL;
    p->len = 0;
    p->fp = open_memstream(&p->text, &p->len);
    if (!p->fp)
        cli_die(c, "%s: out of memory", opt);
}

int plot_output(struct plot *p, const char *target)
{
    if (p->n == PLOT_MAX)
        cli_die(p->c, "%s %s: more than %d files in one plot", p->opt, target, PLOT_MAX);
    struct stat st;
    if (stat(target, &st) == 0 && !S_ISREG(st.st_mode))
        cli_die(p->c, "%s %s: exists and is not a regular file (a plot is drawn into a "
                      "temporary beside it and renamed over it)", p->opt, target);
    struct out *o = &p->out[p->n];
    snprintf(p->target[p->n], sizeof p->target[0], "%s", target);
    out_open_as(o, p->c, p->target[p->n], p->opt);
    out_detach(o);
    plot_path(p->fp, out_name(o));
    return p->n++;
}

void plot_ref(struct plot *p, int k)
{
    plot_path(p->fp, out_name(&p->out[k]));
}

/* PNG ---------------------------------------------------------------- */

static uint32_t crc_table[256];

static void crc_init(void)
{
    for (uint32_t n = 0; n < 256; n++) {
        uint32_t c = n;
        for (int k = 0; k < 8; k++)
            c = c & 1 ? 0xedb88320u ^ (c >> 1) : c >> 1;
        crc_table[n] = c;
    }
}

static uint32_t crc_add(uint32_t crc, const unsigned char *b, size_t n)
{
    for (size_t i = 0; i < n; i++)
        crc = crc_table[(crc ^ b[i]) & 0xff] ^ (crc >> 8);
    return crc;
}

static uint32_t be32(const unsigned char *b)
{
    return (uint32_t)b[0] << 24 | (uint32_t)b[1] << 16 | (uint32_t)b[2] << 8 | b[3];
}

/* NULL if path is a whole PNG: its signature, then chunks, each of its
 * length and a right CRC, through IEND at the end of the file; else why not */
static const char *png_whole(FILE *f)
{
    static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    unsigned char h[8];
    if (fread(h, 1, 8, f) != 8 || memcmp(h, sig, 8))
        return "it is not a PNG";
    if (!crc_table[1])
        crc_init();
    for (;;) {
        if (fread(h, 1, 8, f) != 8)
            return "the PNG is cut short (no IEND chunk)";
        uint32_t len = be32(h);
        if (len > 0x7fffffffu)
            return "a PNG chunk has a bad length";
        uint32_t crc = crc_add(0xffffffffu, h + 4, 4);
        unsigned char b[8192];
        for (uint32_t left = len; left > 0;) {
            const size_t k = left < sizeof b ? left : sizeof b;
            if (fread(b, 1, k, f) != k)
                return "the PNG is cut short (no IEND chunk)";
            crc = crc_add(crc, b, k);
            left -= (uint32_t)k;
        }
        unsigned char cb[4];
        if (fread(cb, 1, 4, f) != 4)
            return "the PNG is cut short (no IEND chunk)";
        if (be32(cb) != (crc ^ 0xffffffffu))
            return "a PNG chunk's CRC is wrong";
        if (!memcmp(h + 4, "IEND", 4))
            return fgetc(f) == EOF ? NULL : "the PNG goes on after its IEND chunk";
    }
}

/* NULL if an SVG: begins with <?xml or <svg, ends with </svg> (and white space) */
static const char *svg_whole(FILE *f)
{
    char b[64];
    const size_t n = fread(b, 1, 5, f);
    if (n < 4 || (memcmp(b, "<?xml", 5) && memcmp(b, "<svg", 4)))
        return "it is not an SVG";
    if (fseek(f, -(long)sizeof b, SEEK_END) != 0 && fseek(f, 0, SEEK_SET) != 0)
        return "it cannot be read back";
    size_t k = fread(b, 1, sizeof b, f);
    while (k > 0 && (b[k - 1] == '\n' || b[k - 1] == '\r' || b[k - 1] == ' ' || b[k - 1] == '\t'))
        k--;
    return k >= 6 && !memcmp(b + k - 6, "</svg>", 6) ? NULL : "the SVG is cut short (no </svg>)";
}

/* NULL if another file (a table gnuplot wrote) ends its last line */
static const char *text_whole(FILE *f)
{
    if (fseek(f, 0, SEEK_END) != 0)
        return "it cannot be read back";
    if (ftell(f) == 0)
        return NULL;
    if (fseek(f, -1, SEEK_END) != 0)
        return "it cannot be read back";
    return fgetc(f) == '\n' ? NULL : "it is cut short (its last line does not end)";
}

static int ends_with(const char *s, const char *sfx)
{
    const size_t a = strlen(s), b = strlen(sfx);
    return a >= b && !strcmp(s + a - b, sfx);
}

static const char empty_why[] = "gnuplot left it empty: its style drew nothing into it (a style of "
                                 "$JETPACK_PLOT_PATH that plots nothing?), or the disk is full or a "
                                 "file size limit (ulimit -f) reached";

/* NULL if output k is whole, else why not */
static const char *whole(const struct plot *p, int k)
{
    FILE *f = fopen(out_name(&p->out[k]), "rbe");
    if (!f)
        return "gnuplot did not write it";
    if (fgetc(f) == EOF && !ferror(f)) {
        fclose(f);
        return empty_why; /* a style that plots nothing, or a full disk */
    }
    rewind(f);
    const char *t = p->target[k];
    const char *why = ends_with(t, ".png") ? png_whole(f)
                      : ends_with(t, ".svg") ? svg_whole(f) : text_whole(f);
    if (!why && ferror(f))
        why = "it cannot be read back";
    fclose(f);
    return why;
}

/* the script written to fd with SIGPIPE blocked in this thread (a gnuplot
 * that stops early closes the pipe: its exit status says why, and the
 * signal must not end the app); 0, or -1 if gnuplot did not take all of it */
static int feed(int fd, const char *text, size_t len)
{
    sigset_t pipe_set, old;
    sigemptyset(&pipe_set);
    sigaddset(&pipe_set, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &pipe_set, &old);
    int rc = 0, broke = 0;
    for (size_t at = 0; at < len;) {
        const ssize_t w = write(fd, text + at, len - at);
        if (w < 0 && errno == EINTR)
            continue;
        if (w <= 0) {
            broke = w < 0 && errno == EPIPE;
            rc = -1;
            break;
        }
        at += (size_t)w;
    }
    if (broke) { /* the SIGPIPE this write raised, taken before the mask is restored */
        const struct timespec zero = {0, 0};
        while (sigtimedwait(&pipe_set, NULL, &zero) < 0 && errno == EINTR)
            continue;
    }
    pthread_sigmask(SIG_SETMASK, &old, NULL);
    return rc;
}

/* every output removed and named with why (k: the one it is about, -1: all) */
static void give_up(struct plot *p, int k, const char *why)
{
    for (int i = 0; i < p->n; i++) {
        out_abort(&p->out[i]);
        if (i == k || k < 0)
            fprintf(stderr, "%s: %s %s: not written (%s)\n", p->c->prog, p->opt, p->target[i], why);
        else
            fprintf(stderr, "%s: %s %s: not written (drawn by the same gnuplot run as %s, "
                            "which is not: %s)\n", p->c->prog, p->opt, p->target[i], p->target[k],
                    why);
    }
}

int plot_run(struct plot *p)
{
    const int bad_text = fclose(p->fp) != 0;
    p->fp = NULL;
    char why[512];
    if (bad_text) {
        free(p->text);
        give_up(p, -1, "out of memory for the gnuplot script");
        return -1;
    }
    int fds[2];
    if (pipe(fds) != 0 || fcntl(fds[0], F_SETFD, FD_CLOEXEC) != 0
        || fcntl(fds[1], F_SETFD, FD_CLOEXEC) != 0) {
        snprintf(why, sizeof why, "cannot make a pipe to gnuplot: %s", strerror(errno));
        free(p->text);
        give_up(p, -1, why);
        return -1;
    }
    /* gnuplot: the script on its standard input, its standard output
     * (nothing, normally) on our standard error, not in the app's output */
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, fds[0], STDIN_FILENO);
    posix_spawn_file_actions_adddup2(&fa, STDERR_FILENO, STDOUT_FILENO);
    char *argv[] = {"gnuplot", NULL};
    pid_t pid;
    const int e = posix_spawnp(&pid, "gnuplot", &fa, NULL, argv, environ);
    posix_spawn_file_actions_destroy(&fa);
    close(fds[0]);
    if (e != 0) {
        close(fds[1]);
        free(p->text);
        if (e == ENOENT && p->optional) {
            static int noted; /* once a run */
            for (int i = 0; i < p->n; i++)
                out_abort(&p->out[i]);
            if (!noted++)
                fprintf(stderr, "%s: note: gnuplot is not installed (not found on PATH): the %s "
                                "plots are not drawn\n", p->c->prog, p->opt);
            return 1;
        }
        snprintf(why, sizeof why, "cannot run gnuplot: %s%s", strerror(e),
                 e == ENOENT ? "; gnuplot is not installed or not on PATH (Debian: apt-get "
                               "install gnuplot-nox)" : "");
        give_up(p, -1, why);
        return -1;
    }
    cli_live_child(p->c, pid);
    feed(fds[1], p->text, p->len);
    close(fds[1]);
    free(p->text);
    p->text = NULL;
    int st;
    pid_t w;
    while ((w = waitpid(pid, &st, 0)) < 0 && errno == EINTR)
        continue;
    cli_live_child(p->c, 0);
    if (w < 0) {
        snprintf(why, sizeof why, "cannot wait for gnuplot: %s", strerror(errno));
        give_up(p, -1, why);
        return -1;
    }
    if (!WIFEXITED(st) || WEXITSTATUS(st) != 0) {
        if (WIFSIGNALED(st))
            snprintf(why, sizeof why, "gnuplot was killed by signal %d, %s%s", WTERMSIG(st),
                     strsignal(WTERMSIG(st)),
                     WTERMSIG(st) == SIGXFSZ ? ": a file size limit (ulimit -f)" : "");
        else
            snprintf(why, sizeof why, "gnuplot failed, exit status %d; its messages are above",
                     WEXITSTATUS(st));
        give_up(p, -1, why);
        return -1;
    }
    for (int k = 0; k < p->n; k++) {
        const char *bad = whole(p, k);
        if (bad) {
            snprintf(why, sizeof why, "%s%s", bad, bad == empty_why ? "" : "; is the disk full or a file "
                                                              "size limit (ulimit -f) reached?");
            give_up(p, k, why);
            return -1;
        }
    }
    int rc = 0;
    for (int k = 0; k < p->n; k++)
        if (rc != 0)
            out_abort(&p->out[k]);
        else if (out_commit(&p->out[k], p->c) != 0)
            rc = -1;
    return rc;
}
