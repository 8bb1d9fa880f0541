#!/bin/sh
# The jetpack written as an explicit layout (tests/aircraft/p11-explicit.ini:
# [duct.NAME], [engine.NAME], [vane.NAME], [controls], [mixer]) is the
# twin form's p11.ini: every app prints the same bytes for both (trims,
# linearisations and derivatives, closed-loop handling qualities, a sweep,
# a simulated flight), and a sweep over an instance's parameter
# (duct.rh.position.z with duct.lh.position.z) is the twin form's sweep of
# duct.position.z.  A layout of another shape is refused with the reason.
# Usage: layout_app.sh BUILD_APPS_DIR TESTS_AIRCRAFT_DIR FIG13_COMMAND
apps=$1
ex=$2/p11-explicit.ini
command=$3
. "$(dirname "$0")/testlib.sh"

same() { # label, app and arguments: p11 and the explicit file give the same bytes
    label=$1; shift
    app=$1; shift
    st1=0; "$apps/$app" --aircraft p11 "$@" > "$tmp/a" 2> "$tmp/ea" || st1=$?
    st2=0; "$apps/$app" --aircraft "$ex" "$@" > "$tmp/b" 2> "$tmp/eb" || st2=$?
    if [ "$st1" -eq "$st2" ] && [ -s "$tmp/a" ] && cmp -s "$tmp/a" "$tmp/b"; then ok; else
        bad "$label: p11.ini and p11-explicit.ini differ (exit $st1, $st2): $(diff "$tmp/a" "$tmp/b" | head -n 4) $(cat "$tmp/eb")"
    fi
}
same "fig12 trim" jp-trim --format csv
same "speed trims" jp-trim --speed 0:28:1 --format csv
same "linearisation, modes" jp-lin --speed 0:28:2 --format csv
same "derivatives at 10 m/s" jp-lin --speed 10 --print derivatives --format csv
same "attitude loop, hq" jp-lin --speed 0:10:10 --closed-loop attitude --hq --format csv
same "sweep" jp-sweep --param mass.mass=200,240 --modes-at 0,10 --format csv
# a flight: the history's bytes (the summary on stdout has the wall time)
"$apps/jp-sim" --aircraft p11 --controller attitude --command "$command" --duration 20 -o "$tmp/h1.csv" > /dev/null 2>&1
"$apps/jp-sim" --aircraft "$ex" --controller attitude --command "$command" --duration 20 -o "$tmp/h2.csv" > /dev/null 2>&1
[ -s "$tmp/h1.csv" ] && cmp -s "$tmp/h1.csv" "$tmp/h2.csv" && ok || bad "fig13 flight histories differ"
# both ducts by name = the twin form's duct
"$apps/jp-sweep" --aircraft p11 --param duct.position.z=0.1,0.3 --format csv > "$tmp/s1" 2>&1
"$apps/jp-sweep" --aircraft "$ex" --set duct.lh.position.z=0.1 --param duct.rh.position.z=0.1 --format csv > "$tmp/s2a" 2>&1
"$apps/jp-sweep" --aircraft "$ex" --set duct.lh.position.z=0.3 --param duct.rh.position.z=0.3 --format csv > "$tmp/s2b" 2>&1
# the rows (design 1 and 2) of the twin sweep against the two one-point
# sweeps: the same aircraft from other bases (each sweep's curves start
# from its base aircraft's trim), so the same numbers to the trims'
# tolerance (csv_near, tests/testlib.sh)
sed -n 2p "$tmp/s1" | cut -d, -f3- > "$tmp/t1"; sed -n 3p "$tmp/s1" | cut -d, -f3- > "$tmp/t2"
sed -n 2p "$tmp/s2a" | cut -d, -f3- > "$tmp/e1"; sed -n 2p "$tmp/s2b" | cut -d, -f3- > "$tmp/e2"
[ -s "$tmp/t1" ] && csv_near "$tmp/t1" "$tmp/e1" 1e-9 && csv_near "$tmp/t2" "$tmp/e2" 1e-9 \
    && ok || bad "duct.rh/lh.position.z sweep: '$(cat "$tmp/e1")' '$(cat "$tmp/e2")' vs '$(cat "$tmp/t1")' '$(cat "$tmp/t2")'"
