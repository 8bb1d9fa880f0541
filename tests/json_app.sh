#!/bin/sh
# Every JSON output of every app, read by a strict JSON parser (Python's
# json: the text strict UTF-8, no control character in a string, no
# NaN/Infinity, no duplicate key), with an aircraft name that holds a quote,
# a backslash, control bytes, a line break, bytes of no UTF-8 character
# and | < ~ - (and the input files named so): the name comes back as given, each byte of no UTF-8
# character as U+FFFD.  The writers are hand-written (tables.c's
# lb_json_string; doc/performance.md says why not yajl_gen).
# Usage: json_app.sh BUILD_APPS_DIR AIRCRAFT_DIR COMMAND_CSV TRIM_DATA_CSV
apps=$1
export JETPACK_AIRCRAFT_PATH=$2
cmd=$3
data=$4
. "$(dirname "$0")/testlib.sh"
py=/usr/bin/python3
[ -x "$py" ] || py=python3
name=$(printf 'q"b\\s\001\tn\nl\377\303(|<~-')
# check FILE...: each file strict JSON; with NAME_IN set, its "aircraft"
# (where it has one) the name as given, U+FFFD for the bad bytes
check() {
    for f in "$@"; do
        NAME_IN=$name "$py" - "$f" <<'PY' && ok || bad "$f is no strict JSON (or the name changed): $(head -c 300 "$f")"
import json, os, sys
raw = open(sys.argv[1], "rb").read()
text = raw.decode("utf-8")          # strict: an invalid byte raises
def const(c):
    raise ValueError("non-JSON constant " + c)
def pairs(kv):
    keys = [k for k, _ in kv]
    if len(set(keys)) != len(keys):
        raise ValueError("duplicate key in " + repr(keys))
    return dict(kv)
d = json.loads(text, parse_constant=const, object_pairs_hook=pairs, strict=True)
want = os.environb[b"NAME_IN"].decode("utf-8", "replace")
def names(x):
    if isinstance(x, dict):
        for k, v in x.items():
            if k == "aircraft":
                yield v
            yield from names(v)
    elif isinstance(x, list):
        for v in x:
            yield from names(v)
for got in names(d):
    assert got == want, (got, want)
PY
    done
}
set_name="aircraft.name=$name"
# the input files under hostile names too (a message or a warning in the
# JSON may name them)
cp "$cmd" "$tmp/c$name.csv" && cmd="$tmp/c$name.csv"
cp "$data" "$tmp/d$name.csv" && data="$tmp/d$name.csv"
# jp-trim: stdout and -o FILE
"$apps/jp-trim" --set "$set_name" --pitch 0:2:1 --format json > "$tmp/trim.json" 2> "$tmp/err" \
    && "$apps/jp-trim" --set "$set_name" --pitch 0:2:1 --format json -o "$tmp/trim-o.json" 2>> "$tmp/err" \
    && ok || bad "jp-trim: $(cat "$tmp/err")"
check "$tmp/trim.json" "$tmp/trim-o.json"
# jp-lin: the table, and every JSON file of -o DIR (V*.json, the modes,
# the derivatives, hq.json and a closed loop's Bode files)
"$apps/jp-lin" --set "$set_name" --speed 0:10:5 --format json > "$tmp/lin.json" 2> "$tmp/err" \
    && "$apps/jp-lin" --set "$set_name" --speed 0:10:5 -o "$tmp/lin" > /dev/null 2>> "$tmp/err" \
    && "$apps/jp-lin" --set "$set_name" --speed 0:10:5 --closed-loop attitude --hq -o "$tmp/linhq" \
        > /dev/null 2>> "$tmp/err" \
    && ok || bad "jp-lin: $(cat "$tmp/err")"
check "$tmp/lin.json" "$tmp"/lin/*.json "$tmp"/linhq/*.json
[ -f "$tmp/lin/modes.json" ] && [ -f "$tmp/linhq/hq.json" ] && [ -f "$tmp/linhq/V5_bode.json" ] \
    && grep -q '"aircraft"' "$tmp/lin/V0.json" \
    && ok || bad "jp-lin -o: the JSON files: $(ls "$tmp/lin" "$tmp/linhq")"
# jp-sweep: the summary on stdout, summary.json and trims.json
"$apps/jp-sweep" --set "$set_name" --param duct.position.z=0.1,0.2 --speed 0:10:5 --format json \
    -o "$tmp/sweep" > "$tmp/sweep.json" 2> "$tmp/err" \
    && ok || bad "jp-sweep: $(cat "$tmp/err")"
check "$tmp/sweep.json" "$tmp"/sweep/*.json
# jp-sim: the summary and the streamed history (with the writer thread)
"$apps/jp-sim" --set "$set_name" --controller attitude --command "$cmd" --duration 2 --format json \
    -o "$tmp/h.json" > "$tmp/sim.json" 2> "$tmp/err" \
    && ok || bad "jp-sim: $(cat "$tmp/err")"
check "$tmp/sim.json" "$tmp/h.json"
# jp-eval
"$apps/jp-eval" --set "$set_name" --hover --format json > "$tmp/eval.json" 2> "$tmp/err" \
    && "$apps/jp-eval" --set "$set_name" --hover --breakdown --format json > "$tmp/evalb.json" 2>> "$tmp/err" \
    && ok || bad "jp-eval: $(cat "$tmp/err")"
check "$tmp/eval.json" "$tmp/evalb.json"
# jp-fit: one object (estimates, correlation, residuals, warnings)
"$apps/jp-fit" --set "$set_name" --free duct.position.z --trim-data "$data" --format json \
    > "$tmp/fit.json" 2> "$tmp/err" \
    && ok || bad "jp-fit: $(cat "$tmp/err")"
check "$tmp/fit.json"
# the checker itself rejects what it must (else every check above is void)
printf '[1, NaN]\n' > "$tmp/nan.json"
printf '{"a": "\377"}\n' > "$tmp/utf8.json"
printf '{"a": "x\ty"}\n' > "$tmp/ctl.json"
printf '{"a": 1, "a": 2}\n' > "$tmp/dup.json"
printf '{"aircraft": "q"}\n' > "$tmp/other.json"
for f in nan utf8 ctl dup other; do
    before=$fail
    check "$tmp/$f.json" 2> /dev/null
    [ "$fail" -eq $((before + 1)) ] && fail=$before && ok || bad "the checker takes $f.json"
done
finish
