#!/bin/sh
# jp-fit as a user meets it: trims of a "true" aircraft (tests/data:
# p11 with duct.position.z 0.30, vane.pitch.area 0.07, cp_height_max 0.8,
# written by jp-trim) give back those values from p11's; the fitted file
# loads and carries them; bad data is one line and status 2.
# Flights of the same truth (jp-sim histories, every state recorded): output
# error recovers it, with the commands held between samples where they step;
# equation error comes near it in a fraction of the time and starts output
# error.
# Usage: fit_app.sh JP_FIT JP_TRIM DATA_CSV JP_SIM
fit=$1
trim=$2
data=$3
sim=$4
srcdir=$(cd "$(dirname "$0")/.." && pwd)
. "$(dirname "$0")/testlib.sh"
"$fit" --free duct.position.z --free vane.pitch.area --free duct.cp_height_max --trim-data "$data" \
    --sigma eta_deg=0.5 --sigma airspeed_mps=0.3 --sigma throttle=0.005 --format csv -o "$tmp/fitted.ini" > "$tmp/est.csv" 2> "$tmp/err" \
    && ok || bad "jp-fit: $(cat "$tmp/err")"
awk -F, 'NR > 1 { t[$1] = $4 } END {
    ok = (t["duct.position.z"] - 0.30) ^ 2 < 1e-12 && (t["vane.pitch.area"] - 0.07) ^ 2 < 1e-12 && (t["duct.cp_height_max"] - 0.8) ^ 2 < 1e-10
    exit !ok }' "$tmp/est.csv" && ok || bad "estimates: $(cat "$tmp/est.csv")"
head -n 1 "$tmp/est.csv" | grep -qx 'parameter,unit,start,estimate,std_error,status' && ok || bad "columns: $(head -n 1 "$tmp/est.csv")"
# the fitted file carries each estimate as the fit gave it (the digits that
# read back exactly), under its comment
area=$(awk -F, '$1 == "vane.pitch.area" { print $4 }' "$tmp/est.csv")
grep -A1 '^; fitted by jp-fit: vane.pitch.area = 0.07 +- .*(1 sigma, identified)' "$tmp/fitted.ini" | grep -q "^area = $area ; m^2" \
    && ok || bad "fitted file: $(grep -A1 fitted "$tmp/fitted.ini") (estimate $area)"
# and reproduces the data: the estimates are the truth to 1e-15, the trims
# stop at residuals of 1e-9 (testlib's csv_near)
"$trim" --aircraft "$tmp/fitted.ini" --format csv > "$tmp/refit.csv" 2> /dev/null && csv_near "$tmp/refit.csv" "$data" 1e-9 \
    && ok || bad "the fitted aircraft does not reproduce the data"
# the same trims given at their airspeeds: the model trims at each airspeed
# and the pitch attitude is measured; the truth comes back as well
"$fit" --free duct.position.z --free vane.pitch.area --free duct.cp_height_max --trim-data "$data" \
    --operating-point airspeed_mps --format csv > "$tmp/est2.csv" 2> "$tmp/err" && awk -F, 'NR > 1 { t[$1] = $4 } END {
    ok = (t["duct.position.z"] - 0.30) ^ 2 < 1e-12 && (t["vane.pitch.area"] - 0.07) ^ 2 < 1e-12 && (t["duct.cp_height_max"] - 0.8) ^ 2 < 1e-10
    exit !ok }' "$tmp/est2.csv" && ok || bad "by airspeed: $(cat "$tmp/est2.csv" "$tmp/err")"
"$fit" --free vane.pitch.area --trim-data "$data" --operating-point airspeed_mps > "$tmp/t2" 2> /dev/null \
    && grep -q '^trim:pitch_down_deg' "$tmp/t2" && ! grep -q '^trim:airspeed_mps' "$tmp/t2" \
    && ok || bad "by airspeed, the residual columns: $(cat "$tmp/t2")"
# --plot: measured, start and fitted per column, the residual fitted - measured
"$fit" --free duct.position.z --trim-data "$data" --plot "$tmp/p" > /dev/null 2> "$tmp/err" \
    && head -n 1 "$tmp/p-trims.csv" | grep -q '^pitch_down_deg,measured_eta_deg,start_eta_deg,fitted_eta_deg,residual_eta_deg,measured_airspeed_mps,' \
    && "$trim" --format csv > "$tmp/p11.csv" \
    && awk -F, 'FNR == NR { if (FNR > 1) e[FNR] = $3; next }
        FNR > 1 { n++; if (($4 - $2 - $5) ^ 2 > 1e-20 || ($3 - e[FNR]) ^ 2 > 1e-18) bad = 1 } END { exit bad || n != 31 }' "$tmp/p11.csv" "$tmp/p-trims.csv" \
    && ok || bad "--plot data: $(cat "$tmp/err"; head -n 3 "$tmp/p-trims.csv")"
