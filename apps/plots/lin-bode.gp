# jp-lin --hq -o DIR's Bode plots: the closed loop's frequency responses
# of one point (DIR/NAME_bode.csv), magnitude above, phase below, as PNG
# and SVG.  jp-lin sets the variables below and then loads this file.
# Restyle by a copy of this file in a directory of $JETPACK_PLOT_PATH
# (doc/outputs.md).
#
# The variables (jp-lin sets every one):
#   bode_csv             the point's frequency responses (NAME_bode.csv)
#   out_png, out_svg     the files written (NAME_bode.png, .svg)
#   title                the figure's title (the controller, the point)
set datafile separator ','
set grid
set logscale x
set key outside right
set lmargin 12
set rmargin 34
do for [fmt in 'png svg'] {
  if (fmt eq 'png') { set terminal pngcairo size 1000,700 font 'Sans,10' } else { set terminal svg size 1000,700 font 'Sans,10' }
  set termoption noenhanced
  set output (fmt eq 'png' ? out_png : out_svg)
  set multiplot layout 2,1 title title
  do for [panel in 'mag_dB phase_deg'] {
    if (panel eq 'mag_dB') {
      set xlabel ''
      set ylabel 'Magnitude [dB]'
    } else {
      set xlabel 'Frequency [rad/s]'
      set ylabel 'Phase [deg]'
    }
    plot bode_csv using 'frequency_radps':'pitch_'.panel with lines lw 2 dt 1 title 'theta / pitch command', \
      bode_csv using 'frequency_radps':'roll_'.panel with lines lw 2 dt 2 title 'phi / roll command', \
      bode_csv using 'frequency_radps':'yaw_'.panel with lines lw 2 dt 3 title 'psi / yaw-rate command', \
      bode_csv using 'frequency_radps':'climb_rate_'.panel with lines lw 2 dt 4 title 'climb rate / its command'
  }
  unset multiplot
  unset output
}
