#!/bin/sh
# jp-lin as a user meets it: the per-point files of -o DIR (names, units,
# A of the right size, the Octave file), the modal and derivative tables,
# and the errors for reserved or bad options.
# Usage: lin_app.sh JP_LIN
lin=$1
. "$(dirname "$0")/testlib.sh"

"$lin" --speed 0:10:10 --outputs airspeed,nz,theta -o "$tmp/out" > "$tmp/tables.txt" 2> "$tmp/err" && ok \
    || bad "jp-lin failed: $(cat "$tmp/err")"
for f in V0.json V0.m V0_A.csv V0_B.csv V0_C.csv V0_D.csv V10.json modes.csv derivatives.csv modes.json derivatives.json; do
    [ -s "$tmp/out/$f" ] && ok || bad "missing $f"
done
j="$tmp/out/V10.json"
# per-point names: unique for every point and valid Octave identifiers
"$lin" --speed 0:0.01:0.001 -o "$tmp/fine" --print modes > /dev/null 2>&1
[ "$(ls "$tmp/fine" | grep -c '\.m$')" -eq 11 ] && ls "$tmp/fine" | grep '\.m$' | grep -qvE '^[A-Za-z][A-Za-z0-9_]*\.m$' && bad "bad identifiers: $(ls "$tmp/fine")" || ok
[ "$(ls "$tmp/fine" | grep -c '\.m$')" -eq 11 ] && [ -f "$tmp/fine/V0p003.m" ] && ok || bad "11 points, 11 names: $(ls "$tmp/fine" | grep '\.m$' | tr '\n' ' ')"
grep -q '"airspeed_mps": 10' "$j" && grep -q '"pitch_down_deg": ' "$j" && ok || bad "json header"
grep -q '"states": \["u", "v", "w", "p", "q", "r", "phi", "theta", "psi", "xg", "yg", "zg", "Pe"\]' "$j" && ok || bad "json states"
grep -q '"inputs": \["xi", "eta", "zeta", "thr"\]' "$j" && ok || bad "json inputs"
grep -q '"trim": {"status": "converged"' "$j" && ok || bad "json trim"
# mode shapes: the largest part has phase 0, a part at the rounding of
# the largest (the zeros of decoupled blocks at hover) has no phase (null:
# it used to print the angle of the sign of a zero), every other a phase
# in (-180, 180]; hover has such zeros
python3 - "$tmp/out/V0.json" "$j" <<'PY' && ok || bad "mode-shape phases"
import json, sys
nulls = 0
for f in sys.argv[1:]:
    for m in json.load(open(f))["modes"]:
        sh = m["shape"]
        big = max(sh, key=lambda k: sh[k]["magnitude"])
        assert sh[big]["phase_deg"] == 0, (f, m["name"], big, sh[big])
        for k, v in sh.items():
            if v["magnitude"] <= 1e-12 * sh[big]["magnitude"]:
                assert v["phase_deg"] is None, (f, m["name"], k, v)
                nulls += 1
            else:
                assert -180 < v["phase_deg"] <= 180, (f, m["name"], k, v)
assert nulls > 0
PY
# -o DIR whose files' paths would not fit: an error naming it, and no file
# written under a cut name (it wrote "V0_A.c" and the like before)
long="$tmp"
for k in 1 2 3 4 5 6; do long="$long/$(printf '%0225d' 0)"; done
long="$long/$(printf '%030d' 0)"
mkdir -p "$long"
"$lin" --speed 0:4:2 -o "$long/out" > /dev/null 2> "$tmp/long.err"; rc=$?
[ $rc -eq 2 ] && grep -q 'V0_A.csv: the path is too long' "$tmp/long.err" \
    && [ -z "$(ls -A "$long/out" 2>/dev/null)" ] && ok || bad "long -o path: rc $rc, $(ls -A "$long/out" 2>/dev/null | head -3)"
