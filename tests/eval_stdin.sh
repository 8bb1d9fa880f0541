#!/bin/sh
# jp-eval on stdin: 10^5 points are all evaluated, in order; a malformed
# line is an error naming its line number, with nothing written.
# Usage: eval_stdin.sh JP_EVAL AIRCRAFT_INI
eval_bin=$1
ac=$2
. "$(dirname "$0")/testlib.sh"

# 10^5 hover-like points with a varying forward speed
awk 'BEGIN { for (i = 0; i < 100000; i++)
    printf "%.6f,0,0,0,0,0,0,-0.1,0,0,0,-10,100000,0,0.02,0,0.7\n", (i % 300) / 10.0 }' > "$tmp/in.csv"
if "$eval_bin" --aircraft "$ac" --format csv < "$tmp/in.csv" > "$tmp/out.csv" 2> "$tmp/err"; then
    n=$(wc -l < "$tmp/out.csv")
    [ "$n" -eq 100001 ] && ok || bad "expected 100001 lines (header + 10^5), got $n"
    last=$(tail -n 1 "$tmp/out.csv" | cut -d, -f1)
    [ "$last" = "100000" ] && ok || bad "last point numbered $last"
    # rows with the same input give the same bits
    a=$(sed -n '2p' "$tmp/out.csv" | cut -d, -f2-)
    b=$(sed -n '302p' "$tmp/out.csv" | cut -d, -f2-)
    [ "$a" = "$b" ] && ok || bad "equal inputs gave different outputs"
else
    bad "10^5 lines: exit non-zero: $(cat "$tmp/err")"
fi

# malformed lines
printf '0,0,0,0,0,0,0,0,0,0,0,-10,100000,0,0,0,0.7\n# comment\n\n0,0,0,0,0,0,0,0,0,0,0,-10,100000,0,0,0\n' > "$tmp/short.csv"
st=0; "$eval_bin" --aircraft "$ac" < "$tmp/short.csv" > "$tmp/o" 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -q "stdin:4: expected 17 comma-separated numbers" "$tmp/err" && [ ! -s "$tmp/o" ] \
    && ok || bad "16 values on line 4: exit $st, $(cat "$tmp/err")"
printf '0,0,0,0,0,0,0,0,0,0,0,-10,100000,0,0,0,0.7\n0,0,0,x,0,0,0,0,0,0,0,-10,100000,0,0,0,0.7\n' > "$tmp/nan.csv"
st=0; "$eval_bin" --aircraft "$ac" < "$tmp/nan.csv" > "$tmp/o" 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -q "stdin:2: field 4 is not a number" "$tmp/err" && ok || bad "bad field: $(cat "$tmp/err")"
printf '0,0,0,0,0,0,0,0,0,0,0,-10,-5,0,0,0,0.7\n' > "$tmp/neg.csv"
st=0; "$eval_bin" --aircraft "$ac" < "$tmp/neg.csv" > "$tmp/o" 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -q "stdin:1: engine power Pe = -5 W is negative" "$tmp/err" && ok || bad "negative power: $(cat "$tmp/err")"
# finite input that overflows in the model: a message and a failure, never '-' or null
for st in "0,0,1e160,0,0,0,0,0,0,0,0,-10,100000" "1e200,0,0,0,0,0,0,0,0,0,0,-10,100000"; do
    for fmt in table csv json; do
        rc=0; "$eval_bin" --aircraft "$ac" --state "$st" --control 0,0,0,0.7 --format "$fmt" > "$tmp/o" 2> "$tmp/err" || rc=$?
        [ "$rc" -ne 0 ] && [ ! -s "$tmp/o" ] && grep -q "_dot is .*: the model overflowed in the" "$tmp/err" \
            && ok || bad "overflow $st ($fmt): exit $rc, out '$(cat "$tmp/o")', err '$(cat "$tmp/err")'"
    done
done
# --hover '' is no altitude
st=0; "$eval_bin" --aircraft "$ac" --hover "" > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -q "expected an altitude" "$tmp/err" && ok || bad "--hover '': $st $(cat "$tmp/err")"
# -o: nothing left behind on failure, the file on success
st=0; "$eval_bin" --aircraft "$ac" -o "$tmp/x.csv" < "$tmp/short.csv" 2>/dev/null || st=$?
[ "$st" -ne 0 ] && [ -z "$(ls "$tmp" | grep x.csv)" ] && ok || bad "-o left a file after a failure"
# the closed-form hover point: w_dot is zero to the rounding of g's terms (1e-12)
"$eval_bin" --aircraft "$ac" --hover --format json -o "$tmp/h.json" \
    && python3 -c 'import json, sys; d = json.load(open(sys.argv[1]))[0]; assert abs(d["w_dot_mps2"]) < 1e-12, d' "$tmp/h.json" \
    && ok || bad "-o h.json: $(cat "$tmp/h.json")"