sed -n 1p "$tmp/s2a" | grep -q '^design,duct.rh.position.z_m,' && ok || bad "sweep header: $(sed -n 1p "$tmp/s2a")"
# another shape: a vane driven by two controls is not the jetpack's; the
# trim takes any four controls, one per axis, but the simulation does not
st=0; "$apps/jp-trim" --aircraft "$ex" --set "mixer.roll_rh=xi + 0.1 * zeta" --format csv > "$tmp/out" 2> "$tmp/err" || st=$?
[ "$st" -eq 0 ] && [ "$(grep -c ',converged,' "$tmp/out")" -eq 31 ] && ok || bad "a mixed roll vane did not trim: exit $st $(head -n 3 "$tmp/out")"
# no control commanding yaw: neither the trim nor the controllers can
# work, and jp-sim says so
st=0; "$apps/jp-sim" --aircraft "$ex" --set controls.zeta=none,deg,-30,30 --duration 1 > "$tmp/out" 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -q "cannot simulate: the layout has 4 controls commanding roll 1, pitch 1, yaw 0, climb 1 times" "$tmp/err" \
    && ok || bad "a layout without a yaw control simulated: exit $st $(cat "$tmp/out" "$tmp/err")"
# nor do jp-trim and jp-lin: they refuse before a table whose columns
# would name controls for axes they do not command
for app in jp-trim jp-lin; do
    st=0; "$apps/$app" --aircraft "$ex" --set controls.zeta=none,deg,-30,30 --speed 0 > "$tmp/out" 2> "$tmp/err" || st=$?
    [ "$st" -eq 2 ] && [ ! -s "$tmp/out" ] && grep -q "^$app: cannot trim this aircraft: the layout has 4 controls commanding roll 1, pitch 1, yaw 0, climb 1 times" "$tmp/err" \
        && ok || bad "$app on a layout without a yaw control: exit $st $(cat "$tmp/out" "$tmp/err")"
done
# the quad flies the attitude controller through its throttle
# differentials: a 5 deg nose-down step at 1 s is held to 0.1 deg by 8 s,
# and it flies forward; its history has the layout's columns
st=0; "$apps/jp-sim" --aircraft quad --controller attitude --step pitch:-5:1 --duration 8 -o "$tmp/q.csv" > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 0 ] && head -n 1 "$tmp/q.csv" | grep -q '^t_s,u_mps,.*,zg_m,Pe_m_fr_W,Pe_m_fl_W,Pe_m_rl_W,Pe_m_rr_W,altitude_m,airspeed_mps,climb_rate_mps,throttle,droll,dpitch,dyaw,thrust_fr_N,thrust_fl_N,thrust_rl_N,thrust_rr_N,gear_up_N,cmd_roll_deg,cmd_pitch_deg,' \
    && awk -F, 'NR == 1 { for (k = 1; k <= NF; k++) c[$k] = k; next } { th = $c["theta_deg"]; u = $c["u_mps"] } END { d = th + 5; exit !(d < 0.1 && d > -0.1 && u > 1) }' "$tmp/q.csv" \
    && ok || bad "quad attitude step: exit $st $(head -n 1 "$tmp/q.csv") $(tail -n 1 "$tmp/q.csv") $(cat "$tmp/err")"
