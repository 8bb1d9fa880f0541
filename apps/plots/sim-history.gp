# jp-sim --plot's figure: the history's columns against time, one panel
# per unit, as PNG and SVG.  jp-sim sets the variables below and then
# loads this file.  Restyle by a copy of this file in a directory of
# $JETPACK_PLOT_PATH (doc/outputs.md).
#
# The variables (jp-sim sets every one):
#   history              the history (CSV) the columns are read from
#   out_png, out_svg     the files written
#   title                the figure's title ('jp-sim: AIRCRAFT, HISTORY')
#   n_signals            the columns drawn, signal_1 .. signal_N (names
#                        in the history's header, in --plot's order)
#   n_panels             the panels, one per unit: panel_unit_G ('[deg]')
#                        and panel_signals_G (its columns' numbers, '1 3')
set datafile separator ','
set grid
set key outside right
set lmargin 12
set rmargin 24
do for [fmt in 'png svg'] {
  if (fmt eq 'png') { set terminal pngcairo size 1000,120 + 260 * n_panels font 'Sans,10' } else { set terminal svg size 1000,120 + 260 * n_panels font 'Sans,10' }
  set termoption noenhanced
  set output (fmt eq 'png' ? out_png : out_svg)
  set multiplot layout n_panels,1 title title
  do for [g = 1:n_panels] {
    set xlabel (g == n_panels ? 'Time [s]' : '')
    set ylabel value(sprintf('panel_unit_%d', g))
    # a column's dash type by its place in --plot's list
    plot for [k in value(sprintf('panel_signals_%d', g))] history using 't_s':value('signal_'.k) \
      with lines lw 2 dt 1 + (k - 1) % 4 title value('signal_'.k)
  }
  unset multiplot
  unset output
}
