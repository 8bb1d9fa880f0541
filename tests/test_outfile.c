/* apps/common/outfile.c with leftovers.c and writeerr.c, as outfile.h
 * promises: a regular file written under a temporary beside it and renamed
 * into place (a new one 0666 less the umask, a replaced one keeping its
 * mode; the old file whole on any failure: a full disk by RLIMIT_FSIZE,
 * out_abort); a symbolic link followed, the link staying a link; a
 * directory refused; a FIFO and a character device written in place (a
 * failed write there reported: /dev/full's); a staged directory that
 * appears whole or not at all (an error exit, a conflict at the rename);
 * a stop signal (SIGTERM, SIGINT) that removes the unfinished outputs and
 * names them; the MANIFEST's removal of an earlier run's files and of
 * nothing else.  Every file is under a mkdtemp directory, removed at the
 * end; what ends the process runs in a forked child (childrun.h). */
#define _GNU_SOURCE
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <ftw.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include "check.h"
#include "childrun.h"

#include "cli.h"
#include "outfile.h"

static struct cli c;
static char top[4096];

/* top/name, a new directory for one case */
static const char *subdir(const char *name)
{
    static char d[8][4200];
    static int k;
    char *p = d[k++ % 8];
    snprintf(p, 4200, "%s/%s", top, name);
    if (mkdir(p, 0777) != 0) {
        perror(p);
        exit(99);
    }
    return p;
}

/* dir/name, in one of 64 buffers used in turn (a case keeps its few
 * paths; a path it holds long is subdir's) */
static const char *join(const char *dir, const char *name)
{
    static char b[64][4400];
    static int k;
    char t[4400];
    snprintf(t, sizeof t, "%s/%s", dir, name);
    char *p = b[k++ % 64];
    memcpy(p, t, sizeof t);
    return p;
}

static int cmp(const void *a, const void *b) { return strcmp(*(char **)a, *(char **)b); }

/* dir's entries, sorted, ' '-separated ("" for none); a temporary is
 * shown as NAME.tmp.* */
static const char *entries(const char *dir)
{
    static char out[4096];
    char *names[64];
    int n = 0;
    out[0] = '\0';
    DIR *d = opendir(dir);
    if (!d)
        return "(no directory)";
    for (struct dirent *e; (e = readdir(d)) && n < 64;) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, ".."))
            continue;
        char *s = strdup(e->d_name), *t = strstr(s, ".tmp.");
        if (t && strlen(t) == 11)
            strcpy(t, ".tmp.*");
        names[n++] = s;
    }
    closedir(d);
    qsort(names, (size_t)n, sizeof names[0], cmp);
    for (int i = 0; i < n; i++) {
        if (i)
            strcat(out, " ");
        strncat(out, names[i], sizeof out - strlen(out) - 2);
        free(names[i]);
    }
    return out;
}

static void put_file(const char *path, const char *text, mode_t mode)
{
    FILE *f = fopen(path, "w");
    if (!f || fputs(text, f) < 0 || fclose(f) != 0) {
        perror(path);
        exit(99);
    }
    chmod(path, mode);
}

/* the file's text ("(missing)" if it cannot be read) */
static const char *text_of(const char *path)
{
    static char b[4][256];
    static int k;
    char *p = b[k++ % 4];
    FILE *f = fopen(path, "r");
    if (!f)
        return "(missing)";
    const size_t n = fread(p, 1, 255, f);
    p[n] = '\0';
    fclose(f);
    return p;
}

static mode_t mode_of(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 ? st.st_mode & 07777 : (mode_t)-1;
}

#define CHECK_STR(got, want, what) \
    CHECK(!strcmp((got), (want)), "%s: '%s', expected '%s'", what, (got), (want))

