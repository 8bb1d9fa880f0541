#!/bin/sh
# Every figure the studies and --plot options draw is rendered here and
# gnuplot writes no warning while drawing it (an empty range, a missing
# column); each PNG is a real image.  Usage: figures.sh BUILD_DIR SOURCE_DIR
build=$1
src=$2
. "$(dirname "$0")/testlib.sh"
command -v gnuplot > /dev/null || { bad "gnuplot is not installed (the quick start installs gnuplot-nox)"; finish; exit 1; }
png() { # a PNG of some size
    [ -s "$1" ] && [ "$(head -c 4 "$1" | od -An -c | tr -d ' ')" = "211PNG" ] && [ "$(wc -c < "$1")" -gt 10000 ]
}
for s in fig12 fig13 modes takeoff duct-height vane-area duct-height-vane-area identification hq layouts control-design; do
    sh "$src/studies/$s/run.sh" "$build" "$tmp/$s" > "$tmp/$s.out" 2> "$tmp/$s.err" && ok || bad "study $s failed: $(tail -n 3 "$tmp/$s.err")"
    # (gnuplot's warnings; not the apps' of a flight or trim outside the
    # model's validity, the vortex-ring range of a descent)
    grep -i "warning" "$tmp/$s.err" | grep -v "outside the model's validity" && bad "gnuplot warned while drawing $s" || ok
done
for f in fig12/fig12-p11.png fig12/fig12-p11-original.png fig13/fig13.png modes/root-locus.png \
         modes/derivatives.png takeoff/takeoff.png duct-height/trim-curves.png duct-height/summary.png \
         vane-area/p11/trim-curves.png vane-area/p11/summary.png vane-area/p11-original/summary.png \
         duct-height-vane-area/trim-curves.png duct-height-vane-area/summary.png duct-height-vane-area/margin-map.png \
         identification/identification.png identification/joint-trims.png identification/joint-flight.png hq/hq.png \
         layouts/layouts.png control-design/control-design.png; do
    png "$tmp/$f" && ok || bad "no image $f"
done
# the committed gallery is what the studies draw now (the committed
# identification.png once labelled its residual with the opposite sign of
# the study's): studies/gallery.sh's copy of these renders, file for file
# and pixel for pixel (the PNGs' bytes; regenerate with sh studies/gallery.sh)
sh "$src/studies/gallery.sh" "$build" "$tmp/gallery" "$tmp" > /dev/null 2> "$tmp/gallery.err" \
    && ok || bad "studies/gallery.sh: $(cat "$tmp/gallery.err")"
[ "$(cd "$tmp/gallery" && ls)" = "$(cd "$src/studies/gallery" && ls)" ] && ok \
    || bad "studies/gallery holds $(cd "$src/studies/gallery" && ls | tr '\n' ' '), the studies draw $(cd "$tmp/gallery" && ls | tr '\n' ' ')"