# A.csv: a header and 13 rows of 13 values with units
[ "$(wc -l < "$tmp/out/V10_A.csv")" -eq 14 ] && ok || bad "A.csv rows"
head -n 1 "$tmp/out/V10_A.csv" | grep -q '^row,u \[m/s\],v \[m/s\]' && ok || bad "A.csv header: $(head -n 1 "$tmp/out/V10_A.csv")"
[ "$(sed -n 2p "$tmp/out/V10_A.csv" | awk -F, '{print NF}')" -eq 14 ] && ok || bad "A.csv columns"
grep -q "^A = \[" "$tmp/out/V10.m" && grep -q "^states = {'u \[m/s\]', 'v \[m/s\]'" "$tmp/out/V10.m" && ok || bad ".m file"
# the Pe_dot row of A: -1/tau on the diagonal
sed -n 14p "$tmp/out/V10_A.csv" | awk -F, '$1 == "Pe_dot [W/s]" && ($14 + 4 < 1e-8 && $14 + 4 > -1e-8) { f = 1 } END { exit !f }' \
    && ok || bad "Pe row: $(sed -n 14p "$tmp/out/V10_A.csv")"
# tables: modes with names, derivatives with units
grep -q "engine lag" "$tmp/tables.txt" && grep -q "heave subsidence" "$tmp/tables.txt" && ok || bad "mode names"
grep -q "^Xu  *1/s" "$tmp/tables.txt" && grep -q "^M_eta  *1/s^2" "$tmp/tables.txt" && ok || bad "derivative rows"
# derivatives as Padfield names them: in a turn the roll vane's Z_xi appears,
# the kinematic U0 is not in Zq, and no throttle derivative is listed
"$lin" --speed 10 --turn-rate 10 --print derivatives --format csv > "$tmp/turn.csv" 2>&1
grep -q '^Z_xi,' "$tmp/turn.csv" && ! grep -q '_thr,' "$tmp/turn.csv" && ok || bad "turn derivatives: $(cut -d, -f1 "$tmp/turn.csv" | tr '\n' ' ')"
zq=$("$lin" --speed 20 --print derivatives --format csv | awk -F, '$1 == "Zq" { print $3 }')
awk -v v="$zq" 'BEGIN { exit !(v < 1e-6 && v > -1e-6) }' && ok || bad "Zq at 20 m/s is $zq: the kinematic U0 is not a derivative"
# a derivative within its error bound is 0: at 14 m/s Xq, A's u_dot/q
# less the kinematic -w0, comes out of the differences as about 1e-11
# against a bound of 1e-9, and the table gives 0; Xu, far beyond its bound,
# is A's entry itself
"$lin" --speed 14 -o "$tmp/x14" --print derivatives --format csv > "$tmp/d14.csv" 2> /dev/null
xq=$(awk -F, '$1 == "Xq" { print $3 }' "$tmp/d14.csv"); xu=$(awk -F, '$1 == "Xu" { print $3 }' "$tmp/d14.csv")
python3 - "$tmp/x14/V14.json" "$xq" "$xu" <<'PY' && ok || bad "Xq within its bound at 14 m/s: table $xq, Xu $xu"
import json, sys
d = json.load(open(sys.argv[1])); S = d["states"]; A = d["A"]; E = d["errA"]
u, q, w = S.index("u"), S.index("q"), S.index("w")
raw = A[u][q] + d["trim"]["x"][w]          # u_dot/q = Xq - w0
assert raw != 0.0 and abs(raw) <= E[u][q], (raw, E[u][q])
# doc/outputs.md's figures: 1.4e-11 against a bound of 1.3e-9
assert abs(raw - 1.4e-11) <= 0.05e-11 and abs(E[u][q] - 1.3e-9) <= 0.05e-9, (raw, E[u][q])
assert float(sys.argv[2]) == 0.0, sys.argv[2]
assert float(sys.argv[3]) == A[u][u] and abs(A[u][u]) > E[u][u], (sys.argv[3], A[u][u])
PY
# csv on stdout: the modes table
"$lin" --speed 5 --print modes --format csv | head -n 1 | grep -q '^airspeed_mps,pitch_down_deg,mode,kind,track,re_1ps,im_radps,damping,wn_radps,wd_radps,period_s,tau_s,t_half_s,t_double_s,err_1ps,dominant$' \
    && ok || bad "modes csv header"
