# The paper's attitude controller against jp-design's LQR schedule, p11 and
# the quad (studies/control-design/run.sh sets dir): the least stable
# closed-loop root and the pitch bandwidth across the envelope, and the
# Figure-13 pitch command flown by each with its pitch control.
set datafile separator ","
set termoption noenhanced
set grid
set key box opaque
sel(a, c) = stringcolumn("aircraft") eq a && stringcolumn("controller") eq c ? column("max_re_1ps") : 1/0
r = dir.'/roots.csv'
h(a, c) = dir.'/'.a.'-'.c.'-hq.csv'
f(a, c) = dir.'/'.a.'-'.c.'-fig13.csv'
cp = "#1f4e9c"
cq = "#c0392b"
set multiplot layout 3,2 title "The paper's attitude controller (dashed) against jp-design's LQR schedule (solid), p11 (blue) and the quad (red); bandwidth as ADS-33E-PRF defines it"
set xlabel "Airspeed [m/s]"
set ylabel "Least stable closed-loop root [1/s]"
set key bottom right
plot r using "airspeed_mps":(sel("p11", "attitude")) with linespoints dt 2 lw 2 pt 6 lc rgb cp title "p11 attitude", \
     r using "airspeed_mps":(sel("p11", "lqr")) with linespoints lw 2 pt 7 lc rgb cp title "p11 LQR", \
     r using "airspeed_mps":(sel("quad", "attitude")) with linespoints dt 2 lw 2 pt 6 lc rgb cq title "quad attitude", \
     r using "airspeed_mps":(sel("quad", "lqr")) with linespoints lw 2 pt 7 lc rgb cq title "quad LQR"
set ylabel "Pitch bandwidth [rad/s]"
set logscale y
set key top left
plot h("p11", "attitude") using "airspeed_mps":"pitch_bw_radps" with linespoints dt 2 lw 2 pt 6 lc rgb cp title "p11 attitude", \
     h("p11", "lqr") using "airspeed_mps":"pitch_bw_radps" with linespoints lw 2 pt 7 lc rgb cp title "p11 LQR", \
     h("quad", "attitude") using "airspeed_mps":"pitch_bw_radps" with linespoints dt 2 lw 2 pt 6 lc rgb cq title "quad attitude", \
     h("quad", "lqr") using "airspeed_mps":"pitch_bw_radps" with linespoints lw 2 pt 7 lc rgb cq title "quad LQR"
unset logscale y
set xlabel "Time [s]"
set xrange [0:60]
set ylabel "p11 pitch attitude [deg]"
set yrange [-18:5]
set key bottom left
plot f("p11", "lqr") using "t_s":"cmd_pitch_deg" with lines lw 1.5 lc rgb "black" title "command (Figure 13)", \
     f("p11", "attitude") using "t_s":"theta_deg" with lines dt 2 lw 2 lc rgb cp title "attitude controller", \
     f("p11", "lqr") using "t_s":"theta_deg" with lines lw 2 lc rgb cp title "LQR schedule"
set ylabel "quad pitch attitude [deg]"
set yrange [*:*]
plot f("quad", "lqr") using "t_s":"cmd_pitch_deg" with lines lw 1.5 lc rgb "black" title "command (Figure 13)", \
     f("quad", "attitude") using "t_s":"theta_deg" with lines dt 2 lw 2 lc rgb cq title "attitude controller", \
     f("quad", "lqr") using "t_s":"theta_deg" with lines lw 2 lc rgb cq title "LQR schedule"
set yrange [*:*]
set ylabel "p11 pitch vane deflection eta [deg]"
set key top left
plot f("p11", "attitude") using "t_s":"eta_deg" with lines dt 2 lw 2 lc rgb cp title "attitude controller", \
     f("p11", "lqr") using "t_s":"eta_deg" with lines lw 2 lc rgb cp title "LQR schedule"
set ylabel "quad throttle differential dpitch [-]"
plot f("quad", "attitude") using "t_s":"dpitch" with lines dt 2 lw 2 lc rgb cq title "attitude controller", \
     f("quad", "lqr") using "t_s":"dpitch" with lines lw 2 lc rgb cq title "LQR schedule"
unset multiplot
