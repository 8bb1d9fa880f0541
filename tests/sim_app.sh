#!/bin/sh
# jp-sim as a user meets it: the history file and its columns, the Figure
# 13 command file, and clear errors for bad command files and shapes.
# Usage: sim_app.sh JP_SIM FIG13_COMMANDS
sim=$1
fig13=$2
. "$(dirname "$0")/testlib.sh"

"$sim" --command "$fig13" --duration 60 -o "$tmp/fig13.csv" > "$tmp/out" 2>&1 && ok || bad "fig13 run: $(cat "$tmp/out")"
grep -q "^done: ran to t = 60.000 s (attitude)" "$tmp/out" && ok || bad "summary: $(cat "$tmp/out")"
[ "$(wc -l < "$tmp/fig13.csv")" -eq 6002 ] && ok || bad "expected 6001 samples"
# the summary's wall time says what it times: the history's rows with -o only
grep -q "ms wall (the run, with the history's rows; " "$tmp/out" && ok || bad "wall label with -o: $(grep integrator "$tmp/out")"
"$sim" --command "$fig13" --duration 2 > "$tmp/out2" 2>&1
grep -q "ms wall (the run; not the start" "$tmp/out2" && ok || bad "wall label without -o: $(grep integrator "$tmp/out2")"
head -n 1 "$tmp/fig13.csv" | grep -q '^t_s,u_mps,v_mps,w_mps,p_radps,q_radps,r_radps,phi_deg,theta_deg,psi_deg,xg_m,yg_m,zg_m,Pe_W,altitude_m,airspeed_mps,climb_rate_mps,xi_deg,eta_deg,zeta_deg,throttle,thrust_rh_N,thrust_lh_N,vane_roll_Fy_N,vane_pitch_Fx_N,vane_yaw_Fx_rh_N,gear_up_N,cmd_roll_deg,cmd_pitch_deg,cmd_yaw_rate_degps,cmd_climb_rate_mps,gear_1_up_N,gear_2_up_N,gear_3_up_N,gear_4_up_N$' \
    && ok || bad "history header: $(head -n 1 "$tmp/fig13.csv")"
# the pitch attitude follows the command: at 47.9 s (15 deg held for 3.7 s) within 1 deg
awk -F, '$1 == 47.9 { d = $9 - $29; ok = (d < 1 && d > -1) } END { exit !ok }' "$tmp/fig13.csv" \
    && ok || bad "pitch at 47.9 s: $(awk -F, '$1 == 47.9' "$tmp/fig13.csv" | cut -d, -f9,29)"

err() { # expected text, then the command file content
    want=$1
    printf "%b" "$2" > "$tmp/cmd.csv"
    st=0; "$sim" --command "$tmp/cmd.csv" --duration 1 > /dev/null 2> "$tmp/err" || st=$?
    [ "$st" -eq 2 ] && grep -qF -- "$want" "$tmp/err" && ok || bad "expected '$want', got exit $st: $(cat "$tmp/err")"
}
err "cmd.csv:3: field 2 (pitch) is not a number" "time_s,pitch_deg\n0,0\n1,x\n"
err "cmd.csv:4: time 1 s does not increase (previous row 2 s)" "time_s,pitch_deg\n0,0\n2,-5\n1,0\n"
err "cmd.csv:1: unknown column 'bank_deg'" "time_s,bank_deg\n0,0\n"
err "cmd.csv:3: expected 2 comma-separated numbers, got 1" "time_s,pitch_deg\n0,0\n1\n"
err "cmd.csv:1: column 'pitch_rate_degps' commands a rate: it needs --controller rate" "time_s,pitch_rate_degps\n0,0\n"
st=0; "$sim" --step yaw:5:1 > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -q "unknown axis 'yaw'" "$tmp/err" && ok || bad "--step yaw: $(cat "$tmp/err")"
st=0; "$sim" --gust 1,2:0:1 > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -q "expected X,Y,Z:T0:DURATION" "$tmp/err" && ok || bad "--gust: $(cat "$tmp/err")"
err "cmd.csv:1: column 2 of the header has no name" "time_s,,pitch_deg\n0,0,0\n"
err "cmd.csv:3: field 2 (pitch) is 1e+300: expected a command within +-90" "time_s,pitch_deg\n0,0\n1,1e300\n"
err "cmd.csv:2: field 2 (pitch) is not a number" "time_s,pitch_deg\n0,0x10\n"
# a UTF-8 byte-order mark is accepted, as in aircraft files
printf '\357\273\277time_s,pitch_deg\n0,0\n1,-5\n' > "$tmp/bom.csv"
"$sim" --command "$tmp/bom.csv" --duration 2 > /dev/null 2> "$tmp/err" && ok || bad "BOM: $(cat "$tmp/err")"
st=0; "$sim" --command "$tmp" > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -q "is a directory" "$tmp/err" && ok || bad "directory as command file: $(cat "$tmp/err")"
# non-finite shapes and gusts, overlong durations: clear errors before any run
for a in "--step roll:nan:0.5" "--step pitch:inf:0.5" "--doublet roll:5:nan:1" "--doublet roll:5:0.2:1e999" \
         "--gust nan,0,0:0.2:0.5" "--gust 5,0,0:inf:0.5" "--duration 1e20" "--step pitch:1e300:1"; do
    st=0; "$sim" $a --duration 1 > /dev/null 2> "$tmp/err" || st=$?
    case "$a" in --duration*) st=0; "$sim" $a --output-step 1 > /dev/null 2> "$tmp/err" || st=$? ;; esac
    [ "$st" -eq 2 ] && [ -s "$tmp/err" ] && ok || bad "$a: exit $st"