# the local-velocity option adds roll damping: Lp < 0
lp=$("$lin" --speed 10 --duct-local-velocity --print derivatives --format csv | awk -F, '$1 == "Lp" { print $3 }')
awk -v v="$lp" 'BEGIN { exit !(v < -0.01) }' && ok || bad "Lp with --duct-local-velocity: $lp"
lp0=$("$lin" --speed 10 --print derivatives --format csv | awk -F, '$1 == "Lp" { print $3 }')
awk -v v="$lp0" 'BEGIN { exit !(v == 0) }' && ok || bad "Lp without: $lp0"
# the names at 10 m/s do not depend on the other points asked
"$lin" --speed 10 --print modes --format csv | awk -F, '$1 == 10 { print $3 }' > "$tmp/n1"
"$lin" --speed 0:28:2 --print modes --format csv | awk -F, '$1 == 10 { print $3 }' > "$tmp/n2"
[ -s "$tmp/n1" ] && cmp -s "$tmp/n1" "$tmp/n2" && ok || bad "names at 10 m/s differ: $(cat "$tmp/n1") / $(cat "$tmp/n2")"
# an aircraft name with quotes, backslashes and a tab still makes valid JSON
tab=$(printf '\t')
"$lin" --speed 10 --set "aircraft.name=say \"hi\" \\ now${tab}x" -o "$tmp/q" --print modes > /dev/null 2>&1
python3 -c 'import json, sys; d = json.load(open(sys.argv[1])); assert d["aircraft"] == "say \"hi\" \\ now\tx", d["aircraft"]' "$tmp/q/V10.json" \
    && grep -q 'now\\u0009x' "$tmp/q/V10.json" && ok || bad "JSON with a quoted aircraft name"
for f in "$tmp"/q/*.json; do python3 -c 'import json, sys; json.load(open(sys.argv[1]))' "$f" || bad "invalid JSON $f"; done
# a reduced model that is not valid says so
"$lin" --speed 12 --model long --print modes > /dev/null 2> "$tmp/err" && grep -q "warning: speed 12: the longitudinal model has a root 1.7" "$tmp/err" \
    && ok || bad "--model long at 12 m/s: no warning: $(cat "$tmp/err")"
# the header states the coupling as a root shift in 1/s, different per point
"$lin" --speed 0:8:8 --print modes | grep '^==' > "$tmp/hdr"
[ "$(grep -c 'coupling moves a root by up to [0-9.]* 1/s' "$tmp/hdr")" -eq 2 ] && [ "$(sed 's/.*up to \([0-9.]*\).*/\1/' "$tmp/hdr" | sort -u | wc -l)" -eq 2 ] \
    && ok || bad "coupling header: $(cat "$tmp/hdr")"
# the quad's and the tandem's hover roots differ by rounding only (4e-15
# and 1e-15 1/s) with and without the coupling blocks: no shift is claimed
# for them (README)
for ac in quad tandem; do
    "$lin" --aircraft $ac --speed 0 --climb 0 --print modes 2> /dev/null | grep '^==' > "$tmp/hdr"
    grep -q "(longitudinal-lateral coupling moves no root beyond the roots' error bounds)$" "$tmp/hdr" \
        && ok || bad "$ac coupling header: $(cat "$tmp/hdr")"
done
# --stencil 2 is what the JSON says and gives another A
"$lin" --speed 10 --stencil 2 -o "$tmp/s2" --print modes > /dev/null 2>&1 && "$lin" --speed 10 -o "$tmp/s4" --print modes > /dev/null 2>&1 && ok || bad "stencil runs"
grep -q '"stencil": 2' "$tmp/s2/V10.json" && grep -q '"stencil": 4' "$tmp/s4/V10.json" && ok || bad "stencil in JSON"
cmp -s "$tmp/s2/V10_A.csv" "$tmp/s4/V10_A.csv" && bad "--stencil 2 gives the same A as 4" || ok
# a pitch of 90 deg is no trim, and jp-lin says why
st=0; "$lin" --pitch 90 > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 1 ] && grep -q "no linearisation: invalid: f cannot be evaluated" "$tmp/err" && ! grep -q "converged" "$tmp/err" \
    && ok || bad "--pitch 90: $st $(cat "$tmp/err")"
