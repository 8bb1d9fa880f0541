/* jp-sim --plot: the time history's columns drawn against time by
 * gnuplot (plot.h), one panel per unit, into NAME.png and NAME.svg beside
 * the history NAME.csv. */
#ifndef JETPACK_APPS_SIMPLOT_H
#define JETPACK_APPS_SIMPLOT_H

#include "cli.h"

/* Dies unless gnuplot can read the history hist back (plot_source) and
 * its plots' names are not hist itself. */
void simplot_check(const struct cli *c, const char *hist);

/* Dies unless every column of sigs (comma-separated) is one of cols. */
void simplot_columns(const struct cli *c, const char *sigs, const char *const *cols, int ncols);

/* Draws the columns of sigs (comma-separated, already checked) against
 * time into NAME.png and NAME.svg: one panel per unit, each with its unit
 * on the axis, every path and label passed exactly (plot.h); 0, or -1
 * when the plots are not written (said on stderr). */
int simplot_history(const struct cli *c, const char *aircraft, const char *hist, const char *sigs);

#endif
