#!/bin/sh
# jp-lin --hq --hq-criteria FILE and jp-sweep --hq --hq-criteria FILE on
# synthetic criteria (no boundary ships with the toolkit): one level_NAME
# column per criterion (jp-sweep: level_NAME_<V>mps per speed) whose
# Levels are those of the metrics the same run prints (a boundary placed
# between two points' bandwidths gives Level 1 to one and 2 to the other;
# a boundary exactly at a printed value gives the worse Level, or the
# better with on_boundary = better), a source_NAME column with each
# criterion's source, the metric columns unchanged; pandas reads the CSV
# and Octave its numbers; the file's errors name file and line (exit 2,
# no DIR made).
# Usage: hq_criteria_app.sh JP_LIN JP_SWEEP
lin=$1
sweep=$2
. "$(dirname "$0")/testlib.sh"
col() { awk -F, -v c="$2" -v r="$3" 'NR == 1 { for (k = 1; k <= NF; k++) if ($k == c) i = k; next } NR == r + 1 { print $i }' "$1"; }
lag="--set controller.actuator_time_constant=0.05"

# the metrics without criteria: pitch bandwidth 10.2058 at hover, 10.1951
# at 10 m/s; mid-term damping 0.4818 and 0.4900
"$lin" --closed-loop attitude --hq --speed 0:10:10 $lag --format csv > "$tmp/base.csv" 2> "$tmp/err" \
    && ok || bad "jp-lin --hq: $(cat "$tmp/err")"
b0=$(col "$tmp/base.csv" pitch_bw_radps 1); b1=$(col "$tmp/base.csv" pitch_bw_radps 2)
d0=$(col "$tmp/base.csv" midterm_damping 1); d1=$(col "$tmp/base.csv" midterm_damping 2)
mid=$(awk -v a="$b0" -v b="$b1" 'BEGIN { printf "%.10g", (a + b) / 2 }')
dmid=$(awk -v a="$d0" -v b="$d1" 'BEGIN { printf "%.10g", (a + b) / 2 }')
awk -v a="$b0" -v b="$b1" -v m="$mid" 'BEGIN { exit !(b < m && m < a) }' && ok || bad "boundary $mid not between $b1 and $b0"

# pbw: bandwidth against phase delay, a vertical Level 1/2 line between
# the two points, Level 2/3 at 9 rad/s; damp: thresholds of the mid-term
# damping between the two points (the better Level greater); edge: the
# hover bandwidth itself as a threshold (on the boundary); box: regions
# around the hover point (Level 1) and around both (Level 2)
cat > "$tmp/crit.ini" << EOF
; synthetic criteria for the test: from no standard
[pbw]
source = Synthetic "test" boundary, not from any standard; line 1
response_type = attitude command
task = test only
x = pitch_bw_radps
y = pitch_tau_p_s
better = right
beyond = extend
level12 = $mid,0 $mid,0.1
level23 = 9,0 9,0.1

[damp]
source = synthetic thresholds
x = midterm_damping
better = greater
level12 = $dmid
level23 = 0.3

[edge]
source = synthetic, at the printed hover bandwidth
x = pitch_bw_radps
better = greater
level12 = $b0
level23 = 5

[box]
source = synthetic regions
x = pitch_bw_radps
y = midterm_damping
level1_region = 10.2,0.4 10.3,0.4 10.3,0.485 10.2,0.485
level2_region = 10,0.4 10.3,0.4 10.3,0.6 10,0.6
EOF
sed 's/^level12 = \([0-9.e-]*\)$/level12 = \1\non_boundary = better/' "$tmp/crit.ini" > "$tmp/crit-better.ini"
"$lin" --closed-loop attitude --hq --speed 0:10:10 $lag --hq-criteria "$tmp/crit.ini" --format csv > "$tmp/lin.csv" 2> "$tmp/err" \
    && ok || bad "jp-lin --hq-criteria: $(cat "$tmp/err")"
head -n 1 "$tmp/lin.csv" | grep -q ',oscillatory_modes,level_pbw,level_damp,level_edge,level_box,source_pbw,source_damp,source_edge,source_box$' \
    && ok || bad "jp-lin columns: $(head -n 1 "$tmp/lin.csv")"
