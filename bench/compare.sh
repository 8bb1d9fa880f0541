#!/bin/bash
# Two or more builds timed on the same command, interleaved run by run
# (a shared machine's load then falls on each alike): fig13's 60 s flight
# with its history (issue 14's `jp-sim ... -o h.csv`), each run into a new
# directory, whole process; prints each build's best and median in ms.
# Usage: compare.sh N BUILD_DIR...   (each with apps/jp-sim; from the
# source tree, or with JETPACK_AIRCRAFT_PATH set)
set -eu
[ $# -ge 2 ] || { echo "compare.sh: expected N and at least one build (usage: compare.sh N BUILD_DIR...)" >&2; exit 2; }
n=$1
shift
here=$(cd "$(dirname "$0")/.." && pwd)
cmd=$here/studies/fig13/command.csv
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
for b in "$@"; do
    [ -x "$b/apps/jp-sim" ] || { echo "compare.sh: no $b/apps/jp-sim" >&2; exit 2; }
done
for ((i = 0; i < n; i++)); do
    for ((k = 1; k <= $#; k++)); do
        b=${!k}
        rm -rf "$dir/out" && mkdir "$dir/out" && sync
        t0=$EPOCHREALTIME
        "$b/apps/jp-sim" --controller attitude --command "$cmd" --duration 60 \
            --output-step 0.01 -o "$dir/out/h.csv" > /dev/null 2>&1 \
            || { echo "compare.sh: $b/apps/jp-sim failed" >&2; exit 1; }
        t1=$EPOCHREALTIME
        echo "$(( 10#${t1/./} - 10#${t0/./} ))" >> "$dir/t$k"
    done
done
for ((k = 1; k <= $#; k++)); do
    sort -n "$dir/t$k" | awk -v b="${!k}" -v n="$n" '{ a[NR] = $1 }
        END { printf "%s: best %.2f ms, median %.2f ms (%d runs)\n", b, a[1] / 1000,
              a[int((NR + 1) / 2)] / 1000, n }'
done
