#!/bin/sh
# jp-sweep: a single design point reproduces jp-trim; the results are the
# same, byte for byte, for 1, 2 and 4 threads and for 3 shards put
# together; the summary agrees with the trim curve; bad input fails clearly.
# --hq: the closed loop's metrics per design agree with jp-lin --hq's and
# move with the swept gain; its mid-term columns are jp-lin --hq's.
# Usage: sweep_app.sh JP_SWEEP JP_TRIM JP_LIN
sweep=$1
trim=$2
lin=$3
. "$(dirname "$0")/testlib.sh"

# one value = jp-trim, for p11 and (by moving the ducts up) p11-original.
# A sweep's curves start from the base aircraft's trim at their first
# point: at the file's own duct height that is the design itself and the
# trims are jp-trim's bit for bit; at another (p11-original's) they are
# the same trims to the solver's tolerance (csv_near: residuals of at most
# 1e-9), with the same statuses and reasons
"$sweep" --param duct.position.z=0.25 -o "$tmp/one" > /dev/null 2>&1 || bad "single sweep failed"
"$trim" --format csv > "$tmp/trim.csv" 2>/dev/null
cut -d, -f3- "$tmp/one/trims.csv" > "$tmp/one.csv"
cmp -s "$tmp/one.csv" "$tmp/trim.csv" && ok || bad "sweep over one value differs from jp-trim (p11)"
"$sweep" --param duct.position.z=-0.35 -o "$tmp/orig" > /dev/null 2>&1 || bad "single sweep failed"
"$trim" --aircraft p11-original --format csv > "$tmp/trim-orig.csv" 2>/dev/null
cut -d, -f3- "$tmp/orig/trims.csv" > "$tmp/orig.csv"
csv_near "$tmp/orig.csv" "$tmp/trim-orig.csv" 1e-9 && ok || bad "sweep over one value differs from jp-trim (p11-original)"
# with --cold every trim of the sweep is cold, as jp-trim --cold's: bit for
# bit at any design
"$sweep" --cold --param duct.position.z=-0.35 -o "$tmp/cold" > /dev/null 2>&1 || bad "--cold sweep failed"
"$trim" --cold --aircraft p11-original --format csv > "$tmp/trim-cold.csv" 2>/dev/null
cut -d, -f3- "$tmp/cold/trims.csv" > "$tmp/cold.csv"
[ -s "$tmp/cold.csv" ] && cmp -s "$tmp/cold.csv" "$tmp/trim-cold.csv" && ok || bad "sweep --cold differs from jp-trim --cold (p11-original)"
# and the comparison can fail: eta one part in 1e-7 off
awk -F, -v OFS=, 'NR == 3 { $3 = $3 * (1 + 1e-7) } { print }' "$tmp/trim-orig.csv" > "$tmp/off.csv"
! csv_near "$tmp/orig.csv" "$tmp/off.csv" 1e-9 && ok || bad "csv_near does not see eta off by 1e-7"

# the grid as written: -0.4:0.4:0.02 holds 0 and -0.36 exactly
"$sweep" --param duct.position.z=-0.4:0.4:0.02 --pitch 0 --format csv 2>/dev/null | awk -F, 'NR > 1 { print $2 }' > "$tmp/grid"
grep -qx 0 "$tmp/grid" && grep -qx -- -0.36 "$tmp/grid" && [ "$(wc -l < "$tmp/grid")" -eq 41 ] && ok || bad "sweep grid: $(tr '\n' ' ' < "$tmp/grid")"

# a design that is no physical aircraft has no summary numbers but its
# parameters and n_trimmed: NaN in CSV, null in JSON, - in the table (the
# attitudes of the largest eta and of the largest trimmable pitch-down
# were 0: the grid's first value, their trim indices never set); and a
# design that trims nowhere the same (its margin is -limit, by its rule)
"$sweep" --threads 1 --param vane.pitch.area=0.06,-1 --pitch 0:30:10 --format csv > "$tmp/inv.csv" 2>/dev/null
[ "$(awk -F, '$3 == "invalid" { print $4 "," $5 "," $6 "," $7 "," $8 "," $9 "," $10 "," $11 }' "$tmp/inv.csv")" \
    = "0,NaN,NaN,NaN,NaN,NaN,NaN,NaN" ] && ok || bad "invalid design's summary (CSV): $(grep invalid "$tmp/inv.csv")"
