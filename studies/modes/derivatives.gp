# Stability and control derivatives of p11 against airspeed, with the
# duct.local_velocity option off (solid) and on (dashed).
set datafile separator ","
set termoption noenhanced
set key top right font ",8"
set grid
set xlabel "Airspeed [m/s]"
set multiplot layout 2, 3 title "p11 derivatives against airspeed (solid: paper's CG formulation, dashed: local duct airspeed)"
groups = "Xu,Zw Mu,Mw Mq,Lp,Nr Lv,Nv M_eta,L_xi,N_zeta Lq,Mp"
do for [k = 1:words(groups)] {
    g = word(groups, k)
    gs = g
    while (strstrt(gs, ",") > 0) { gs = gs[1:strstrt(gs, ",") - 1] . " " . gs[strstrt(gs, ",") + 1:] }
    n = words(gs)
    set title g
    set ylabel ""
    plot for [i=1:n] off using "derivative":word(gs,i) with lines lw 2 lc i title word(gs,i), \
         for [i=1:n] on using "derivative":word(gs,i) with lines lw 2 dt 2 lc i notitle
}
unset multiplot
