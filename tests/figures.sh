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
for s in fig12 fig13 modes takeoff duct-height vane-area duct-height-vane-area identification hq layouts; do
    sh "$src/studies/$s/run.sh" "$build" "$tmp/$s" > "$tmp/$s.out" 2> "$tmp/$s.err" && ok || bad "study $s failed: $(tail -n 3 "$tmp/$s.err")"
    grep -i "warning" "$tmp/$s.err" && bad "gnuplot warned while drawing $s" || ok
done
for f in fig12/fig12-p11.png fig12/fig12-p11-original.png fig13/fig13.png modes/root-locus.png \
         modes/derivatives.png takeoff/takeoff.png duct-height/trim-curves.png duct-height/summary.png \
         vane-area/p11/trim-curves.png vane-area/p11/summary.png vane-area/p11-original/summary.png \
         duct-height-vane-area/trim-curves.png duct-height-vane-area/summary.png duct-height-vane-area/margin-map.png \
         identification/identification.png identification/joint-trims.png identification/joint-flight.png hq/hq.png \
         layouts/layouts.png; do
    png "$tmp/$f" && ok || bad "no image $f"
done
# jp-sim --plot: one panel per unit group
"$build/apps/jp-sim" --step pitch:-10:1 --duration 5 -o "$tmp/sim.csv" --plot theta_deg,eta_deg,airspeed_mps,q_radps \
    > /dev/null 2> "$tmp/sim.err" && png "$tmp/sim.png" && [ -s "$tmp/sim.svg" ] && ok || bad "jp-sim --plot: $(cat "$tmp/sim.err")"
grep -i warning "$tmp/sim.err" && bad "gnuplot warned for jp-sim --plot" || ok
finish