"$sweep" --threads 1 --param vane.pitch.area=0.06,-1 --pitch 0:30:10 --format json > "$tmp/inv.json" 2>/dev/null
grep '"status": "invalid"' "$tmp/inv.json" | grep -q '"eta_max_at_pitch_down_deg": null, "eta_zero_cross_pitch_down_deg": null, "max_trimmable_pitch_down_deg": null,' \
    && ok || bad "invalid design's summary (JSON): $(grep invalid "$tmp/inv.json")"
"$sweep" --threads 1 --param vane.pitch.area=0.06,-1 --pitch 0:30:10 > "$tmp/inv.txt" 2>/dev/null
[ "$(awk '$3 == "invalid" { print $4, $5, $6, $7, $8, $9, $10, $11 }' "$tmp/inv.txt")" = "0 - - - - - - -" ] \
    && ok || bad "invalid design's summary (table): $(grep invalid "$tmp/inv.txt")"
"$sweep" --param vane.pitch.area=0.06 --pitch 60:80:10 --format csv > "$tmp/none.csv" 2>/dev/null
[ "$(awk -F, 'NR == 2 { print $4 "," $6 "," $7 "," $8 "," $9 "," $11 }' "$tmp/none.csv")" = "0,NaN,NaN,NaN,NaN,NaN" ] \
    && ok || bad "design that trims nowhere: $(sed -n 2p "$tmp/none.csv")"

# a trim where f cannot be evaluated is invalid in the sweep's trims too
"$sweep" --param vane.pitch.area=0.06 --pitch 85:95:5 -o "$tmp/p90" > /dev/null 2>&1
grep -q '^1,0.06,90,NaN,.*,invalid,"invalid: f cannot be evaluated' "$tmp/p90/trims.csv" && ! grep -q ',converged,' "$tmp/p90/trims.csv" \
    && ok || bad "pitch 90 in a sweep: $(cat "$tmp/p90/trims.csv")"

# the summary against the curve: p11 peaks at 5.86 deg near 10 deg, crosses
# zero between 26 and 27 deg, trims all 31 points (margin 30 - peak);
# p11-original trims 13 of 31 (margin -30 * 18/31)
awk -F, 'function near(a, b) { return a - b < 1e-9 && b - a < 1e-9 }
    NR == 2 { ok = ($4 == 31 && $6 > 5.8 && $6 < 5.9 && near($7, 10) && $8 > 26 && $8 < 27 && near($9, 30) \
    && near($10, 30 - $6)) } END { exit !ok }' "$tmp/one/summary.csv" \
    && ok || bad "p11 summary: $(sed -n 2p "$tmp/one/summary.csv")"
awk -F, 'function near(a, b) { return a - b < 1e-9 && b - a < 1e-9 }
    NR == 2 { ok = ($4 == 13 && near($9, 12) && near($10, -30 * 18 / 31)) } END { exit !ok }' \
    "$tmp/orig/summary.csv" && ok || bad "p11-original summary: $(sed -n 2p "$tmp/orig/summary.csv")"

# threads and shards
args="--param duct.position.z=-0.4:0.4:0.2 --param vane.pitch.area=0.03,0.06,0.09 --pitch 0:30:5 --modes-at 0,10"
for t in 1 2 4; do
    "$sweep" $args --threads $t -o "$tmp/t$t" > /dev/null 2>&1 || bad "threads $t failed"
done
for f in summary.csv trims.csv summary.json trims.json; do
    cmp -s "$tmp/t1/$f" "$tmp/t2/$f" && cmp -s "$tmp/t1/$f" "$tmp/t4/$f" && ok || bad "$f differs between thread counts"
done
for k in 1 2 3; do
    "$sweep" $args --shard $k/3 -o "$tmp/s$k" > /dev/null 2>&1 || bad "shard $k/3 failed"
done
for f in summary.csv trims.csv; do
    cat "$tmp/s1/$f" "$tmp/s2/$f" "$tmp/s3/$f" | sort -s -t, -k1,1n > "$tmp/joined-$f"
    cmp -s "$tmp/joined-$f" "$tmp/t1/$f" && ok || bad "3 shards of $f do not join to the whole"
done
[ "$(wc -l < "$tmp/t1/summary.csv")" -eq 16 ] && ok || bad "15 design points expected"
# without -o the sweep keeps no trims (only the summaries): the same summary
for t in 1 2; do
    "$sweep" $args --threads $t --format csv > "$tmp/nodir$t.csv" 2> /dev/null || bad "threads $t without -o failed"
    cmp -s "$tmp/nodir$t.csv" "$tmp/t1/summary.csv" && ok \
        || bad "summary without -o (threads $t) differs from the one with -o"