for f in "$tmp/gallery"/*.png; do
    cmp -s "$f" "$src/studies/gallery/$(basename "$f")" && ok \
        || bad "studies/gallery/$(basename "$f") is stale: the study draws another figure (sh studies/gallery.sh)"
done
# axis labels in words with units, titles without file paths: jp-fit
# --plot's (the joint fit's; it labelled axes theta_deg and put the CSV's
# path in the title), takeoff.png's one unit per axis (not "m, m/s" nor a
# "throttle x 2000")
for f in joint-flight joint-trims; do
    s="$tmp/identification/$f.svg"
    [ -s "$s" ] && ! grep -q "$tmp" "$s" && ! grep -q "<text>theta_deg</text>\|<text>eta_deg</text>\|<text>pitch_down_deg</text>" "$s" \
        && grep -q "pitch-vane deflection eta \[deg\]" "$s" && ok || bad "$f.svg: raw column names or a path: $(grep -o '<text>[^<]*</text>' "$s" | head -n 3)"
done
grep -q "pitch attitude theta \[deg\]" "$tmp/identification/joint-flight.svg" && ok || bad "joint-flight.svg: theta not in words"
! grep -q "m, m/s\|x 2000" "$tmp/takeoff/takeoff.svg" && grep -q "Throttle \[-\]" "$tmp/takeoff/takeoff.svg" \
    && ok || bad "takeoff.svg mixes units on an axis"
# identification.png's residual panel plots fitted - measured theta:
# its curve, as gnuplot draws it (set table), against the two flight
# files' theta_deg columns found by name and subtracted here (awk)
id="$tmp/identification"
gnuplot -e "dir='$id'; set table '$tmp/ident.tab'" "$src/studies/identification/identification.gp" 2> /dev/null
paste -d, "$id/flight.csv" "$id/flight-fitted.csv" | awk -F, -v tab="$tmp/ident.tab" '
    function abs(x) { return x < 0 ? -x : x }
    NR == 1 { for (i = NF; i >= 1; i--) if ($i == "t_s") tcol = i   # the first file: the lowest
              for (i = 1; i <= NF; i++) if ($i == "theta_deg") { if (!tm) tm = i; else tf = i }
              next }
    { n++; t[n] = $tcol; r[n] = $tf - $tm; if (abs(r[n]) > big) big = abs(r[n]) }
    END {
        k = 0; on = 0
        while ((getline line < tab) > 0) {
            if (line ~ /Curve title: "fitted - measured"/) { on = 1; continue }
            if (!on || line ~ /^#/ || line !~ /[0-9]/) continue
            split(line, f, " "); k++
            if (k > n || abs(f[1] - t[k]) > 1e-9 || abs(f[2] - r[k]) > 1e-5 * (1 + abs(r[k]))) {
                print "row " k ": plotted " f[1] ", " f[2] "; fitted - measured " t[k] ", " r[k]; exit 1 }
        }
        if (k != n || n < 100 || big == 0) { print "plotted " k " of " n " rows, largest residual " big; exit 1 }
    }' > "$tmp/ident.cmp" && ok || bad "identification.png residual panel is not fitted - measured: $(cat "$tmp/ident.cmp")"
# jp-sim --plot: one panel per unit group
"$build/apps/jp-sim" --step pitch:-10:1 --duration 5 -o "$tmp/sim.csv" --plot theta_deg,eta_deg,airspeed_mps,q_radps \
    > /dev/null 2> "$tmp/sim.err" && png "$tmp/sim.png" && [ -s "$tmp/sim.svg" ] && ok || bad "jp-sim --plot: $(cat "$tmp/sim.err")"
grep -i warning "$tmp/sim.err" | grep -v "outside the model's validity" && bad "gnuplot warned for jp-sim --plot" || ok
# jp-sweep --plot for other layouts and edge cases, each drawn without a
# gnuplot warning or failure: the quad's pitch control is a fraction
# (dpitch [-], margin against its limit 1); a sweep where nothing trims
# (p11 heavier than its engine lifts) says so in every panel; the single
# duct's 6-DOF trims above hover saturate (one trim per design: points,
# flat axes given a range)
sweep_plot() { # NAME ARGS...: the sweep with --plot into $tmp/NAME
    name=$1; shift
    "$build/apps/jp-sweep" "$@" -o "$tmp/$name" --plot > /dev/null 2> "$tmp/$name.err" \
        && ok || bad "jp-sweep --plot $name: $(cat "$tmp/$name.err")"
    grep -i "warning\|gnuplot failed" "$tmp/$name.err" && bad "gnuplot warned or failed for $name" || ok
    for f in trim-curves summary; do png "$tmp/$name/$f.png" && ok || bad "$name: no $f.png"; done
}
sweep_plot quad --aircraft quad --param duct.fr.position.z=-0.1:0.1:0.05 --param duct.fl.position.z=-0.1,0.1 --climb 0 --speed 0:20:4
png "$tmp/quad/margin-map.png" && ok || bad "quad: no margin-map.png"
grep -qx "pc = 'Pitch control dpitch \[-\]'" "$tmp/quad/plots.gp" && grep -qx "pmax = 1" "$tmp/quad/plots.gp" \
    && ok || bad "quad plots: not the pitch control's words: $(grep '^p[cm]' "$tmp/quad/plots.gp")"
grep -qx "pc = 'Pitch-vane deflection eta \[deg\]'" "$tmp/duct-height/plots.gp" && grep -qx "pmax = 30" "$tmp/duct-height/plots.gp" \
    && ok || bad "p11 plots: not eta's words"
# the script names the DIR given as its data's default, not the staging
# directory the run drew from (a new DIR is written whole): gnuplot draws
# again from it alone
grep -qx "if (!exists('dir')) dir = '$tmp/quad'" "$tmp/quad/plots.gp" && rm "$tmp/quad/summary.png" \
    && gnuplot "$tmp/quad/plots.gp" 2> "$tmp/quad.regp" && png "$tmp/quad/summary.png" \
    && [ -z "$(ls -A "$tmp" | grep '\.tmp\.')" ] \
    && ok || bad "quad plots.gp: not drawn again from DIR: $(grep "dir = " "$tmp/quad/plots.gp") $(cat "$tmp/quad.regp")"
# two values of the second parameter: the zero-margin label halfway up
# the map (0.075 m^2), not on its top edge under the title (where the
# middle row, an edge row, put it)
sweep_plot two --param duct.position.z=-0.4:0.4:0.2 --param vane.pitch.area=0.05,0.1 --pitch 0:30:10
grep -qx "zero_label = 1" "$tmp/two/plots.gp" && grep -qx "zero_label_y = 0.075" "$tmp/two/plots.gp" \
    && grep -q "zero margin: the lowest trimmable design" "$tmp/two/margin-map.svg" \
    && ok || bad "two: the zero-margin label is not halfway up: $(grep '^zero_label' "$tmp/two/plots.gp")"
sweep_plot heavy --param mass.mass=300:900:300 --pitch 0:10:5
# (the words drawn: both trim-curve panels and the summary's left one)
cat "$tmp/heavy/trim-curves.svg" "$tmp/heavy/summary.svg" | grep -c "no design point trims" | grep -qx 3 \
    && ok || bad "heavy: the empty panels do not say so"
sweep_plot heavy2 --param mass.mass=300:900:300 --param duct.position.z=-0.1,0.1 --pitch 0:10:5
sweep_plot single --aircraft single-duct --param vane.pitch.area=0.002:0.006:0.002 --climb 0 --speed 0:10:5
grep -qx "trim_most = 1" "$tmp/single/plots.gp" && ok || bad "single: one trim per design is not drawn as points"
finish
