# Takeoff, transition, landing: altitude, speeds, attitude, gear force and
# throttle, one quantity (one unit) per panel, the keys beside the panels.
set datafile separator ","
set termoption noenhanced
set grid
set key outside right top vertical font ",9" width -2
set lmargin 12
set rmargin 25
set multiplot layout 5, 1 title "p11: takeoff from rest, climb to 5 m, transition to 10 m/s, stop and landing (attitude controller)"
set format x ""
set ylabel "Altitude [m]"
plot csv using "t_s":"altitude_m" with lines lw 2 title "altitude"
set ylabel "Speed [m/s]"
plot csv using "t_s":"u_mps" with lines lw 2 title "forward speed u", \
     csv using "t_s":"climb_rate_mps" with lines lw 1 title "climb rate"
set ylabel "Attitude [deg]"
plot csv using "t_s":"theta_deg" with lines lw 2 title "pitch attitude theta", \
     csv using "t_s":"cmd_pitch_deg" with lines lw 1 dt 2 title "pitch command", \
     csv using "t_s":"phi_deg" with lines lw 1 title "roll attitude phi"
set ylabel "Force [N]"
plot csv using "t_s":"gear_up_N" with lines lw 2 title "gear, vertical force"
set format x "%g"
set xlabel "Time [s]"
set ylabel "Throttle [-]"
set yrange [0:1]
plot csv using "t_s":"throttle" with lines lw 2 title "throttle"
unset multiplot