# a sweep of another layout: the quad, one duct's height, 6-DOF trims; the
# pitch control's columns by its name (a fraction: no _deg), and at the
# file's own height the largest |dpitch| and the hover throttle are
# jp-trim's
st=0; "$apps/jp-sweep" --aircraft quad --param duct.fr.position.z=-0.1,0.1 --speed 0:20:5 --climb 0 --format csv > "$tmp/qs" 2> "$tmp/err" || st=$?
[ "$st" -eq 0 ] && head -n 1 "$tmp/qs" | grep -q '^design,duct.fr.position.z_m,status,n_trimmed,hover_throttle,dpitch_max_abs,dpitch_max_at_pitch_down_deg,dpitch_zero_cross_pitch_down_deg,max_trimmable_pitch_down_deg,control_margin,airspeed_at_max_trimmable_mps,reason$' \
    && ok || bad "quad sweep: exit $st $(head -n 1 "$tmp/qs") $(cat "$tmp/err")"
"$apps/jp-trim" --aircraft quad --speed 0:20:5 --climb 0 --format csv > "$tmp/qt" 2>/dev/null
want=$(awk -F, 'NR > 1 && $10 == "converged" { a = $3 < 0 ? -$3 : $3; if (a > m) m = a } NR == 2 { h = $4 } END { printf "%.12g %.12g", m, h }' "$tmp/qt")
got=$(awk -F, 'NR == 2 { printf "%.12g %.12g", $6, $5 }' "$tmp/qs")
[ -n "$want" ] && [ "$want" = "$got" ] && ok || bad "quad sweep at the file's height: '$got', jp-trim gives '$want'"
# --plot: the figures' data in the pitch control's units (a fraction), the
# same numbers as summary.csv (tests/figures.sh draws them)
st=0; "$apps/jp-sweep" --aircraft quad --param duct.fr.position.z=-0.1,0.1 --speed 0:20:5 --climb 0 --plot -o "$tmp/qd" > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 0 ] && head -n 1 "$tmp/qd/summary-curve.dat" | grep -q "^# duct.fr.position.z_m dpitch_max_abs control_margin dpitch_zero_cross_pitch_down_deg " \
    && [ "$(awk -F, 'NR > 1 { printf "%.9g %.9g\n", $6, $10 }' "$tmp/qd/summary.csv")" = "$(awk '!/^#/ && NF { printf "%.9g %.9g\n", $2, $3 }' "$tmp/qd/summary-curve.dat")" ] \
    && ok || bad "quad --plot data: exit $st $(cat "$tmp/err"; head -n 3 "$tmp/qd/summary-curve.dat")"
# a sweep of the single duct's level trims: its rotor torque leaves a
# lateral residual, and the summary and stderr say to sweep its 6-DOF
# trims instead
st=0; "$apps/jp-sweep" --aircraft single-duct --param vane.pitch.area=0.004,0.005 --pitch 0:10:5 --format csv > "$tmp/sl" 2> "$tmp/err" || st=$?
[ "$st" -eq 0 ] && grep -q "warning: at 2 of 2 design points level trims leave a lateral residual (the aircraft is not laterally symmetric; see the reason column): sweep its 6-DOF trims with --climb 0" "$tmp/err" \
    && [ "$(grep -c 'level trims leave a lateral residual: the aircraft is not laterally symmetric; sweep its 6-DOF trims (--climb 0)' "$tmp/sl")" -eq 2 ] \
    && ok || bad "single duct level sweep: exit $st $(cat "$tmp/sl" "$tmp/err")"