/* a regular file: a temporary beside it until out_commit, then in place */
static void test_atomic(void)
{
    const char *d = subdir("atomic");
    struct out o;
    const char *path = join(d, "new.csv");
    FILE *fp = out_open_path(&o, &c, path);
    fputs("a,b\n1,2\n", fp);
    CHECK_STR(entries(d), "new.csv.tmp.*", "before out_commit: only the temporary");
    CHECK(out_commit(&o, &c) == 0, "out_commit of new.csv");
    CHECK_STR(entries(d), "new.csv", "after out_commit");
    CHECK_STR(text_of(path), "a,b\n1,2\n", "new.csv");
    CHECK(mode_of(path) == 0644, "a new file: mode %o, expected 0644 (0666 less umask 022)",
          (unsigned)mode_of(path));
    /* a replaced file keeps its mode */
    put_file(join(d, "old.csv"), "old\n", 0600);
    fp = out_open_path(&o, &c, join(d, "old.csv"));
    fputs("new\n", fp);
    CHECK_STR(text_of(join(d, "old.csv")), "old\n", "the old file until out_commit");
    CHECK(out_commit(&o, &c) == 0, "out_commit of old.csv");
    CHECK_STR(text_of(join(d, "old.csv")), "new\n", "replaced");
    CHECK(mode_of(join(d, "old.csv")) == 0600, "a replaced file: mode %o, expected 0600",
          (unsigned)mode_of(join(d, "old.csv")));
    /* out_abort: the old file as it was, no temporary */
    fp = out_open_path(&o, &c, join(d, "old.csv"));
    fputs("half", fp);
    out_abort(&o);
    CHECK_STR(text_of(join(d, "old.csv")), "new\n", "after out_abort");
    CHECK_STR(entries(d), "new.csv old.csv", "after out_abort: no temporary");
    /* out_open: -o from the struct cli; "-" and NULL are stdout */
    struct cli c2 = c;
    c2.output = "-";
    CHECK(out_open(&o, &c2) == stdout, "-o - is stdout");
    c2.output = NULL;
    CHECK(out_open(&o, &c2) == stdout, "no -o is stdout");
}

/* a full disk (RLIMIT_FSIZE, SIGXFSZ ignored as cli_init does) in a
 * child: out_commit fails naming the file and the error, the old file is
 * whole, no temporary is left; a new file is not made at all */
static void test_full_disk(void)
{
    const char *d = subdir("full");
    put_file(join(d, "h.csv"), "the old history\n", 0644);
    for (int fresh = 0; fresh < 2; fresh++) {
        const char *path = join(d, fresh ? "fresh.csv" : "h.csv");
        struct child ch;
        IN_CHILD(&ch, {
            signal(SIGXFSZ, SIG_IGN);
            struct rlimit rl = {4096, 4096};
            setrlimit(RLIMIT_FSIZE, &rl);
            struct out o;
            FILE *fp = out_open_path(&o, &c, path);
            for (int k = 0; k < 20000; k++)
                fputs("0.123456789,", fp);
            _exit(out_commit(&o, &c) == -1 ? 3 : 4);
        });
        char want[4600];
        snprintf(want, sizeof want, "jp-test: -o %s: cannot write: File too large\n", path);
        CHECK(child_code(&ch) == 3 && !strcmp(ch.err, want),
              "full disk, %s: status %d, stderr '%s', expected '%s'", path, child_code(&ch), ch.err,
              want);
    }
    CHECK_STR(text_of(join(d, "h.csv")), "the old history\n", "the old file after a full disk");
    CHECK_STR(entries(d), "h.csv", "after a full disk: no temporary, no new file");
}

