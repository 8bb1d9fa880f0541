#!/bin/sh
# jp-trim as a user meets it: the columns, the exit status with failed
# points, infeasible points printed without trim numbers, atomic -o.
# Usage: trim_app.sh JP_TRIM
trim=$1
. "$(dirname "$0")/testlib.sh"

"$trim" --format csv > "$tmp/p11.csv" 2> "$tmp/err" && ok || bad "p11 fig12 run failed: $(cat "$tmp/err")"
head -n 1 "$tmp/p11.csv" | grep -qx "pitch_down_deg,airspeed_mps,eta_deg,throttle,thrust_per_duct_N,engine_power_kW,mass_flow_kgps,cp_height_m,residual,status,reason,warning" \
    && ok || bad "header: $(head -n 1 "$tmp/p11.csv")"
[ "$(wc -l < "$tmp/p11.csv")" -eq 32 ] && ok || bad "expected 31 points"
[ "$(grep -c ',converged,' "$tmp/p11.csv")" -eq 31 ] && ok || bad "not all converged"

# saturated points: exit 1 without --keep-going, 0 with; still printed
st=0; "$trim" --aircraft p11-original --format csv > "$tmp/orig.csv" 2> "$tmp/err" || st=$?
[ "$st" -eq 1 ] && ok || bad "p11-original: exit $st, expected 1"
grep -q "did not trim" "$tmp/err" && ok || bad "no summary on stderr"
grep '^30,' "$tmp/orig.csv" | grep -q ',saturated,"saturated: eta at its upper bound 30 deg' && ok \
    || bad "the 30 deg point is not printed as saturated: $(grep '^30,' "$tmp/orig.csv")"
# the numbers of a saturated point are blank, not a trim
grep '^30,' "$tmp/orig.csv" | grep -q '^30,NaN,NaN,NaN,NaN,NaN,NaN,NaN,' && ok || bad "numbers printed for a saturated point"
"$trim" --aircraft p11-original --keep-going > /dev/null 2>&1 && ok || bad "--keep-going exit non-zero"

# infeasible: a 20 m/s climb
st=0; "$trim" --climb 20 --format json > "$tmp/climb.json" 2>/dev/null || st=$?
[ "$st" -eq 1 ] && ok || bad "20 m/s climb: exit $st"
grep -q '"status": "infeasible"' "$tmp/climb.json" && grep -q 'more power than the engine has' "$tmp/climb.json" \
    && grep -q '"throttle": null' "$tmp/climb.json" && ok || bad "infeasible json: $(cat "$tmp/climb.json")"

# general columns
"$trim" --wind 0,-5,0 --format csv | head -n 1 | grep -q ',status,phi_deg,xi_deg,zeta_deg,reason,warning$' && ok || bad "general columns"

# -o: atomic; nothing left behind on failure
"$trim" --speed 0:10:5 -o "$tmp/out.csv" --format csv && [ "$(wc -l < "$tmp/out.csv")" -eq 4 ] && ok || bad "-o"
st=0; "$trim" --speed 0:10:5 -o "$tmp/nodir/out.csv" 2>/dev/null || st=$?
[ "$st" -ne 0 ] && ok || bad "-o into a missing directory succeeded"
[ -z "$(ls "$tmp" | grep '\.tmp\.')" ] && ok || bad "temporary file left behind"

# where f cannot be evaluated there is no trim: never 'converged'
st=0; "$trim" --pitch 90 --format csv > "$tmp/p90.csv" 2>/dev/null || st=$?
[ "$st" -eq 1 ] && grep -q '^90,NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN,invalid,"invalid: f cannot be evaluated at the point: theta' "$tmp/p90.csv" \
    && ok || bad "--pitch 90: exit $st: $(cat "$tmp/p90.csv")"
st=0; "$trim" --pitch 85:95:1 --format csv > "$tmp/p85.csv" 2>/dev/null || st=$?
[ "$st" -eq 1 ] && ! grep -q ',converged,' "$tmp/p85.csv" && grep -q '^90,.*,invalid,' "$tmp/p85.csv" \
    && ok || bad "--pitch 85:95:1: $(cat "$tmp/p85.csv")"
# a descent trim keeps its numbers and warns that momentum theory does not hold
"$trim" --climb -2 --format csv > "$tmp/desc.csv" 2>/dev/null && grep -q ',converged,.*vortex-ring range -2 <= V1/v_h < 0' "$tmp/desc.csv" \
    && ok || bad "descent warning: $(cat "$tmp/desc.csv")"
"$trim" --climb 2 --format csv | grep -q 'vortex' && bad "climb warns of a vortex ring" || ok
# implausible parameters are refused at load, naming the key
st=0; "$trim" --set engine.power_max=1e200 --speed 10 2> "$tmp/err" > /dev/null || st=$?
[ "$st" -eq 2 ] && grep -q "\[engine\] power_max: expected a number in \[1, 1e+08\] W" "$tmp/err" \
    && ok || bad "power_max 1e200: $st $(cat "$tmp/err")"

