/* The apps' one gnuplot driver.  A plot's script is written in memory and
 * given to gnuplot on its standard input (gnuplot run without a shell);
 * every name in it is passed so that gnuplot reads it as that very file
 * or text (plot_string, plot_path): never a pipe ('<cmd', '|cmd'), a
 * special file ('-', '+', '++', '$datablock', ''), a home directory
 * ('~'), a command substitution (`cmd`) or another name (a line break).
 * Every file the script writes (plot_output) goes to a temporary beside
 * its target (out_open_as; its own name in a staging directory), which
 * is put in place only when gnuplot succeeded and the file is whole (a
 * PNG's chunks through IEND, an SVG's closing </svg>); otherwise every
 * output of the script is removed and named "not written", with why.  A
 * stop signal removes the temporaries too (leftovers.c), gnuplot
 * stopped first. */
#ifndef JETPACK_APPS_PLOT_H
#define JETPACK_APPS_PLOT_H

#include <stddef.h>
#include <stdio.h>

#include "outfile.h" /* struct out */

struct cli;

#define PLOT_MAX 8

struct plot {
    const struct cli *c;
    const char *opt;      /* the option messages name: "--plot", "--hq" */
    int optional;         /* gnuplot not installed: a note and no images, not a failure */
    FILE *fp;             /* the script, in memory */
    char *text;
    size_t len;
    int n;
    struct out out[PLOT_MAX];
    char target[PLOT_MAX][4200];
};

/* s as a gnuplot string expression whose value is s exactly: single-quoted
 * (no escapes, no substitution; a quote doubled), a control character
 * (a line break) as a double-quoted octal escape joined by '.' ('a'."\012".'b'),
 * and so is a quote that starts a piece or follows a quote ("\047".'a':
 * gnuplot 5.4 cannot read '''a' nor 'a''''b'). */
void plot_string(FILE *fp, const char *s);

/* A file's path for gnuplot: plot_string of the path, with "./" before a
 * relative one that does not start with a letter, digit, '_' or '.', so
 * that gnuplot opens that file whatever its first character. */
void plot_path(FILE *fp, const char *path);

/* The file a plot reads its data back from (opt names it in the message):
 * dies unless path is a regular file or missing (to be written): standard
 * output ("-"), a FIFO or a device cannot be read back. */
void plot_source(const struct cli *c, const char *opt, const char *path);

/* A script for gnuplot begun (the text goes to p->fp). */
void plot_begin(struct plot *p, const struct cli *c, const char *opt);

/* A file the script writes, target (kept as given: it must outlive p):
 * its temporary made, and its name written to the script, as plot_path;
 * returns its index for plot_ref.  Dies (status 2) for a target that is
 * not a regular file or cannot have a temporary beside it. */
int plot_output(struct plot *p, const char *target);
/* output k's name written to the script again */
void plot_ref(struct plot *p, int k);

/* The figure's style, the gnuplot file name (e.g. "sweep-maps.gp", no
 * '/'), loaded by the script (`load '...'`) after the variables the app
 * set with plot_var: found in $JETPACK_PLOT_PATH's directories
 * (':'-separated: a user's restyled copies) first, then, for a program of
 * the build tree, the source tree's apps/plots, else the installed
 * DATADIR/jetpack/plots found from the program's own place and the one
 * configured at build time.  Dies (status 2) naming the directories
 * searched when there is none. */
void plot_style(struct plot *p, const char *name);

/* The file plot_style loads, its path into out (opt names the option in
 * the message): for a check before any work, or a copy of the style
 * (jp-sweep's DIR/plots.gp).  Dies (status 2) as plot_style does. */
void plot_style_find(const struct cli *c, const char *opt, const char *name, char *out,
                     size_t n);

/* The style's text copied into fp (after a comment naming it): a script
 * the user runs again that does not depend on the installation. */
void plot_style_copy(FILE *fp, const struct cli *c, const char *opt, const char *name);

/* The directories plot_style searches, ':'-separated, into out. */
void plot_style_path(char *out, size_t n);

/* A variable of the script: name = value as a gnuplot string (plot_string),
 * or a number (plot_num: %.17g, NaN as NaN). */
void plot_var(struct plot *p, const char *name, const char *value);
void plot_num(struct plot *p, const char *name, double value);

/* Runs gnuplot on the script and puts its outputs in place: 0 when all
 * are; -1 when none is (each named "not written" on stderr with why:
 * gnuplot missing, its exit status, a file cut short); 1 when gnuplot is
 * not installed and p->optional (a note said so, nothing written). */
int plot_run(struct plot *p);

#endif