"$apps/jp-sweep" --aircraft single-duct --param vane.pitch.area=0.004,0.005 --pitch 0:10:5 --climb 0 --format csv > "$tmp/sl" 2> "$tmp/err"
[ ! -s "$tmp/err" ] && ! grep -q lateral "$tmp/sl" && ok || bad "single duct 6-DOF sweep: $(cat "$tmp/sl" "$tmp/err")"
# a mode's kind says only what A resolves: no printed part of a root lies
# within its error bound (err_1ps), and near hover, where the single
# duct's CP model has a kink in v (A's one-sided entries, errA 3e-6), the
# slow roots within their bounds (3e-4 1/s) are neutral, not a 5.7e-5 1/s
# "coupled pitch-roll oscillation" of a 25,000 s period
"$apps/jp-lin" --aircraft single-duct --climb 0 --speed 0:10:0.5 --print modes --format csv > "$tmp/sdm" 2> /dev/null
head -n 1 "$tmp/sdm" | grep -q ',re_1ps,im_radps,.*,err_1ps,dominant$' \
    && awk -F, 'NR > 1 && (($6 != 0 && ($6 < 0 ? -$6 : $6) <= $15) || ($7 != 0 && $7 <= $15)) { bad = 1 }
                NR > 1 && $6 == 0 && $15 > 1e-7 { z++ } END { exit bad || z < 2 }' "$tmp/sdm" \
    && grep -q '^1,[^,]*,neutral coupled pitch-roll mode,neutral,' "$tmp/sdm" \
    && ok || bad "single-duct modes within their bounds: $(cut -d, -f1,3,6,7,15 "$tmp/sdm" | head -20 | tr '\n' '|')"
# mode names never cut a state's name: the quad's engine-lag modes (a
# name the two share, told apart by their dominant states) list whole
# engine powers; every token in a name's parentheses is one of its states
"$apps/jp-lin" --aircraft quad --speed 0 --climb 0 --closed-loop attitude --print modes --format csv > "$tmp/qm" 2> /dev/null
awk -F, 'NR > 1 && $3 ~ /\(/ { s = $3; sub(/^[^(]*\(/, "", s); sub(/\).*$/, "", s); n = split(s, t, " ")
        for (k = 1; k <= n; k++) if (t[k] !~ /^(u|v|w|p|q|r|phi|theta|psi|xg|yg|zg|Pe_m_fr|Pe_m_fl|Pe_m_rl|Pe_m_rr|[.][.][.])$/) bad = 1; m++ }
     END { exit bad || m < 2 }' "$tmp/qm" \
    && grep -q '^0,[^,]*,engine lag subsidence (Pe_m_fr Pe_m_fl Pe_m_rr Pe_m_rl),' "$tmp/qm" \
    && ok || bad "quad mode names: $(cut -d, -f3 "$tmp/qm" | tr '\n' '|')"
# the derivative table's note names the controls that act through the
# engine lag: the jetpack's throttle, the quad's four controls
"$apps/jp-lin" --aircraft quad --speed 0 --climb 0 --print derivatives > "$tmp/qd.txt" 2> /dev/null
grep -q '^   (thr, droll, dpitch, dyaw) act through the engine lag' "$tmp/qd.txt" && ! grep -q "B's Pe_dot/thr" "$tmp/qd.txt" \
    && "$apps/jp-lin" --speed 0 --print derivatives 2> /dev/null | grep -q "see X_Pe, Z_Pe, M_Pe and B's Pe_dot/thr" \
    && ok || bad "derivative note: $(sed -n 4,6p "$tmp/qd.txt")"
# the trim curves' title says what the trims are: level flight at --climb 0,
# a steady climb at --climb 2
grep -qx "kind = 'level-flight'" "$tmp/qd/plots.gp" && ok || bad "quad --plot: $(grep '^kind' "$tmp/qd/plots.gp")"
"$apps/jp-sweep" --aircraft quad --param duct.fr.position.z=-0.1,0.1 --speed 0:10:5 --climb 2 --plot -o "$tmp/qc" > /dev/null 2>&1
grep -qx "kind = 'steady-flight (climb 2 m/s, turn 0 deg/s)'" "$tmp/qc/plots.gp" && ok || bad "climbing sweep's title: $(grep '^kind' "$tmp/qc/plots.gp")"
# jp-eval --hover: the closed form balances the quad (symmetric), not the
# single duct (its rotor torque), and says so for that one
"$apps/jp-eval" --aircraft quad --hover > /dev/null 2> "$tmp/err" && [ ! -s "$tmp/err" ] && ok || bad "quad --hover: $(cat "$tmp/err")"
"$apps/jp-eval" --aircraft single-duct --hover > /dev/null 2> "$tmp/err" \
    && grep -q "warning: the closed-form hover point does not balance this aircraft (r_dot = -15.6" "$tmp/err" \
    && ok || bad "single-duct --hover: $(cat "$tmp/err")"