if command -v gnuplot > /dev/null; then
    [ "$(head -c 4 "$tmp/p-trims.png" | od -An -c | tr -d ' ')" = "211PNG" ] && grep -q '<svg' "$tmp/p-trims.svg" \
        && ok || bad "--plot figures: $(ls "$tmp")"
    # the figure is the style apps/plots/fit-trims.gp's; a copy in
    # $JETPACK_PLOT_PATH restyles it (here: a title of its own in the SVG)
    mkdir "$tmp/style"
    sed 's/title fig_title/title "restyled ".fig_title/' "$srcdir/apps/plots/fit-trims.gp" > "$tmp/style/fit-trims.gp"
    JETPACK_PLOT_PATH=$tmp/style "$fit" --free duct.position.z --trim-data "$data" --plot "$tmp/r" > /dev/null 2> "$tmp/err" \
        && grep -q '>restyled Fit of p11 to measured trims' "$tmp/r-trims.svg" && ! grep -q 'restyled' "$tmp/p-trims.svg" \
        && ok || bad "--plot restyled by JETPACK_PLOT_PATH: $(cat "$tmp/err")"
fi
# flights of the truth at 100 Hz: a 10 s pitch step and the Figure-13 flight
true_set="--set duct.position.z=0.30 --set vane.pitch.area=0.07 --set duct.cp_height_max=0.8"
free3="--free duct.position.z --free vane.pitch.area --free duct.cp_height_max"
"$sim" $true_set --step pitch:-10:1 --duration 10 --output-step 0.01 -o "$tmp/step.csv" > /dev/null
"$sim" $true_set --command "$srcdir/studies/fig13/command.csv" --duration 60 --output-step 0.01 -o "$tmp/f13.csv" > /dev/null
near() { # CSV of estimates, relative tolerance
    awk -F, -v tol="$2" 'NR > 1 { t = ($1 == "duct.position.z") ? 0.30 : (($1 == "vane.pitch.area") ? 0.07 : 0.8)
        d = ($4 - t) / t; if (d < 0) d = -d; if (d > tol) bad = 1; n++ } END { exit bad || n != 3 }' "$1"
}
# a step at a sample time: held, the truth; linear, the edge moves and the
# estimates are biased (what --help says)
"$fit" $free3 --controller attitude --flight-data "$tmp/step.csv" --commands hold --format csv > "$tmp/e.csv" 2> "$tmp/err" \
    && near "$tmp/e.csv" 1e-5 && ok || bad "step, --commands hold: $(cat "$tmp/e.csv" "$tmp/err")"
# (the bias: beyond 10 of the standard errors, which take the residuals
# for noise and so do not cover it)
"$fit" $free3 --controller attitude --flight-data "$tmp/step.csv" --format csv > "$tmp/e.csv" 2> "$tmp/err" \
    && awk -F, 'NR > 1 { t = ($1 == "duct.position.z") ? 0.30 : (($1 == "vane.pitch.area") ? 0.07 : 0.8)
        d = $4 - t; if (d < 0) d = -d; if (d > 10 * $5) far = 1 } END { exit !far }' "$tmp/e.csv" \
    && ok || bad "step, linear: expected a bias beyond 10 standard errors: $(cat "$tmp/e.csv" "$tmp/err")"
# equation error on the smooth flight: within 0.5 %, with its caveat; then
# output error from it: the truth
"$fit" $free3 --flight-data "$tmp/f13.csv" --method equation-error --format csv > "$tmp/e.csv" 2> "$tmp/err" \
    && near "$tmp/e.csv" 0.005 && grep -q "note: equation error's standard errors take the residuals for white noise" "$tmp/err" \
    && ok || bad "equation error: $(cat "$tmp/e.csv" "$tmp/err")"
"$fit" $free3 --flight-data "$tmp/f13.csv" --method equation-error > "$tmp/t" 2> /dev/null \
    && grep -q '^ee:u_dot_mps2 ' "$tmp/t" && grep -q '^ee:q_dot_radps2 ' "$tmp/t" && ! grep -q '^ee:v_dot' "$tmp/t" \
    && grep -q '(equation error)' "$tmp/t" && ok || bad "equation error's table: $(cat "$tmp/t")"
"$fit" $free3 --controller attitude --flight-data "$tmp/f13.csv" --method equation-error+output-error --format csv > "$tmp/e.csv" 2> "$tmp/err" \
    && near "$tmp/e.csv" 1e-5 && grep -q "equation-error start (.* iterations): duct.position.z 0.29" "$tmp/err" \
    && ok || bad "equation error then output error: $(cat "$tmp/e.csv" "$tmp/err")"
"$fit" --free vane.pitch.area --flight-data "$tmp/f13.csv" --method equation-error --columns ee:q_dot_radps2 > "$tmp/t" 2> /dev/null \
    && [ "$(grep -c '^ee:' "$tmp/t")" -eq 1 ] && ok || bad "--columns ee:q_dot_radps2: $(cat "$tmp/t")"
