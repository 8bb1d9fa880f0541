# Takeoff, transition, landing: altitude, attitude, speed, gear force.
set datafile separator ","
set termoption noenhanced
set grid
set xlabel "Time [s]"
set key top right font ",9"
set multiplot layout 3, 1 title "p11: takeoff from rest, climb to 5 m, 10 m/s, stop, landing"
set ylabel "m, m/s"
plot csv using "t_s":"altitude_m" with lines lw 2 title "altitude [m]", \
     csv using "t_s":"u_mps" with lines lw 2 title "u [m/s]", \
     csv using "t_s":"climb_rate_mps" with lines lw 1 title "climb rate [m/s]"
set ylabel "deg"
plot csv using "t_s":"theta_deg" with lines lw 2 title "theta [deg]", \
     csv using "t_s":"cmd_pitch_deg" with lines lw 1 dt 2 title "pitch command [deg]", \
     csv using "t_s":"phi_deg" with lines lw 1 title "phi [deg]"
set ylabel "N"
plot csv using "t_s":"gear_up_N" with lines lw 2 title "gear, vertical force [N]", \
     csv using "t_s":(column("throttle") * 2000) with lines lw 1 title "throttle x 2000"
unset multiplot