# the metric columns as without criteria (the 27 first, before any quoted source)
cut -d, -f1-27 "$tmp/lin.csv" | cmp -s - "$tmp/base.csv" && ok || bad "the metric columns changed"
# the Levels recomputed from the metrics the run printed
awk -F, -v m="$mid" -v dm="$dmid" -v b0="$b0" 'NR == 1 { for (k = 1; k <= NF; k++) c[$k] = k; next }
    { bw = $c["pitch_bw_radps"]; d = $c["midterm_damping"]
      p = bw > m ? 1 : bw > 9 ? 2 : 3; q = d > dm ? 1 : d > 0.3 ? 2 : 3; e = bw > b0 ? 1 : bw > 5 ? 2 : 3
      x = (bw > 10.2 && bw < 10.3 && d > 0.4 && d < 0.485) ? 1 : (bw > 10 && bw < 10.3 && d > 0.4 && d < 0.6) ? 2 : 3
      got[NR] = $c["level_pbw"] " " $c["level_damp"] " " $c["level_edge"] " " $c["level_box"]
      want[NR] = p " " q " " e " " x }
    END { for (r = 2; r <= NR; r++) if (got[r] != want[r]) { print "row " r ": " got[r] " expected " want[r]; bad = 1 } exit bad || NR != 3 }' "$tmp/lin.csv" > "$tmp/why" \
    && ok || bad "Levels against the printed metrics: $(cat "$tmp/why")"
# the values themselves: hover (the higher bandwidth, the lower damping)
# Level 1 by pbw, 2 by damp, 2 on edge's boundary, 1 in the box; 10 m/s
# the other way round, 2 by edge, 2 in the box's Level 2 region
[ "$(col "$tmp/lin.csv" level_pbw 1) $(col "$tmp/lin.csv" level_damp 1) $(col "$tmp/lin.csv" level_edge 1) $(col "$tmp/lin.csv" level_box 1)" = "1 2 2 1" ] \
    && [ "$(col "$tmp/lin.csv" level_pbw 2) $(col "$tmp/lin.csv" level_damp 2) $(col "$tmp/lin.csv" level_edge 2) $(col "$tmp/lin.csv" level_box 2)" = "2 1 2 2" ] \
    && ok || bad "Levels: $(cut -d, -f28-31 "$tmp/lin.csv" | tr '\n' ' ')"
# on_boundary = better: the hover point on edge's boundary is Level 1
"$lin" --closed-loop attitude --hq --speed 0 $lag --hq-criteria "$tmp/crit-better.ini" --format csv > "$tmp/better.csv" 2> "$tmp/err"
[ "$(col "$tmp/better.csv" level_edge 1)" = 1 ] && ok || bad "on_boundary = better: $(cat "$tmp/err" "$tmp/better.csv")"
# the sources, quoted where they hold a comma or a quote
grep -qF ',"Synthetic ""test"" boundary, not from any standard; line 1",synthetic thresholds,"synthetic, at the printed hover bandwidth",synthetic regions' "$tmp/lin.csv" \
    && ok || bad "sources: $(tail -n 1 "$tmp/lin.csv")"
# JSON: the Level a number, the source a string, per criterion
"$lin" --closed-loop attitude --hq --speed 0 $lag --hq-criteria "$tmp/crit.ini" --format json > "$tmp/lin.json" 2> /dev/null
grep -q '"level_pbw": 1,' "$tmp/lin.json" && grep -qF '"source_pbw": "Synthetic \"test\" boundary, not from any standard; line 1"' "$tmp/lin.json" \
    && ok || bad "JSON: $(cat "$tmp/lin.json")"
# the table names the criteria file
"$lin" --closed-loop attitude --hq --speed 0 $lag --hq-criteria "$tmp/crit.ini" > "$tmp/lin.txt" 2> /dev/null
head -n 1 "$tmp/lin.txt" | grep -qF "Levels by the criteria of $tmp/crit.ini, their sources in source_NAME" \
    && ok || bad "table header: $(head -n 1 "$tmp/lin.txt")"
# -o DIR: hq.csv is stdout's table
"$lin" --closed-loop attitude --hq --speed 0:10:10 $lag --hq-criteria "$tmp/crit.ini" --format csv -o "$tmp/out" > /dev/null 2>&1
cmp -s "$tmp/out/hq.csv" "$tmp/lin.csv" && ok || bad "hq.csv differs from stdout"
# the open loop: no attitude bandwidth, no Level from it (NaN); the
# damping threshold still decides
"$lin" --hq --speed 0 --hq-criteria "$tmp/crit.ini" --format csv > "$tmp/open.csv" 2> /dev/null
[ "$(col "$tmp/open.csv" level_pbw 1)" = NaN ] && [ "$(col "$tmp/open.csv" level_damp 1)" = 3 ] \
    && ok || bad "open loop: $(cat "$tmp/open.csv")"