# open loop (the default): the recorded controls replayed from the recorded
# initial state; the first 10 s of the Figure-13 flight give the truth to
# 1e-3; over 30 s the unstable aircraft diverges, and the error says so
head -n 1001 "$tmp/f13.csv" > "$tmp/f10.csv"
head -n 3001 "$tmp/f13.csv" > "$tmp/f30.csv"
"$fit" $free3 --flight-data "$tmp/f10.csv" --format csv > "$tmp/e.csv" 2> "$tmp/err" \
    && near "$tmp/e.csv" 1e-3 && ok || bad "open loop, 10 s: $(cat "$tmp/e.csv" "$tmp/err")"
"$fit" $free3 --flight-data "$tmp/f10.csv" > "$tmp/t" 2> /dev/null && ! grep -q '^flight:eta_deg' "$tmp/t" \
    && grep -q '^flight:theta_deg' "$tmp/t" && ok || bad "open loop: eta is an input: $(cat "$tmp/t")"
st=0; "$fit" $free3 --flight-data "$tmp/f30.csv" > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -ne 0 ] && grep -q "diverged.*open loop an unstable aircraft diverges" "$tmp/err" \
    && ok || bad "open loop, 30 s: $st $(cat "$tmp/err")"
st=0; "$fit" $free3 --flight-data "$tmp/f10.csv" --columns flight:eta_deg > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -q "eta_deg is a recorded control, the input of the open-loop replay" "$tmp/err" \
    && ok || bad "open loop, eta as an output: $st $(cat "$tmp/err")"
# a history without the engine power cannot be fitted by equation error
cut -d, -f1-13,15- "$tmp/step.csv" > "$tmp/nope.csv"
st=0; "$fit" --free vane.pitch.area --flight-data "$tmp/nope.csv" --method equation-error > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && [ "$(wc -l < "$tmp/err")" -eq 1 ] && grep -q "nope.csv:1: no Pe_W column: equation error and the open-loop replay need every state and control as jp-sim.s history has them (u_mps ... zg_m, Pe_W, xi_deg, eta_deg, zeta_deg, throttle)" "$tmp/err" \
    && ok || bad "no Pe_W: $st $(cat "$tmp/err")"
# JSON: the estimates, correlations, residuals and the fit in one object
"$fit" --free duct.position.z --free vane.pitch.area --trim-data "$data" --format json > "$tmp/fit.json" 2> /dev/null
python3 -c 'import json, sys; d = json.load(open(sys.argv[1])); assert len(d["estimates"]) == 2 and len(d["correlation"]) == 2 and d["correlation"][0][0] == 1 and len(d["residuals"]) == 3 and d["dof"] == 91, d' "$tmp/fit.json" \
    && ok || bad "JSON: $(cat "$tmp/fit.json")"
# an unidentifiable pair is said
"$fit" --free vane.pitch.area --free vane.pitch.factor --trim-data "$data" > /dev/null 2> "$tmp/err" \
    && grep -q "warning: the data cannot identify the combination" "$tmp/err" && ok || bad "area and factor: $(cat "$tmp/err")"
# bad data: one line, status 2
bad_data() { # expected text, CSV content, extra options
    want=$1
    printf "%b" "$2" > "$tmp/d.csv"
    st=0; "$fit" --free vane.pitch.area --trim-data "$tmp/d.csv" $3 > /dev/null 2> "$tmp/err" || st=$?
    [ "$st" -eq 2 ] && [ "$(wc -l < "$tmp/err")" -eq 1 ] && grep -qF -- "$want" "$tmp/err" && ok || bad "expected '$want': exit $st, $(cat "$tmp/err")"
}
bad_data "no pitch_down_deg column" "eta_deg\n1\n2\n"
bad_data "no airspeed_mps column (the operating point of each row, --operating-point)" "pitch_down_deg,eta_deg\n0,0\n10,5\n" "--operating-point airspeed_mps"
bad_data "--operating-point theta: expected pitch_down_deg or airspeed_mps" "pitch_down_deg,eta_deg\n0,0\n10,5\n" "--operating-point theta"
bad_data "--method ee: expected output-error, equation-error or equation-error+output-error" "pitch_down_deg,eta_deg\n0,0\n10,5\n" "--method ee"
bad_data "--method equation-error needs --flight-data FILE" "pitch_down_deg,eta_deg\n0,0\n10,5\n" "--method equation-error"
bad_data "--controller auto: expected none, rate or attitude" "pitch_down_deg,eta_deg\n0,0\n10,5\n" "--controller auto"
bad_data "--commands step: expected linear or hold" "pitch_down_deg,eta_deg\n0,0\n10,5\n" "--commands step"
bad_data "no measured column" "pitch_down_deg,status\n0,ok\n"
bad_data "eta_deg is 'NaN': expected a number" "pitch_down_deg,eta_deg\n0,0\n10,NaN\n"
bad_data "column 'eta_rad': expected eta_deg" "pitch_down_deg,eta_rad\n0,0\n"
bad_data "1 measurements for 1 free parameters: expected more data than parameters" "pitch_down_deg,eta_deg\n0,0\n"
bad_data "unknown parameter" "pitch_down_deg,eta_deg\n0,0\n10,5\n" "--free vane.pitch.nonsense"
bad_data "expected COL=VALUE" "pitch_down_deg,eta_deg\n0,0\n10,5\n" "--sigma eta=1"
# --- what the fit is worth (issue 28: each of these was false before) ---
tsig="--sigma eta_deg=0.5 --sigma airspeed_mps=0.3 --sigma throttle=0.005"
py=/usr/bin/python3
# a parameter the trims cannot see: not identifiable, an infinite standard
# error, said on stderr; never 0
for unseen in gear.stiffness engine.time_constant gyro.inertia mass.ixx controller.rate_gain_pitch; do
    "$fit" --free duct.position.z --free $unseen --trim-data "$data" --format csv > "$tmp/u.csv" 2> "$tmp/err" \
        && awk -F, -v p=$unseen '$1 == p && $5 == "Inf" && $6 == "not_identifiable" { f = 1 } END { exit !f }' "$tmp/u.csv" \
        && grep -q "warning: $unseen is not identifiable from this data: it has no effect on any fitted column" "$tmp/err" \
        && ok || bad "$unseen beside the duct height: $(cat "$tmp/u.csv" "$tmp/err")"
