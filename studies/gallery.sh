#!/bin/sh
# Regenerates the figures of studies/README.md: runs every study into
# BUILD/studies and copies its PNGs to studies/gallery/.
# Usage: sh studies/gallery.sh [BUILD_DIR]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-build}
out="$build/studies"
mkdir -p "$out" "$here/gallery"
for s in fig12 fig13 modes takeoff duct-height vane-area duct-height-vane-area identification hq layouts; do
    sh "$here/$s/run.sh" "$build" "$out/$s" > /dev/null
done
cp "$out/fig12/fig12-p11.png" "$out/fig12/fig12-p11-original.png" "$out/fig13/fig13.png" \
   "$out/modes/root-locus.png" "$out/modes/derivatives.png" "$out/takeoff/takeoff.png" "$here/gallery/"
cp "$out/duct-height/trim-curves.png" "$here/gallery/duct-height-trim-curves.png"
cp "$out/duct-height/summary.png" "$here/gallery/duct-height-summary.png"
cp "$out/vane-area/p11/summary.png" "$here/gallery/vane-area-p11-summary.png"
cp "$out/vane-area/p11-original/summary.png" "$here/gallery/vane-area-p11-original-summary.png"
cp "$out/duct-height-vane-area/margin-map.png" "$here/gallery/margin-map.png"
cp "$out/duct-height-vane-area/trim-curves.png" "$here/gallery/duct-height-vane-area-trim-curves.png"
cp "$out/identification/identification.png" "$here/gallery/identification.png"
cp "$out/identification/joint-flight.png" "$here/gallery/identification-joint-flight.png"
cp "$out/hq/hq.png" "$here/gallery/hq.png"
cp "$out/layouts/layouts.png" "$here/gallery/layouts.png"
echo "Written: $here/gallery/*.png"
