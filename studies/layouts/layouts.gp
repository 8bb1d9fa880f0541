# Four layouts of the ducted-fan model (studies/layouts/run.sh sets dir):
# the 6-DOF trim from hover to 20 m/s and the rigid-body roots at hover and
# 10 m/s.
set datafile separator ","
set termoption noenhanced
set grid
set key top left box opaque
ok(c) = stringcolumn("status") eq "converged" ? column(c) : 1/0
files = "p11 single-duct tandem quad"
names = "p11 (jetpack, twin form) single-duct (8 kg UAV) tandem (1.4 t, 2 motors) quad (450 kg, 4 motors)"
colors = "#1f4e9c #c0392b #27ae60 #8e44ad"
f(i) = dir.'/'.word(files, i).'-trim.csv'
m(i) = dir.'/'.word(files, i).'-modes.csv'
t(i) = word(files, i)
c(i) = word(colors, i)
set multiplot layout 2,2 title "Four ducted-fan layouts, one model: 6-DOF trims 0-20 m/s and the open-loop rigid-body roots at hover and 10 m/s"
set xlabel "Airspeed [m/s]"
set ylabel "Pitch-down attitude [deg]"
plot for [i=1:4] f(i) using "airspeed_mps":(ok("pitch_down_deg")) with linespoints lw 2 pt 7 ps 0.5 lc rgb c(i) title t(i)
set ylabel "Collective throttle [-]"
set key bottom right box opaque
plot for [i=1:4] f(i) using "airspeed_mps":(ok("throttle")) with linespoints lw 2 pt 7 ps 0.5 lc rgb c(i) title t(i)
set ylabel "Shaft power per mass [W/kg]"
set key top left box opaque
plot for [i=1:4] f(i) using "airspeed_mps":(ok("engine_power_kW") * 1000 / word("220 8 1400 450", i)) with linespoints lw 2 pt 7 ps 0.5 lc rgb c(i) title t(i)
set xlabel "Real part [1/s]"
set ylabel "Imaginary part [rad/s]"
set key top left box opaque
set xzeroaxis lt -1
set yzeroaxis lt -1
# the rigid-body roots (engine lags at -1/T left out: they sit far left);
# the single duct's nutation at 36 rad/s is off the scale (README)
set xrange [-3:1.5]
set yrange [-2.5:2.5]
rig(c) = strstrt(stringcolumn("mode"), "engine lag") == 0 ? column(c) : 1/0
plot for [i=1:4] m(i) using (column("airspeed_mps") == 0 ? rig("re_1ps") : 1/0):"im_radps" with points pt 7 ps 1.3 lc rgb c(i) title t(i).' hover', \
     for [i=1:4] m(i) using (column("airspeed_mps") == 0 ? rig("re_1ps") : 1/0):(-column("im_radps")) with points pt 7 ps 1.3 lc rgb c(i) notitle, \
     for [i=1:4] m(i) using (column("airspeed_mps") == 10 ? rig("re_1ps") : 1/0):"im_radps" with points pt 6 ps 1.6 lw 2 lc rgb c(i) title t(i).' 10 m/s', \
     for [i=1:4] m(i) using (column("airspeed_mps") == 10 ? rig("re_1ps") : 1/0):(-column("im_radps")) with points pt 6 ps 1.6 lw 2 lc rgb c(i) notitle
unset multiplot