done
"$fit" --free gear.stiffness --trim-data "$data" $tsig --format csv > "$tmp/u.csv" 2> "$tmp/err" \
    && grep -q '^gear.stiffness,N/m,40000,40000,Inf,not_identifiable$' "$tmp/u.csv" && ok || bad "one unseen parameter: $(cat "$tmp/u.csv" "$tmp/err")"
# JSON: no NaN, no -nan: null (a strict parser)
"$fit" --free duct.position.z --free gear.stiffness --trim-data "$data" --format json > "$tmp/u.json" 2> /dev/null \
    && $py -c 'import json, sys
def bad(c): raise ValueError(c)
d = json.load(open(sys.argv[1]), parse_constant=bad)
assert d["correlation"][1] == [None, None] and d["correlation"][0][0] == 1, d["correlation"]
assert d["estimates"][1]["std_error"] is None and d["estimates"][1]["status"] == "not_identifiable"
assert d["p_value"] is None and d["goodness_of_fit"] == "untested" and len(d["warnings"]) == 1
assert all(r["sigma_from"] == "estimated" and r["sigma_dof"] > 29 for r in d["residuals"])' "$tmp/u.json" \
    && ok || bad "JSON of an unidentifiable fit: $(cat "$tmp/u.json")"
# goodness of fit: the stated noise 10 times too small, an unfitted
# parameter wrong (body drag +30 %): warned, with chi^2 and p; the right
# noise: consistent, no warning
sig10="--sigma eta_deg=0.05 --sigma airspeed_mps=0.03 --sigma throttle=0.0005"
"$fit" --free duct.position.z --free vane.pitch.area --trim-data "$data" $sig10 > "$tmp/t" 2> "$tmp/err" \
    && grep -q 'p = .*: residuals_too_large)' "$tmp/t" \
    && grep -q 'warning: chi^2 .* on 91 degrees of freedom (p = .*): the residuals are larger than the stated noise allows: the noise is understated or the model is wrong' "$tmp/err" \
    && ok || bad "noise 10 times too small: $(head -n 1 "$tmp/t"; cat "$tmp/err")"
"$trim" --set body.cda=1.3,1.56,1.04 --set duct.position.z=0.30 --set vane.pitch.area=0.07 --set duct.cp_height_max=0.8 \
    --format csv > "$tmp/drag.csv" 2> /dev/null
awk -F, -v OFS=, 'NR == 1 { print; next } { srand(NR); $2 += 0.3 * (rand() - 0.5) * 3.46; $3 += 0.5 * (rand() - 0.5) * 3.46; $4 += 0.005 * (rand() - 0.5) * 3.46; print }' "$tmp/drag.csv" > "$tmp/dragn.csv"
"$fit" --free duct.position.z --free vane.pitch.area --free duct.cp_height_max --trim-data "$tmp/dragn.csv" $tsig --format json > "$tmp/d.json" 2> "$tmp/err" \
    && $py -c 'import json, sys; d = json.load(open(sys.argv[1])); assert d["goodness_of_fit"] == "residuals_too_large" and d["p_value"] < 0.001, d' "$tmp/d.json" \
    && ok || bad "body drag +30 %, unfitted: not flagged: $(cat "$tmp/d.json" "$tmp/err")"
"$fit" --free duct.position.z --free vane.pitch.area --free duct.cp_height_max --trim-data "$data" $tsig > "$tmp/t" 2> "$tmp/err"
grep -q 'p = 1: residuals_too_small)' "$tmp/t" && grep -q 'the noise is overstated' "$tmp/err" \
    && ok || bad "noise-free data with noise stated: $(head -n 1 "$tmp/t"; cat "$tmp/err")"