done
# --plot: columns checked before the run, not with --format json, NAME.png beside NAME.csv,
# every path quoted for gnuplot
st=0; "$sim" --duration 1 -o "$tmp/p.csv" --plot no_such_col > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && [ ! -e "$tmp/p.csv" ] && grep -q "no column 'no_such_col'" "$tmp/err" && ok || bad "--plot bad column: $st $(cat "$tmp/err")"
st=0; "$sim" --duration 1 -o "$tmp/p.json" --format json --plot t_s > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && [ ! -e "$tmp/p.json" ] && [ ! -e "$tmp/p.png" ] && ok || bad "--format json --plot: $st"
if command -v gnuplot > /dev/null; then
    "$sim" --duration 1 -o "$tmp/h.csv" --plot theta_deg > /dev/null 2>&1 && [ -s "$tmp/h.png" ] && [ -s "$tmp/h.svg" ] \
        && ok || bad "plot names: $(ls "$tmp")"
    (cd "$tmp" && "$sim" --duration 1 -o "x'; system('touch pwned'); 'y.csv" --plot t_s > /dev/null 2>&1)
    [ ! -e "$tmp/pwned" ] && ok || bad "a quote in -o ran a shell command through gnuplot"
fi
# --format applies to the summary
"$sim" --duration 1 --format csv | head -n 1 | grep -q '^status,reason,controller,t_end_s' && ok || bad "csv summary"
"$sim" --duration 1 --format json | python3 -c 'import json, sys; d = json.load(sys.stdin); assert d[0]["status"] == "done"' \
    && ok || bad "json summary"
