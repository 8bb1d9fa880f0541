/* Output files, staging directories and the MANIFEST of a directory
 * output; see outfile.h.  The records of what an unfinished run leaves
 * and their removal on a stop signal are leftovers.c's. */
#include "outfile.h"
#include "cli.h"
#include "writeerr.h"
#include "leftovers.h"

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
 * live slot (cli_live_reserve) before it is created; another name where one
 * exists; NULL and errno if none can be made. */
static FILE *open_exclusive(struct out *o)
{
    for (int attempt = 0; attempt < 100; attempt++) {
        if (tmp_name(o->tmp, sizeof o->tmp, o->real) != 0)
            return NULL;
        cli_live_publish(o);
        FILE *fp = fopen(o->tmp, "wxe");
        if (fp || errno != EEXIST)
            return fp;
    }
    errno = EEXIST;
    return NULL;
}

const char *cli_stage_dir(const struct cli *c, const char *dir)
{
    struct stat st;
    if (!dir[0] || lstat(dir, &st) == 0 || errno != ENOENT) {
        cli_mkdir(c, dir); /* there (or no name): its checks, or its error */
        /* its files are replaced one by one: a stop names it, until
         * cli_stage_commit */
        cli_pending(c, dir, "; the files written so far are in it, the others as they were");
        snprintf(cli_staged_target, sizeof cli_staged_target, "%s", dir); /* for cli_stage_commit */
        return NULL;
    }
    /* the target without its trailing slashes ("out/" is out, and its
     * staging directory out.tmp.XXXXXX beside it) */
    size_t len = strlen(dir);
    while (len > 1 && dir[len - 1] == '/')
        len--;
    char target[sizeof cli_staged_target];
    if (len >= sizeof target)
        cli_die(c, "-o %s: the path is too long", dir);
    memcpy(target, dir, len);
    target[len] = '\0';
    cli_guard_leftovers(c);
    char name[sizeof cli_staged_dir];
    if (tmp_name(name, sizeof name, target) != 0)
        cli_die(c, "-o %s: the path is too long", dir);
    /* 0777 less the umask, as mkdir makes DIR */
    for (int attempt = 1; mkdir(name, 0777) != 0; attempt++)
        if (errno != EEXIST || attempt == 100 || tmp_name(name, sizeof name, target) != 0)
            cli_die(c, "-o %s: cannot create the directory: %s", dir, strerror(errno));
    memcpy(cli_staged_target, target, len + 1);
    cli_staged_fd = open(name, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (cli_staged_fd < 0) {
        const int e = errno;
        rmdir(name);
        cli_die(c, "-o %s: cannot open the staging directory %s: %s", dir, name, strerror(e));
    }
    cli_publish(cli_staged_dir, name);
    return cli_staged_dir;
}

int cli_stage_commit(const struct cli *c)
{
    if (!cli_staged_dir[0]) { /* a DIR that was there: written in place */
        cli_pending_drop(cli_staged_target);
        return 0;
    }
    if (rename(cli_staged_dir, cli_staged_target) != 0) {
        const int e = errno;
        fprintf(stderr, "%s: -o %s: cannot put the written directory in place: %s%s\n", c->prog,
                cli_staged_target, strerror(e),
                e == ENOTEMPTY || e == EEXIST || e == ENOTDIR
                    ? " (it was made by another while this run wrote it)" : "");
        char why[200] = "";
        size_t at = 0;
        cli_put(why, sizeof why, &at, "it could not be put in place");
        cli_unstage(why, sizeof why, at);
        return -1;
    }
    cli_staged_dir[0] = '\0';
    atomic_signal_fence(memory_order_seq_cst);
    close(cli_staged_fd);
    cli_staged_fd = -1;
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
    cli_live_reserve(o, c);
    o->fp = open_exclusive(o);
    if (!o->fp) {
        const int e = errno;
        cli_live_drop(o);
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
    cli_live_reserve(o, c);
    o->fp = open_exclusive(o);
    if (!o->fp) {
        const int e = errno;
        cli_live_drop(o);
        cli_die(c, "%s %s: cannot create a temporary file beside it: %s", opt, path, strerror(e));
    }
    if (fchmod(fileno(o->fp), st.st_mode & 07777) != 0) { /* before anything is written */
        const int e = errno;
        fclose(o->fp);
        unlink(o->tmp);
        cli_live_drop(o);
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
    const size_t n = strlen(cli_staged_dir);
    if (n && !strncmp(path, cli_staged_dir, n) && path[n] == '/')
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
            fprintf(stderr, "%s: out of memory\n", cli_exit_prog);
            exit(2);
        }
        track_names = t;
    }
    if (!(track_names[track_n++] = strdup(name))) {
        fprintf(stderr, "%s: out of memory\n", cli_exit_prog);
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
    cli_pending_drop(o->target);
    if (!o->target) { /* reported at exit (close_stdout) */
        if (fflush(stdout) != 0)
            cli_note_write_error(stdout, errno);
        return ferror(stdout) ? -1 : 0;
    }
    out_unlock(o);
    /* a detached file (out_detach) is written by another: nothing to close */
    const int e_before = errno;
    int bad = 0, e0 = e_before;
    if (o->fp) {
        const int had = ferror(o->fp) != 0;
        const int recorded = cli_forget_write_error(o->fp);
        errno = 0;
        const int close_bad = fclose(o->fp) != 0;
        bad = had || close_bad;
        e0 = cli_write_errno(close_bad, errno, recorded, e_before);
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
        cli_live_drop(o);
        fprintf(stderr, "%s: %s %s: cannot write: %s\n", c->prog, o->opt, o->target, strerror(e));
        return -1;
    }
    cli_live_drop(o);
    track_target(o->target);
    return 0;
}

void out_abort(struct out *o)
{
    if (!o->target)
        return;
    cli_pending_drop(o->target);
    if (o->fp) {
        out_unlock(o);
        cli_forget_write_error(o->fp);
        fclose(o->fp);
    }
    o->fp = NULL;
    free(o->buf);
    o->buf = NULL;
    if (o->staged)
        unlink(o->target);
    else if (!o->direct)
        unlink(o->tmp);
    cli_live_drop(o);
}


