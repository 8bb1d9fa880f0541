#!/bin/sh
# The real client: Octave with its control package reads jp-lin's files and
# the CSV of jp-trim, jp-sweep and jp-sim (tests/octave_client.m says what
# it checks).  Octave is part of the quick start's packages; without it
# this test fails, it does not skip.
# Usage: octave.sh JP_LIN JP_TRIM JP_SWEEP JP_SIM
lin=$1
trim=$2
sweep=$3
sim=$4
. "$(dirname "$0")/testlib.sh"
client=$(cd "$(dirname "$0")" && pwd)/octave_client.m
command -v octave > /dev/null || { bad "octave is not installed (./quickstart installs octave and octave-control)"; finish; exit 1; }
"$lin" --speed 10 --scale -o "$tmp/lin" --print modes > /dev/null 2>&1 && ok || bad "jp-lin -o"
awk -F, 'NR > 1 { print $6 "," $7 "," $8 "," $9 }' "$tmp/lin/modes.csv" > "$tmp/modes.txt"
"$lin" --speed 10 --closed-loop attitude --scale -o "$tmp/cl" --print modes > /dev/null 2>&1 && ok || bad "jp-lin --closed-loop -o"
# an aircraft of another layout: the quad, 16 states, its own controls
"$lin" --aircraft quad --speed 0 --climb 0 -o "$tmp/quad" --print modes > /dev/null 2>&1 && ok || bad "jp-lin --aircraft quad -o"
awk -F, 'NR > 1 { print $6 "," $7 "," $8 "," $9 }' "$tmp/quad/modes.csv" > "$tmp/quad_modes.txt"
"$trim" --aircraft p11-original --keep-going --format csv -o "$tmp/trim.csv" 2> /dev/null && ok || bad "jp-trim"
"$sweep" --param vane.pitch.area=0.03,0.06,0.09 --pitch 0:30:10 -o "$tmp/sweep" > /dev/null 2>&1 && ok || bad "jp-sweep"
"$sim" --duration 1 -o "$tmp/sim.csv" > /dev/null 2>&1 && ok || bad "jp-sim"
(cd "$tmp" && JP_OCTAVE_DIR="$tmp" octave --no-gui --quiet --norc "$client") > "$tmp/out" 2> "$tmp/err"
st=$?
grep -q '^octave: [0-9]* passed, 0 failed$' "$tmp/out" && [ "$st" -eq 0 ] && ok \
    || bad "octave (exit $st): $(cat "$tmp/out") $(grep -v 'X11\|GUI\|execution_exception' "$tmp/err")"
# an aircraft name with a CR, control bytes, quotes and bytes that are no
# UTF-8: V0.m runs and is only data (its CR ended the comment line and the
# rest of the name ran as code: "INJECTED"; Octave warned of the bytes)
wname=$(printf 'a\001\033[31m q\047\042 \\ \377\376 \303\251 \177\rdisp(\047INJECTED\047);%%')
"$lin" --set "aircraft.name=$wname" --speed 0 -o "$tmp/wname" > /dev/null 2>&1 && ok || bad "jp-lin weird name -o"
(cd "$tmp/wname" && octave --no-gui --quiet --norc --eval "V0; printf('size %d %d, %s\\n', size(A), states{1})") > "$tmp/wout" 2> "$tmp/werr"
[ "$(cat "$tmp/wout")" = "size 13 13, u [m/s]" ] && ! grep -qi "invalid\|warning\|error: parse" "$tmp/werr" \
    && ok || bad "V0.m with a weird aircraft name: $(cat "$tmp/wout" "$tmp/werr")"
finish