# --track-step: 0 or a step of bounded points (1e-300 made 1e300 of them,
# an int overflow in the envelope)
st=0; "$lin" --speed 0:10:10 --track-step 1e-300 > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -q -- "--track-step 1e-300: expected 0 or a step from 1e-4 to 1000" "$tmp/err" && ok || bad "--track-step 1e-300: $st $(cat "$tmp/err")"
# reserved and bad options
# the attitude controller stabilises the envelope: every closed-loop root in the left half plane
"$lin" --closed-loop attitude --speed 0:28:4 --print modes --format csv > "$tmp/cl.csv" 2> "$tmp/err" && ok || bad "--closed-loop attitude: $(cat "$tmp/err")"
[ "$(awk -F, 'NR > 1' "$tmp/cl.csv" | wc -l)" -ge 40 ] && ok || bad "closed-loop modes missing"
awk -F, 'NR > 1 && $6 >= 0 { bad = 1 } END { exit bad }' "$tmp/cl.csv" && ok || bad "unstable closed-loop root: $(awk -F, 'NR > 1 && $6 >= 0' "$tmp/cl.csv")"
st=0; "$lin" --closed-loop sideways 2> "$tmp/err" > /dev/null || st=$?
[ "$st" -eq 2 ] && grep -q "expected rate or attitude" "$tmp/err" && ok || bad "--closed-loop sideways: $(cat "$tmp/err")"
# --hq: the metrics table to stdout and hq.csv / hq.json in -o DIR; the
# attitude loop's pitch bandwidth at hover as test_hq computes it (13.93)
"$lin" --closed-loop attitude --hq --speed 0 --format csv -o "$tmp/hq" > "$tmp/hq.csv" 2> "$tmp/err" \
    && [ -s "$tmp/hq/hq.csv" ] && [ -s "$tmp/hq/hq.json" ] && cmp -s "$tmp/hq.csv" "$tmp/hq/hq.csv" \
    && awk -F, 'NR == 2 && $3 == "attitude" && $5 > 13.9 && $5 < 13.96 { f = 1 } END { exit !f }' "$tmp/hq.csv" \
    && ok || bad "--hq: $(cat "$tmp/err" "$tmp/hq.csv")"
# the Bode data of the point: the pitch phase is -135 deg at the pitch
# phase bandwidth of hq.csv (interpolated between the grid's frequencies)
head -n 1 "$tmp/hq/V0_bode.csv" | grep -qx 'frequency_radps,pitch_mag_dB,pitch_phase_deg,roll_mag_dB,roll_phase_deg,yaw_mag_dB,yaw_phase_deg,climb_rate_mag_dB,climb_rate_phase_deg' \
    && ok || bad "bode columns: $(head -n 1 "$tmp/hq/V0_bode.csv")"
wbw=$(awk -F, 'NR == 2 { print $6 }' "$tmp/hq.csv")
awk -F, -v wb="$wbw" 'NR > 1 { if (pw != "" && pw < wb && $1 >= wb) { a = (log(wb) - log(pw)) / (log($1) - log(pw)); ph = pp + a * ($3 - pp) } pw = $1; pp = $3 }
    END { d = ph + 135; exit !(d < 1e-9 && d > -1e-9) }' "$tmp/hq/V0_bode.csv" && ok || bad "pitch phase at the bandwidth $wbw"
if command -v gnuplot > /dev/null; then
    [ "$(head -c 4 "$tmp/hq/V0_bode.png" | od -An -c | tr -d ' ')" = "211PNG" ] && [ -s "$tmp/hq/V0_bode.svg" ] && ok || bad "no Bode plot"
fi
# --hq alone: the open loop (controller none): no attitude bandwidth, the
# heave fit of the climb rate's throttle response (test_hq checks it
# against the two-pole closed form: T 7.304 s at hover), no Bode files
"$lin" --hq --speed 0 --format csv -o "$tmp/hqo" > "$tmp/hqo.csv" 2> "$tmp/err" \
    && awk -F, 'NR == 2 && $3 == "none" && $5 == "NaN" && $10 == "NaN" && $21 > 7.2 && $21 < 7.4 { f = 1 } END { exit !f }' "$tmp/hqo.csv" \
    && [ -s "$tmp/hqo/hq.csv" ] && [ ! -e "$tmp/hqo/V0_bode.csv" ] \
    && ok || bad "--hq, open loop: $(cat "$tmp/err" "$tmp/hqo.csv")"