/* links followed (the link stays a link), a loop and a directory refused */
static void test_links_and_dirs(void)
{
    const char *d = subdir("links");
    put_file(join(d, "real.csv"), "old\n", 0640);
    if (symlink("real.csv", join(d, "link.csv")) != 0 || symlink("nothere.csv", join(d, "dangling.csv"))
        || symlink("loop2", join(d, "loop1")) || symlink("loop1", join(d, "loop2"))) {
        perror("symlink");
        exit(99);
    }
    struct out o;
    FILE *fp = out_open_path(&o, &c, join(d, "link.csv"));
    fputs("through the link\n", fp);
    CHECK(out_commit(&o, &c) == 0, "out_commit through a link");
    struct stat st;
    CHECK(lstat(join(d, "link.csv"), &st) == 0 && S_ISLNK(st.st_mode), "link.csv is still a link");
    CHECK_STR(text_of(join(d, "real.csv")), "through the link\n", "the file the link names");
    CHECK(mode_of(join(d, "real.csv")) == 0640, "its mode kept: %o",
          (unsigned)mode_of(join(d, "real.csv")));
    fp = out_open_path(&o, &c, join(d, "dangling.csv"));
    fputs("made\n", fp);
    CHECK(out_commit(&o, &c) == 0, "out_commit through a dangling link");
    CHECK(lstat(join(d, "dangling.csv"), &st) == 0 && S_ISLNK(st.st_mode), "dangling.csv still a link");
    CHECK_STR(text_of(join(d, "nothere.csv")), "made\n", "the missing file a link names, made");
    CHECK_STR(entries(d), "dangling.csv link.csv loop1 loop2 nothere.csv real.csv", "no temporaries");

    struct child ch;
    char want[4600];
    IN_CHILD(&ch, out_open_path(&o, &c, join(d, "loop1")));
    snprintf(want, sizeof want, "jp-test: -o %s: cannot resolve the path (following its links): "
             "Too many levels of symbolic links\n", join(d, "loop1"));
    CHECK(child_code(&ch) == 2 && !strcmp(ch.err, want), "a link loop: %d '%s'", child_code(&ch), ch.err);
    IN_CHILD(&ch, out_open_as(&o, &c, d, "--plot"));
    snprintf(want, sizeof want, "jp-test: --plot %s: is a directory (expected a file)\n", d);
    CHECK(child_code(&ch) == 2 && !strcmp(ch.err, want), "a directory: %d '%s'", child_code(&ch), ch.err);
    IN_CHILD(&ch, out_open_path(&o, &c, join(d, "no/such/dir.csv")));
    snprintf(want, sizeof want, "jp-test: -o %s: cannot create a temporary file beside it: No such "
             "file or directory\n", join(d, "no/such/dir.csv"));
    CHECK(child_code(&ch) == 2 && !strcmp(ch.err, want), "a missing parent: %d '%s'",
          child_code(&ch), ch.err);
    /* cli_mkdir: DIR only, not a chain; a file there is no directory */
    IN_CHILD(&ch, cli_mkdir(&c, join(d, "real.csv")));
    snprintf(want, sizeof want, "jp-test: -o %s: exists and is not a directory\n", join(d, "real.csv"));
    CHECK(child_code(&ch) == 2 && !strcmp(ch.err, want), "cli_mkdir over a file: '%s'", ch.err);
    IN_CHILD(&ch, cli_mkdir(&c, join(d, "a/b")));
    snprintf(want, sizeof want, "jp-test: -o %s: cannot create the directory: No such file or "
             "directory\n", join(d, "a/b"));
    CHECK(child_code(&ch) == 2 && !strcmp(ch.err, want), "cli_mkdir of a chain: '%s'", ch.err);
}

/* a FIFO and a character device: written in place, never renamed over;
 * a failed write there (/dev/full) reported */