# the quad's closed loop with vane actuators: they lag its roll, pitch and
# yaw controls and are named after them, in their units
st=0; "$apps/jp-lin" --aircraft quad --speed 0 --climb 0 --closed-loop attitude --set controller.actuator_time_constant=0.05 -o "$tmp/qcl" > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 0 ] && tail -n 3 "$tmp/qcl/V0_A.csv" | cut -d, -f1 | tr '\n' ' ' | grep -q '^droll_act_dot \[1/s\] dpitch_act_dot \[1/s\] dyaw_act_dot \[1/s\] $' \
    && head -n 1 "$tmp/qcl/V0_A.csv" | grep -q ',droll_act \[-\],dpitch_act \[-\],dyaw_act \[-\]$' \
    && ok || bad "quad closed loop actuators: exit $st $(head -n 1 "$tmp/qcl/V0_A.csv") $(cat "$tmp/err")"
# identification needs the jetpack's layout (its data columns are eta_deg ...)
# identification over other layouts: the data's columns are named by the
# aircraft's controls (the quad's dpitch and throttle), and data of a
# changed aircraft give the change back from the file's value
fitv() { # CSV of estimates, the truth, relative tolerance: the one estimate within it
    awk -F, -v t="$2" -v tol="$3" 'NR == 2 { d = ($4 - t) / t; if (d < 0) d = -d; n = (d <= tol) } END { exit !(n && NR == 2) }' "$1"
}
fit=$apps/jp-fit
# the quad's level trims with body.cda.x 1.0 (0.8 in its file)
"$apps/jp-trim" --aircraft quad --set body.cda.x=1.0 --pitch 0:20:2 --format csv > "$tmp/qt.csv"
st=0; "$fit" --aircraft quad --free body.cda.x --trim-data "$tmp/qt.csv" --sigma dpitch=0.001 --sigma airspeed_mps=0.01 --sigma throttle=0.001 --format csv > "$tmp/e" 2> "$tmp/err" || st=$?
[ "$st" -eq 0 ] && fitv "$tmp/e" 1.0 1e-12 && ok || bad "quad trims: exit $st $(cat "$tmp/e" "$tmp/err")"
"$fit" --aircraft quad --free body.cda.x --trim-data "$tmp/qt.csv" > "$tmp/t" 2>&1 \
    && grep -q '^trim:dpitch ' "$tmp/t" && grep -q '^trim:throttle ' "$tmp/t" && ok || bad "quad residual table: $(cat "$tmp/t")"
st=0; "$fit" --aircraft quad --free body.cda.x --trim-data "$tmp/qt.csv" --sigma eta_deg=0.5 > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -q "expected COL=VALUE with COL a measured column (dpitch, airspeed_mps, throttle, pitch_down_deg; theta_deg, q_radps, u_mps, w_mps, dpitch, altitude_m;" "$tmp/err" \
    && ok || bad "quad --sigma eta_deg: exit $st $(cat "$tmp/err")"
printf 'pitch_down_deg,eta_deg\n0,0\n5,1\n' > "$tmp/td.csv"
st=0; "$fit" --aircraft quad --free mass.mass --trim-data "$tmp/td.csv" > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -q "td.csv:1: no measured column: expected any of dpitch, airspeed_mps, throttle, pitch_down_deg other than" "$tmp/err" \
    && ok || bad "quad data with eta_deg: exit $st $(cat "$tmp/err")"
