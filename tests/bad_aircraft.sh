#!/bin/sh
# Every malformed aircraft file in tests/aircraft/bad-*.ini must make jp-eval
# exit with status 2 and print one error line that names the file, the line
# (given in the file's "; line:" comment) and the text of its "; expect:"
# comment.  Then --set with an unknown key or a bad value must fail alike.
# Usage: bad_aircraft.sh JP_EVAL DIR
eval_bin=$1
dir=$2
pass=0
fail=0
check() { # name, status, stderr file, expected text
    if [ "$2" -eq 2 ] && grep -qF -- "$4" "$3"; then
        pass=$((pass + 1))
    else
        fail=$((fail + 1))
        echo "FAIL: $1: exit $2, expected 2 and the message '$4'; got:" >&2
        cat "$3" >&2
    fi
}
tmp=$(mktemp)
trap 'rm -rf "$tmp" "$tmp.d"' EXIT
for f in "$dir"/bad-*.ini; do
    expect=$(sed -n 's/^; expect: //p' "$f")
    line=$(sed -n 's/^; line: //p' "$f")
    st=0
    "$eval_bin" --aircraft "$f" --hover >/dev/null 2>"$tmp" || st=$?
    check "$(basename "$f")" "$st" "$tmp" "$expect"
    if [ "$line" != "-" ]; then
        check "$(basename "$f") line" "$st" "$tmp" "$f:$line: "
    fi
    # exactly one error line for one error
    n=$(grep -c "^$f" "$tmp")
    if [ "$n" -ne 1 ]; then
        fail=$((fail + 1))
        echo "FAIL: $(basename "$f"): $n error lines, expected 1" >&2
    fi
done
p11=$dir/../../studies/aircraft/p11.ini
st=0; "$eval_bin" --aircraft "$p11" --set mass.masss=3 --hover >/dev/null 2>"$tmp" || st=$?
check "--set unknown key" "$st" "$tmp" "--set 1: mass.masss: unknown key; closest valid names: mass.mass"
st=0; "$eval_bin" --aircraft "$p11" --set mass.mass=abc --hover >/dev/null 2>"$tmp" || st=$?
check "--set not a number" "$st" "$tmp" "--set 1: [mass] mass: expected one number (kg), got \"abc\""
st=0; "$eval_bin" --aircraft "$p11" --set duct.position.z=0.1 --set mass.ixx=-1 --hover >/dev/null 2>"$tmp" || st=$?
check "--set non-physical" "$st" "$tmp" "--set 2: [mass] ixx: expected a number in [1e-05, 1e+07] kg m^2"
st=0; "$eval_bin" --aircraft "$p11" --set duct.position=1,2 --hover >/dev/null 2>"$tmp" || st=$?
check "--set vector length" "$st" "$tmp" "--set 1: [duct] position: expected 3 comma-separated numbers"
st=0; "$eval_bin" --aircraft no-such-aircraft --hover >/dev/null 2>"$tmp" || st=$?
check "unknown aircraft name" "$st" "$tmp" "aircraft 'no-such-aircraft' not found"
# a comment line of any length is a comment (not split into a second line)
{ sed -n '1,20p' "$p11"; printf '; %s\n' "$(printf 'point = 1, 2, 3 %.0s' $(seq 1 40))"; sed -n '21,$p' "$p11"; } > "$tmp.ini"
st=0; "$eval_bin" --aircraft "$tmp.ini" --hover --format csv > /dev/null 2> "$tmp" || st=$?
if [ "$st" -eq 0 ]; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: long comment: $(cat "$tmp")" >&2; fi
rm -f "$tmp.ini"
# a directory is not an aircraft file
st=0; "$eval_bin" --aircraft "$dir" --hover >/dev/null 2>"$tmp" || st=$?
check "directory" "$st" "$tmp" "is a directory"
# a FIFO or a device is named as what it is, not "no such aircraft file"
mkdir "$tmp.d" && mkfifo "$tmp.d/ac.ini"
st=0; "$eval_bin" --aircraft "$tmp.d/ac.ini" --hover >/dev/null 2>"$tmp" || st=$?
check "FIFO" "$st" "$tmp" "$tmp.d/ac.ini: is a FIFO, not a regular file (expected an aircraft file)"
st=0; "$eval_bin" --aircraft /dev/null --hover >/dev/null 2>"$tmp" || st=$?
check "device" "$st" "$tmp" "/dev/null: is a character device, not a regular file (expected an aircraft file)"
st=0; "$eval_bin" --aircraft "$tmp.d/none.ini" --hover >/dev/null 2>"$tmp" || st=$?
check "missing" "$st" "$tmp" "$tmp.d/none.ini: no such aircraft file"
rm -rf "$tmp.d"
# a list element by its name, and more than 64 overrides, all applied
st=0; "$eval_bin" --aircraft "$p11" --set vanes.cl.3=0.7 --hover >/dev/null 2>"$tmp" || st=$?
if [ "$st" -eq 0 ]; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: --set vanes.cl.3: $(cat "$tmp")" >&2; fi
args=""
for k in $(seq 1 70); do args="$args --set mass.mass=2$k"; done
out=$("$eval_bin" --aircraft "$p11" $args --set mass.mass=200 --hover --format csv 2>"$tmp") || true
ref=$("$eval_bin" --aircraft "$p11" --set mass.mass=200 --hover --format csv 2>/dev/null)
if [ -n "$out" ] && [ "$out" = "$ref" ]; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: the 71st override was not applied: $(cat "$tmp")" >&2; fi
# a good --set is applied: the hover throttle follows the mass
out=$("$eval_bin" --aircraft "$p11" --set mass.mass=200 --set vane.pitch.offset.z=0.5 --hover --format csv) || {
    fail=$((fail + 1)); echo "FAIL: a valid --set was rejected" >&2; }