static void test_fifo_and_devices(void)
{
    const char *d = subdir("fifo");
    const char *fifo = join(d, "pipe");
    if (mkfifo(fifo, 0600) != 0) {
        perror("mkfifo");
        exit(99);
    }
    const char *got = join(d, "got.txt");
    fflush(stdout);
    const pid_t reader = fork();
    if (reader == 0) { /* the FIFO's reader: what it reads into got.txt */
        alarm(20); /* a build that renames over the FIFO leaves it unopened */
        char b[256];
        const int in = open(fifo, O_RDONLY), out = open(got, O_WRONLY | O_CREAT | O_TRUNC, 0600);
        ssize_t n;
        while ((n = read(in, b, sizeof b)) > 0)
            if (write(out, b, (size_t)n) != n)
                _exit(1);
        _exit(0);
    }
    struct out o;
    FILE *fp = out_open_path(&o, &c, fifo);
    CHECK(o.direct == 1, "a FIFO: written in place (direct %d)", o.direct);
    fputs("into the fifo\n", fp);
    CHECK(out_commit(&o, &c) == 0, "out_commit of a FIFO");
    int st;
    waitpid(reader, &st, 0);
    CHECK_STR(text_of(got), "into the fifo\n", "what the FIFO's reader read");
    struct stat sb;
    CHECK(lstat(fifo, &sb) == 0 && S_ISFIFO(sb.st_mode), "the FIFO is still a FIFO");
    CHECK_STR(entries(d), "got.txt pipe", "no temporary beside a FIFO");

    /* the character devices null and full: made here (root), or a link
     * here to /dev's (followed: the device is what is written) */
    const char *null = join(d, "null"), *full = join(d, "full");
    if (mknod(null, S_IFCHR | 0666, makedev(1, 3)) != 0 && symlink("/dev/null", null) != 0) {
        perror("null");
        exit(99);
    }
    if (mknod(full, S_IFCHR | 0666, makedev(1, 7)) != 0 && symlink("/dev/full", full) != 0) {
        perror("full");
        exit(99);
    }
    fp = out_open_path(&o, &c, null);
    CHECK(o.direct == 1, "a device: written in place (direct %d)", o.direct);
    fputs("gone\n", fp);
    CHECK(out_commit(&o, &c) == 0, "out_commit of the null device");
    CHECK(stat(null, &sb) == 0 && S_ISCHR(sb.st_mode), "null is still a device");
    struct child ch;
    IN_CHILD(&ch, {
        struct out o2;
        FILE *f2 = out_open_path(&o2, &c, full);
        for (int k = 0; k < 20000; k++)
            fputs("0.123456789,", f2);
        _exit(out_commit(&o2, &c) == -1 ? 3 : 4);
    });
    char want[4600];
    snprintf(want, sizeof want, "jp-test: -o %s: write error: No space left on device\n", full);
    CHECK(child_code(&ch) == 3 && !strcmp(ch.err, want), "/dev/full: %d '%s'", child_code(&ch), ch.err);
    CHECK(stat(full, &sb) == 0 && S_ISCHR(sb.st_mode), "full is still a device");
    CHECK_STR(entries(d), "full got.txt null pipe", "no temporary beside the devices");
}