printf 'pitch_down_deg,dpitch_deg\n0,0\n5,1\n' > "$tmp/td.csv"
st=0; "$fit" --aircraft quad --free mass.mass --trim-data "$tmp/td.csv" > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -q "td.csv:1: column 'dpitch_deg': expected dpitch (the unit jp-trim writes)" "$tmp/err" \
    && ok || bad "quad data with dpitch_deg: exit $st $(cat "$tmp/err")"
# the single duct's trims are 6-DOF ones (its rotor torque): by attitude
# and by airspeed, mass 8.4 (8 in its file)
"$apps/jp-trim" --aircraft single-duct --climb 0 --set mass.mass=8.4 --pitch 0:10:1 --format csv > "$tmp/st.csv"
"$fit" --aircraft single-duct --free mass.mass --trim-data "$tmp/st.csv" --format csv > "$tmp/e" 2> "$tmp/err" \
    && fitv "$tmp/e" 8.4 1e-12 && ok || bad "single duct trims: $(cat "$tmp/e" "$tmp/err")"
"$fit" --aircraft single-duct --free mass.mass --trim-data "$tmp/st.csv" --operating-point airspeed_mps --format csv > "$tmp/e" 2> "$tmp/err" \
    && fitv "$tmp/e" 8.4 1e-9 && ok || bad "single duct trims by airspeed: $(cat "$tmp/e" "$tmp/err")"
# flights through the attitude controller (a 5 deg nose-down step at 1 s,
# 50 Hz, the commands held): output error gives the truth to 1e-6 (the
# histories' own integration error, jp-sim's default tolerance); equation
# error from every state and control of the history (Pe_m_fr_W ...,
# dpitch ...) to 1e-4 (central differences at 50 Hz); the open-loop replay
# of the first second (hover) exactly
for ac in quad:480 single-duct:8.4; do
    a=${ac%%:*}; mt=${ac#*:}
    "$apps/jp-sim" --aircraft "$a" --climb 0 --controller attitude --set mass.mass="$mt" --step pitch:-5:1 --duration 8 --output-step 0.02 -o "$tmp/h-$a.csv" > /dev/null 2>&1
    "$fit" --aircraft "$a" --free mass.mass --controller attitude --commands hold --flight-data "$tmp/h-$a.csv" --format csv > "$tmp/e" 2> "$tmp/err" \
        && fitv "$tmp/e" "$mt" 1e-6 && ok || bad "$a flight, output error: $(cat "$tmp/e" "$tmp/err")"
    "$fit" --aircraft "$a" --free mass.mass --method equation-error --flight-data "$tmp/h-$a.csv" --format csv > "$tmp/e" 2> "$tmp/err" \
        && fitv "$tmp/e" "$mt" 1e-4 && ok || bad "$a flight, equation error: $(cat "$tmp/e" "$tmp/err")"
    head -n 51 "$tmp/h-$a.csv" > "$tmp/h1.csv"
    "$fit" --aircraft "$a" --free mass.mass --flight-data "$tmp/h1.csv" --format csv > "$tmp/e" 2> "$tmp/err" \
        && fitv "$tmp/e" "$mt" 1e-12 && ok || bad "$a flight, open-loop replay: $(cat "$tmp/e" "$tmp/err")"
done
cut -d, -f1-13,15- "$tmp/h-quad.csv" > "$tmp/nope.csv" # without Pe_m_fr_W
st=0; "$fit" --aircraft quad --free mass.mass --flight-data "$tmp/nope.csv" > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -q "nope.csv:1: no Pe_m_fr_W column: equation error and the open-loop replay need every state and control as jp-sim's history has them (u_mps ... zg_m, Pe_m_fr_W, Pe_m_fl_W, Pe_m_rl_W, Pe_m_rr_W, throttle, droll, dpitch, dyaw)" "$tmp/err" \
    && ok || bad "quad flight without Pe_m_fr_W: exit $st $(cat "$tmp/err")"
# the single duct has no level trims (its rotor torque): its feed-forward
# schedule is of 6-DOF trims at the same attitudes, so it holds hover, and
# after a 5 deg nose-down step it flies at that trim: u = V cos 5 deg and
# eta as jp-trim --climb 0 --pitch 5 gives (1.00770 m/s, 5.37515 deg); with
# a schedule of zeros it would fall 19 m in 5 s
st=0; "$apps/jp-sim" --aircraft single-duct --controller attitude --climb 0 --duration 5 > "$tmp/out" 2> "$tmp/err" || st=$?
[ "$st" -eq 0 ] && [ ! -s "$tmp/err" ] \
    && grep -q '^final: t 5.000 s, altitude 100.000 m' "$tmp/out" && ok || bad "single duct hover: exit $st $(cat "$tmp/out" "$tmp/err")"
"$apps/jp-trim" --aircraft single-duct --climb 0 --pitch 5 --format csv > "$tmp/sdt" 2>&1
st=0; "$apps/jp-sim" --aircraft single-duct --controller attitude --climb 0 --step pitch:-5:1 --duration 10 -o "$tmp/sd.csv" > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 0 ] && awk -F, -v V="$(sed -n 2p "$tmp/sdt" | cut -d, -f2)" -v E="$(sed -n 2p "$tmp/sdt" | cut -d, -f3)" \
    'NR == 1 { for (k = 1; k <= NF; k++) c[$k] = k; next } { u = $c["u_mps"]; e = $c["eta_deg"]; th = $c["theta_deg"] }
     END { du = u / (V * cos(5 * atan2(1, 1) / 45)) - 1; de = e - E; exit !(V > 0.9 && du * du < 1e-4 && de * de < 1e-4 && (th + 5) * (th + 5) < 1e-4) }' "$tmp/sd.csv" \
    && ok || bad "single duct pitch step: exit $st $(cat "$tmp/sdt") $(tail -n 1 "$tmp/sd.csv") $(cat "$tmp/err")"