# bounds: an optimum inside is found; one beyond is held there and said so
"$fit" --free duct.position.z --trim-data "$data" $tsig --format csv > "$tmp/b0.csv" 2> /dev/null
for b in 0.25:0.35 0.2:0.4; do
    "$fit" --free duct.position.z=$b --trim-data "$data" $tsig --format csv > "$tmp/b.csv" 2> "$tmp/err" \
        && awk -F, 'FNR == NR { if (FNR == 2) e = $4; next } FNR == 2 { d = ($4 - e) / e; if (d < 0) d = -d; exit !(d < 1e-8 && $6 == "identified") }' "$tmp/b0.csv" "$tmp/b.csv" \
        && ok || bad "bounds $b around the optimum: $(cat "$tmp/b0.csv" "$tmp/b.csv" "$tmp/err")"
done
"$fit" --free duct.position.z=0.2:0.28 --trim-data "$data" $tsig --format csv > "$tmp/b.csv" 2> "$tmp/err" \
    && grep -q '^duct.position.z,m,0.25,0.28,NaN,at_upper_bound$' "$tmp/b.csv" \
    && grep -q 'warning: duct.position.z is held at its upper bound 0.28: the optimum lies beyond it' "$tmp/err" \
    && ok || bad "an optimum beyond the bound: $(cat "$tmp/b.csv" "$tmp/err")"
# bounds beyond the plausible range are refused (the transformation over
# 1e300 m made the duct height look like it had no effect); a wide bound
# within it finds the optimum
st=0; "$fit" --free duct.position.z=-1e300:1e300 --trim-data "$data" > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -q 'the bounds -1e+300:1e+300 reach beyond its plausible range -50:50' "$tmp/err" \
    && ok || bad "bounds of 1e300: $st $(cat "$tmp/err")"
# (to 1e-4 of its standard error: the transformation over a range 400
# times the parameter resolves it to about 1e-7 of itself)
"$fit" --free duct.position.z=-50:50 --trim-data "$data" $tsig --format csv > "$tmp/b.csv" 2> "$tmp/err" \
    && awk -F, 'FNR == NR { if (FNR == 2) { e = $4; s = $5 } next } FNR == 2 { d = $4 - e; if (d < 0) d = -d; exit !(d < 1e-4 * s && $6 == "identified") }' "$tmp/b0.csv" "$tmp/b.csv" \
    && ok || bad "bounds -50:50: $(cat "$tmp/b.csv" "$tmp/err")"
# a noise so small that chi^2 overflows: said, not 'exceeded max number of iterations'
st=0; "$fit" --free duct.position.z --trim-data "$data" --sigma eta_deg=1e-300 --sigma airspeed_mps=1e-300 --sigma throttle=1e-300 > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -q 'overflows the sum of squares' "$tmp/err" && ok || bad "noise 1e-300: $st $(cat "$tmp/err")"
# every noise scaled by one factor scales the standard errors by it and
# leaves the estimates (times 1e10 made both parameters 'not_identifiable'
# and stopped at the start)
"$fit" --free duct.position.z --free vane.pitch.area --trim-data "$data" $tsig --format csv > "$tmp/s1.csv" 2> /dev/null
"$fit" --free duct.position.z --free vane.pitch.area --trim-data "$data" --sigma eta_deg=5e9 --sigma airspeed_mps=3e9 \
    --sigma throttle=5e7 --format csv > "$tmp/s2.csv" 2> /dev/null
awk -F, 'FNR == NR { if (FNR > 1) { e[$1] = $4; s[$1] = $5 } next }
    FNR > 1 { n++; de = ($4 - e[$1]) / e[$1]; ds = ($5 / s[$1] - 1e10) / 1e10; if (de < 0) de = -de; if (ds < 0) ds = -ds
              if (!(de < 1e-8 && ds < 1e-6 && $6 == "identified")) bad = 1 } END { exit bad || n != 2 }' "$tmp/s1.csv" "$tmp/s2.csv" \
    && ok || bad "noise times 1e10: $(cat "$tmp/s1.csv" "$tmp/s2.csv")"
# a noise given twice is refused; a data file's name with a line break
# cannot break the fitted file's comment
bad_data "--sigma eta_deg=0.6: that column's noise is given twice" "pitch_down_deg,eta_deg\n0,0\n10,5\n20,7\n" "--sigma eta_deg=0.5 --sigma eta_deg=0.6"
cp "$data" "$tmp/tr
x.csv"
"$fit" --free duct.position.z --trim-data "$tmp/tr
x.csv" -o "$tmp/nl.ini" > /dev/null 2>&1 && grep -q '^; fitted by jp-fit: duct.position.z = .* from .*tr?x.csv$' "$tmp/nl.ini" \
    && ok || bad "a data name with a line break: $(grep fitted "$tmp/nl.ini")"
