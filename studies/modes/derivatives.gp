# Stability and control derivatives of p11 against airspeed, with the
# duct.local_velocity option off (solid) and on (dashed).  The hover point
# (0 m/s) is a marker of its own: the per-axis CP height is discontinuous
# there (README, The model), so it is not joined to forward flight.
set datafile separator ","
set termoption noenhanced
# each panel's key in its top margin, clear of the curves; its y label
# says in words what the derivatives are
set key tmargin horizontal center font ",9"
set grid
set xlabel "Airspeed [m/s]"
set xrange [-1:29]
set multiplot layout 2, 3 title "Stability and control derivatives of p11 against airspeed\nlines: forward flight (solid: the paper's CG airspeed, dashed: the local airspeed at each duct); markers: hover (filled: CG, open: local)\n"
groups = "Xu,Zw Mu,Mw Mq,Lp,Nr Lv,Nv M_eta,L_xi,N_zeta Lq,Mp"
units = "1/s rad/(m_s) 1/s rad/(m_s) 1/s^2 1/s"
words_of = "speed_and_heave_damping pitch_stability rate_damping dihedral_and_weathercock control_power gyroscopic_coupling"
do for [k = 1:words(groups)] {
    g = word(groups, k)
    gs = g
    while (strstrt(gs, ",") > 0) { gs = gs[1:strstrt(gs, ",") - 1] . " " . gs[strstrt(gs, ",") + 1:] }
    n = words(gs)
    u = word(units, k)
    while (strstrt(u, "_") > 0) { u = u[1:strstrt(u, "_") - 1] . " " . u[strstrt(u, "_") + 1:] }
    w = word(words_of, k)
    while (strstrt(w, "_") > 0) { w = w[1:strstrt(w, "_") - 1] . " " . w[strstrt(w, "_") + 1:] }
    set ylabel w." [".u."]"
    plot for [i=1:n] off every ::1 using "derivative":word(gs,i) with lines lw 2 lc i title word(gs,i), \
         for [i=1:n] on every ::1 using "derivative":word(gs,i) with lines lw 2 dt 2 lc i notitle, \
         for [i=1:n] off every ::0::0 using "derivative":word(gs,i) with points pt 7 ps 1.2 lc i notitle, \
         for [i=1:n] on every ::0::0 using "derivative":word(gs,i) with points pt 6 ps 1.6 lc i notitle
}
unset multiplot