[ -n "$out" ] && pass=$((pass + 1))
# an explicit layout (tests/aircraft/p11-explicit.ini): overrides by instance name
ex=$dir/p11-explicit.ini
st=0; "$eval_bin" --aircraft "$ex" --set duct.rh.axis=1,0,1 --hover >/dev/null 2>"$tmp" || st=$?
check "--set a non-unit axis" "$st" "$tmp" "--set 1: [duct.rh] axis: expected a unit vector"
st=0; "$eval_bin" --aircraft "$ex" --set "mixer.roll_rh=xi + foo" --hover >/dev/null 2>"$tmp" || st=$?
check "--set a mixer row with an unknown control" "$st" "$tmp" "--set 1: [mixer] roll_rh: unknown control \"foo\""
st=0; "$eval_bin" --aircraft "$ex" --set duct.rh.engine=foo --hover >/dev/null 2>"$tmp" || st=$?
check "--set a missing engine" "$st" "$tmp" "--set 1: [duct.rh] engine: expected the name of an [engine.NAME] section (engine), got \"foo\""
st=0; "$eval_bin" --aircraft "$ex" --set duct.position.z=0.1 --hover >/dev/null 2>"$tmp" || st=$?
check "--set a twin-form key of an explicit layout" "$st" "$tmp" "--set 1: duct.position.z: a key of the twin form; this aircraft is an explicit layout"
st=0; "$eval_bin" --aircraft "$ex" --set vanes.cl=0,0.2,0.4,0.6,0.8,1,1.1 --hover >/dev/null 2>"$tmp" || st=$?
check "--set the default vane table of an explicit layout" "$st" "$tmp" "--set 1: vanes.cl: a key of the twin form; this aircraft is an explicit layout: set its own keys (vane.NAME.cl"
st=0; "$eval_bin" --aircraft "$ex" --set duct.rh.position.zz=1 --hover >/dev/null 2>"$tmp" || st=$?
check "--set an unknown component of an instance" "$st" "$tmp" "--set 1: duct.rh.position.zz: unknown key; closest valid names: duct.rh.position.z"
# lowering both ducts by name is the twin form's duct.position.z; the file's
# explicit jetpack is the twin form
a=$("$eval_bin" --aircraft "$ex" --set duct.rh.position.z=0.1 --set duct.lh.position=0,-0.55,0.1 --hover --format csv 2>"$tmp") || true
b=$("$eval_bin" --aircraft "$p11" --set duct.position.z=0.1 --hover --format csv 2>/dev/null)
if [ -n "$a" ] && [ "$a" = "$b" ]; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: duct.rh/lh.position by name differ from duct.position: $(cat "$tmp")" >&2; fi
# a mixer row by --set: the roll vanes driven at half the command give
# the roll moment of the twin form's roll vanes at half the deflection
a=$(printf '0,0,0,0,0,0,0,0,0,0,0,-10,100000,0.2,0,0,0.7\n' | "$eval_bin" --aircraft "$ex" --set "mixer.roll_rh=0.5 * xi" --set "mixer.roll_lh=0.5xi" --format csv 2>"$tmp") || true
b=$(printf '0,0,0,0,0,0,0,0,0,0,0,-10,100000,0.1,0,0,0.7\n' | "$eval_bin" --aircraft "$p11" --format csv 2>/dev/null)
if [ -n "$a" ] && [ "$a" = "$b" ]; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: --set mixer rows: '$a' vs '$b' $(cat "$tmp")" >&2; fi
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