# jp-sweep: per speed, the Levels of its own columns; the sources once,
# before reason
"$sweep" --param controller.attitude_gain_pitch=1.5,3,6 --pitch 0 --modes-at 0,10 --hq attitude $lag \
    --hq-criteria "$tmp/crit.ini" -o "$tmp/sw" --format csv > "$tmp/sweep.csv" 2> "$tmp/err" \
    && ok || bad "jp-sweep --hq-criteria: $(cat "$tmp/err")"
head -n 1 "$tmp/sweep.csv" | grep -q ',heave_tau_0mps_s,midterm_mode_0mps,midterm_wn_0mps_radps,midterm_damping_0mps,oscillatory_modes_0mps,level_pbw_0mps,level_damp_0mps,level_edge_0mps,level_box_0mps,max_real_10mps_1ps,.*,level_box_10mps,source_pbw,source_damp,source_edge,source_box,reason$' \
    && ok || bad "jp-sweep columns: $(head -n 1 "$tmp/sweep.csv")"
awk -F, -v m="$mid" 'NR == 1 { for (k = 1; k <= NF; k++) c[$k] = k; next }
    { for (v = 0; v <= 10; v += 10) { bw = $c["pitch_bw_" v "mps_radps"]
        w = bw > m ? 1 : bw > 9 ? 2 : 3; if ($c["level_pbw_" v "mps"] != w) bad = 1; n++ } }
    END { exit bad || n != 6 }' "$tmp/sweep.csv" && ok || bad "jp-sweep Levels against its bandwidths: $(cat "$tmp/sweep.csv")"
# the gain of 1.5 (9.41 rad/s) is Level 2, the gain of 3 (the hover point above) Level 1
[ "$(col "$tmp/sweep.csv" level_pbw_0mps 1) $(col "$tmp/sweep.csv" level_pbw_0mps 2)" = "2 1" ] \
    && ok || bad "jp-sweep pbw Levels: $(col "$tmp/sweep.csv" level_pbw_0mps 1) $(col "$tmp/sweep.csv" level_pbw_0mps 2)"
cmp -s "$tmp/sw/summary.csv" "$tmp/sweep.csv" && grep -q '"level_pbw_0mps": 2,' "$tmp/sw/summary.json" \
    && grep -q '"source_damp": "synthetic thresholds",' "$tmp/sw/summary.json" && ok || bad "summary files"

# the most columns: two parameters, eight speeds, four criteria (12 + 8 x
# (13 + 4) + 4 + 1)
"$sweep" --param controller.attitude_gain_pitch=3 --param controller.climb_gain=0.1 --pitch 0 \
    --modes-at 0,1,2,3,4,5,6,7 --hq attitude --hq-criteria "$tmp/crit.ini" --format csv > "$tmp/wide.csv" 2> "$tmp/err"
awk -F, 'NR == 1 { n = NF } END { exit !(n == 12 + 8 * 17 + 4 + 1 && NR == 2) }' "$tmp/wide.csv" \
    && ok || bad "eight speeds with criteria: $(head -c 300 "$tmp/wide.csv") $(cat "$tmp/err")"

# pandas reads the CSV: the Levels numbers (NaN where none), the sources text
py=/usr/bin/python3
if "$py" -c 'import pandas' 2> /dev/null; then
    "$py" - "$tmp/lin.csv" "$tmp/sweep.csv" "$tmp/open.csv" > "$tmp/out.txt" 2>&1 << 'PY'
import math, sys
import pandas as pd
lin, sw, op = (pd.read_csv(f) for f in sys.argv[1:4])
fails = []
if list(lin["level_pbw"]) != [1, 2] or lin["level_pbw"].dtype.kind not in "if":
    fails.append("jp-lin level_pbw %s" % list(lin["level_pbw"]))
if lin["source_pbw"][0] != 'Synthetic "test" boundary, not from any standard; line 1':
    fails.append("source %r" % lin["source_pbw"][0])
if list(sw["level_pbw_0mps"]) != [2, 1, 1] or sw["source_edge"][0] != "synthetic, at the printed hover bandwidth":
    fails.append("jp-sweep %s" % list(sw["level_pbw_0mps"]))
if not math.isnan(op["level_pbw"][0]) or op["level_damp"][0] != 3:
    fails.append("open loop %s" % list(op.iloc[0]))
if list(sw["midterm_mode_0mps"]) != ["pitch-roll gyroscopic oscillation"] * 2 + ["pitch oscillation"]:
    fails.append("mid-term modes %s" % list(sw["midterm_mode_0mps"]))
print("\n".join(fails))
sys.exit(1 if fails else 0)
PY
    [ $? -eq 0 ] && ok || bad "pandas: $(cat "$tmp/out.txt")"
else
    bad "pandas is not installed (the quick start installs python3-pandas)"
