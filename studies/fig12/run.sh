#!/bin/sh
# Reproduces the paper's Figure 12: level-flight trim of pitch-vane
# deflection and airspeed against pitch-down attitude 0-30 deg, for p11
# (ducts lowered) and p11-original (ducts high, where the vane saturates).
# Writes CSV, PNG and SVG to OUT (default BUILD/studies/fig12) and prints
# the p11 table.
# Usage: sh studies/fig12/run.sh [BUILD_DIR] [OUT_DIR]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-build}
out=${2:-$build/studies/fig12}
mkdir -p "$out"
trim="$build/apps/jp-trim"
[ -x "$trim" ] || { echo "run.sh: $trim not found: build first (meson compile -C $build)" >&2; exit 2; }
for ac in p11 p11-original; do
    # p11-original has saturated points by design: keep going, they are data
    "$trim" --aircraft "$ac" --pitch 0:30:1 --format csv --keep-going -o "$out/fig12-$ac.csv"
done
dmax=$(sed -n 's/^max_deflection *= *\([0-9.]*\).*/\1/p' "$here/../aircraft/p11.ini")
if command -v gnuplot >/dev/null; then
    for ac in p11 p11-original; do
        for fmt in png svg; do
            if [ $fmt = png ]; then term="pngcairo size 900,600 font 'Sans,11'"; else term="svg size 900,600 font 'Sans,11'"; fi
            sat=$(awk -F, 'NR > 1 && $10 == "saturated" { print $1; exit }' "$out/fig12-$ac.csv")
            gnuplot -e "set terminal $term; set output '$out/fig12-$ac.$fmt'; csv='$out/fig12-$ac.csv'; title='Level-flight trim, $ac'; dmax=$dmax; sat=${sat:--1}" "$here/fig12.gp"
        done
    done
else
    echo "run.sh: gnuplot not found: CSV written, no plots" >&2
fi
echo "Figure 12, p11 (ducts lowered): level-flight trim against pitch-down attitude"
"$trim" --aircraft p11 --pitch 0:30:1
echo
echo "p11-original (ducts high): the pitch vane saturates"
# the columns that show it, from the CSV written above (the whole table,
# cut to a terminal's width, lost its status column): a saturated point
# has no trim numbers
awk -F, 'function v(s) { return s == "NaN" || s == "" ? "-" : sprintf("%.6g", s) }
    NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i
              printf "%14s  %12s  %12s  %9s  %s\n", "pitch_down_deg", "airspeed_mps", "eta_deg", "throttle", "status"; next }
    { printf "%14s  %12s  %12s  %9s  %s\n", $c["pitch_down_deg"], v($c["airspeed_mps"]), v($c["eta_deg"]), v($c["throttle"]), $c["status"] }' \
    "$out/fig12-p11-original.csv"
echo
echo "Written: $out/fig12-p11.{csv,png,svg} $out/fig12-p11-original.{csv,png,svg}"