# mid-term: the least damped oscillatory mode of the modal table, open and
# closed loop (columns by name: the modal table's damping and wn)
for cl in "" "--closed-loop attitude"; do
    # shellcheck disable=SC2086
    "$lin" $cl --speed 0:10:5 --format csv --print modes > "$tmp/mt_modes.csv" 2> /dev/null
    # shellcheck disable=SC2086
    "$lin" $cl --hq --speed 0:10:5 --format csv > "$tmp/mt_hq.csv" 2> /dev/null
    awk -F, 'FNR == 1 { for (i = 1; i <= NF; i++) c[FILENAME, $i] = i; next }
        FILENAME == ARGV[1] { if ($c[FILENAME, "kind"] == "oscillation") {
                V = $1; z = $c[FILENAME, "damping"]
                if (!(V in best) || z < best[V]) { best[V] = z; wn[V] = $c[FILENAME, "wn_radps"]; name[V] = $c[FILENAME, "mode"] } }
            next }
        { V = $1; n++
          if (!(V in best) || $c[FILENAME, "midterm_damping"] != best[V] || $c[FILENAME, "midterm_wn_radps"] != wn[V] \
              || $c[FILENAME, "midterm_mode"] != name[V]) bad++ }
        END { exit !(n == 3 && bad == 0) }' "$tmp/mt_modes.csv" "$tmp/mt_hq.csv" \
        && ok || bad "midterm ${cl:-open loop}: $(cat "$tmp/mt_hq.csv")"
done
st=0; "$lin" --hq --closed-loop rate --print modes 2> "$tmp/err" > /dev/null || st=$?
[ "$st" -eq 2 ] && grep -q "cannot go with --print" "$tmp/err" && ok || bad "--hq --print: $st $(cat "$tmp/err")"
st=0; "$lin" --outputs bogus 2> "$tmp/err" > /dev/null || st=$?
[ "$st" -eq 2 ] && grep -q "unknown output 'bogus'" "$tmp/err" && ok || bad "--outputs bogus"
# a trim outside the model's validity (axial descent in the vortex-ring
# range, jp-trim's warning column) is said: one stderr line for the run,
# naming the first point, and in the table under each point's header; a
# level curve says nothing of it (it said nothing at all before)
"$lin" --climb -2 --speed 0:2:2 > "$tmp/desc.txt" 2> "$tmp/desc.err"
grep -q "^jp-lin: warning: 2 of 2 points are trims outside the model's validity; the first, speed 0: rh duct V1/v_h = .*vortex-ring range -2 <= V1/v_h < 0" "$tmp/desc.err" \
    && [ "$(grep -c '^   warning: rh duct V1/v_h = .*vortex-ring range' "$tmp/desc.txt")" -eq 2 ] \
    && ok || bad "jp-lin in descent: $(cat "$tmp/desc.err"); $(grep -c warning "$tmp/desc.txt") table lines"
"$lin" --climb -2 --speed 0 --format csv -o "$tmp/descdir" > /dev/null 2> "$tmp/desc.err"
grep -q "^jp-lin: warning: 1 of 1 points are trims outside the model's validity (each one's V\*.json says so in trim.warning); the first, speed 0: " "$tmp/desc.err" \
    && grep -q '"warning": "rh duct V1/v_h' "$tmp/descdir/V0.json" && ok || bad "jp-lin -o in descent: $(cat "$tmp/desc.err")"
"$lin" --speed 0:10:5 > "$tmp/level.txt" 2> "$tmp/level.err"
! grep -q "warning" "$tmp/level.err" && ! grep -q "warning" "$tmp/level.txt" && ok || bad "jp-lin level: $(cat "$tmp/level.err")"
# an aircraft name with control bytes (a CR, an ESC), quotes, a backslash,
# DEL and bytes that are no UTF-8 (the loader takes any text for it; the
# layout's duct, engine, vane and control names are identifiers): every
# JSON file of -o DIR parses (the name's control bytes escaped, each bad
# byte U+FFFD), and V0.m holds no control byte, valid UTF-8 (its CR ended
# the comment and started code before: octave.sh runs it)
wname=$(printf 'a\001\033[31m q\047\042 \\ \377\376 \303\251 \177\rdisp(\047INJECTED\047);%%')
"$lin" --set "aircraft.name=$wname" --speed 0 -o "$tmp/wname" > /dev/null 2> "$tmp/err" || bad "jp-lin weird name: $(cat "$tmp/err")"
/usr/bin/python3 - "$tmp/wname" <<'PY' && ok || bad "weird name in the JSON and .m files"
import json, os, sys
d = sys.argv[1]
want = "a\x01\x1b[31m q'\" \\ \ufffd\ufffd \u00e9 \x7f\rdisp('INJECTED');%"
for f in sorted(os.listdir(d)):
    if f.endswith(".json"):
        with open(os.path.join(d, f), "rb") as fp:
            v = json.loads(fp.read().decode("utf-8"))  # strict: valid UTF-8 and JSON
        if f == "V0.json" and v["aircraft"] != want:
            sys.exit("V0.json aircraft: %r" % v["aircraft"])
