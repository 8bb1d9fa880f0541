#!/bin/bash
# Peak resident memory of jp-sweep at 1e4, 1e5 and 1e6 design points (two
# --param of 100 x 100, 316 x 316, 1000 x 1000; a single attitude each,
# --pitch 0:0:1, so that the 1e6 run takes seconds), without and with -o
# DIR (written into a temporary directory, removed after), from
# /usr/bin/time -v's "Maximum resident set size".
# Usage: sweep_rss.sh JP_SWEEP [SIZES...]   (SIZES: designs per axis, default 100 316 1000)
# Exit 2 on a missing program or a run that fails.
set -eu
[ $# -ge 1 ] || { echo "sweep_rss.sh: expected the jp-sweep program" >&2; exit 2; }
sweep=$1
shift
[ -x "$sweep" ] || { echo "sweep_rss.sh: no program '$sweep'" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "sweep_rss.sh: needs /usr/bin/time (GNU time: -v)" >&2; exit 2; }
sizes=${*:-100 316 1000}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf '%-10s %-6s %10s %8s\n' designs output peak_MB wall_s
for k in $sizes; do
    # k values per axis: A:B:STEP with B = A + (k - 1) * STEP exactly
    z=$(awk -v k="$k" 'BEGIN { printf "-0.4:%.6f:%.6f", -0.4 + (k - 1) * 0.0008, 0.0008 }')
    a=$(awk -v k="$k" 'BEGIN { printf "0.03:%.7f:%.7f", 0.03 + (k - 1) * 0.0001, 0.0001 }')
    for o in none dir; do
        rm -rf "$tmp/out"
        set -- --param "duct.position.z=$z" --param "vane.pitch.area=$a" --pitch 0:0:1 --format csv
        [ $o = dir ] && set -- "$@" -o "$tmp/out"
        if ! /usr/bin/time -v "$sweep" "$@" > "$tmp/stdout" 2> "$tmp/time"; then
            echo "sweep_rss.sh: $sweep $* failed:" >&2
            tail -n 30 "$tmp/time" >&2
            exit 2
        fi
        n=$(($(wc -l < "$tmp/stdout") - 1))
        rss=$(awk -F': ' '/Maximum resident set size/ { print $2 }' "$tmp/time")
        wall=$(awk -F': ' '/Elapsed \(wall clock\)/ { print $2 }' "$tmp/time")
        printf '%-10s %-6s %10.1f %8s\n' "$n" "$o" "$(awk -v r="$rss" 'BEGIN { print r / 1024 }')" "$wall"
    done
done