# a hover (the Figure-13 flight's first 8 s) replayed open loop: the pitch
# vane is not deflected, its area moves theta and q by rounding only: not
# identifiable (it was 'identified', 2e-14 +- 7e12 m^2: the columns' values
# near 0 made the rounding's effect look large)
head -n 801 "$tmp/f13.csv" > "$tmp/f8.csv"
"$fit" --free vane.pitch.area --flight-data "$tmp/f8.csv" --columns theta_deg,q_radps --sigma theta_deg=0.2 --sigma q_radps=0.01 \
    --format csv > "$tmp/h.csv" 2> /dev/null && grep -q '^vane.pitch.area,m^2,0.06,0.06,Inf,not_identifiable$' "$tmp/h.csv" \
    && ok || bad "the vane area in a hover: $(cat "$tmp/h.csv")"
# data made by the starting aircraft itself: fitted at its start, said so
# (it was 'exceeded max number of iterations', noise given or estimated)
"$trim" --format csv > "$tmp/own.csv"
for sg in "$tsig" ""; do
    "$fit" --free duct.position.z --free vane.pitch.area --trim-data "$tmp/own.csv" $sg > "$tmp/t" 2> "$tmp/err" \
        && grep -q "the data fitted to the predictions' precision" "$tmp/t" && grep -q '^duct.position.z  *m  *0.25  *0.25 ' "$tmp/t" \
        && ok || bad "own data (${sg:-noise estimated}): $(cat "$tmp/t" "$tmp/err")"
done
# refused: a parameter free twice, a switch
bad_data "--free vane.pitch.area: given twice" "pitch_down_deg,eta_deg\n0,0\n10,5\n20,7\n" "--free vane.pitch.area"
bad_data "--free duct.local_velocity: a switch (0 or 1)" "pitch_down_deg,eta_deg\n0,0\n10,5\n20,7\n" "--free duct.local_velocity"
# too little data for an estimated noise: refused (it gave 2.7e-16)
head -n 2 "$data" > "$tmp/one.csv"
st=0; "$fit" --free duct.position.z --free vane.pitch.area --trim-data "$tmp/one.csv" > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -q 'cannot be estimated from its residuals: the free parameters leave it .* degrees of freedom (at least 3 needed): give its noise' "$tmp/err" \
    && ok || bad "one row, noise estimated: $st $(cat "$tmp/err")"
# -o: the fitted aircraft is the one fitted: the --set overrides and the
# estimates (it dropped the overrides: trim eta 4.56 against 3.91 deg)
"$fit" --set body.cda=1.3,1.56,1.04 --set duct.cp_height_max=0.8 --free duct.position.z --free vane.pitch.area \
    --trim-data "$tmp/dragn.csv" $tsig -o "$tmp/fitted2.ini" > /dev/null 2>&1 \
    && "$trim" --aircraft "$tmp/fitted2.ini" --pitch 10 --format csv > "$tmp/a.csv" \
    && est=$("$fit" --set body.cda=1.3,1.56,1.04 --set duct.cp_height_max=0.8 --free duct.position.z --free vane.pitch.area \
        --trim-data "$tmp/dragn.csv" $tsig --format csv 2> /dev/null | awk -F, 'NR > 1 { printf " --set %s=%s", $1, $4 }') \
    && "$trim" --set body.cda=1.3,1.56,1.04 --set duct.cp_height_max=0.8 $est --pitch 10 --format csv > "$tmp/b.csv" \
    && cmp -s "$tmp/a.csv" "$tmp/b.csv" && ok || bad "-o with --set: the file is another aircraft: $(cat "$tmp/a.csv" "$tmp/b.csv")"
# a flight flown by the attitude controller needs its commands: named
"$sim" --step pitch:-10:1 --duration 2 --output-step 0.1 -o "$tmp/s2.csv" > /dev/null
cut -d, -f1,6,9 "$tmp/s2.csv" > "$tmp/nocmd.csv"
st=0; "$fit" --free vane.pitch.area --controller attitude --flight-data "$tmp/nocmd.csv" > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -q 'no command column for --controller attitude: expected any of roll_deg, pitch_deg, yaw_rate_degps, climb_rate_mps' "$tmp/err" \
    && ok || bad "no command column: $st $(cat "$tmp/err")"
# a trial step outside the parameters' valid range (an inertia beyond the
# triangle inequality) is rejected, the fit goes on (it aborted: exit 2)
"$sim" --set mass.iyy=90 --step pitch:-10:1 --duration 10 --output-step 0.05 -o "$tmp/s90.csv" > /dev/null
"$fit" --free mass.iyy --free duct.position.z --controller attitude --flight-data "$tmp/s90.csv" --columns theta_deg,q_radps \
    --sigma theta_deg=0.2 --sigma q_radps=0.01 > "$tmp/t" 2> "$tmp/err" \
    && grep -q 'trial steps rejected; chi^2' "$tmp/t" \
    && grep -q 'warning: [0-9]* trial steps of the solver were rejected (.*), the last: the candidate parameters are not valid: mass.iyy: principal inertias' "$tmp/err" \
    && ok || bad "an invalid trial step: $(cat "$tmp/t" "$tmp/err")"
