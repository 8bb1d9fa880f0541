#!/bin/sh
# Regenerates the figures of studies/README.md: runs every study into
# BUILD/studies and copies its PNGs to studies/gallery/.
# Usage: sh studies/gallery.sh [BUILD_DIR [GALLERY_DIR [STUDIES_DIR]]]
# (GALLERY_DIR default studies/gallery; with STUDIES_DIR the studies
# already run there, as tests/figures.sh runs them, are copied from it
# instead of run again: tests/figures.sh compares that gallery with the
# committed one)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-build}
gallery=${2:-$here/gallery}
out=${3:-}
if [ -z "$out" ]; then
    out="$build/studies"
    mkdir -p "$out"
    for s in fig12 fig13 modes takeoff duct-height vane-area duct-height-vane-area identification hq layouts control-design; do
        sh "$here/$s/run.sh" "$build" "$out/$s" > /dev/null
    done
fi
mkdir -p "$gallery"
cp "$out/fig12/fig12-p11.png" "$out/fig12/fig12-p11-original.png" "$out/fig13/fig13.png" \
   "$out/modes/root-locus.png" "$out/modes/derivatives.png" "$out/takeoff/takeoff.png" "$gallery/"
cp "$out/duct-height/trim-curves.png" "$gallery/duct-height-trim-curves.png"
cp "$out/duct-height/summary.png" "$gallery/duct-height-summary.png"
cp "$out/vane-area/p11/summary.png" "$gallery/vane-area-p11-summary.png"
cp "$out/vane-area/p11-original/summary.png" "$gallery/vane-area-p11-original-summary.png"
cp "$out/duct-height-vane-area/margin-map.png" "$gallery/margin-map.png"
cp "$out/duct-height-vane-area/trim-curves.png" "$gallery/duct-height-vane-area-trim-curves.png"
cp "$out/identification/identification.png" "$gallery/identification.png"
cp "$out/identification/joint-flight.png" "$gallery/identification-joint-flight.png"
cp "$out/hq/hq.png" "$gallery/hq.png"
cp "$out/layouts/layouts.png" "$gallery/layouts.png"
cp "$out/control-design/control-design.png" "$gallery/control-design.png"
echo "Written: $gallery/*.png"