# the history is streamed: a 1200 s flight written to a device made here
# needs no more memory than a short one (bounded, whatever the duration)
if mknod "$tmp/null" c 1 3 2>/dev/null; then
    rss() { python3 -c 'import resource, subprocess, sys
subprocess.run(sys.argv[1:], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)' "$@"; }
    short=$(rss "$sim" --duration 10 -o "$tmp/null")
    long=$(rss "$sim" --duration 1200 -o "$tmp/null")
    [ "$long" -lt $((short + 4096)) ] && ok || bad "memory grows with the duration: ${short} kB for 10 s, ${long} kB for 1200 s"
else
    bad "cannot create a device (the suite runs as root in CI)"
fi
# a gust is felt: lateral motion appears
"$sim" --gust 0,-5,0:1:2 --duration 4 -o "$tmp/gust.csv" > /dev/null 2>&1 && \
    awk -F, 'NR > 1 && ($8 > 0.5 || $8 < -0.5) { f = 1 } END { exit !f }' "$tmp/gust.csv" && ok || bad "no roll response to a side gust"
# the command file's line rules (apps/common/datafile.h): /dev/zero fails at line 1
# at once, in bounded memory; a line over 65536 bytes is an error at its line
st=0; bounded "$sim" --command /dev/zero --duration 1 > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -qx "jp-sim: /dev/zero:1: the line contains a NUL byte (expected text)" "$tmp/err" \
    && ok || bad "--command /dev/zero: exit $st, $(head -c 300 "$tmp/err")"
awk 'BEGIN { print "time_s,pitch_deg"; s = "0,0"; while (length(s) < 70000) s = s " "; print s }' > "$tmp/long.csv"
st=0; "$sim" --command "$tmp/long.csv" --duration 1 > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -q "long.csv:2: the line is longer than 65536 bytes" "$tmp/err" && ok || bad "long line: $st $(head -c 300 "$tmp/err")"
# a file starting after t = 0: its first row is held from 0, and a note says so
printf 'time_s,pitch_deg\n2,-5\n3,0\n' > "$tmp/late.csv"
"$sim" --command "$tmp/late.csv" --duration 1 > /dev/null 2> "$tmp/err" \
    && grep -q "note: --command .*late.csv starts at t = 2 s: its first row's commands are held from t = 0" "$tmp/err" \
    && ok || bad "late start: $(cat "$tmp/err")"
"$sim" --command "$fig13" --duration 1 > /dev/null 2> "$tmp/err" && ! grep -q "note" "$tmp/err" && ok || bad "note for a file from 0: $(cat "$tmp/err")"
# a shape's and a gust's numbers are read whole: hexadecimal is no number
for a in "--step pitch:0x5:1" "--ramp pitch:5:0:0x2" "--gust 0x5,0,0:1:1" "--gust 5,0,0:1e300:1"; do
    st=0; "$sim" $a --duration 1 > /dev/null 2> "$tmp/err" || st=$?
    [ "$st" -eq 2 ] && grep -q "expected" "$tmp/err" && ok || bad "$a: exit $st $(cat "$tmp/err")"
done
st=0; "$sim" --output-step 1e300 --duration 1 > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -q -- "--output-step 1e+300: expected a step in (0, 1e6\] s" "$tmp/err" && ok || bad "--output-step 1e300: $st $(cat "$tmp/err")"
# a flight outside the model's validity (the vortex-ring range of a
# descent) is said on stderr: a start trim in descent; with -o every
# sample is checked (the count, the first, the deepest), without it the
# final state; a hover says nothing (its V1 of rounding, -1e-14 m/s, is no
# descent)
"$sim" --climb -1 --duration 1 > /dev/null 2> "$tmp/desc.err"
grep -q "^jp-sim: warning: the start trim is outside the model's validity: rh duct V1/v_h = .*vortex-ring range" "$tmp/desc.err" \
    && grep -q "^jp-sim: warning: the final state (t = 1.000 s) is outside the model's validity: rh duct" "$tmp/desc.err" \
    && ok || bad "jp-sim start in descent: $(cat "$tmp/desc.err")"
"$sim" --step climb_rate:-1:1 --duration 3 -o "$tmp/desc.csv" > /dev/null 2> "$tmp/desc.err"
grep -q "^jp-sim: warning: the flight is outside the model's validity at [0-9]* of its 301 samples, from t = 1.0[0-9]* s; the deepest, at t = .* s: rh duct V1/v_h = " "$tmp/desc.err" \
    && ! grep -q "start trim" "$tmp/desc.err" && ok || bad "jp-sim flying in descent: $(cat "$tmp/desc.err")"
"$sim" --duration 3 -o "$tmp/hover.csv" > /dev/null 2> "$tmp/hover.err"
"$sim" --duration 3 > /dev/null 2>> "$tmp/hover.err"
[ ! -s "$tmp/hover.err" ] && ok || bad "jp-sim hover: $(cat "$tmp/hover.err")"
# at most 2,000,000 lines of a command file: an endless stream of valid
# rows fails there, not when memory runs out
st=0; awk 'BEGIN { print "time_s,roll_deg"; for (i = 0; ; i++) printf "%.6f,0\n", i * 1e-6 }' \
    | "$sim" --command /dev/stdin --duration 1 > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -q '/dev/stdin:2000001: more than 2000000 lines (the most a data file may have)' "$tmp/err" \
    && ok || bad "endless rows: $st $(head -c 300 "$tmp/err")"
# a tolerance the double-precision state cannot meet (1e-100 ran for ever)
st=0; timeout 20 "$sim" --duration 1 --tolerance 1e-100 > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -q -- '--tolerance 1e-100: expected a number in \[1e-14, 1)' "$tmp/err" && ok || bad "--tolerance 1e-100: $st $(cat "$tmp/err")"
"$sim" --command "$fig13" --duration 5 --tolerance 1e-14 > /dev/null 2>&1 && ok || bad "--tolerance 1e-14 does not finish"
finish