# --list: the aircraft's 13 states and 4 controls, the control ranges from
# the file (max_deflection = 30 deg in p11.ini; throttle 0..1)
"$eval_bin" --aircraft "$ac" --list > "$tmp/list" 2> "$tmp/err" \
    && [ "$(grep -c '^state ' "$tmp/list")" -eq 13 ] && [ "$(grep -c '^control ' "$tmp/list")" -eq 4 ] \
    && grep -q '^state Pe  *W$' "$tmp/list" \
    && grep -q '^control xi  *rad axis roll  range -30\.\.30 deg$' "$tmp/list" \
    && grep -q '^control thr  *-   axis climb range 0\.\.1 -$' "$tmp/list" \
    && grep -q '^# 2 ducts$' "$tmp/list" && grep -q '^# 1 engines$' "$tmp/list" && grep -q '^# 6 vanes$' "$tmp/list" \
    && grep -q '^duct rh  *engine engine position 0,0.55,0.25 m axis 0,0,1 spin 1 diameter 0.52 m$' "$tmp/list" \
    && grep -q '^duct lh  *engine engine position 0,-0.55,0.25 m' "$tmp/list" \
    && grep -q '^vane yaw_lh  *duct lh area 0.06 m^2 lift -1,0,0$' "$tmp/list" \
    && ok || bad "--list: $(cat "$tmp/list" "$tmp/err")"
# stdin's line rules (apps/common/datafile.h): /dev/zero ends at line 1 at once,
# in bounded memory and time (it ran for ever); a NUL byte after the 17
# numbers is an error, not junk ignored; a byte-order mark and CRLF are text
st=0; bounded "$eval_bin" --aircraft "$ac" < /dev/zero > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -qx "jp-eval: stdin:1: the line contains a NUL byte (expected text)" "$tmp/err" \
    && ok || bad "stdin /dev/zero: exit $st, $(head -c 300 "$tmp/err")"
printf '0,0,0,0,0,0,0,0,0,0,0,-10,100000,0,0,0,0.7\n0,0,0,0,0,0,0,0,0,0,0,-10,100000,0,0,0,0.7\0junk\n' > "$tmp/nul.csv"
st=0; "$eval_bin" --aircraft "$ac" < "$tmp/nul.csv" > "$tmp/o" 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -q "stdin:2: the line contains a NUL byte" "$tmp/err" && [ ! -s "$tmp/o" ] && ok || bad "NUL after 17 numbers: exit $st, $(cat "$tmp/err")"
awk 'BEGIN { s = "0"; while (length(s) < 70000) s = s ",0"; print s }' > "$tmp/long.csv"
st=0; "$eval_bin" --aircraft "$ac" < "$tmp/long.csv" > "$tmp/o" 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -q "stdin:1: the line is longer than 65536 bytes" "$tmp/err" && ok || bad "long line: exit $st, $(head -c 300 "$tmp/err")"
printf '0,0,0,0,0,0,0,0,0,0,0,-10,100000,0,0,0,0.7\n' > "$tmp/one.csv"
printf '\357\273\2770,0,0,0,0,0,0,0,0,0,0,-10,100000,0,0,0,0.7\r\n' > "$tmp/bom.csv"
"$eval_bin" --aircraft "$ac" --format csv < "$tmp/one.csv" > "$tmp/o1" 2>&1
"$eval_bin" --aircraft "$ac" --format csv < "$tmp/bom.csv" > "$tmp/o2" 2> "$tmp/err" && cmp -s "$tmp/o1" "$tmp/o2" \
    && ok || bad "BOM and CRLF on stdin: $(cat "$tmp/err")"
# --hover's value may be negative: taken as its value, and refused as one
st=0; "$eval_bin" --aircraft "$ac" --hover -5 > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -q -- "--hover '-5': -5 is out of range (expected 0 to 100000 m above the ground)" "$tmp/err" \
    && ok || bad "--hover -5: $st $(cat "$tmp/err")"
"$eval_bin" --aircraft "$ac" --hover 0 > /dev/null 2>&1 && ok || bad "--hover 0 refused"
"$eval_bin" --aircraft "$ac" --hover --format csv > /dev/null 2>&1 && ok || bad "--hover before an option"
finish
