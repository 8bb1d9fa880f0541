/* Output files, staging directories and the removal of unfinished
 * outputs on a stop signal; see outfile.h. */
#include "outfile.h"
#include "cli.h"
#include "writeerr.h"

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
    put(b, sizeof b, &at, cli_exit_prog);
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
    pending_drop(o->target);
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
    live_drop(o);
}

