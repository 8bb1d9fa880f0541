# p11's handling-quality metrics (ADS-33E-PRF definitions): called by
# run.sh with dir = the output directory.
set datafile separator ","
set termoption noenhanced
set grid
# every key in its panel's top margin, clear of the data
set key tmargin horizontal center maxcols 2 font ",9"
# a point of an unstable closed loop (max_real_1ps > 0) is left out: its
# metrics mean nothing
ok(c) = column("max_real_1ps") <= 1e-9 ? column(c) : 1/0
set multiplot layout 2,3 title "p11: handling-quality metrics (ADS-33E-PRF definitions; closed loops: stable points only; no Level boundaries drawn)\n"
set xlabel "Airspeed [m/s]"
set ylabel "Bandwidth [rad/s]"
plot dir.'/attitude.csv' using "airspeed_mps":(ok("pitch_bw_radps")) with linespoints lw 2 pt 7 ps 0.6 lc rgb "#1f4e9c" title "pitch, attitude controller", \
     dir.'/attitude.csv' using "airspeed_mps":(ok("roll_bw_radps")) with linespoints lw 2 pt 5 ps 0.6 lc rgb "#1f4e9c" dt 2 title "roll, attitude controller", \
     dir.'/rate.csv' using "airspeed_mps":(ok("pitch_bw_radps")) with linespoints lw 2 pt 7 ps 0.6 lc rgb "#c0392b" title "pitch, rate controller", \
     dir.'/rate.csv' using "airspeed_mps":(ok("roll_bw_radps")) with linespoints lw 2 pt 5 ps 0.6 lc rgb "#c0392b" dt 2 title "roll, rate controller"
set ylabel "Heave fit [s]"
plot dir.'/attitude.csv' using "airspeed_mps":(ok("heave_T_s")) with linespoints lw 2 pt 7 ps 0.6 lc rgb "#1f4e9c" title "T, attitude controller", \
     dir.'/attitude.csv' using "airspeed_mps":(ok("heave_tau_s")) with linespoints lw 2 pt 5 ps 0.6 lc rgb "#1f4e9c" dt 2 title "tau, attitude controller", \
     dir.'/rate.csv' using "airspeed_mps":(ok("heave_T_s")) with linespoints lw 2 pt 7 ps 0.6 lc rgb "#c0392b" title "T, rate controller", \
     dir.'/rate.csv' using "airspeed_mps":(ok("heave_tau_s")) with linespoints lw 2 pt 5 ps 0.6 lc rgb "#c0392b" dt 2 title "tau, rate controller"
set ylabel "Mid-term: least damping ratio [-]"
set yrange [-1.1:1.7]
plot dir.'/attitude.csv' using "airspeed_mps":(ok("midterm_damping")) with linespoints lw 2 pt 7 ps 0.6 lc rgb "#1f4e9c" title "attitude controller", \
     dir.'/rate.csv' using "airspeed_mps":(ok("midterm_damping")) with linespoints lw 2 pt 7 ps 0.6 lc rgb "#c0392b" title "rate controller", \
     dir.'/open.csv' using "airspeed_mps":"midterm_damping" with linespoints lw 2 pt 9 ps 0.6 lc rgb "#555555" dt 3 title "open loop (unstable: all points)"
set xlabel "Bandwidth [rad/s] (actuator lags 0.02-0.2 s, hover and 10 m/s)"
set ylabel "Phase delay [s]"
set autoscale y
set yrange [0:0.085]
set xrange [4.5:12.5]  # (room for the labels of the edge points)
plot dir.'/lag.csv' using "pitch_bw_radps":"pitch_tau_p_s" with points pt 7 ps 1 lc rgb "#1f4e9c" title "pitch", \
     dir.'/lag.csv' using "roll_bw_radps":"roll_tau_p_s" with points pt 5 ps 1 lc rgb "#c0392b" title "roll", \
     dir.'/lag.csv' using "pitch_bw_radps":(column("airspeed_mps") == 0 ? column("pitch_tau_p_s") : 1/0):(sprintf("%g s", column("actuator_time_constant_s"))) with labels offset 0,1 font ",8" notitle
set autoscale y
set autoscale x
set offsets graph 0.04, graph 0.04, graph 0.06, graph 0.06  # the end points clear of the border
set xlabel "Pitch attitude gain [1/s]"
set ylabel "Pitch bandwidth [rad/s]"
plot dir.'/gains.csv' every 3::1 using "attitude_gain_pitch_1ps":"pitch_bw_radps" with linespoints lw 2 pt 7 lc rgb "#1f4e9c" title "hover, 50 ms actuator lag"
unset multiplot