done
"$sweep" --param mass.mass=-100,220 --pitch 0:10:5 --format csv > "$tmp/nodir-phys.csv" 2> /dev/null
"$sweep" --param mass.mass=-100,220 --pitch 0:10:5 -o "$tmp/dir-phys" > /dev/null 2>&1
cmp -s "$tmp/nodir-phys.csv" "$tmp/dir-phys/summary.csv" && ok \
    || bad "a non-physical design's summary without -o differs from the one with -o"

# a non-physical design point is reported and the sweep goes on
st=0; "$sweep" --param mass.mass=-100,220 --pitch 0:10:5 --format csv > "$tmp/phys.csv" 2> "$tmp/err" || st=$?
[ "$st" -eq 0 ] && grep -q '^1,-100,invalid,' "$tmp/phys.csv" && grep -q '^2,220,ok,' "$tmp/phys.csv" \
    && grep -q "not physical" "$tmp/err" && ok || bad "non-physical point: exit $st $(cat "$tmp/phys.csv" "$tmp/err")"

# bad input
check_err() { # expected text, args...
    want=$1; shift
    st=0; "$sweep" "$@" > /dev/null 2> "$tmp/err" || st=$?
    [ "$st" -eq 2 ] && grep -qF -- "$want" "$tmp/err" && ok || bad "$*: exit $st, '$(cat "$tmp/err")', expected '$want'"
}
check_err "closest valid names: duct.position.z" --param duct.positon.z=0:1:0.5
check_err "the step is 0" --param duct.position.z=0:1:0
check_err "the step has the wrong sign" --param duct.position.z=0:1:-0.5
check_err "not a number" --param duct.position.z=abc
check_err "value 2 is not a number" --param duct.position.z=0.1,x
# a blank value is no value (it was taken, and its number was whatever the
# memory held: 0 for duct.position.z in one run)
check_err "value 2 is not a number" --param "duct.position.z=0.1,  ,0.2"
check_err "value 1 is not a number" --param "duct.position.z= ,0.2"
check_err "expected K/N with 1 <= K <= N" --param duct.position.z=0 --shard 4/3
# K/N read whole, the same either side: " 1/2" was taken, "1/2 " refused
check_err "--shard ' 1/2': expected K/N with 1 <= K <= N" --param duct.position.z=0 --shard " 1/2"
check_err "--shard '1/2 ': expected K/N with 1 <= K <= N" --param duct.position.z=0 --shard "1/2 "
check_err "--shard '+1/2': expected K/N" --param duct.position.z=0 --shard "+1/2"
check_err "--shard '1/99999999999': expected K/N" --param duct.position.z=0 --shard "1/99999999999"
check_err "--modes-at '0,-10': -10 is out of range (expected 0 to 1000 m/s)" --param duct.position.z=0 --modes-at 0,-10
check_err "give at least one --param" --pitch 0:10:5
check_err "--hq needs --modes-at LIST" --param controller.attitude_gain_pitch=3 --hq attitude
check_err "--hq hover: expected rate or attitude" --param controller.attitude_gain_pitch=3 --hq hover --modes-at 0
# a controller gain's column carries its unit; --hq adds the metrics, the
# same as jp-lin --hq at that design, rising with the pitch attitude gain
"$sweep" --param controller.attitude_gain_pitch=1.5,3,6 --pitch 0 --modes-at 0 --hq attitude --format csv > "$tmp/hq.csv" 2> "$tmp/err" \
    && head -n 1 "$tmp/hq.csv" | grep -q '^design,controller.attitude_gain_pitch_1ps,.*,cl_max_real_0mps_1ps,pitch_bw_0mps_radps,roll_bw_0mps_radps,pitch_tau_p_0mps_s,heave_T_0mps_s,heave_tau_0mps_s,' \
    && ok || bad "--hq columns: $(head -n 1 "$tmp/hq.csv") $(cat "$tmp/err")"
col() { awk -F, -v c="$2" -v r="$3" 'NR == 1 { for (k = 1; k <= NF; k++) if ($k == c) i = k; next } NR == r + 1 { print $i }' "$1"; }
"$lin" --closed-loop attitude --hq --speed 0 --set controller.attitude_gain_pitch=3 --format csv > "$tmp/lin.csv" 2> /dev/null
[ "$(col "$tmp/hq.csv" pitch_bw_0mps_radps 2)" = "$(col "$tmp/lin.csv" pitch_bw_radps 1)" ] \
    && [ "$(col "$tmp/hq.csv" heave_T_0mps_s 2)" = "$(col "$tmp/lin.csv" heave_T_s 1)" ] \
    && ok || bad "--hq against jp-lin --hq: $(col "$tmp/hq.csv" pitch_bw_0mps_radps 2) vs $(col "$tmp/lin.csv" pitch_bw_radps 1)"