m = open(os.path.join(d, "V0.m"), "rb").read()
text = m.decode("utf-8")  # valid UTF-8
bad = [c for c in text if (ord(c) < 0x20 and c != "\n") or ord(c) == 0x7f]
if bad:
    sys.exit("V0.m control characters: %r" % bad)
if not text.split("\n")[0].startswith("% jp-lin: a\ufffd\ufffd[31m q'\" \\ \ufffd\ufffd \u00e9 \ufffd\ufffddisp("):
    sys.exit("V0.m first line: %r" % text.split("\n")[0])
PY
# a point's grid value as given in its files: V24.json's airspeed is 24
# (the trim's |V0b| was 23.999999999999996), pitch0p1.json's pitch-down
# 0.1 (17 digits gave 0.10000000000000001); the trim's own where the
# point is not one (a --climb trim's airspeed, a --speed trim's attitude),
# at 17 digits (its last two are f's rounding: 27.9611201265860 to 1e-13)
"$lin" --speed 0:28:4 -o "$tmp/grid" > /dev/null 2>&1
"$lin" --pitch 0:0.3:0.1 -o "$tmp/gridp" > /dev/null 2>&1
grep -qx '  "airspeed_mps": 24,' "$tmp/grid/V24.json" && grep -qx '  "pitch_down_deg": 0.1,' "$tmp/gridp/pitch0p1.json" \
    && grep -q '^% jp-lin: p11 linearised at airspeed 24 m/s, pitch-down 27.9611 deg$' "$tmp/grid/V24.m" \
    && grep -Eqx '  "pitch_down_deg": 27\.9611201265860[0-9]{2},' "$tmp/grid/V24.json" \
    && ok || bad "grid values in the point files: $(grep -h '_mps\|_deg' "$tmp/grid/V24.json" "$tmp/gridp/pitch0p1.json" | head -4)"
# a DIR used again: the files of the earlier run's list (jp-lin-files.txt)
# that this run does not write are removed (other points, an earlier
# --hq's), never a file jp-lin did not make (one the list does not name,
# one it names outside DIR or that is no regular file); the old build left
# V0* and V4* beside the new points
rm -rf "$tmp/again" "$tmp/outside" && mkdir "$tmp/outside"
"$lin" --speed 0:4:2 -o "$tmp/again" > /dev/null 2>&1
printf 'mine\n' > "$tmp/again/notes.txt"; printf 'mine\n' > "$tmp/again/V9.json"; printf 'mine\n' > "$tmp/outside/x"
mkdir "$tmp/again/V5.json"; ln -s ../outside/x "$tmp/again/V6.json"
printf '../outside/x\nV5.json\nV6.json\n\n.\n' >> "$tmp/again/jp-lin-files.txt"
"$lin" --speed 1:3:2 --closed-loop attitude --hq -o "$tmp/again" > /dev/null 2>&1
l1=$(ls "$tmp/again" | tr '\n' ' ')
"$lin" --speed 1 -o "$tmp/again" > /dev/null 2>&1
l2=$(ls "$tmp/again" | tr '\n' ' ')
[ "$l1" = "V1.json V1.m V1_A.csv V1_B.csv V1_bode.csv V1_bode.json V1_bode.png V1_bode.svg V3.json V3.m V3_A.csv V3_B.csv V3_bode.csv V3_bode.json V3_bode.png V3_bode.svg V5.json V6.json V9.json derivatives.csv derivatives.json hq.csv hq.json jp-lin-files.txt modes.csv modes.json notes.txt " ] \
    && [ "$l2" = "V1.json V1.m V1_A.csv V1_B.csv V5.json V6.json V9.json derivatives.csv derivatives.json jp-lin-files.txt modes.csv modes.json notes.txt " ] \
    && [ -f "$tmp/outside/x" ] && [ -L "$tmp/again/V6.json" ] && [ -d "$tmp/again/V5.json" ] \
    && [ "$(grep -v '^#' "$tmp/again/jp-lin-files.txt" | tr '\n' ' ')" = "V1.json V1.m V1_A.csv V1_B.csv derivatives.csv derivatives.json modes.csv modes.json " ] \
    && ok || bad "DIR used again: after --hq $l1; after one point $l2"
finish