# grid values as written: 24 and 28, not 23.999999999999996
"$trim" --speed 0:28:2 --format csv | awk -F, 'NR > 1 { printf "%s ", $2 }' > "$tmp/grid"
[ "$(cat "$tmp/grid")" = "0 2 4 6 8 10 12 14 16 18 20 22 24 26 28 " ] && ok || bad "speed grid: $(cat "$tmp/grid")"
st=0; "$trim" --speed 1e16:1.000000000000001e16:1 2> "$tmp/err" > /dev/null || st=$?
[ "$st" -eq 2 ] && grep -q "below the resolution" "$tmp/err" && ok || bad "step below resolution: $st $(cat "$tmp/err")"
for v in 0x10 inf nan 1e999; do
    st=0; "$trim" --speed "$v" 2> "$tmp/err" > /dev/null || st=$?
    [ "$st" -eq 2 ] && grep -q "not a number" "$tmp/err" && ok || bad "--speed $v accepted: $st"
done
"$trim" --climb 1e-310 --speed 0 > /dev/null 2>&1 && ok || bad "a subnormal is a number"

# bad options
st=0; "$trim" --pitch 0:30 2> "$tmp/err" >/dev/null || st=$?
[ "$st" -eq 2 ] && grep -q "expected A:B:STEP" "$tmp/err" && ok || bad "bad range: $(cat "$tmp/err")"
st=0; "$trim" --pitch 0:30:1 --speed 3 2> "$tmp/err" >/dev/null || st=$?
[ "$st" -eq 2 ] && ok || bad "--pitch with --speed accepted"
st=0; "$trim" --wind 1,2 2> "$tmp/err" >/dev/null || st=$?
[ "$st" -eq 2 ] && grep -q "expected 3 comma-separated numbers" "$tmp/err" && ok || bad "--wind 1,2: $(cat "$tmp/err")"
# A:B:STEP's numbers are read whole, never cut at 63 characters: 63 zeros
# and 5 is 5 (it trimmed 0-5), a step of 5e-0...01 (60 zeros) is 0.5 (it took 5)
z=$(awk 'BEGIN { while (length(s) < 63) s = s "0"; print s }')
"$trim" --speed "${z}5:10:1" --format csv 2> /dev/null | awk -F, 'NR > 1 { printf "%s ", $2 }' > "$tmp/grid"
[ "$(cat "$tmp/grid")" = "5 6 7 8 9 10 " ] && ok || bad "63 zeros then 5:10:1: $(cat "$tmp/grid")"
"$trim" --speed "0:2:5e-0${z%???}1" --format csv 2> /dev/null | awk -F, 'NR > 1 { printf "%s ", $2 }' > "$tmp/grid"
[ "$(cat "$tmp/grid")" = "0 0.5 1 1.5 2 " ] && ok || bad "a step of 5e-0, 60 zeros, 1: $(cat "$tmp/grid")"
# every option's value in its meaningful range, or an error naming the option
for a in "--speed 5 --heading 1e308 --sideslip 1e308:--heading '1e308': 1e+308 is out of range (expected -360 to 360 deg)" \
         "--speed 5 --sideslip 181:--sideslip '181': 181 is out of range (expected -180 to 180 deg)" \
         "--speed -5:--speed '-5': -5 is out of range (expected 0 to 1000 m/s)" \
         "--speed -2:2:1:--speed '-2:2:1': -2 is out of range (expected 0 to 1000 m/s)" \
         "--speed 1e300:--speed '1e300': 1e+300 is out of range (expected 0 to 1000 m/s)" \
         "--pitch 0:400:100:--pitch '0:400:100': 200 is out of range (expected -180 to 180 deg)" \
         "--climb 1e300:--climb '1e300': 1e+300 is out of range (expected -100 to 100 m/s)" \
         "--turn-rate -1e5:--turn-rate '-1e5': -100000 is out of range (expected -1000 to 1000 deg/s)" \
         "--wind 0,1e300,0:--wind '0,1e300,0': 1e+300 is out of range (expected -200 to 200 m/s)" \
         "--altitude 1e300:--altitude '1e300': 1e+300 is out of range (expected 0 to 100000 m)" \
         "--altitude -1:--altitude '-1': -1 is out of range (expected 0 to 100000 m)" \
         "--climb x:--climb 'x': not a number (expected a decimal number)" \
         "--climb 1,2:--climb '1,2': expected one decimal number, got more"; do
    st=0; "$trim" ${a%%:--*} > "$tmp/o" 2> "$tmp/err" || st=$?
    want="jp-trim: --${a#*:--}"
    [ "$st" -eq 2 ] && [ "$(cat "$tmp/err")" = "$want" ] && [ ! -s "$tmp/o" ] && ok || bad "${a%%:--*}: exit $st, '$(cat "$tmp/err")', expected '$want'"
done
"$trim" --speed 5 --heading -360 --sideslip 180 --turn-rate 0 --climb 0 > /dev/null 2>&1 && ok || bad "the ends of the ranges"
finish