awk -v a="$(col "$tmp/hq.csv" pitch_bw_0mps_radps 1)" -v b="$(col "$tmp/hq.csv" pitch_bw_0mps_radps 2)" -v c="$(col "$tmp/hq.csv" pitch_bw_0mps_radps 3)" \
    'BEGIN { exit !(a < b && b < c) }' && ok || bad "the pitch bandwidth does not rise with the gain: $(cat "$tmp/hq.csv")"
lag="--set controller.actuator_time_constant=0.05"
# jp-sweep's mid-term columns are jp-lin's at the same design and speed
# (one speed each: both trims cold, the same closed loop bit for bit)
for ctl in attitude rate; do
    for spd in 0 10; do
        "$sweep" --param controller.attitude_gain_pitch=3 --pitch 0 --modes-at $spd --hq $ctl $lag --format csv > "$tmp/mt.csv" 2> /dev/null
        "$lin" --closed-loop $ctl --hq --speed $spd $lag --format csv > "$tmp/mtl.csv" 2> /dev/null
        mts="$(col "$tmp/mt.csv" midterm_mode_${spd}mps 1),$(col "$tmp/mt.csv" midterm_wn_${spd}mps_radps 1),$(col "$tmp/mt.csv" midterm_damping_${spd}mps 1),$(col "$tmp/mt.csv" oscillatory_modes_${spd}mps 1)"
        mtl="$(col "$tmp/mtl.csv" midterm_mode 1),$(col "$tmp/mtl.csv" midterm_wn_radps 1),$(col "$tmp/mtl.csv" midterm_damping 1),$(col "$tmp/mtl.csv" oscillatory_modes 1)"
        [ "$mts" = "$mtl" ] && [ -n "$(col "$tmp/mt.csv" midterm_wn_${spd}mps_radps 1)" ] && ok || bad "$ctl, $spd m/s: jp-sweep's mid-term '$mts', jp-lin's '$mtl'"
    done
done
# the most columns: two parameters, eight speeds (12 + 8 x 13 + 1; the
# summary had room for 64: with --hq from six speeds on the row overran it)
"$sweep" --param controller.attitude_gain_pitch=3 --param controller.climb_gain=0.1 --pitch 0 \
    --modes-at 0,1,2,3,4,5,6,7 --hq attitude --format csv > "$tmp/wide.csv" 2> "$tmp/err"
awk -F, 'NR == 1 { n = NF } END { exit !(n == 12 + 8 * 13 + 1 && NR == 2) }' "$tmp/wide.csv" \
    && ok || bad "eight speeds: $(head -c 300 "$tmp/wide.csv") $(cat "$tmp/err")"
# what the summary's curve columns are (doc/outputs.md): the zero crossing
# of eta is the linear interpolation between the trimmed points around it,
# the largest trimmable pitch-down the curve's last point when all of it
# trims (n_trimmed = its points), the largest |eta| at a swept point
"$sweep" --param vane.pitch.area=0.05 --pitch 0:30:10 -o "$tmp/zc" > /dev/null 2>&1
awk -F, 'FNR == 1 { for (i = 1; i <= NF; i++) h[FILENAME, $i] = i; next }
    FILENAME ~ /trims/ { n++; p[n] = $h[FILENAME, "pitch_down_deg"]; e[n] = $h[FILENAME, "eta_deg"]; next }
    { zc = $h[FILENAME, "eta_zero_cross_pitch_down_deg"]; mt = $h[FILENAME, "max_trimmable_pitch_down_deg"]
      nt = $h[FILENAME, "n_trimmed"]; ma = $h[FILENAME, "eta_max_at_pitch_down_deg"] }
    END { for (k = 2; k <= n; k++) if (e[k - 1] > 1e-6 && e[k] < 0) want = p[k - 1] + (p[k] - p[k - 1]) * e[k - 1] / (e[k - 1] - e[k])
          d = zc - want; if (d < 0) d = -d
          exit !(n == 4 && nt == 4 && mt == p[n] && d <= 1e-9 * (1 + want) && (ma == 0 || ma == 10 || ma == 20 || ma == 30)) }' \
    "$tmp/zc/trims.csv" "$tmp/zc/summary.csv" \
    && ok || bad "summary curve columns: $(cat "$tmp/zc/summary.csv")"
