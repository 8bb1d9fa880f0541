# Figure 13: pitch attitude of the simulated jetpack against the command
# (top) and the pitch vane that holds it (bottom), each on its own axis.
set datafile separator ","
set termoption noenhanced
set grid
set xrange [0:60]
set multiplot layout 2,1 title "p11, nested attitude controller: the paper's Figure 13 pitch-command flight"
set key bottom left box opaque reverse Left
set ylabel "Pitch attitude [deg]"
set ytics 4
# room above and below the curves: the dip near 45 s (-15.96 deg) ran
# along the bottom border
set offsets 0, 0, graph 0.08, graph 0.08
set format x ""
set tmargin 3
plot csv using "t_s":"cmd_pitch_deg" with lines lw 2 dt 2 lc rgb "#000000" title "command", \
     csv using "t_s":"theta_deg" with lines lw 2 lc rgb "#1f4e9c" title "model"
set format x "%g"
set xlabel "Time [s]"
set ylabel "Pitch vane eta [deg]"
set ytics 5
set offsets 0, 0, graph 0.05, graph 0.05
set key top left box opaque reverse Left
set tmargin 1
plot csv using "t_s":"eta_deg" with lines lw 2 lc rgb "#b2182b" title "pitch vane eta"
unset multiplot