fi
# Octave's csvread: the Level columns are numbers (text columns read as 0)
if command -v octave > /dev/null 2>&1; then
    i=$(head -n 1 "$tmp/lin.csv" | tr ',' '\n' | grep -n '^level_pbw$' | cut -d: -f1)
    octave --no-gui --quiet --eval "d = csvread('$tmp/lin.csv', 1, 0); exit(!(isequal(d(:, $i)', [1 2])))" > "$tmp/oct" 2>&1 \
        && ok || bad "octave: $(cat "$tmp/oct")"
fi

# errors: file and line, status 2, nothing written
crit_err() { # file content (printf format), expected text
    printf "$1" > "$tmp/bad.ini"
    st=0; "$lin" --closed-loop attitude --hq --speed 0 --hq-criteria "$tmp/bad.ini" -o "$tmp/nodir" > /dev/null 2> "$tmp/err" || st=$?
    [ "$st" -eq 2 ] && grep -qF -- "$2" "$tmp/err" && [ ! -e "$tmp/nodir" ] && ok || bad "criteria '$1': exit $st, '$(cat "$tmp/err")', expected '$2'"
}
crit_err '[c]\nx = pitch_bw_radps\nbetter = greater\nlevel12 = 2\nlevel23 = 1\n' "bad.ini:1: [c] source: missing key"
crit_err '[c]\nsource = s\nx = bandwidth\nbetter = greater\nlevel12 = 2\nlevel23 = 1\n' "bad.ini:3: x = bandwidth: unknown metric"
crit_err '[c]\nsource = s\nx = pitch_bw_radps\ny = pitch_tau_p_s\nbetter = right\nlevel12 = 2,0\nlevel23 = 1,0 1,1\n' "bad.ini:6: level12: 1 point"
crit_err '[c]\nsource = s\nx = pitch_bw_radps\nbetter = greater\nlevel12 = NaN\nlevel23 = 1\n' "bad.ini:5: level12: value 1 \"NaN\": NaN and infinities are not coordinates"
crit_err '[c]\nsource = s\nx = pitch_bw_radps\ny = pitch_tau_p_s\nbetter = right\nlevel12 = 2,0 3,0.2 2,0.1\nlevel23 = 1,0 1,1\n' "bad.ini:6: level12: point 3 (2,0.1) does not follow point 2 (3,0.2)"
crit_err '[c]\nsource = s\nsauce = s\n' "bad.ini:3: [c] sauce: unknown key"
crit_err '[c]\nsource = s\nsource = t\n' "bad.ini:3: [c] source: a duplicate key (the first at line 2)"
crit_err '[c]\nsource = s\nx = midterm_damping\nbetter = greater\nlevel12 = 0.3\nlevel23 = 0.1\n[c]\n' "bad.ini:7: [c]: a duplicate criterion (the first at line 1)"
crit_err '' "bad.ini: no criteria"
crit_err '[c]\nsource = s\000\n' "bad.ini:2: the line contains a NUL byte"
st=0; "$lin" --hq --hq-criteria "$tmp/none.ini" --speed 0 > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -qF "$tmp/none.ini: cannot open the criteria file: No such file or directory" "$tmp/err" && ok || bad "missing file: $(cat "$tmp/err")"
st=0; "$lin" --hq --hq-criteria "$tmp" --speed 0 > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -qF "is a directory" "$tmp/err" && ok || bad "directory: $(cat "$tmp/err")"
st=0; bounded "$lin" --hq --hq-criteria /dev/zero --speed 0 > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -qF "/dev/zero: larger than 1048576 bytes" "$tmp/err" && ok || bad "/dev/zero: exit $st $(cat "$tmp/err")"
st=0; "$lin" --closed-loop attitude --speed 0 --hq-criteria "$tmp/crit.ini" > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -qF -- "--hq-criteria $tmp/crit.ini needs --hq" "$tmp/err" && ok || bad "without --hq: $(cat "$tmp/err")"
st=0; "$sweep" --param controller.attitude_gain_pitch=3 --modes-at 0 --hq-criteria "$tmp/crit.ini" > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -qF -- "needs --hq rate|attitude" "$tmp/err" && ok || bad "jp-sweep without --hq: $(cat "$tmp/err")"
printf '[c]\nsource = s\nx = nope\n' > "$tmp/bad.ini"
st=0; "$sweep" --param controller.attitude_gain_pitch=3 --modes-at 0 --hq attitude --hq-criteria "$tmp/bad.ini" -o "$tmp/nosweep" > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -qF "bad.ini:3: x = nope: unknown metric" "$tmp/err" && [ ! -e "$tmp/nosweep" ] && ok || bad "jp-sweep bad file: $(cat "$tmp/err")"
finish
