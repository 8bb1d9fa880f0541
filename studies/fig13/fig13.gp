# Figure 13: pitch attitude of the simulated jetpack against the command.
set datafile separator ","
set termoption noenhanced
set grid
set key bottom left box opaque
set xlabel "Time [s]"
set ylabel "Pitch attitude [deg]"
set xrange [0:60]
set yrange [-20:5]
set title "Pitch-attitude command and simulated response (p11, attitude controller)"
plot csv using "t_s":"cmd_pitch_deg" with lines lw 2 dt 2 lc rgb "#444444" title "command", \
     csv using "t_s":"theta_deg" with lines lw 2 lc rgb "#1f4e9c" title "model", \
     csv using "t_s":"eta_deg" with lines lw 1 lc rgb "#c0392b" title "pitch vane eta"