/* a staged directory: DIR appears at cli_stage_commit, whole, or never */
static void test_staging(void)
{
    const char *d = subdir("stage");
    const char *dir = join(d, "out");
    struct child ch;
    IN_CHILD(&ch, {
        const char *s = cli_stage_dir(&c, dir);
        if (!s)
            _exit(10);
        for (int k = 0; k < 3; k++) {
            char p[4400];
            snprintf(p, sizeof p, "%s/f%d.csv", s, k);
            struct out o;
            fprintf(out_open_path(&o, &c, p), "file %d\n", k);
            if (out_commit(&o, &c) != 0)
                _exit(11);
            if (!strcmp(entries(d), "out") || strcmp(entries(d), "out.tmp.*"))
                _exit(12); /* DIR only at the commit */
        }
        _exit(cli_stage_commit(&c) == 0 ? 0 : 13);
    });
    CHECK(child_code(&ch) == 0 && !ch.err[0], "a staged directory: %d '%s'", child_code(&ch), ch.err);
    CHECK_STR(entries(d), "out", "after cli_stage_commit: DIR, no staging directory");
    CHECK_STR(entries(dir), "f0.csv f1.csv f2.csv", "DIR's files");
    CHECK_STR(text_of(join(dir, "f2.csv")), "file 2\n", "f2.csv");
    /* DIR there: no staging, NULL */
    IN_CHILD(&ch, _exit(cli_stage_dir(&c, dir) == NULL ? 0 : 1));
    CHECK(child_code(&ch) == 0, "cli_stage_dir of an existing DIR: %d '%s'", child_code(&ch), ch.err);

    /* an error exit after some files: nothing of DIR */
    const char *dir2 = join(d, "out2");
    IN_CHILD(&ch, {
        const char *s = cli_stage_dir(&c, dir2);
        char p[4400];
        snprintf(p, sizeof p, "%s/a.csv", s);
        struct out o;
        fputs("a\n", out_open_path(&o, &c, p));
        out_commit(&o, &c);
        snprintf(p, sizeof p, "%s/b.csv", s);
        fputs("half", out_open_path(&o, &c, p));
        cli_die(&c, "point 2: no trim");
    });
    char want[9000];
    snprintf(want, sizeof want, "jp-test: point 2: no trim\njp-test: -o %s: not written (the run did "
             "not finish; the files written so far are removed with the staging directory)\n", dir2);
    CHECK(child_code(&ch) == 2 && !strcmp(ch.err, want), "an error exit while staging: %d '%s'",
          child_code(&ch), ch.err);
    CHECK_STR(entries(d), "out", "after the error exit: no out2, no staging directory");

    /* DIR made by another meanwhile: -1, named, the staging directory removed */
    const char *dir3 = join(d, "out3");
    IN_CHILD(&ch, {
        const char *s = cli_stage_dir(&c, dir3);
        char p[4400];
        snprintf(p, sizeof p, "%s/a.csv", s);
        struct out o;
        fputs("ours\n", out_open_path(&o, &c, p));
        out_commit(&o, &c);
        mkdir(dir3, 0777);
        put_file(join(dir3, "theirs.csv"), "theirs\n", 0644);
        _exit(cli_stage_commit(&c) == -1 ? 3 : 4);
    });
    snprintf(want, sizeof want, "jp-test: -o %s: cannot put the written directory in place: "
             "Directory not empty (it was made by another while this run wrote it)\njp-test: -o %s: "
             "not written (it could not be put in place; the files written so far are removed "
             "with the staging directory)\n", dir3, dir3);
    CHECK(child_code(&ch) == 3 && !strcmp(ch.err, want), "a conflict at the rename: %d '%s'",
          child_code(&ch), ch.err);
    CHECK_STR(entries(d), "out out3", "after the conflict: no staging directory");
    CHECK_STR(entries(dir3), "theirs.csv", "the other's DIR untouched");
}

/* a stop signal mid-write: the temporaries and the staged directory
 * removed, each target named, the process ended by that signal */
static void test_signals(void)
{
    const char *d = subdir("signal");
    static const int sigs[3] = {SIGTERM, SIGINT, SIGHUP};
    static const char *const names[3] = {"SIGTERM", "SIGINT", "SIGHUP"};
    for (int kind = 0; kind < 3; kind++) {
        int ready[2];
        if (pipe(ready) != 0)
            exit(99);
        const char *path = join(d, "h.csv"), *dir = join(d, "dir");
        struct child ch;
        if (!child_start(&ch)) {
            close(ready[0]);
            struct out o;
            if (kind == 0) { /* a file, half written */
                FILE *fp = out_open_path(&o, &c, path);
                for (int k = 0; k < 10000; k++)
                    fputs("0.123456789,", fp);
                fflush(fp);
            } else if (kind == 1) { /* a staged directory with a file in it */
                const char *s = cli_stage_dir(&c, dir);
                char p[4400];
                snprintf(p, sizeof p, "%s/a.csv", s);
                fputs("a\n", out_open_path(&o, &c, p));
                out_commit(&o, &c);
                snprintf(p, sizeof p, "%s/b.csv", s);
                fputs("b", out_open_path(&o, &c, p));
                fflush(o.fp);
            } else { /* an output not begun (the points being computed) */
                cli_pending(&c, path, " before its first row");
            }
            if (write(ready[1], "x", 1) != 1)
                _exit(98);
            for (;;)
                pause();
        }
        close(ready[1]);
        char x;
        CHECK(read(ready[0], &x, 1) == 1, "the child ready");
        close(ready[0]);
        kill(ch.pid, sigs[kind]);
        child_wait(&ch);
        char want[9000];
        if (kind == 0)
            snprintf(want, sizeof want, "jp-test: -o %s: not written (stopped by SIGTERM)\n", path);
        else if (kind == 1)
            snprintf(want, sizeof want, "jp-test: -o %s: not written (stopped by SIGINT; the files "
                     "written so far are removed with the staging directory)\n", dir);
        else
            snprintf(want, sizeof want, "jp-test: -o %s: not written (stopped by SIGHUP before its "
                     "first row)\n", path);
        CHECK(WIFSIGNALED(ch.status) && WTERMSIG(ch.status) == sigs[kind] && !strcmp(ch.err, want),
              "%s: status %d, stderr '%s', expected '%s'", names[kind], child_code(&ch), ch.err, want);
        CHECK_STR(entries(d), "", "after the stop signal: nothing left");
    }
}

