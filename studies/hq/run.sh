#!/bin/sh
# Handling-quality metrics of p11 (ADS-33E-PRF definitions, hq.h): the
# attitude and the rate controller across 0-28 m/s, the vane actuator lag
# (the model's vanes are instantaneous: no -180 deg frequency, no phase
# delay) and the loop gains at hover.  No Level verdicts: no boundary with a
# cited source is in the toolkit.
# Usage: sh studies/hq/run.sh [BUILD_DIR] [OUT_DIR]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-build}
out=${2:-$build/studies/hq}
mkdir -p "$out"
lin="$build/apps/jp-lin"
for ctl in attitude rate; do
    "$lin" --closed-loop $ctl --hq --speed 0:28:2 --format csv > "$out/$ctl.csv"
done
# the open loop (controller none): heave to throttle, mid-term modes
"$lin" --hq --speed 0:28:2 --format csv > "$out/open.csv"
# the vane actuator lag, at hover and 10 m/s, attitude controller
: > "$out/lag.csv"
for lag in 0.02 0.05 0.1 0.2; do
    "$lin" --closed-loop attitude --hq --speed 0:10:10 --set controller.actuator_time_constant=$lag \
        --format csv | awk -F, -v lag=$lag -v first="$([ -s "$out/lag.csv" ] && echo 0 || echo 1)" \
        'NR == 1 { if (first) print "actuator_time_constant_s," $0; next } { print lag "," $0 }' >> "$out/lag.csv"
done
# the loop gains at hover, attitude controller (50 ms actuator lag, so that
# the phase delay exists)
: > "$out/gains.csv"
for g in 1.5 3 6; do
    for cg in 0.05 0.1 0.2; do
        "$lin" --closed-loop attitude --hq --speed 0 --set controller.actuator_time_constant=0.05 \
            --set controller.attitude_gain_pitch=$g --set controller.climb_gain=$cg --format csv \
            | awk -F, -v g=$g -v cg=$cg -v first="$([ -s "$out/gains.csv" ] && echo 0 || echo 1)" \
            'NR == 1 { if (first) print "attitude_gain_pitch_1ps,climb_gain_spm," $0; next } { print g "," cg "," $0 }' >> "$out/gains.csv"
    done
done
# the duct height, a small jp-sweep with --hq (50 ms actuator lag)
"$build/apps/jp-sweep" --param duct.position.z=-0.2:0.4:0.2 --pitch 0 --modes-at 0,10 --hq attitude \
    --set controller.actuator_time_constant=0.05 --format csv > "$out/sweep-duct.csv"
. "$here/../draw.sh"
draw "$here/hq.gp" "$out/hq" 1500,880 10 "dir='$out'"
echo "Written: $out/ (attitude.csv, rate.csv, open.csv, lag.csv, gains.csv, sweep-duct.csv, hq.{png,svg})"
