# Root locus of the p11 rigid-body eigenvalues against airspeed 0-28 m/s.
# Called by run.sh with off = 'off/modes.csv', on = 'on/modes.csv'.
set datafile separator ","
set termoption noenhanced
set multiplot layout 1, 2 title "p11 eigenvalues, 0-28 m/s (colour: airspeed)"
set grid
set xlabel "Real part [1/s]"
set ylabel "Imaginary part [rad/s]"
set cblabel "Airspeed [m/s]"
set palette defined (0 "#1f4e9c", 14 "#2ca02c", 28 "#c0392b")
set cbrange [0:28]
set xrange [-4.5:1.5]
set yrange [-3.5:3.5]
set arrow 1 from 0, graph 0 to 0, graph 1 nohead dashtype 2 lc rgb "#888888"
set title "CG airspeed at the ducts (paper)"
plot off using "re_1ps":"im_radps":"airspeed_mps" with points pt 7 ps 0.8 lc palette notitle, \
     off using "re_1ps":(-column("im_radps")):"airspeed_mps" with points pt 7 ps 0.8 lc palette notitle
set title "local airspeed at each duct (duct.local_velocity)"
plot on using "re_1ps":"im_radps":"airspeed_mps" with points pt 7 ps 0.8 lc palette notitle, \
     on using "re_1ps":(-column("im_radps")):"airspeed_mps" with points pt 7 ps 0.8 lc palette notitle
unset multiplot