# a sweep larger than memory streams: its rows go to the outputs in design
# order as they are done, so that its peak resident memory does not grow
# with the number of designs: 22,500 designs with -o DIR (the old build
# kept about 5 KB each until the end: 120 MB) in under 40 MB, its summary
# the same as stdout's and the rows in design order.  (AddressSanitizer's
# shadow memory is no measure of the app's: the size not checked there.)
python3 -c 'import resource, subprocess, sys
with open(sys.argv[1], "w") as out:
    r = subprocess.run(sys.argv[2:], stdout=out, stderr=subprocess.DEVNULL)
print(r.returncode, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)' "$tmp/big.csv" \
    "$sweep" --param duct.position.z=-0.149:0:0.001 --param vane.pitch.area=0.03:0.179:0.001 \
    --pitch 0:0:1 --format csv -o "$tmp/big" > "$tmp/rss"
read -r bst brss < "$tmp/rss"
asan=0; grep -q __asan_init "$sweep" 2> /dev/null && asan=1
[ "$bst" -eq 0 ] && { [ "$asan" -eq 1 ] || [ "$brss" -lt 40000 ]; } \
    && [ "$(wc -l < "$tmp/big/summary.csv")" -eq 22501 ] && cmp -s "$tmp/big.csv" "$tmp/big/summary.csv" \
    && awk -F, 'NR > 1 && $1 != NR - 1 { exit 1 }' "$tmp/big/trims.csv" \
    && ok || bad "a sweep of 22,500 designs: status $bst, peak RSS $brss KB (at most 40000)"
rm -rf "$tmp/big"
# an invalid design after 19 valid ones (its window slot used before, with
# 1 and 2 threads): its trims' rows as those of the invalid design alone
# (a slot's trims were reused without clearing: the rows showed the last
# design's residuals)
"$sweep" --param vane.pitch.area=-0.01 --pitch 0:30:10 -o "$tmp/inv1" > /dev/null 2>&1
for th in 1 2; do
    "$sweep" --param vane.pitch.area=0.030,0.035,0.040,0.045,0.050,0.055,0.060,0.065,0.070,0.075,0.080,0.085,0.090,0.095,0.100,0.105,0.110,0.115,0.120,-0.01 --pitch 0:30:10 --threads $th -o "$tmp/inv20" > /dev/null 2>&1
    [ "$(grep -c invalid "$tmp/inv20/trims.csv")" -eq 4 ] \
        && [ "$(grep invalid "$tmp/inv20/trims.csv" | cut -d, -f3-)" = "$(grep invalid "$tmp/inv1/trims.csv" | cut -d, -f3-)" ] \
        && ok || bad "an invalid design after valid ones, $th threads: $(grep invalid "$tmp/inv20/trims.csv" | head -2)"
    rm -rf "$tmp/inv20"
done
# trims outside the model's validity (the vortex-ring range of a descent):
# each design's reason says how many, and one stderr line for the sweep;
# a level sweep says nothing of it (nothing did before but trims.csv)
"$sweep" --param vane.pitch.area=0.06,0.07 --speed 0:10:5 --climb -1 --format csv > "$tmp/desc.csv" 2> "$tmp/desc.err"
[ "$(grep -c ',"2 of 3 trims in the vortex-ring range -2 <= V1/v_h < 0, where momentum theory is not valid (the trims'"'"' warning)"$' "$tmp/desc.csv")" -eq 2 ] \
    && grep -q "^jp-sweep: warning: at 2 of 2 design points trims are outside the model's validity (4 trims in all): axial descent in the vortex-ring range" "$tmp/desc.err" \
    && ! grep -q "lateral" "$tmp/desc.err" \
    && ok || bad "sweep in descent: $(cat "$tmp/desc.csv" "$tmp/desc.err")"
"$sweep" --param vane.pitch.area=0.06,0.07 --speed 0:10:5 --format csv > "$tmp/lev.csv" 2> "$tmp/lev.err"
[ ! -s "$tmp/lev.err" ] && ! grep -q vortex "$tmp/lev.csv" && ok || bad "level sweep: $(cat "$tmp/lev.err")"
# the airspeed at the largest trimmable attitude of a sweep by airspeed
# is the grid's value as given: 28 (|V0b| of the trim was
# 27.999999999999996, issue 29)
"$sweep" --param vane.pitch.area=0.06,0.09 --speed 0:28:2 --format csv 2> /dev/null | cut -d, -f11 > "$tmp/vmax"
[ "$(tr '\n' ' ' < "$tmp/vmax")" = "airspeed_at_max_trimmable_mps 28 28 " ] && ok || bad "airspeed at max trimmable: $(tr '\n' ' ' < "$tmp/vmax")"
finish
