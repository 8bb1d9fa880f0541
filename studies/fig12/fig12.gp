# Figure 12 of the paper: trimmed pitch-vane deflection and airspeed against
# pitch-down attitude in level flight.  Called by run.sh with
#   csv = 'trim.csv', title = '...', dmax = 30 (deg), sat = first saturated
#   attitude (deg) or -1
set datafile separator ","
set termoption noenhanced
set key top left box opaque
set grid
set xlabel "Pitch down attitude [deg]"
set ylabel "Pitch vane deflection [deg]"
set y2label "Airspeed [m/s]"
# (a margin of 1 deg: the end points' markers clear of the borders)
set xrange [-1:31]
set xtics 0, 5, 30
# the airspeed axis's ticks on the deflection axis's grid lines: both
# ranges 9 tick intervals of 5 (airspeed 0, hover, off the bottom border)
set yrange [-10:35]
set y2range [-5:40]
set ytics -10, 5, 35 nomirror
set y2tics 0, 5, 40
set title title
set arrow 1 from -1, dmax to 31, dmax nohead dashtype 2 lc rgb "#999999"
set label 1 sprintf("vane limit %g deg", dmax) at 29, dmax + 1.2 right tc rgb "#666666"
# the attitudes without a trim (the vane would have to exceed its limit)
if (sat >= 0) {
    set object 1 rect from sat - 0.5, graph 0 to 31, graph 1 fc rgb "#f3d9d9" fs solid 0.5 noborder behind
    set label 2 "no trim: pitch vane saturated" at sat + 0.5, 15 tc rgb "#a03030"
}
plot csv using "pitch_down_deg":"eta_deg" with linespoints lw 2 pt 7 ps 0.6 lc rgb "#1f4e9c" title "Pitch vane (model)", \
     csv using "pitch_down_deg":"airspeed_mps" axes x1y2 with linespoints lw 2 pt 5 ps 0.6 lc rgb "#c0392b" title "Airspeed (model)"