# open loop from controls recorded at 10 Hz: said to be coarse; at 100 Hz not
"$sim" --command "$srcdir/studies/fig13/command.csv" --duration 10 --output-step 0.1 -o "$tmp/c10.csv" > /dev/null
"$fit" --free vane.pitch.area --flight-data "$tmp/c10.csv" --columns theta_deg,q_radps --sigma theta_deg=0.2 --sigma q_radps=0.01 \
    > /dev/null 2> "$tmp/err" && grep -q "warning: the recorded controls are sampled every 0.1 s, coarse for the model's fastest mode (|lambda| 4 1/s" "$tmp/err" \
    && ok || bad "coarse controls, 10 Hz: $(cat "$tmp/err")"
"$fit" --free vane.pitch.area --flight-data "$tmp/f10.csv" --columns theta_deg,q_radps --sigma theta_deg=0.2 --sigma q_radps=0.01 \
    > /dev/null 2> "$tmp/err" && ! grep -q "coarse" "$tmp/err" && ok || bad "coarse controls, 100 Hz: $(cat "$tmp/err")"
# flight data: a jp-sim history; clear errors for bad ones
flight() { printf "%b" "$1" > "$tmp/f.csv"; st=0; "$fit" --free vane.pitch.area --controller attitude --flight-data "$tmp/f.csv" $2 > /dev/null 2> "$tmp/err" || st=$?; }
flight "time_s,pitch_deg,theta_deg\n0,0,0\n0.2,0,0\n0.1,0,0\n"
[ "$st" -eq 2 ] && grep -q "f.csv:4: time 0.1 s does not increase" "$tmp/err" && ok || bad "non-monotonic time: $st $(cat "$tmp/err")"
flight "time_s,pitch_deg,theta_deg\n0,0,0\n0.1,0,0\n0.3,0,0\n"
[ "$st" -eq 2 ] && grep -q "off the uniform step" "$tmp/err" && ok || bad "non-uniform time: $(cat "$tmp/err")"
flight "time_s,pitch_rad,theta_deg\n0,0,0\n0.1,0,0\n"
[ "$st" -eq 2 ] && grep -q "f.csv:1: column 'pitch_rad': expected pitch_deg (the unit jp-sim writes)" "$tmp/err" && ok || bad "a command in rad: $(cat "$tmp/err")"
flight "time_s,pitch_deg,theta_rad\n0,0,0\n0.1,0,0\n"
[ "$st" -eq 2 ] && grep -q "column 'theta_rad': expected theta_deg" "$tmp/err" && ok || bad "a measurement in rad: $(cat "$tmp/err")"
flight "t,pitch_deg,theta_deg\n0,0,0\n"
[ "$st" -eq 2 ] && grep -q "no time_s column" "$tmp/err" && ok || bad "no time: $(cat "$tmp/err")"
flight "time_s,pitch_deg,theta_deg\n0,0,NaN\n0.1,0,0\n"
[ "$st" -eq 2 ] && grep -q "expected a number" "$tmp/err" && ok || bad "NaN in a flight: $(cat "$tmp/err")"
flight "time_s,pitch_deg,theta_deg,q_radps\n0,0,0,0\n0.1,0,0,0\n0.2,0,0,0\n" "--sigma theta_deg=0.2"
[ "$st" -eq 2 ] && grep -q "give the noise of every measured column, or of none" "$tmp/err" && ok || bad "mixed sigma: $(cat "$tmp/err")"
flight "time_s,pitch_deg,theta_deg\n0,0,0\n0.1,0,0\n0.2,0,0\n" "--columns u_mps"
[ "$st" -eq 2 ] && grep -q "'u_mps' is not a measured column" "$tmp/err" && ok || bad "--columns: $(cat "$tmp/err")"
# the data files' line rules (apps/common/datafile.h): an endless line (/dev/zero:
# NUL bytes) is an error at line 1 found in bounded memory and time, as is
# a line over 65536 bytes; a byte-order mark and CRLF are read as text
for opt in --trim-data --flight-data; do
    st=0; bounded "$fit" --free vane.pitch.area --controller attitude $opt /dev/zero \
        > /dev/null 2> "$tmp/err" || st=$?
    [ "$st" -eq 2 ] && grep -qx "jp-fit: /dev/zero:1: the line contains a NUL byte (expected text)" "$tmp/err" \
        && ok || bad "$opt /dev/zero: exit $st, $(head -c 300 "$tmp/err")"
