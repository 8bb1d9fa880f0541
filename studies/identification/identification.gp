# Measured (synthetic, noisy) against fitted: the trim curve and the flight
# of the joint estimate.  Called by run.sh with dir = the output directory.
set datafile separator ","
set termoption noenhanced
set grid
set multiplot layout 2,2 title "p11: identification of duct height, pitch-vane area and CP cap from synthetic flight-test data (points: measured, lines: fitted)"
# the keys boxed wide enough for their text (pngcairo's metrics), where
# no data lies
set key bottom left box opaque reverse Left width 1
set xlabel "Pitch-down attitude [deg]"
set ylabel "Pitch-vane deflection eta [deg]"
plot dir.'/trims.csv' using "pitch_down_deg":"eta_deg" with points pt 7 ps 0.6 lc rgb "#444444" title "measured", \
     dir.'/trims-fitted.csv' using "pitch_down_deg":"eta_deg" with lines lw 2 lc rgb "#1f4e9c" title "fitted"
set ylabel "Airspeed [m/s]"
set key top left box opaque reverse Left width 1
plot dir.'/trims.csv' using "pitch_down_deg":"airspeed_mps" with points pt 7 ps 0.6 lc rgb "#444444" title "measured", \
     dir.'/trims-fitted.csv' using "pitch_down_deg":"airspeed_mps" with lines lw 2 lc rgb "#1f4e9c" title "fitted"
set xlabel "Time [s]"
set ylabel "Pitch attitude [deg]"
set key bottom left box opaque reverse Left width 1
plot dir.'/flight.csv' using "t_s":"theta_deg" with points pt 7 ps 0.3 lc rgb "#444444" title "measured", \
     dir.'/flight-fitted.csv' using "t_s":"theta_deg" with lines lw 2 lc rgb "#1f4e9c" title "fitted"
set ylabel "Residual of theta [deg]"
set key top left box opaque reverse Left width 1
# the two files side by side: theta_deg's column found by name in each
# header (a column added to the history moves it), and the residual
# fitted - measured, jp-fit's sign (its --plot, its "residuals")
col(f, name) = int(system("head -n 1 '".f."' | tr , '\\n' | grep -n -x -m 1 '".name."' | cut -d: -f1"))
tm = col(dir.'/flight.csv', "theta_deg")
tf = col(dir.'/flight-fitted.csv', "theta_deg")
nm = int(system("head -n 1 '".dir."/flight.csv' | tr , '\\n' | wc -l"))
if (tm < 1 || tf < 1) { print "identification.gp: no theta_deg column in the flight files"; exit status 1 }
plot "< paste -d, ".dir."/flight.csv ".dir."/flight-fitted.csv" using 1:(column(nm + tf) - column(tm)) with lines lw 1 lc rgb "#b2182b" title "fitted - measured"
unset multiplot