# the tandem's history: a force column per vane, along its lift (a roll
# command to the right: its roll vanes push to the left, -y below the CG)
st=0; "$apps/jp-sim" --aircraft tandem --controller attitude --climb 0 --step roll:5:1 --duration 2 -o "$tmp/t.csv" > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 0 ] && head -n 1 "$tmp/t.csv" | grep -q ',thrust_front_N,thrust_rear_N,vane_roll_front_N,vane_yaw_front_N,vane_roll_rear_N,vane_yaw_rear_N,gear_up_N,' \
    && awk -F, 'NR == 1 { for (k = 1; k <= NF; k++) c[$k] = k; next } $1 == 1.1 { f = $c["vane_roll_front_N"]; x = $c["xi_deg"] } END { exit !(f < -1 && x < 0) }' "$tmp/t.csv" \
    && ok || bad "tandem history: exit $st $(head -n 1 "$tmp/t.csv") $(cat "$tmp/err")"
# a level trim of the single duct balances u, w, q and leaves its rotor
# torque in r_dot: not converged, with the way to trim it
st=0; "$apps/jp-trim" --aircraft single-duct --speed 0 --format csv > "$tmp/out" 2> /dev/null || st=$?
[ "$st" -eq 1 ] && grep -q ',not converged,"not converged: the level trim balances u, w, q (pitch, eta, throttle) and leaves 15.6 in r_dot: the aircraft is not laterally symmetric; trim it in 6 DOF (the general trim: --climb 0)"' "$tmp/out" \
    && ok || bad "single-duct level trim: exit $st $(cat "$tmp/out")"
"$apps/jp-trim" --aircraft single-duct --speed 0 --climb 0 --format csv > "$tmp/out" 2> /dev/null && grep -q ',converged,' "$tmp/out" \
    && ok || bad "single-duct 6-DOF trim: $(cat "$tmp/out")"
finish
