#!/bin/sh
# Takeoff and landing: from rest on the gear, engine off: spool up, lift
# off, climb to 5 m, hover, transition to 10 m/s, stop, descend and land
# (command.csv), flown with the attitude controller.  Plots altitude,
# attitude, speed and gear force.  Tolerance 1e-6: at rest on the ground
# the near-zero airspeed makes the step control work hard (see lib/analysis/sim.c).
# Usage: sh studies/takeoff/run.sh [BUILD_DIR] [OUT_DIR]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-build}
out=${2:-$build/studies/takeoff}
mkdir -p "$out"
"$build/apps/jp-sim" --aircraft p11 --controller attitude --on-ground --command "$here/command.csv" \
    --duration 60 --tolerance 1e-6 -o "$out/takeoff.csv"
. "$here/../draw.sh"
draw "$here/takeoff.gp" "$out/takeoff" 1000,1100 10 "csv='$out/takeoff.csv'"
echo "Written: $out/takeoff.csv, $out/takeoff.{png,svg}"