done
awk 'BEGIN { s = "pitch_down_deg,eta_deg,"; while (length(s) < 70000) s = s "x"; print s }' > "$tmp/long.csv"
st=0; "$fit" --free vane.pitch.area --trim-data "$tmp/long.csv" > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -q "long.csv:1: the line is longer than 65536 bytes" "$tmp/err" && ok || bad "long line: $st $(head -c 300 "$tmp/err")"
"$fit" --free vane.pitch.area --trim-data "$data" --format csv > "$tmp/plain.csv" 2> /dev/null
printf '\357\273\277' | cat - "$data" | sed 's/$/\r/' > "$tmp/bom.csv"
"$fit" --free vane.pitch.area --trim-data "$tmp/bom.csv" --format csv > "$tmp/bom.out" 2> "$tmp/err" \
    && cmp -s "$tmp/plain.csv" "$tmp/bom.out" && ok || bad "BOM and CRLF in trim data: $(cat "$tmp/err")"
printf '\357\273\277' | cat - "$tmp/step.csv" > "$tmp/stepbom.csv"
"$fit" $free3 --controller attitude --flight-data "$tmp/step.csv" --commands hold --format csv > "$tmp/e1.csv" 2> /dev/null
"$fit" $free3 --controller attitude --flight-data "$tmp/stepbom.csv" --commands hold --format csv > "$tmp/e2.csv" 2> "$tmp/err" \
    && cmp -s "$tmp/e1.csv" "$tmp/e2.csv" && ok || bad "BOM in flight data: $(cat "$tmp/err")"
# two columns of one name; a row given twice; a cell that overflows the fit
bad_data "d.csv:1: columns 2 and 3 are both named 'eta_deg'" "pitch_down_deg,eta_deg,eta_deg\n0,0,0\n10,5,5\n"
bad_data "d.csv:5: the same row as line 3" "pitch_down_deg,eta_deg\n0,0\n10,5\n20,6\n10,5\n"
bad_data "d.csv:3: eta_deg is '1e300': expected a number from -1e+09 to 1e+09" "pitch_down_deg,eta_deg\n0,0\n10,1e300\n"
bad_data "d.csv:3: eta_deg is '1e999': expected a number from -1e+09 to 1e+09" "pitch_down_deg,eta_deg\n0,0\n10,1e999\n"
bad_data "d.csv:2: pitch_down_deg is '1e300': expected a number from -180 to 180" "pitch_down_deg,eta_deg\n1e300,0\n10,5\n"
bad_data "d.csv:2: the line contains a NUL byte" "pitch_down_deg,eta_deg\n0,0\0junk\n10,5\n"
# CSV by libcsv: quoted fields (a comma, a doubled quote inside) read as
# the plain ones; a quote out of place, or not closed on its line, is an
# error at its line (it was read as the field up to the quote)
awk -F, 'BEGIN { OFS = "," } NR == 1 { $0 = $0 ",\"a note, \"\"quoted\"\"\"" ; print; next }
    { for (i = 1; i <= NF; i++) $i = "\"" $i "\""; print $0 ",x" }' "$data" > "$tmp/quoted.csv"
"$fit" --free vane.pitch.area --trim-data "$tmp/quoted.csv" --format csv > "$tmp/quoted.out" 2> "$tmp/err" \
    && cmp -s "$tmp/plain.csv" "$tmp/quoted.out" && ok || bad "quoted trim data: $(cat "$tmp/err"; head -n 2 "$tmp/quoted.csv")"
bad_data "d.csv:3: field 2: a quote out of place" "pitch_down_deg,eta_deg\n0,0\n10,\"5\"0\n20,6\n"
bad_data "d.csv:3: field 2: its quote is not closed on the line" "pitch_down_deg,eta_deg\n0,0\n10,\"5\n20,6\n"
flight "time_s,pitch_deg,theta_deg\n0,0,0\n0.1,0,0\"\n"
[ "$st" -eq 2 ] && grep -q "f.csv:3: field 3: a quote out of place" "$tmp/err" && ok || bad "a quote in a flight: $(cat "$tmp/err")"
flight "time_s,pitch_deg,theta_deg,theta_deg\n0,0,0,0\n0.1,0,0,0\n"
[ "$st" -eq 2 ] && grep -q "f.csv:1: columns 3 and 4 are both named 'theta_deg'" "$tmp/err" && ok || bad "twin flight columns: $(cat "$tmp/err")"
flight "t_ms,pitch_deg,theta_deg\n0,0,0\n100,0,0\n"
[ "$st" -eq 2 ] && grep -q "f.csv:1: column 't_ms': expected time_s or t_s (the unit jp-sim writes)" "$tmp/err" && ok || bad "t_ms: $(cat "$tmp/err")"
flight "time_s,pitch_deg,theta_deg\n0,0,0\n0.1,0,1e300\n"
[ "$st" -eq 2 ] && grep -q "f.csv:3: theta_deg is '1e300': expected a number from" "$tmp/err" && ok || bad "1e300 in a flight: $(cat "$tmp/err")"
flight "time_s,pitch_deg,theta_deg\n0,0,0\n0.1,x,0\n"
[ "$st" -eq 2 ] && grep -q "f.csv:3: pitch_deg is 'x': expected a number" "$tmp/err" && ok || bad "a bad command names its column: $(cat "$tmp/err")"
finish