/* the MANIFEST: an earlier run's files this one does not write removed,
 * never another file, a link, a directory, a path */
static void test_manifest(void)
{
    const char *d = subdir("manifest");
    const char *w = subdir("manifest/w");
    struct child ch;
    /* run 1 writes x.csv, y.csv and notes y.png */
    IN_CHILD(&ch, {
        cli_track_dir(w);
        struct out o;
        fputs("x\n", out_open_path(&o, &c, join(w, "x.csv")));
        out_commit(&o, &c);
        fputs("y\n", out_open_path(&o, &c, join(w, "y.csv")));
        out_commit(&o, &c);
        put_file(join(w, "y.png"), "png", 0644);
        cli_track_note("y.png");
        _exit(cli_track_finish(&c, w, "MANIFEST", 0) == 0 ? 0 : 3);
    });
    CHECK(child_code(&ch) == 0, "run 1: %d '%s'", child_code(&ch), ch.err);
    CHECK_STR(text_of(join(w, "MANIFEST")), "# the files jp-test wrote here; a later jp-test -o into "
              "this directory removes those of them it does not write (and never another file)\n"
              "x.csv\ny.csv\ny.png\n", "the MANIFEST of run 1");
    /* the user's own files, and a MANIFEST that names things never ours */
    put_file(join(w, "notes.txt"), "mine\n", 0644);
    mkdir(join(w, "sub"), 0777);
    put_file(join(d, "outside.csv"), "outside\n", 0644);
    symlink("../outside.csv", join(w, "lnk.csv"));
    FILE *m = fopen(join(w, "MANIFEST"), "a");
    fputs("sub\nlnk.csv\n../outside.csv\n.\n..\nMANIFEST\n", m);
    fclose(m);
    /* run 2 writes x.csv only */
    IN_CHILD(&ch, {
        cli_track_dir(w);
        struct out o;
        fputs("x2\n", out_open_path(&o, &c, join(w, "x.csv")));
        out_commit(&o, &c);
        _exit(cli_track_finish(&c, w, "MANIFEST", 1) == 0 ? 0 : 3);
    });
    CHECK(child_code(&ch) == 0, "run 2: %d '%s'", child_code(&ch), ch.err);
    CHECK_STR(entries(w), "MANIFEST lnk.csv notes.txt sub x.csv", "run 2 removed y.csv and y.png only");
    CHECK_STR(text_of(join(d, "outside.csv")), "outside\n", "the file outside untouched");
    CHECK_STR(text_of(join(w, "MANIFEST")), "# the files jp-test wrote here; a later jp-test -o into "
              "this directory removes those of them it does not write (and never another file)\n"
              "x.csv\n", "the MANIFEST of run 2");
}

static int rm_one(const char *p, const struct stat *s, int flag, struct FTW *f)
{
    (void)s, (void)flag, (void)f;
    return remove(p);
}

int main(void)
{
    umask(022);
    c.prog = "jp-test";
    cli_exit_prog = "jp-test";
    const char *base = getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp";
    snprintf(top, sizeof top, "%s/jp-test-outfile.XXXXXX", base);
    if (!mkdtemp(top)) {
        perror("mkdtemp");
        return 99;
    }
    test_atomic();
    test_full_disk();
    test_links_and_dirs();
    test_fifo_and_devices();
    test_staging();
    test_signals();
    test_manifest();
    nftw(top, rm_one, 16, FTW_DEPTH | FTW_PHYS);
    return check_done("outfile");
}
