# jp-sweep --plot's figures: trim-curves, summary and, for two
# parameters, margin-map, each as PNG and SVG.  jp-sweep sets the
# variables below and then loads this file (a copy of it is kept in
# DIR/plots.gp after them).  Restyle by a copy of this file in a
# directory of $JETPACK_PLOT_PATH (doc/outputs.md).
#
# The variables (jp-sweep sets every one):
#   dir                  the directory of the data files (trim-curves.dat,
#                        summary-curve.dat, margin-grid.dat)
#   out_trim_curves_png, out_trim_curves_svg, out_summary_png, ...svg,
#   out_margin_map_png, ...svg, out_margin_contour   the files written
#   n_params             1 or 2 swept parameters
#   l1, l2               their names in words with units (l2 '' for one)
#   p1_lo, p1_hi, p2_lo, p2_hi   their ranges
#   ac, kind             the aircraft; the trims (level or steady flight)
#   pn, pu, pc, pk, pmax the pitch control: name, unit, axis words, key
#                        word, upper limit (the margin's reference)
#   trim_most            the most trims of one design point (1: points)
#   trim_xr, trim_pr, trim_sr (0/1) and their _lo, _hi: a range for a
#                        flat axis (pitch-down, pitch control, airspeed)
#   empty_x_lo, empty_x_hi   the x range of a panel with no trim
#   panel_value_1..6, panel_trims_1..6   the second parameter's value of
#                        each small multiple and whether it has a trim
#   has_2..has_7         summary-curve.dat's column has a number
#   sum1_*, sum2_*       a summary panel's axes: _y2 (drawn), _yr and
#                        _y2r (0/1: a range) with _lo and _hi
#   any_eta, boundary    the eta map has a number; the margin changes sign
#   zero_label, zero_label_x, zero_label_y   the contour's label
#   margin_knee          where the margin colours turn (just below 0)
pm = sprintf('%g%s', pmax, pu eq '-' ? '' : ' '.pu)
set termoption noenhanced
set grid
# a sequential colour map that prints in grey: dark to light
set palette defined (0 '#08306b', 0.35 '#2171b5', 0.7 '#6baed6', 1 '#c6dbef')
if (n_params == 2) { set cbrange [p2_lo:p2_hi] } else { set cbrange [p1_lo:p1_hi] }
do for [fmt in 'png svg'] {
  if (fmt eq 'png') { set terminal pngcairo size 1300,560 font 'Sans,11' } else { set terminal svg size 1300,560 font 'Sans,11' }
  set termoption noenhanced
  # trim curves, coloured by the (first) parameter
  set output (fmt eq 'png' ? out_trim_curves_png : out_trim_curves_svg)
  set cbrange [p1_lo:p1_hi]
  if (n_params == 1) {
    set multiplot layout 1,2 margins 0.06,0.91,0.12,0.9 spacing 0.19 title ac.': '.kind.' trim curves, one per '.l1.' (colour)'
    set cblabel l1
    set xlabel 'Pitch-down attitude [deg]'
    set ylabel pc
    if (trim_most == 0) {
      set xrange [empty_x_lo:empty_x_hi]
      set yrange [-pmax:pmax]
      set label 2 'no design point trims here' at graph 0.5, 0.5 center front
    }
    if (trim_xr) { set xrange [trim_xr_lo:trim_xr_hi] }
    if (trim_pr) { set yrange [trim_pr_lo:trim_pr_hi] }
    if (trim_most > 1) {
      plot dir.'/trim-curves.dat' using 1:2:4 with lines lw 1.5 lc palette notitle
    } else {
      plot dir.'/trim-curves.dat' using 1:2:4 with points pt 7 ps 1 lc palette notitle
    }
    set ylabel 'Airspeed [m/s]'
    set autoscale y
    if (trim_most == 0) { set yrange [0:1] }
    if (trim_sr) { set yrange [trim_sr_lo:trim_sr_hi] }
    if (trim_most > 1) {
      plot dir.'/trim-curves.dat' using 1:3:4 with lines lw 1.5 lc palette notitle
    } else {
      plot dir.'/trim-curves.dat' using 1:3:4 with points pt 7 ps 1 lc palette notitle
    }
    unset multiplot
    unset label 2
    set autoscale xy
  } else {
    # small multiples: eta curves against attitude at six values of the
    # second parameter (every design of the first in each panel); the
    # margin map shows every value
    set multiplot layout 2,3 title ac.': '.pk.' trim curves (colour: '.l1.'), one panel per '.l2.' (the margin map shows every value)'
    set cblabel l1
    set xlabel 'Pitch-down attitude [deg]'
    set ylabel pn.' ['.pu.']'
    do for [q = 1:6] {
      v = value(sprintf('panel_value_%d', q))
      if (value(sprintf('panel_trims_%d', q))) {
        unset label 2
        set autoscale xy
        if (trim_xr) { set xrange [trim_xr_lo:trim_xr_hi] }
        if (trim_pr) { set yrange [trim_pr_lo:trim_pr_hi] }
      } else {
        set xrange [empty_x_lo:empty_x_hi]
        set yrange [-pmax:pmax]
        set label 2 'no design point trims here' at graph 0.5, 0.5 center front
      }
      set title sprintf('%s = %g', l2, v)
      if (trim_most > 1) {
        plot dir.'/trim-curves.dat' using 1:($5 == v ? $2 : NaN):4 with lines lw 1 lc palette notitle
      } else {
        plot dir.'/trim-curves.dat' using 1:($5 == v ? $2 : NaN):4 with points pt 7 ps 1 lc palette notitle
      }
    }
    unset title
    unset multiplot
    unset label 2
    set autoscale xy
  }
  # the summary against the first parameter; every value of the second
  # as a colour; the keys in each panel's top margin (below the title,
  # clear of the curves), the tick labels level and inside the canvas
  set output (fmt eq 'png' ? out_summary_png : out_summary_svg)
  set multiplot layout 1,2 title ac.': design summary against '.l1.(l2 eq '' ? '' : ' (left: colour '.l2.'; right: a map over both)')."\n"
  set xlabel l1
  set key tmargin center horizontal maxrows 2 width 2 font ',10'
  if (n_params == 2) {
    set cblabel l2
    set cbrange [p2_lo:p2_hi]
  }
  # a summary panel draws the columns that have a number (a curve with
  # none is left out; a panel with none says that no design point trims)
  do for [panel = 1:2] {
    if (panel == 1 || n_params == 1) {
      s = sprintf('sum%d_', panel)
      sep = "plot dir.'/summary-curve.dat'"
      cmd = ''
      y2 = value(s.'y2')
      # a fraction beside attitudes in deg: two axes
      ax = pu eq '-' ? ' axes x1y2' : ''
      if (n_params == 2) {
        set ylabel 'Control margin ['.pu.']'
        if (has_3) { cmd = cmd.sep." using 1:3:8 with lines lw 1 lc palette notitle"; sep = ", ''" }
      } else {
        if (panel == 1) {
          if (pu eq '-') { set ylabel pn.' ['.pu.']' } else { set ylabel 'Angle [deg]' }
          if (y2) { set y2label 'Pitch-down attitude [deg]' }
          if (has_2) { cmd = cmd.sep." using 1:2 with linespoints pt 7 ps 0.6 dt 1 title 'largest |'.pn.'|'"; sep = ", ''" }
          if (has_3) { cmd = cmd.sep." using 1:3 with linespoints pt 5 ps 0.6 dt 2 title 'control margin'"; sep = ", ''" }
          if (has_4) { cmd = cmd.sep." using 1:4".ax." with linespoints pt 9 ps 0.6 dt 3 title pn.' zero crossing (pitch-down)'"; sep = ", ''" }
          if (has_5) { cmd = cmd.sep." using 1:5".ax." with linespoints pt 13 ps 0.6 dt 4 title 'largest trimmable pitch-down'"; sep = ", ''" }
        } else {
          set ylabel 'Hover throttle [-]'
          if (y2) { set y2label 'Airspeed [m/s]' }
          if (has_6) { cmd = cmd.sep." using 1:6 with linespoints pt 7 ps 0.6 title 'hover throttle'"; sep = ", ''" }
          if (has_7) { cmd = cmd.sep." using 1:7 axes x1y2 with linespoints pt 5 ps 0.6 dt 2 title 'airspeed at the largest trimmable pitch-down'"; sep = ", ''" }
        }
      }
      if (y2) {
        set y2tics
        set ytics nomirror
      }
      if (value(s.'yr')) { set yrange [value(s.'yr_lo'):value(s.'yr_hi')] }
      if (y2 && value(s.'y2r')) { set y2range [value(s.'y2r_lo'):value(s.'y2r_hi')] }
      if (cmd eq '') {
        set xrange [p1_lo:p1_hi]
        set label 2 'no design point trims' at graph 0.5, 0.5 center front
        plot NaN notitle
        unset label 2
      } else {
        # the end points' markers and a curve at a range's end (the
        # largest trimmable attitude at 30 deg) clear of the borders
        set autoscale xfix
        set offsets graph 0.02, graph 0.02, graph 0.05, graph 0.05
        eval cmd
      }
      if (y2) {
        unset y2tics
        unset y2label
        set ytics mirror
      }
      set offsets 0, 0, 0, 0
      set autoscale xy
      set autoscale y2
    }
  }
  if (n_params == 2) {
    # the largest |eta| as a map over both parameters (as lines, one per
    # value of the second, they tangled where the curves stop short of
    # the vane limit)
    set ylabel l2
    if (!any_eta) {
      set xrange [p1_lo:p1_hi]
      set yrange [p2_lo:p2_hi]
      set label 2 'no design point trims' at graph 0.5, 0.5 center front
      plot NaN notitle
      unset label 2
      set autoscale xy
    } else {
      set view map
      set pm3d map
      set cblabel 'Largest |'.pn.'| ['.pu.']'
      set cbrange [0:pmax]
      unset key
      splot dir.'/margin-grid.dat' using 1:2:4 with pm3d notitle
      unset view
      unset pm3d
      set autoscale xy
    }
  }
  unset multiplot
  unset key
  # the zero-margin contour (where the margin changes sign): a table
  # gnuplot writes and reads back
  if (n_params == 2 && boundary) {
    set contour base
    set cntrparam levels discrete 0
    unset surface
    set table out_margin_contour
    splot dir.'/margin-grid.dat' using 1:2:3 with lines notitle
    unset table
    unset contour
    set surface
  }
  if (n_params == 2) {
    set output (fmt eq 'png' ? out_margin_map_png : out_margin_map_svg)
    set view map
    set pm3d map
    set xlabel l1
    set ylabel l2
    set cblabel 'Control margin ['.pu.']'
    set title ac.': control margin over '.l1.' and '.l2."\n".'('.pm.' less the largest |'.pn.'|; negative: the share of 0-'.pm.' that does not trim)'
    set cbrange [-pmax:pmax]
    set zrange [-pmax:pmax]
    set palette defined (-pmax '#67001f', margin_knee '#f4a582', 0 '#d1e5f0', pmax '#053061')
    unset key
    # the contour's label beside it
    if (zero_label) { set label 1 'zero margin: the lowest trimmable design' at zero_label_x, zero_label_y left offset 1,0 front tc rgb 'black' }
    if (boundary) {
      splot dir.'/margin-grid.dat' using 1:2:3 with pm3d notitle, \
        out_margin_contour using 1:2:(0) with lines lw 3 lc rgb 'black' notitle
    } else {
      splot dir.'/margin-grid.dat' using 1:2:3 with pm3d notitle
    }
    unset label 1
    unset view
    unset pm3d
    unset title
    set autoscale z
    set palette defined (0 '#08306b', 0.35 '#2171b5', 0.7 '#6baed6', 1 '#c6dbef')
  }
  unset output
}
