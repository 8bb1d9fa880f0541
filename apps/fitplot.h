/* jp-fit's --plot PREFIX: for the trims and for the flight (each set the
 * fit has), the measured columns with the model at the start and at the
 * estimate and the residuals (fitted - measured) as PREFIX-trims.csv and
 * PREFIX-flight.csv (columns: the operating point or time_s, then
 * measured_COL, start_COL, fitted_COL, residual_COL for each column; start
 * NaN throughout when the start does not trim or fly, with a note), drawn
 * by gnuplot as PREFIX-SET.png and .svg through the style
 * apps/plots/fit-trims.gp or fit-flight.gp (plot.h: plot_style; a copy in
 * $JETPACK_PLOT_PATH restyles it).  The style is given the variables
 * data_file, png_file, svg_file, fig_title, x_column, x_label, n_series
 * and for each series K = 1..n_series column_K (COL), label_K (its axis
 * label in words with its unit), unit_K ("[deg]") and start_K (1 when the
 * start is drawn).  Each file is written whole or not at all (outfile.h,
 * plot.h). */
#ifndef JETPACK_APPS_FITPLOT_H
#define JETPACK_APPS_FITPLOT_H

#include "cli.h"
#include "fitdata.h"

/* The CSV files and figures for the data d and/or fd (NULL: none) of the
 * free parameters fp[0..np), base their start, est the estimate (dc names
 * the columns): 0, or -1 when a figure was not made (the CSV files are
 * written); dies (status 2) when a file cannot be written or the fitted
 * model does not trim or fly. */
int fit_plot(const struct cli *c, const struct fit_columns *dc, const struct jp_params *base,
             const char *prefix, const struct jp_fit_param *fp, int np, const double *est,
             const struct jp_trim_data *d, const struct jp_flight_data *fd);

#endif
