#!/bin/bash
# The same-bytes comparison of refactors (issue 30's "21 runs"): every app's
# main outputs written by one build into OUT, so that two builds' OUTs can
# be compared with diff -r.  The runs: jp-lin -o DIR and jp-trim on all five
# aircraft, jp-lin's two closed loops, jp-lin --hq with its Bode files,
# jp-sim's Figure-13 flight as CSV and JSON, the quad's flight, jp-sweep
# with -o and --plot, and jp-fit on trims and on a flight (-o included).
# The wall times and speeds stdout reports are masked.  PNG and SVG images are compared too (they depend on gnuplot's version and
# fonts: compare builds on one machine).
# Usage: same-bytes.sh BUILD_DIR OUT_DIR    (then: diff -r OUT_A OUT_B)
set -eu
[ $# -eq 2 ] || { echo "same-bytes.sh: expected BUILD_DIR and OUT_DIR (usage: same-bytes.sh BUILD_DIR OUT_DIR)" >&2; exit 2; }
b=$(cd "$1" && pwd)/apps
out=$2
[ -x "$b/jp-lin" ] || { echo "same-bytes.sh: no $b/jp-lin" >&2; exit 2; }
[ ! -e "$out" ] || { echo "same-bytes.sh: $out exists (a new directory is expected)" >&2; exit 2; }
here=$(cd "$(dirname "$0")/.." && pwd)
export JETPACK_AIRCRAFT_PATH=$here/studies/aircraft
mkdir -p "$out"
cd "$out"
cmd=$here/studies/fig13/command.csv
n=0
# stdout with the run's wall time and speed masked (they vary run to run)
run() {
    n=$((n + 1))
    { "$@" 2> "run$n.err" || echo "exit $?" >> "run$n.err"; } | sed -E \
        -e 's/[0-9.]+ ms wall/T ms wall/; s/[0-9]+ times faster/N times faster/' \
        -e 's/"wall_ms": [0-9.e+-]+/"wall_ms": T/; s/"times_real_time": [0-9.e+-]+/"times_real_time": N/' > "run$n.out"
}
for a in p11 p11-original quad single-duct tandem; do
    climb=
    [ "$a" = p11 ] || [ "$a" = p11-original ] || climb="--climb 0"
    run "$b/jp-lin" --aircraft $a $climb -o "lin-$a"                          # 1-5
    run "$b/jp-trim" --aircraft $a $climb --format csv                        # 6-10
done
run "$b/jp-lin" --closed-loop attitude -o lin-attitude                       # 11
run "$b/jp-lin" --closed-loop rate --format json                             # 12
run "$b/jp-lin" --closed-loop attitude --hq -o lin-hq                        # 13
run "$b/jp-sim" --controller attitude --command "$cmd" --duration 60 -o fig13.csv       # 14
run "$b/jp-sim" --controller attitude --command "$cmd" --duration 60 --format json -o fig13.json  # 15
run "$b/jp-sim" --aircraft quad --controller attitude --command "$cmd" --duration 20 -o quad.csv  # 16
run "$b/jp-sweep" --param duct.position.z=0.1:0.4:0.1 --param vane.pitch.area=0.05,0.07 \
    --modes-at 0,10 -o sweep --plot                                          # 17
run "$b/jp-trim" --set duct.position.z=0.30 --format csv -o trims.csv        # 18
run "$b/jp-fit" --free duct.position.z --trim-data trims.csv \
    --sigma eta_deg=0.5 --sigma airspeed_mps=0.3 --sigma throttle=0.005 -o fitted-trims.ini         # 19
run "$b/jp-sim" --set duct.position.z=0.30 --controller attitude --command "$cmd" --duration 20 \
    --output-step 0.1 -o flight.csv                                          # 20
run "$b/jp-fit" --free duct.position.z --controller attitude --flight-data flight.csv \
    --columns theta_deg,q_radps --format json --plot fit                     # 21
echo "same-bytes.sh: $n runs into $out"
