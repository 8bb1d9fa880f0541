/* Output files: atomic replacement, devices and FIFOs in place, links
 * followed, directories written whole through a staging directory, the
 * MANIFEST of a directory output, and the removal of unfinished outputs
 * at exit or on a stop signal. */
#ifndef JETPACK_APPS_OUTFILE_H
#define JETPACK_APPS_OUTFILE_H

#include <stdio.h>
#include <sys/types.h>

struct cli;

/* Output to -o PATH.  A missing or regular file (or one a symbolic link
 * points to, the link staying a link) is written under a temporary name
 * beside it and renamed into place by out_commit (a new file gets mode
 * 0666 less the umask, a replaced one keeps its mode); out_abort removes
 * the temporary.  A character device, FIFO or socket is opened and
 * written in place.  A directory is an error. */
struct out {
    FILE *fp;
    char tmp[4200];
    char real[4096];     /* the target after following symbolic links */
    int direct;          /* a device, FIFO or socket: written in place */
    const char *target;
    char *buf;           /* fp's buffer (owned; NULL: stdio's own) */
    int locked;          /* fp's lock held by the thread that opened it */
    int staged;          /* a file of a staged directory: written under its name */
    int live;            /* the slot of tmp among those removed at exit or on a
                            stop signal (-1: none) */
    const char *opt;     /* the option messages name: "-o", or "--plot" ... */
};
FILE *out_open(struct out *o, const struct cli *c);
/* The same for a named file (the target path must outlive o).  A file of
 * the staging directory (cli_stage_dir) is written under its own name
 * instead, with no temporary to rename (one of the same name, this run's
 * own, is replaced); one that fails is removed. */
FILE *out_open_path(struct out *o, const struct cli *c, const char *path);
/* The same, its messages naming the option opt (a string constant, e.g.
 * "--plot") instead of -o. */
FILE *out_open_as(struct out *o, const struct cli *c, const char *path, const char *opt);
/* For a file another program writes (gnuplot's images): the file opened
 * (its temporary, or its own name in a staging directory) is closed
 * again, empty, for that program to write under out_name(o); out_commit
 * then puts it in place (out_abort removes it, as does a stop signal or
 * an exit before). */
void out_detach(struct out *o);
const char *out_name(const struct out *o);
/* Releases the lock out_open takes on the file for its thread (a regular
 * file's stdio calls then only count it), before another thread writes
 * the file (stream_async); out_commit and out_abort work either way. */
void out_unlock(struct out *o);
int out_commit(struct out *o, const struct cli *c);
void out_abort(struct out *o);

/* pid (0: none) the child that writes some of the open outputs'
 * temporaries (gnuplot, out_detach): a stop signal or an exit before the
 * outputs are committed kills it (SIGKILL) and reaps it before their
 * temporaries are removed, so that it cannot make one again. */
void cli_live_child(const struct cli *c, pid_t pid);

/* Creates the directory DIR if it is missing (not its parents), or dies
 * naming it. */
void cli_mkdir(const struct cli *c, const char *dir);

/* A directory written whole: where DIR is missing, a staging directory
 * beside it (DIR.tmp.XXXXXX, made as mkdir would make DIR) takes the
 * files (out_open_path), and cli_stage_commit renames it to DIR once all
 * are written, so that DIR appears complete or not at all; any exit
 * before that (an error, cli_die) removes the staging directory and its
 * files.  Returns the staging directory's path, or NULL if DIR is there
 * (cli_mkdir's checks: its files are then replaced one by one). */
const char *cli_stage_dir(const struct cli *c, const char *dir);
/* target (-o FILE; NULL or "-", stdout, is none) as an output this run
 * will write: a stop signal (SIGINT, SIGTERM, SIGHUP) before it is written
 * says "-o TARGET: not written (stopped by SIG...NOTE)" (NOTE may be NULL),
 * also where no temporary of it exists yet (the points are being
 * computed) or it is written in place (a device, a FIFO, a DIR that is
 * there: cli_stage_dir registers that one).  out_commit and out_abort of
 * target, or cli_stage_commit of the DIR, end it. */
void cli_pending(const struct cli *c, const char *target, const char *note);
/* The staged directory put in place: 0, or -1 with a message naming DIR
 * (say, a DIR made meanwhile by another, not empty) and the staging
 * directory removed.  For a DIR that was there (cli_stage_dir returned
 * NULL), its end: 0. */
int cli_stage_commit(const struct cli *c);

/* The files of a directory output, for the next run into it: from
 * cli_track_dir(WDIR) on, each file out_commit puts in WDIR (and each name
 * given to cli_track_note, as a file gnuplot draws) is listed;
 * cli_track_finish writes the list to WDIR/MANIFEST and, where the
 * directory was there before the run (existed), first removes the
 * regular files the previous list names that this run did not write:
 * files of an earlier run of the app that no longer belong, never a file
 * it did not make (nor a name with a '/', a link or a directory).  0, or
 * -1 with a message. */
void cli_track_dir(const char *wdir);
void cli_track_note(const char *name);
int cli_track_finish(const struct cli *c, const char *wdir, const char *manifest, int existed);

#endif
