#!/bin/sh
# Modes and stability derivatives of p11 across the speed envelope 0-28 m/s,
# with the paper's CG formulation (duct.local_velocity off) and with the
# airspeed taken at each duct (on, which adds rate damping).  Writes, per
# case, the jp-lin output (per-point A, B as CSV/JSON/.m, modes.csv,
# derivatives.csv) and the printed tables, a root locus of the eigenvalues
# against speed and derivative-versus-speed plots (PNG and SVG).
# Usage: sh studies/modes/run.sh [BUILD_DIR] [OUT_DIR]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-build}
out=${2:-$build/studies/modes}
lin="$build/apps/jp-lin"
[ -x "$lin" ] || { echo "run.sh: $lin not found: build first" >&2; exit 2; }
mkdir -p "$out"
for case in off on; do
    flag=""
    [ $case = on ] && flag="--duct-local-velocity"
    "$lin" --aircraft p11 --speed 0:28:2 $flag -o "$out/$case" > "$out/tables-$case.txt"
    # derivatives.csv has one row per derivative; transpose it for plotting
    awk -F, '{ for (i = 1; i <= NF; i++) a[NR, i] = $i; if (NF > nf) nf = NF; nr = NR }
        END { for (i = 1; i <= nf; i++) { if (i == 2) continue; s = "";
              for (j = 1; j <= nr; j++) s = s (j > 1 ? "," : "") a[j, i];
              if (i > 2) sub(/^V_/, "", s); print s } }' "$out/$case/derivatives.csv" |
        sed '2,$s/^\([0-9.]*\)mps,/\1,/' > "$out/$case/derivatives-by-speed.csv"
done
if command -v gnuplot > /dev/null; then
    for fmt in png svg; do
        if [ $fmt = png ]; then term="pngcairo size 1000,700 font 'Sans,10'"; else term="svg size 1000,700 font 'Sans,10'"; fi
        gnuplot -e "set terminal $term; set output '$out/root-locus.$fmt'; off='$out/off/modes.csv'; on='$out/on/modes.csv'" "$here/root-locus.gp"
        # (taller: each panel's key sits above it)
        gnuplot -e "set terminal $(echo "$term" | sed 's/1000,700/1000,780/'); set output '$out/derivatives.$fmt'; off='$out/off/derivatives-by-speed.csv'; on='$out/on/derivatives-by-speed.csv'" "$here/derivatives.gp"
    done
else
    echo "run.sh: gnuplot not found: no plots" >&2
fi
echo "p11 modes across 0-28 m/s, paper's CG formulation (duct.local_velocity off):"
cat "$out/tables-off.txt"
echo
echo "Written: $out/{off,on}/ (per-point matrices, modes.csv, derivatives.csv), $out/tables-{off,on}.txt,"
echo "         $out/root-locus.{png,svg}, $out/derivatives.{png,svg}"
