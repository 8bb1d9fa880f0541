# jp-fit --plot PREFIX: the figure PREFIX-trims.png and .svg, measured trims against the operating point
# (left: measured, the model at the start and at the estimate; right: the
# residuals, fitted - measured), one row per measured column.
#
# jp-fit sets these variables, then loads this file (apps/fitplot.h;
# restyle by a copy of this file in a directory of $JETPACK_PLOT_PATH):
#   data_file            PREFIX-trims.csv, the data drawn
#   png_file, svg_file   the figure's two files
#   fig_title            the figure's title
#   x_column, x_label    the abscissa's column and its label
#   n_series             the measured columns drawn
#   column_K             the K-th (from 1) column's name COL: the CSV has
#                        measured_COL, start_COL, fitted_COL, residual_COL
#   label_K, unit_K      its axis label and its unit ("[deg]")
#   start_K              1 when the model at the start is drawn (0: it did
#                        not trim or fly, and start_COL is NaN)
set datafile separator ','
set grid
# the key in the panel's top margin, clear of the data
set key tmargin horizontal left font ',9'
do for [f = 1:2] {
    height = 80 + 240 * n_series
    if (f == 1) {
        set terminal pngcairo size 1100,height font 'Sans,10'
        set termoption noenhanced
        set output png_file
    } else {
        set terminal svg size 1100,height font 'Sans,10'
        set termoption noenhanced
        set output svg_file
    }
    set multiplot layout n_series,2 title fig_title
    do for [k = 1:n_series] {
        col = value(sprintf('column_%d', k))
        measured = 'measured_'.col
        start = 'start_'.col
        fitted = 'fitted_'.col
        residual = 'residual_'.col
        set xlabel (k == n_series ? x_label : '')
        set ylabel value(sprintf('label_%d', k))
        if (value(sprintf('start_%d', k))) {
            plot data_file using x_column:measured with points pt 7 ps 0.7 lc rgb '#444444' title 'measured', \
                 '' using x_column:start with lines lw 2 dt 2 lc rgb '#c0392b' title 'start', \
                 '' using x_column:fitted with lines lw 2 lc rgb '#1f4e9c' title 'fitted'
        } else {
            plot data_file using x_column:measured with points pt 7 ps 0.7 lc rgb '#444444' title 'measured', \
                 '' using x_column:fitted with lines lw 2 lc rgb '#1f4e9c' title 'fitted'
        }
        set ylabel 'residual '.value(sprintf('unit_%d', k))
        plot 0 with lines lc rgb '#888888' notitle, \
             data_file using x_column:residual with points pt 7 ps 0.7 lc rgb '#1f4e9c' title 'fitted - measured'
    }
    unset multiplot
    unset output
}
