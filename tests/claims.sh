#!/bin/sh
# Claims that cannot drift: every figure that README.md or a study README
# states from a command of this project is recomputed here by rerunning
# that command, and compared at the precision it is stated with.  Each
# claim also checks that the file still states it in those words, so a
# changed number in a README fails until this test is changed with it.
# Not here: the Performance section's timings (machine-dependent; the
# benchmarks measure them and the README says how).
# Usage: claims.sh BUILD_DIR SOURCE_DIR
build=$1
src=$2
. "$(dirname "$0")/testlib.sh"
trim=$build/apps/jp-trim
lin=$build/apps/jp-lin
sweep=$build/apps/jp-sweep

# states FILE PHRASE: the file says PHRASE (line breaks and runs of spaces
# count as one space)
states() {
    text=$(tr -s ' \n' '  ' < "$src/$1")
    phrase=$(printf '%s' "$2" | tr -s ' \n' '  ')
    case "$text" in *"$phrase"*) return 0 ;; *) return 1 ;; esac
}
# claim FILE PHRASE EXPECTED TOLERANCE ACTUAL: FILE states PHRASE, and the
# recomputed ACTUAL is within TOLERANCE of the EXPECTED figure of PHRASE
claim() {
    if ! states "$1" "$2"; then
        bad "$1 no longer says '$2' (update tests/claims.sh with it)"
        return
    fi
    if awk -v a="$5" -v e="$3" -v t="$4" 'BEGIN { d = a - e; if (d < 0) d = -d; exit !(a != "" && d <= t) }'; then
        ok
    else
        bad "$1: '$2' states $3 (+- $4); rerun gives '$5'"
    fi
}
# truth FILE PHRASE CONDITION-EXIT-STATUS: a statement without a number
truth() {
    if ! states "$1" "$2"; then
        bad "$1 no longer says '$2' (update tests/claims.sh with it)"
    elif [ "$3" -eq 0 ]; then
        ok
    else
        bad "$1: '$2' does not hold when rerun"
    fi
}
# col CSV NAME [AWK-CONDITION]: the column NAME of the rows that match
col() {
    awk -F, -v name="$2" -v cond="${3:-1}" 'NR == 1 { for (i = 1; i <= NF; i++) h[$i] = i; next }
        { split(cond, c, "="); if (cond == 1 || $h[c[1]] == c[2]) print $h[name] }' "$1"
}
# mode CSV SPEED NAME FIELD: a field of the mode of that name at that speed
mode() {
    awk -F, -v v="$2" -v n="$3" -v f="$4" 'NR == 1 { for (i = 1; i <= NF; i++) h[$i] = i; next }
        $1 == v && $3 == n { print $h[f]; exit }' "$1"
}
deriv() { # CSV NAME COLUMN-INDEX
    awk -F, -v n="$2" -v k="$3" '$1 == n { print $k }' "$1"
}

R=README.md

# --- Trim (Figure 12) ---------------------------------------------------
"$trim" --format csv > "$tmp/fig12.csv" 2>/dev/null
claim $R "Results for p11: hover at 72.6 % throttle" 72.6 0.05 "$(col "$tmp/fig12.csv" throttle pitch_down_deg=0 | awk '{ print $1 * 100 }')"
peak=$(awk -F, 'NR > 1 && ($3 > m || NR == 2) { m = $3; at = $1 } END { print m, at }' "$tmp/fig12.csv")
claim $R "the pitch-vane trim peaks at
5.86 deg near 10 deg pitch-down" 5.86 0.005 "${peak% *}"
claim $R "5.86 deg near 10 deg pitch-down" 10 0 "${peak#* }"
e26=$(col "$tmp/fig12.csv" eta_deg pitch_down_deg=26)
e27=$(col "$tmp/fig12.csv" eta_deg pitch_down_deg=27)
awk -v a="$e26" -v b="$e27" 'BEGIN { exit !(a > 0 && b < 0) }'
truth $R "crosses zero between 26 and 27 deg" $?
claim $R "26 m/s at 30 deg" 26 0.5 "$(col "$tmp/fig12.csv" airspeed_mps pitch_down_deg=30)"
"$trim" --aircraft p11-original --format csv > "$tmp/orig.csv" 2>/dev/null
first=$(awk -F, 'NR > 1 && $10 != "converged" { print $1 "," $10; exit }' "$tmp/orig.csv")
claim $R "p11-original saturates its pitch vane from 13 deg" 13 0 "${first%,*}"
truth $R "p11-original saturates its pitch vane from 13 deg" "$([ "${first#*,}" = saturated ]; echo $?)"

# --- modes and derivatives ----------------------------------------------
"$lin" --speed 0:12:12 --print modes --format csv > "$tmp/modes.csv" 2>/dev/null
claim $R "Zw = -2 mdot / m = -0.153 1/s in hover" -0.153 0.0005 "$(mode "$tmp/modes.csv" 0 "heave subsidence" re_1ps)"
claim $R "the engine lag at -1/tau = -4 1/s" -4 1e-9 "$(mode "$tmp/modes.csv" 0 "engine lag subsidence" re_1ps)"
claim $R "(3.17 rad/s at hover" 3.17 0.005 "$(mode "$tmp/modes.csv" 0 "pitch-roll gyroscopic oscillation" im_radps)"
claim $R "(+0.46 1/s at
12 m/s)" 0.46 0.005 "$(mode "$tmp/modes.csv" 12 "coupled pitch-roll oscillation" re_1ps)"
for V in 0 0.02 10; do
    "$lin" --speed $V --print derivatives --format csv > "$tmp/d$V.csv" 2>/dev/null
    "$lin" --speed $V --duct-local-velocity --print derivatives --format csv > "$tmp/l$V.csv" 2>/dev/null
done
claim $R "Lp = -0.064 1/s at
hover" -0.064 0.0005 "$(deriv "$tmp/l0.csv" Lp 3)"
claim $R "and -0.198 at 10 m/s" -0.198 0.0005 "$(deriv "$tmp/l10.csv" Lp 3)"
claim $R "Nr = -0.254 at hover" -0.254 0.0005 "$(deriv "$tmp/l0.csv" Nr 3)"
claim $R "and -0.256 at
10 m/s" -0.256 0.0005 "$(deriv "$tmp/l10.csv" Nr 3)"
claim $R "a positive Mq (+0.115 at hover" 0.115 0.0005 "$(deriv "$tmp/l0.csv" Mq 3)"
claim $R "+0.020 at 10 m/s: the ducts are" 0.020 0.0005 "$(deriv "$tmp/l10.csv" Mq 3)"
claim $R "Lv = -0.421 rad/(m s) at 0 m/s" -0.421 0.0005 "$(deriv "$tmp/d0.csv" Lv 3)"
claim $R "but +0.140 at 0.02 m/s" 0.140 0.0005 "$(deriv "$tmp/d0.02.csv" Lv 3)"
claim $R "2 (z_d - h_max) mdot / Ixx = -0.421 rad/(m s)" -0.421 0.0005 "$(deriv "$tmp/d0.csv" Lv 3)"
# a slow pair within its error bound is neutral (README, mode name)
"$lin" --aircraft single-duct --climb 0 --speed 1 --print modes --format csv > "$tmp/sd1.csv" 2>/dev/null
claim $R "a slow pair of roots within their bound of 6.1e-4 1/s" 6.1e-4 0.05e-4 "$(mode "$tmp/sd1.csv" 1 "neutral coupled pitch-roll mode" err_1ps)"
truth $R "a \`neutral coupled pitch-roll mode\`" "$(awk -F, '$1 == 1 && $3 == "neutral coupled pitch-roll mode" && $6 == 0 && $7 == 0 { f = 1 } END { exit !f }' "$tmp/sd1.csv"; echo $?)"
"$lin" --speed 0.02 -o "$tmp/lin002" --print modes > /dev/null 2>&1
j=$(ls "$tmp"/lin002/*.json | grep -v 'modes\|derivatives' | head -n 1)
claim $R "0.1401 with an error bound of 4e-4" 0.1401 0.00005 "$(deriv "$tmp/d0.02.csv" Lv 3)"
# errA row p_dot (4th), column v (2nd)
err=$(awk '/"errA"/ { f = 1; n = 0; next } f && /\[/ { n++; if (n == 4) { gsub(/[][ ]/, ""); split($0, a, ","); print a[2]; exit } }' "$j")
claim $R "0.1401 with an error bound of 4e-4" 4e-4 0.5e-4 "$err"
"$trim" --speed 0.02 --format csv > "$tmp/t002.csv" 2>/dev/null
v1=$(col "$tmp/t002.csv" pitch_down_deg | awk '{ print 0.02 * sin($1 * 3.141592653589793 / 180) }')
claim $R "axial inflow there, 1e-5 m/s)" 1e-5 0.5e-5 "$v1"
claim $R "v_h = sqrt(eps Td /
(rho Ar)), 65 m/s for p11" 65 0.5 "$(col "$tmp/fig12.csv" thrust_per_duct_N pitch_down_deg=0 | awk '{ print sqrt($1 / (1.225 * 3.141592653589793 * 0.52 * 0.52 / 4)) }')"

for V in 0 10; do
    for dd in Mq Lp Nr; do
        [ "$(deriv "$tmp/d$V.csv" $dd 3)" = 0 ] || { bad "$dd at $V m/s is $(deriv "$tmp/d$V.csv" $dd 3), not 0"; }
    done
done
truth $R "no rate damping at
all (Mq = Lp = Nr = 0" 0
claim $R "Lv is +0.14 rad/(m s) in forward
flight" 0.14 0.005 "$(deriv "$tmp/d10.csv" Lv 3)"
"$lin" --speed 0:28:2 --print modes --format csv > "$tmp/open.csv" 2>/dev/null
[ "$(awk -F, 'NR > 1 && $1 != 2 && $3 ~ /^coupled pitch-roll oscillation/ && $6 > 0 { print $1 }' "$tmp/open.csv" | sort -u | wc -l)" -eq 14 ]
truth $R "an oscillation at hover and from 4 m/s on" $?
claim $R "a real divergence at 2 m/s (+0.67 1/s)" 0.67 0.005 "$(mode "$tmp/open.csv" 2 "coupled pitch-roll divergence" re_1ps)"
claim $R "(3.17 rad/s at hover, where it
is unstable)" 1 0 "$(awk -v r="$(mode "$tmp/modes.csv" 0 "pitch-roll gyroscopic oscillation" re_1ps)" 'BEGIN { print (r > 0) }')"

# --- controllers ----------------------------------------------------------
"$lin" --closed-loop attitude --speed 0:28:2 --print modes --format csv > "$tmp/att.csv" 2>/dev/null
slow=$(awk -F, 'NR > 1 && ($6 > m || m == "") { m = $6; at = $1 } END { print m, at }' "$tmp/att.csv")
claim $R "slowest root -0.061 1/s, at 2 m/s" -0.061 0.0005 "${slow% *}"
claim $R "slowest root -0.061 1/s, at 2 m/s" 2 0 "${slow#* }"
awk -F, 'NR > 1 && $6 >= 0 { bad = 1 } END { exit bad }' "$tmp/att.csv"
truth $R "the attitude controller is stable from hover to 28 m/s" $?
"$lin" --closed-loop rate --speed 0:24:2 --print modes --format csv > "$tmp/rate.csv" 2>/dev/null
awk -F, 'NR > 1 && $1 == 0 && $6 > 0 { bad = 1 } END { exit bad }' "$tmp/rate.csv"
truth $R "attitude feedback, leaves a divergence in forward flight: hover is stable" $?
[ "$(awk -F, 'NR > 1 && $1 >= 2 && $1 <= 10 && $3 == "roll divergence" { print $1 }' "$tmp/rate.csv" | wc -l)" -eq 5 ]
truth $R "from 2 to 10 m/s it is a real roll-sideslip root" $?
claim $R "(+0.274 1/s at 2 m/s" 0.274 0.0005 "$(mode "$tmp/rate.csv" 2 "roll divergence" re_1ps)"
claim $R "+0.270 at 4 m/s; phi and v share it" 0.270 0.0005 "$(mode "$tmp/rate.csv" 4 "roll divergence" re_1ps)"
# the 2 m/s root is shared by phi and v: its dominant states
dom=$(awk -F, '$1 == 2 && $3 == "roll divergence" { print $NF }' "$tmp/rate.csv")
truth $R "phi and v share it" "$(case "$dom" in "phi("*" v("*) echo 0 ;; *) echo 1 ;; esac)"
# 24 m/s is printed as the grid value nearest 24
v24=$(awk -F, 'NR > 1 && $1 > 23.9 && $1 < 24.1 { print $1; exit }' "$tmp/rate.csv")
claim $R "at 24 m/s a theta-dominant real root (+0.277 1/s)" 0.277 0.0005 "$(mode "$tmp/rate.csv" "$v24" "pitch divergence" re_1ps)"
dom=$(awk -F, -v v="$v24" '$1 == v && $3 == "pitch divergence" { print $NF }' "$tmp/rate.csv")
truth $R "theta-dominant real root" "$(case "$dom" in "theta("*) echo 0 ;; *) echo 1 ;; esac)"
claim $R "roll divergence beside it (+0.220)" 0.220 0.0005 "$(mode "$tmp/rate.csv" "$v24" "roll divergence" re_1ps)"
k=1
for g in 0.270 0.183 0.119 0.075; do
    r=$("$lin" --closed-loop rate --speed 4 --set controller.rate_gain_roll=$k --set controller.rate_gain_pitch=$k \
        --set controller.rate_gain_yaw=$k --print modes --format csv 2>/dev/null | awk -F, 'NR > 1 && ($6 > m || m == "") { m = $6 } END { print m }')
    claim $R "0.270, 0.183, 0.119, 0.075 1/s at gains of 1, 2, 4, 8 s" $g 0.0005 "$r"
    k=$((k * 2))
done

# --- studies/duct-height ------------------------------------------------
D=studies/duct-height/README.md
"$sweep" --aircraft p11 --param duct.position.z=-0.4:0.4:0.02 --pitch 0:30:1 --modes-at 0,20 -o "$tmp/dh" > /dev/null 2>&1
S=$tmp/dh/summary.csv
# rows by z: match within 1e-9 (the grid's printed values)
zrow() { awk -F, -v z="$1" -v name="$2" 'NR == 1 { for (i = 1; i <= NF; i++) h[$i] = i; next }
    { d = $2 - z; if (d < 0) d = -d; if (d < 1e-9) { print $h[name]; exit } }' "$S"; }
claim $D "becomes possible at z >= -0.08 m" -0.08 1e-9 "$(awk -F, 'NR > 1 && $9 == 30 { print $2; exit }' "$S")"
claim $D "at z = -0.40 m it trims only to 11 deg pitch-down" 11 0 "$(zrow -0.4 max_trimmable_pitch_down_deg)"
claim $D "11 deg pitch-down (1.7 m/s)" 1.7 0.05 "$(zrow -0.4 airspeed_at_max_trimmable_mps)"
claim $D "at -0.30 m
  to 12 deg" 12 0 "$(zrow -0.3 max_trimmable_pitch_down_deg)"
claim $D "at -0.10 m to 24 deg (13 m/s)" 24 0 "$(zrow -0.1 max_trimmable_pitch_down_deg)"
claim $D "at -0.10 m to 24 deg (13 m/s)" 13 0.5 "$(zrow -0.1 airspeed_at_max_trimmable_mps)"
claim $D "saturates at
  13 deg" 13 0 "${first%,*}"
claim $D "26.7 deg at 29 deg pitch-down (z = -0.08 m)" 26.7 0.05 "$(zrow -0.08 eta_max_abs_deg)"
claim $D "26.7 deg at 29 deg pitch-down (z = -0.08 m)" 29 0 "$(zrow -0.08 eta_max_at_pitch_down_deg)"
claim $D "17.4 deg at 23 deg
  (z = 0)" 17.4 0.05 "$(zrow 0 eta_max_abs_deg)"
claim $D "17.4 deg at 23 deg" 23 0 "$(zrow 0 eta_max_at_pitch_down_deg)"
claim $D "6.1 deg at 11 deg (z = +0.24 m)" 6.1 0.05 "$(zrow 0.24 eta_max_abs_deg)"
claim $D "6.1 deg at 11 deg (z = +0.24 m)" 11 0 "$(zrow 0.24 eta_max_at_pitch_down_deg)"
claim $D "5.6 deg at 10 deg
  (z = +0.26 m)" 5.6 0.05 "$(zrow 0.26 eta_max_abs_deg)"
claim $D "5.6 deg at 10 deg" 10 0 "$(zrow 0.26 eta_max_at_pitch_down_deg)"
claim $D "grows from
  3.3 deg to 24.4 deg" 3.3 0.05 "$(zrow -0.08 control_margin_deg)"
claim $D "3.3 deg to 24.4 deg" 24.4 0.05 "$(zrow 0.26 control_margin_deg)"
claim $D "appears at z = +0.24 m" 0.24 1e-9 "$(awk -F, 'NR > 1 && $8 != "NaN" { print $2; exit }' "$S")"
claim $D "(27.9 deg)" 27.9 0.05 "$(zrow 0.24 eta_zero_cross_pitch_down_deg)"
claim $D "25.7 deg at +0.26 m" 25.7 0.05 "$(zrow 0.26 eta_zero_cross_pitch_down_deg)"
claim $D "21.9 deg at +0.30 m" 21.9 0.05 "$(zrow 0.3 eta_zero_cross_pitch_down_deg)"
claim $D "14.9 deg at +0.40 m" 14.9 0.05 "$(zrow 0.4 eta_zero_cross_pitch_down_deg)"
claim $D "the peak moves back to 30 deg" 30 0 "$(zrow 0.32 eta_max_at_pitch_down_deg)"
best=$(awk -F, 'NR > 1 && $10 > m { m = $10; z = $2 } END { print m, z }' "$S")
claim $D "the margin is largest, 25.3 deg, near
  z = +0.30 m" 25.3 0.05 "${best% *}"
claim $D "25.3 deg, near" 0.30 0.011 "${best#* }"
claim $D "real part falling from 0.80 1/s" 0.80 0.005 "$(zrow -0.4 max_real_0mps_1ps)"
claim $D "(z = -0.40 m, time to double 0.86 s)" 0.86 0.005 "$(zrow -0.4 t_double_0mps_s)"
claim $D "to 0.55 1/s (+0.40 m, 1.26 s)" 0.55 0.005 "$(zrow 0.4 max_real_0mps_1ps)"
claim $D "to 0.55 1/s (+0.40 m, 1.26 s)" 1.26 0.005 "$(zrow 0.4 t_double_0mps_s)"
claim $D "0.16 1/s at z = 0 (time to double 4.3 s)" 0.16 0.005 "$(zrow 0 max_real_20mps_1ps)"
claim $D "0.16 1/s at z = 0 (time to double 4.3 s)" 4.3 0.05 "$(zrow 0 t_double_20mps_s)"
claim $D "0.57
  at +0.24 m (1.2 s)" 0.57 0.005 "$(zrow 0.24 max_real_20mps_1ps)"
claim $D "at +0.24 m (1.2 s)" 1.2 0.05 "$(zrow 0.24 t_double_20mps_s)"
claim $D "0.73 at +0.40 m (0.95 s)" 0.73 0.005 "$(zrow 0.4 max_real_20mps_1ps)"
claim $D "0.73 at +0.40 m (0.95 s)" 0.95 0.005 "$(zrow 0.4 t_double_20mps_s)"
claim $D "designs with z <= -0.10 m
  have no 20 m/s trim" -0.10 1e-9 "$(awk -F, 'NR > 1 && $15 == "NaN" { z = $2 } END { print z }' "$S")"

# --- studies/vane-area ----------------------------------------------------
V=studies/vane-area/README.md
for ac in p11 p11-original; do
    "$sweep" --aircraft $ac --param vane.pitch.area=0.02:0.12:0.005 --pitch 0:30:1 -o "$tmp/va-$ac" > /dev/null 2>&1
done
arow() { awk -F, -v a="$2" -v name="$3" 'NR == 1 { for (i = 1; i <= NF; i++) h[$i] = i; next }
    { d = $2 - a; if (d < 0) d = -d; if (d < 1e-9) { print $h[name]; exit } }' "$tmp/va-$1/summary.csv"; }
claim $V "18.9 deg at 0.02 m^2" 18.9 0.05 "$(arow p11 0.02 eta_max_abs_deg)"
claim $V "11.9 at 0.03" 11.9 0.05 "$(arow p11 0.03 eta_max_abs_deg)"
claim $V "7.0 at 0.05" 7.0 0.05 "$(arow p11 0.05 eta_max_abs_deg)"
claim $V "5.86 at the default 0.06" 5.86 0.005 "$(arow p11 0.06 eta_max_abs_deg)"
claim $V "4.4 at 0.08" 4.4 0.05 "$(arow p11 0.08 eta_max_abs_deg)"
claim $V "2.9 at
  0.12" 2.9 0.05 "$(arow p11 0.12 eta_max_abs_deg)"
claim $V "the control margin grows from 11.1 deg to 27.1 deg" 11.1 0.05 "$(arow p11 0.02 control_margin_deg)"
claim $V "the control margin grows from 11.1 deg to 27.1 deg" 27.1 0.05 "$(arow p11 0.12 control_margin_deg)"
[ "$(awk -F, 'NR > 1 && $9 != 30' "$tmp/va-p11/summary.csv" | wc -l)" -eq 0 ]
truth $V "p11 trims the whole envelope with any area from 0.02 m^2" $?
set -- 0.02 3 0.04 7 0.06 12 0.08 16 0.10 22 0.12 28
phr="3 deg at
  0.02 m^2"
claim $V "$phr" 3 0 "$(arow p11-original 0.02 max_trimmable_pitch_down_deg)"
claim $V "7 deg at 0.04" 7 0 "$(arow p11-original 0.04 max_trimmable_pitch_down_deg)"
claim $V "12 deg at 0.06" 12 0 "$(arow p11-original 0.06 max_trimmable_pitch_down_deg)"
claim $V "16 deg at 0.08" 16 0 "$(arow p11-original 0.08 max_trimmable_pitch_down_deg)"
claim $V "22 deg at 0.10" 22 0 "$(arow p11-original 0.1 max_trimmable_pitch_down_deg)"
claim $V "28 deg at 0.12 (twice the default area)" 28 0 "$(arow p11-original 0.12 max_trimmable_pitch_down_deg)"
claim $V "(-26.1 deg to -1.9 deg" -26.1 0.05 "$(arow p11-original 0.02 control_margin_deg)"
claim $V "(-26.1 deg to -1.9 deg" -1.9 0.05 "$(arow p11-original 0.12 control_margin_deg)"

# --- studies/README.md (the gallery) ---------------------------------------
G=studies/README.md
claim $G "the vane peaks at 5.86 deg near 10 deg" 5.86 0.005 "${peak% *}"
claim $G "the vane peaks at 5.86 deg near 10 deg" 10 0 "${peak#* }"
awk -v a="$e26" -v b="$e27" 'BEGIN { exit !(a > 0 && b < 0) }'
truth $G "crosses zero between 26 and 27 deg" $?
claim $G "limit from 13 deg pitch-down" 13 0 "${first%,*}"
[ "$(awk -F, 'NR > 1 && $9 != 30' "$tmp/va-p11/summary.csv" | wc -l)" -eq 0 ]
truth $G "every area trims the envelope" $?
[ "$(awk -F, 'NR > 1 && $10 >= 0' "$tmp/va-p11-original/summary.csv" | wc -l)" -eq 0 ]
truth $G "no area up to 0.12 m^2 trims the whole envelope" $?

# --- studies/duct-height-vane-area ----------------------------------------
M=studies/duct-height-vane-area/README.md
"$sweep" --aircraft p11 --param duct.position.z=-0.4:0.4:0.02 --param vane.pitch.area=0.03:0.12:0.00225 \
    --pitch 0:30:1 -o "$tmp/map" > /dev/null 2>&1
# the lowest z with a non-negative margin, per area
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) h[$i] = i; next }
    $h["control_margin_deg"] >= 0 { a = $h["vane.pitch.area_m2"]; z = $h["duct.position.z_m"]; if (!(a in m) || z < m[a]) m[a] = z }
    END { for (a in m) print a, m[a] }' "$tmp/map/summary.csv" | sort -g > "$tmp/contour"
zat() { awk -v a="$1" '{ d = $1 - a; if (d < 0) d = -d; if (d < 0.0012) { print $2; exit } }' "$tmp/contour"; }
claim $M "z >= +0.10 m at
0.03 m^2" 0.10 1e-9 "$(zat 0.03)"
claim $M "-0.04 m at 0.050 m^2" -0.04 1e-9 "$(zat 0.050)"
claim $M "-0.14 m at 0.073 m^2" -0.14 1e-9 "$(zat 0.073)"
claim $M "-0.22 m at
0.095 m^2" -0.22 1e-9 "$(zat 0.095)"
claim $M "-0.32 m at 0.12 m^2" -0.32 1e-9 "$(zat 0.12)"
awk -v z="$(zat 0.12)" 'BEGIN { exit !(z > -0.35) }'
truth $M "the original concept (z = -0.35 m) would need more than
0.12 m^2 per vane" $?
slope=$(awk '{ n++; sx += $1; sy += $2; sxx += $1 * $1; sxy += $1 * $2 } END { print -(n * sxy - sx * sy) / (n * sxx - sx * sx) }' "$tmp/contour")
claim $M "Each 0.01 m^2 of vane buys about 4.5 cm" 4.5 0.05 "$slope"
claim $M "(41 values) by pitch-vane area 0.03..0.12 m^2 (41 values), 31 trims each
(52,111 trims" 52111 0 "$(awk 'END { print NR - 1 }' "$tmp/map/trims.csv")"
# README: equation error on the noise-free Figure-13 flight at 100 Hz, the
# largest relative error of the three estimates, in %
"$build/apps/jp-sim" --set duct.position.z=0.30 --set vane.pitch.area=0.07 --set duct.cp_height_max=0.8 \
    --command "$src/studies/fig13/command.csv" --duration 60 --output-step 0.01 -o "$tmp/f13-100.csv" > /dev/null
ee=$("$build/apps/jp-fit" --free duct.position.z --free vane.pitch.area --free duct.cp_height_max \
    --flight-data "$tmp/f13-100.csv" --method equation-error --format csv 2> /dev/null | awk -F, 'NR > 1 {
    t = ($1 == "duct.position.z") ? 0.30 : (($1 == "vane.pitch.area") ? 0.07 : 0.8)
    d = ($4 - t) / t; if (d < 0) d = -d; if (d > m) m = d } END { printf "%.2f", 100 * m }')
awk -v e="$ee" 'BEGIN { exit !(e != "" && e <= 0.5) }'
truth $R "lands within 0.5 % of the truth" $?
# README, handling qualities: p11's attitude loop at hover, instantaneous
# vanes (no w180 below 100 rad/s: NaN) and with a 50 ms actuator lag
hq0=$("$build/apps/jp-lin" --closed-loop attitude --hq --speed 0 --format csv 2> /dev/null | awk -F, 'NR == 2 { print $8, $9 }')
[ "$hq0" = "NaN NaN" ]
truth $R "the
attitude phase never reaches -180 deg below 100 rad/s" $?
hq5=$("$build/apps/jp-lin" --closed-loop attitude --hq --speed 0 --set controller.actuator_time_constant=0.05 --format csv 2> /dev/null | awk -F, 'NR == 2 { print $5, $9 }')
claim $R "hover pitch bandwidth is 10.2 rad/s" 10.2 0.05 "${hq5% *}"
claim $R "its phase delay 0.029 s" 0.029 0.0005 "${hq5#* }"
# --- studies/hq ---------------------------------------------------------------
H=studies/hq/README.md
sh "$src/studies/hq/run.sh" "$build" "$tmp/hq" > /dev/null 2>&1 || bad "hq study failed"
hqv() { # file, airspeed, column name: the value
    awk -F, -v v="$2" -v c="$3" 'NR == 1 { for (k = 1; k <= NF; k++) if ($k == c) i = k; next } $1 == v { print $i }' "$tmp/hq/$1"
}
for row in "attitude controller, hover|attitude.csv|0|13.93|13.00|0.831|0.219" \
           "attitude controller, 28 m/s|attitude.csv|28|15.45|14.73|0.902|0.225" \
           "rate controller, hover|rate.csv|0|14.15|13.02|0.831|0.219"; do
    IFS='|' read -r label f v pb rb T tau <<EOT
$row
EOT
    phrase="| $label | $pb rad/s | $rb rad/s | $T s | $tau s |"
    claim $H "$phrase" "$pb" 0.005 "$(hqv $f $v pitch_bw_radps)"
    claim $H "$phrase" "$rb" 0.005 "$(hqv $f $v roll_bw_radps)"
    claim $H "$phrase" "$T" 0.0005 "$(hqv $f $v heave_T_s)"
    claim $H "$phrase" "$tau" 0.0005 "$(hqv $f $v heave_tau_s)"
done
claim $H "(+0.27 1/s at 2 and 4 m/s)" 0.27 0.005 "$(hqv rate.csv 2 max_real_1ps)"
claim $H "least damping ratio is 0.810 at hover" 0.810 0.0005 "$(hqv attitude.csv 0 midterm_damping)"
claim $H "3.33 rad/s) and rises" 3.33 0.005 "$(hqv attitude.csv 0 midterm_wn_radps)"
claim $H "rises to 0.885 at 28 m/s" 0.885 0.0005 "$(hqv attitude.csv 28 midterm_damping)"
claim $H "oscillation, 9.97 rad/s" 9.97 0.005 "$(hqv attitude.csv 28 midterm_wn_radps)"
[ "$(hqv attitude.csv 0 midterm_mode)" = "coupled pitch-roll oscillation" ] && [ "$(hqv attitude.csv 28 midterm_mode)" = "pitch-roll gyroscopic oscillation" ]
truth $H "(coupled pitch-roll oscillation, 3.33 rad/s)" $?
claim $H "at hover it is 0.115" 0.115 0.0005 "$(hqv rate.csv 0 midterm_damping)"
claim $H "velocities at 0.564 rad/s" 0.564 0.0005 "$(hqv rate.csv 0 midterm_wn_radps)"
claim $H "(damping -0.606 at hover)" -0.606 0.0005 "$(hqv open.csv 0 midterm_damping)"
awk -F, 'NR == 1 { for (k = 1; k <= NF; k++) if ($k == "midterm_damping") i = k; next } !($i < 0) { bad = 1 } END { exit bad }' "$tmp/hq/open.csv"
truth $H "unstable at every speed" $?
claim $H "at hover fits T = 7.30 s" 7.30 0.005 "$(hqv open.csv 0 heave_T_s)"
claim $H "and tau = 0.207 s" 0.207 0.0005 "$(hqv open.csv 0 heave_tau_s)"
claim $H "(heave damping Zw = -0.153 1/s" -0.153 0.0005 "$("$build/apps/jp-lin" --speed 0 --print derivatives --format csv 2> /dev/null | awk -F, '$1 == "Zw" { print $3 }')"
claim $H "behind the 0.25 s engine lag)" 0.25 0 "$(awk -F'[=;]' '/^time_constant/ { gsub(/ /, "", $2); print $2 }' "$src/studies/aircraft/p11.ini")"
claim $H "(T = 17.1 s at 4 m/s" 17.1 0.05 "$(hqv open.csv 4 heave_T_s)"
claim $H "498 s at 6 m/s)" 498 0.5 "$(hqv open.csv 6 heave_T_s)"
claim $H "(+0.27 1/s at 2 and 4 m/s)" 0.27 0.005 "$(hqv rate.csv 4 max_real_1ps)"
awk -F, 'NR > 1 && $4 > 1e-9 { bad = 1 } END { exit bad }' "$tmp/hq/attitude.csv"
truth $H "the attitude controller is stable across 0-28 m/s" $?
awk -F, 'NR > 1 && $1 >= 2 && !($4 > 0.2) { bad = 1 } END { exit bad }' "$tmp/hq/rate.csv"
truth $H "from 2 m/s
on its closed loop has an unstable root" $?
awk -F, 'NR > 1 { for (k = 7; k <= 14; k++) if (k != 10 && k != 11 && $k != "NaN") bad = 1 } END { exit bad }' "$tmp/hq/attitude.csv"
truth $H "so w180, the
gain bandwidth and the phase delay do not exist" $?
lagv() { awk -F, -v l="$1" -v c="$2" 'NR == 1 { for (k = 1; k <= NF; k++) if ($k == c) i = k; next } $1 == l && $2 == 0 { print $i }' "$tmp/hq/lag.csv"; }
i=0
for l in 0.02 0.05 0.1 0.2; do
    set -- 11.84 10.21 8.81 5.35; shift $i; bw=$1
    set -- 0.013 0.029 0.048 0.073; shift $i; tp=$1
    claim $H "bandwidth of 11.84, 10.21, 8.81 and 5.35 rad/s" "$bw" 0.005 "$(lagv $l pitch_bw_radps)"
    claim $H "phase delay of 0.013,
0.029, 0.048 and 0.073 s" "$tp" 0.0005 "$(lagv $l pitch_tau_p_s)"
    i=$((i + 1))
done
gv() { awk -F, -v g="$1" -v cg="$2" -v c="$3" 'NR == 1 { for (k = 1; k <= NF; k++) if ($k == c) i = k; next } $1 == g && $2 == cg { print $i }' "$tmp/hq/gains.csv"; }
claim $H "raises the pitch bandwidth from 10.21 to 11.46 rad/s" 10.21 0.005 "$(gv 3 0.1 pitch_bw_radps)"
claim $H "raises the pitch bandwidth from 10.21 to 11.46 rad/s" 11.46 0.005 "$(gv 6 0.1 pitch_bw_radps)"
claim $H "(halving it to 1.5 gives 9.41)" 9.41 0.005 "$(gv 1.5 0.1 pitch_bw_radps)"
claim $H "shortens the heave time constant from 0.831 to 0.393 s" 0.393 0.0005 "$(gv 3 0.2 heave_T_s)"
claim $H "raises its
gain from 0.867 to 0.934" 0.934 0.0005 "$(gv 3 0.2 heave_gain)"
claim $H "raises its
gain from 0.867 to 0.934" 0.867 0.0005 "$(gv 3 0.1 heave_gain)"
sd() { awk -F, -v z="$1" -v c="$2" 'NR == 1 { for (k = 1; k <= NF; k++) if ($k == c) i = k; next } $2 == z { print $i }' "$tmp/hq/sweep-duct.csv"; }
claim $H "raises the hover pitch bandwidth from 7.12
to 11.16 rad/s" 7.12 0.005 "$(sd -0.2 pitch_bw_0mps_radps)"
claim $H "raises the hover pitch bandwidth from 7.12
to 11.16 rad/s" 11.16 0.005 "$(sd 0.4 pitch_bw_0mps_radps)"
claim $H "lowers its phase delay from 0.034 to 0.028 s" 0.034 0.0005 "$(sd -0.2 pitch_tau_p_0mps_s)"
claim $H "lowers its phase delay from 0.034 to 0.028 s" 0.028 0.0005 "$(sd 0.4 pitch_tau_p_0mps_s)"
awk -F, 'NR == 1 { for (k = 1; k <= NF; k++) if ($k == "heave_T_0mps_s") i = k; next } { d = $i - 0.8306; if (d < 0) d = -d; if (d > 0.00005) bad = 1 } END { exit bad }' "$tmp/hq/sweep-duct.csv"
truth $H "the
hover heave fit stays at T = 0.831 s" $?

# --- studies/identification -------------------------------------------------
I=studies/identification/README.md
sh "$src/studies/identification/run.sh" "$build" "$tmp/ident" > /dev/null 2>&1 || bad "identification study failed"
fitval() { awk -F, -v p="$2" -v c="$3" '$1 == p { print $c }' "$tmp/ident/fit-$1.csv"; }
for row in "trims|trims alone|0.303|0.0005|0.00445|0.000005|0.064|0.0005|0.00341|0.000005|0.76|0.005|0.0627|0.00005" \
           "flight|flight alone|0.2954|0.00005|0.00295|0.000005|0.0704|0.00005|0.000835|0.0000005|0.789|0.0005|0.0134|0.00005" \
           "joint|both|0.3009|0.00005|0.00199|0.000005|0.0694|0.00005|0.000731|0.0000005|0.793|0.0005|0.0129|0.00005"; do
    IFS='|' read -r k label ez tz sz tsz ea ta sa tsa ec tc sc tsc <<EOT
$row
EOT
    phrase="| $label | $ez +- $sz | $ea +- $sa | $ec +- $sc |"
    claim $I "$phrase" "$ez" "$tz" "$(fitval $k duct.position.z 4)"
    claim $I "$phrase" "$sz" "$tsz" "$(fitval $k duct.position.z 5)"
    claim $I "$phrase" "$ea" "$ta" "$(fitval $k vane.pitch.area 4)"
    claim $I "$phrase" "$sa" "$tsa" "$(fitval $k vane.pitch.area 5)"
    claim $I "$phrase" "$ec" "$tc" "$(fitval $k duct.cp_height_max 4)"
    claim $I "$phrase" "$sc" "$tsc" "$(fitval $k duct.cp_height_max 5)"
done
# the digits are the fits' own: every noise scaled by 1 + 1e-10 or
# 1 - 1e-9 (the same problem) moves no estimate by 5e-5 and no standard
# error by 2e-3 of itself (the simulations' noise floor, about 1e-3
# standard errors: the README)
ifree="--free duct.position.z --free vane.pitch.area --free duct.cp_height_max"
st=0
for scale in 1e-10 -1e-9; do
    sc() { awk -v v="$1" -v s="$scale" 'BEGIN { printf "%.17g", v * (1 + s) }'; }
    tsig2="--sigma trim:eta_deg=$(sc 0.5) --sigma airspeed_mps=$(sc 0.3) --sigma throttle=$(sc 0.005)"
    fsig2="--sigma theta_deg=$(sc 0.2) --sigma q_radps=$(sc 0.01) --sigma flight:eta_deg=$(sc 0.5)"
    "$build/apps/jp-fit" $ifree --trim-data "$tmp/ident/trims.csv" $tsig2 --format csv > "$tmp/ident/s-trims.csv" 2> /dev/null
    "$build/apps/jp-fit" $ifree --controller attitude --flight-data "$tmp/ident/flight.csv" --columns theta_deg,q_radps,eta_deg $fsig2 --format csv > "$tmp/ident/s-flight.csv" 2> /dev/null
    "$build/apps/jp-fit" $ifree --controller attitude --trim-data "$tmp/ident/trims.csv" --flight-data "$tmp/ident/flight.csv" \
        --columns trim:eta_deg,trim:airspeed_mps,trim:throttle,theta_deg,q_radps,flight:eta_deg $tsig2 $fsig2 --format csv > "$tmp/ident/s-joint.csv" 2> /dev/null
    for k in trims flight joint; do
        awk -F, 'FNR == NR { if (FNR > 1) { e[$1] = $4; s[$1] = $5 } next }
            FNR > 1 { n++; de = ($4 - e[$1]) / e[$1]; ds = ($5 - s[$1]) / s[$1]; if (de < 0) de = -de; if (ds < 0) ds = -ds
                      if (!(de < 5e-5 && ds < 2e-3)) bad = 1 } END { exit bad || n != 3 }' "$tmp/ident/fit-$k.csv" "$tmp/ident/s-$k.csv" || st=1
    done
done
truth $I "the estimates move by less than 5e-5 and the standard errors by
less than 2e-3 of themselves" $st
# within two standard errors of the truth, every one
awk -F, 'FNR > 1 { t = ($1 == "duct.position.z") ? 0.30 : (($1 == "vane.pitch.area") ? 0.07 : 0.8)
         d = $4 - t; if (d < 0) d = -d; if (d > 2 * $5) bad = 1 } END { exit bad }' "$tmp/ident"/fit-*.csv
truth $I "Every estimate lies
within two standard errors of the truth" $?
ra=$(awk -v a="$(fitval trims vane.pitch.area 5)" -v b="$(fitval flight vane.pitch.area 5)" 'BEGIN { printf "%.0f", a / b }')
rc=$(awk -v a="$(fitval trims duct.cp_height_max 5)" -v b="$(fitval flight duct.cp_height_max 5)" 'BEGIN { printf "%.0f", a / b }')
claim $I "measures the vane area four times" 4 0 "$ra"
claim $I "the
CP cap five times more precisely" 5 0 "$rc"
awk -v j="$(fitval joint duct.position.z 5)" -v a="$(fitval trims duct.position.z 5)" -v b="$(fitval flight duct.position.z 5)" \
    'BEGIN { exit !(j < a && j < b) }'
truth $I "shrink the duct
height's error below either alone" $?
# jp-fit --plot's flight data: the start's eta above the fitted one through
# the middle of the flight (10-35 s), at most
ed=$(awk -F, 'NR == 1 { for (k = 1; k <= NF; k++) { if ($k == "start_eta_deg") s = k; if ($k == "fitted_eta_deg") f = k } }
     NR > 1 && $1 >= 10 && $1 <= 35 && $s - $f > m { m = $s - $f } END { printf "%.1f", m }' "$tmp/ident/joint-flight.csv")
claim $I "the start's eta runs up to 2 deg" 2 0.1 "$ed"
[ -s "$tmp/ident/joint-trims.png" ] && [ -s "$tmp/ident/joint-flight.png" ]
truth $I "joint-trims.png\` and \`joint-flight.png\`, drawn by \`jp-fit --plot\`" $?
# --- studies/layouts ----------------------------------------------------------
Y=studies/layouts/README.md
sh "$src/studies/layouts/run.sh" "$build" "$tmp/layouts" > /dev/null 2>&1 || bad "layouts study failed"
cmp_v() { # layout, column of compare.csv: the value
    awk -F, -v a="$1" -v c="$2" 'NR == 1 { for (k = 1; k <= NF; k++) if ($k == c) i = k; next } $1 == a { print $i }' "$tmp/layouts/compare.csv"
}
for row in "p11|0.726|492|+0.608|coupled pitch-roll oscillation|12.76|eta 5.65 deg|+0.394|0.0005|coupled pitch-roll oscillation" \
           "single-duct|0.586|220|+0.700|coupled pitch-roll oscillation|30.71|eta 15.06 deg|+0.0071|0.00005|pitch-roll gyroscopic oscillation" \
           "tandem|0.578|330|+0.889|roll oscillation|12.51|dpitch -0.529|+0.590|0.0005|pitch oscillation" \
           "quad|0.556|198|+0.777|roll oscillation|20.54|dpitch -0.611|+0.923|0.0005|pitch oscillation"; do
    IFS='|' read -r a thr pw r0 m0 pd ctl r10 t10 m10 <<EOT
$row
EOT
    phrase="| $a | $thr | $pw W/kg | $r0 1/s, $m0 | $pd deg | $ctl | $r10 1/s, $m10 |"
    claim $Y "$phrase" "$thr" 0.0005 "$(cmp_v $a hover_throttle)"
    claim $Y "$phrase" "$pw" 0.5 "$(cmp_v $a hover_power_W_per_kg)"
    claim $Y "$phrase" "$r0" 0.0005 "$(cmp_v $a hover_max_re_1ps)"
    claim $Y "$phrase" "$pd" 0.005 "$(cmp_v $a pitch_down_10mps_deg)"
    cv=${ctl##* }; [ "$cv" = deg ] && { cv=${ctl% deg}; cv=${cv##* }; }
    claim $Y "$phrase" "$cv" 0.005 "$(cmp_v $a pitch_control_10mps)"
    claim $Y "$phrase" "$r10" "$t10" "$(cmp_v $a max_re_10mps_1ps)"
    [ "$(cmp_v $a hover_max_re_mode | sed 's/ (.*//')" = "$m0" ] && [ "$(cmp_v $a max_re_10mps_mode | sed 's/ (.*//')" = "$m10" ]
    truth $Y "$phrase" $?
done
ytrim() { # layout, airspeed, column of its trim: the value
    awk -F, -v v="$2" -v c="$3" 'NR == 1 { for (k = 1; k <= NF; k++) if ($k == c) i = k; next } $2 == v { print $i }' "$tmp/layouts/$1-trim.csv"
}
claim $Y "exactly a quarter of its weight, 1103.2 N" 1103.2 0.05 "$(ytrim quad 0 thrust_per_duct_N)"
claim $Y "exactly a quarter of its weight, 1103.2 N" 1103.2 0.05 "$(awk 'BEGIN { printf "%.4f", 450 * 9.80665 / 4 }')"
claim $Y "(1088.0 N and 6886.3 N" 1088.0 0.05 "$(ytrim p11 0 thrust_per_duct_N)"
claim $Y "(1088.0 N and 6886.3 N" 6886.3 0.05 "$(ytrim tandem 0 thrust_per_duct_N)"
claim $Y "against 1078.7 N and 6864.7 N)" 1078.7 0.05 "$(awk 'BEGIN { printf "%.4f", 220 * 9.80665 / 2 }')"
claim $Y "against 1078.7 N and 6864.7 N)" 6864.7 0.05 "$(awk 'BEGIN { printf "%.4f", 1400 * 9.80665 / 2 }')"
claim $Y "yaw vanes at 14.08 deg in hover" 14.08 0.005 "$(ytrim single-duct 0 zeta_deg)"
nut=$(awk -F, 'NR > 1 && $1 == 0 && $3 ~ /gyroscopic/ { print $7 }' "$tmp/layouts/single-duct-modes.csv")
claim $Y "a nutation at 36.0 rad/s" 36.0 0.05 "$nut"
claim $Y "a nutation at 36.0 rad/s" 36.0 0.05 "$(awk 'BEGIN { print 0.01 * 900 / 0.25 }')"
claim $Y "(+0.777 +- 1.534i 1/s)" 1.534 0.0005 "$(awk -F, 'NR > 1 && $1 == 0 && $3 == "roll oscillation" { print $7 }' "$tmp/layouts/quad-modes.csv")"
r_roll=$(awk -F, 'NR > 1 && $1 == 0 && $3 == "roll oscillation" { print $6 "," $7 }' "$tmp/layouts/quad-modes.csv")
r_pitch=$(awk -F, 'NR > 1 && $1 == 0 && $3 == "pitch oscillation" { print $6 "," $7 }' "$tmp/layouts/quad-modes.csv")
awk -v a="$r_roll" -v b="$r_pitch" 'BEGIN { split(a, x, ","); split(b, y, ","); d = (x[1] - y[1])^2 + (x[2] - y[2])^2; exit !(a != "" && d < 1e-18) }'
truth $Y "are the same pair" $?
claim $Y "the rear-left motor would need 1.016 of full throttle" 1.016 0.0005 \
    "$("$trim" --aircraft quad --speed 21 --climb 0 --format csv 2> /dev/null | sed -n 's/.*engine m_rl would need throttle \([0-9.]*\) .*/\1/p')"
awk -F, 'NR > 1 { t = log(2) / $8; if (t < 0.75 || t >= 1.25) bad = 1 } END { exit bad }' "$tmp/layouts/compare.csv"
truth $Y "(doubling in 0.8 to 1.2 s)" $?
st=0
for a in single-duct tandem quad; do
    "$lin" --aircraft $a --speed 0:10:10 --climb 0 --closed-loop attitude --hq --format csv 2> /dev/null \
        | awk -F, 'NR == 1 { for (k = 1; k <= NF; k++) if ($k == "max_real_1ps") i = k; next } { n++; if (!($i <= 1e-9)) bad = 1 } END { exit bad || n != 2 }' || st=1
done
truth $Y "the attitude loop is stable at hover and 10 m/s on all three" $st
claim $Y "needs 492 W/kg" 492 0.5 "$(cmp_v p11 hover_power_W_per_kg)"
claim $Y "carry 450 kg on 198 W/kg" 198 0.5 "$(cmp_v quad hover_power_W_per_kg)"
claim $Y "-0.529 and -0.611 (more thrust" -0.529 0.0005 "$(cmp_v tandem pitch_control_10mps)"
claim $Y "-0.529 and -0.611 (more thrust" -0.611 0.0005 "$(cmp_v quad pitch_control_10mps)"

# --- studies/control-design ---------------------------------------------------
D=studies/control-design/README.md
sh "$src/studies/control-design/run.sh" "$build" "$tmp/cd" > /dev/null 2>&1 || bad "control-design study failed"
hu() { # a stated figure: half a unit of its last digit
    awk -v x="$1" 'BEGIN { d = index(x, ".") ? length(x) - index(x, ".") : 0; print 0.5 * 10 ^ -d }'
}
cd_v() { # aircraft, controller, column of summary.csv: the value
    awk -F, -v a="$1" -v c="$2" -v n="$3" 'NR == 1 { for (k = 1; k <= NF; k++) if ($k == n) i = k; next }
        $1 == a && $2 == c { print $i }' "$tmp/cd/summary.csv"
}
# one row of the table per aircraft and controller: each number against the rerun
for row in "p11|attitude|p11, attitude|-0.0612|13.93|15.45|none|0.831|0.219|1.906|13.80|0.598|0.29|eta 16.37 deg" \
           "p11|lqr|p11, LQR|-0.4537|74.08|87.01|none|none|none|2.213|13.21|1.152|0.59|eta 11.29 deg" \
           "quad|attitude|quad, attitude|-0.1170|5.862|4.109|0.0330|0.623|0.0483|3.619|14.73|1.320|0.22|dpitch 0.831" \
           "quad|lqr|quad, LQR|-0.4724|11.31|10.81|0.00533|none|none|2.418|14.13|1.164|0.66|dpitch 0.4905"; do
    IFS='|' read -r a c lab re bw0 bwn tp T tau rms pk slow t63 ctl <<EOT
$row
EOT
    cv=${ctl#* }; cv=${cv% deg}
    if [ "$T" = none ]; then heave=none; else heave="$T s, $tau s"; fi
    if [ "$tp" = none ]; then tps=none; else tps="$tp s"; fi
    phrase="| $lab | $re 1/s | $bw0 / $bwn rad/s | $tps | $heave | $rms deg, $pk deg | $slow deg | $t63 s | $ctl |"
    claim $D "$phrase" "$re" "$(hu $re)" "$(cd_v $a $c envelope_max_re_1ps)"
    claim $D "$phrase" "$bw0" "$(hu $bw0)" "$(cd_v $a $c pitch_bw_hover_radps)"
    claim $D "$phrase" "$bwn" "$(hu $bwn)" "$(cd_v $a $c pitch_bw_top_radps)"
    # "none": the metric is NaN (no -180 deg frequency; no climb-rate channel)
    for pair in "$tp|pitch_tau_p_hover_s" "$T|heave_T_hover_s" "$tau|heave_tau_hover_s"; do
        IFS='|' read -r want name <<EOT
$pair
EOT
        got=$(cd_v $a $c $name)
        if [ "$want" = none ]; then [ "$got" = nan ] || [ "$got" = NaN ]; truth $D "$phrase" $?
        else claim $D "$phrase" "$want" "$(hu $want)" "$got"; fi
    done
    claim $D "$phrase" "$rms" "$(hu $rms)" "$(cd_v $a $c fig13_rms_err_deg)"
    claim $D "$phrase" "$pk" "$(hu $pk)" "$(cd_v $a $c fig13_peak_err_deg)"
    claim $D "$phrase" "$slow" "$(hu $slow)" "$(cd_v $a $c fig13_slow_peak_err_deg)"
    claim $D "$phrase" "$t63" "$(hu $t63)" "$(cd_v $a $c fig13_t63_s)"
    claim $D "$phrase" "$cv" "$(hu $cv)" "$(cd_v $a $c fig13_peak_pitch_control)"
    [ "$(cd_v $a $c fig13_status)" = done ]
    truth $D "$phrase" $?
done
# the least stable roots' modes and where they are
rt() { awk -F, -v a="$1" -v c="$2" -v v="$3" -v k="$4" '$1 == a && $2 == c && $3 == v { print $k }' "$tmp/cd/roots.csv"; }
[ "$(rt p11 attitude 2 5)" = "sideslip subsidence" ] && [ "$(rt quad attitude 0 5)" = "yaw subsidence" ] \
    && [ "$(rt p11 lqr 28 5)" = "pitch oscillation" ] && [ "$(rt p11 lqr 0 5)" = "coupled pitch-roll oscillation (theta u phi v)" ] \
    && [ "$(rt quad lqr 20 5)" = "pitch oscillation" ]
truth $D "its slowest roots are the pitch oscillation at speed and the coupled pitch-roll oscillation at hover" $?
awk -F, 'NR > 1 && $2 == "lqr" { if ($4 > -0.45 || $4 < -0.85) bad = 1; n++ } NR > 1 && $4 >= 0 { bad = 1 }
    END { exit bad || n != 26 }' "$tmp/cd/roots.csv"
truth $D "to between -0.45 and -0.85 1/s" $?
# the overshoots: the quad's attitude loop to -27 deg for -15; the LQR's none
mn=$(awk -F, 'NR == 1 { for (k = 1; k <= NF; k++) c[$k] = k; next } $1 >= 44.2 && $1 < 48.2 && (m == "" || $c["theta_deg"] < m) { m = $c["theta_deg"] } END { printf "%.0f", m }' "$tmp/cd/quad-attitude-fig13.csv")
claim $D "to -27 deg for -15" -27 0 "$mn"
os() { # the largest overshoot of a Figure-13 flight, deg
    awk -F, 'NR == 1 { for (k = 1; k <= NF; k++) c[$k] = k; next }
        { t = $c["theta_deg"]; m = $c["cmd_pitch_deg"]; s = $1; n++ }
        # while a step is held (36.2-40, 44.2-48, 52.2-55 s): beyond it;
        # after each return to level (40.2-44, 48.2-52, 55.2-60 s): above 0
        (s >= 36.2 && s <= 40) || (s >= 44.2 && s <= 48) || (s >= 52.2 && s <= 55) { if (m - t > o) o = m - t }
        (s >= 40.2 && s <= 44) || (s >= 48.2 && s <= 52) || s >= 55.2 { if (t > o) o = t }
        END { if (n > 5000) printf "%.6f", o }' "$tmp/cd/$1-fig13.csv"
}
claim $D "by up to 3.16 deg on p11" 3.16 0.005 "$(os p11-attitude)"
claim $D "the LQR overshoots by at most 0.032 deg" 0.032 0.0005 "$(os quad-lqr)"
claim $D "0.013 deg on p11)" 0.013 0.0005 "$(os p11-lqr)"
# no climb-rate channel: the commands in the file, no integrals, the heave fit NaN
grep -q '^commands = phi:roll, theta:pitch, r:yaw_rate$' "$tmp/cd/p11-lqr.ini" && ! grep -q '^integrals' "$tmp/cd/p11-lqr.ini" \
    && ! grep -q '^integrals' "$tmp/cd/quad-lqr.ini" && "$build/apps/jp-design" --help | grep -q -- '(default none; not with'
truth $D "it writes no integral states" $?
# the takeoff with the LQR schedule
to() { sed -n 's/^diverged: at t = \([0-9.]*\) s: .*/\1/p' "$tmp/cd/$1-lqr-takeoff.txt"; }
claim $D "p11 diverges at t = 15.250 s" 15.250 0.0005 "$(to p11)"
claim $D "the quad at t = 19.100 s" 19.100 0.0005 "$(to quad)"
alt() { awk -F, 'NR == 1 { for (k = 1; k <= NF; k++) if ($k == "altitude_m") i = k; next } $1 == 11 { printf "%.2f", $i }' "$tmp/cd/$1-lqr-takeoff.csv"; }
claim $D "(p11 at 1.08 m, the quad at 0.97 m)" 1.08 0 "$(alt p11)"
claim $D "(p11 at 1.08 m, the quad at 0.97 m)" 0.97 0 "$(alt quad)"

# doc/model.md 13, other layouts: what the code does, each rerun
M=doc/model.md
ev=$build/apps/jp-eval
# the duct frame's switch to the body y axis: the code's test, and its angle
grep -q 'fabs(dot3(dm->a, ex)) < 0.9 ? ex : ey' "$src/lib/model/model.c" \
    && awk 'BEGIN { a = atan2(sqrt(1 - 0.81), 0.9) * 180 / 3.141592653589793; exit !(sprintf("%.2f", a) == "25.84") }'
truth $M "where \`|a.x| >= 0.9\` (a within 25.84 deg of +x or of -x) the body y axis takes x's place, projected the same way" $?
# engine power states in the file order of the [engine.NAME] sections
[ "$("$ev" --aircraft quad --list | awk '$1 == "state" && $2 ~ /^Pe_/ { printf "%s ", substr($2, 4) }')" = \
  "$(sed -n 's/^\[engine\.\(.*\)\]$/\1/p' "$src/studies/aircraft/quad.ini" | tr '\n' ' ')" ]
truth $M "in the file order of the \`[engine.NAME]\` sections" $?
# an engine that drives no duct is refused
sed -e 's/^\[engine.m_fr\]/[engine.spare]\npower_max = 40000\ntime_constant = 0.05\n[engine.m_fr]/' \
    -e 's/^m_fr = thr - 0.3/spare = thr\nm_fr = thr - 0.3/' "$src/studies/aircraft/quad.ini" > "$tmp/spare.ini"
"$ev" --hover --aircraft "$tmp/spare.ini" 2>&1 | grep -q '^.*spare.ini:27: \[engine.spare\]: the engine drives no duct'
truth $M "An engine that drives no duct is refused" $?
# the mixer: a constant and a control given twice are refused at their line
sed 's/^m_fr = thr - 0.3/m_fr = thr + 0.5 - 0.3/' "$src/studies/aircraft/quad.ini" > "$tmp/const.ini"
sed 's/^m_fr = thr - 0.3 \* droll/m_fr = thr - 0.3 * thr/' "$src/studies/aircraft/quad.ini" > "$tmp/twice.ini"
{ "$ev" --hover --aircraft "$tmp/const.ini" 2>&1 | grep -q 'const.ini:105: \[mixer\] m_fr: expected a control name'; } \
    && { "$ev" --hover --aircraft "$tmp/twice.ini" 2>&1 | grep -q 'twice.ini:105: \[mixer\] m_fr: control thr appears twice'; }
truth $M "a term without a control (a constant) and a control given twice in a row are refused, each with its line" $?
# a vane's lift with a component along its duct's axis is taken as given
"$ev" --aircraft single-duct --set vane.pitch.lift=-0.6,0,0.8 --state 0,0,0,0,0,0,0,0,0,0,0,-10,1800 \
    --control 0,0.1,0,0.5 --breakdown --format csv > "$tmp/lift.csv" 2> /dev/null \
    && awk -F, '$2 == "vane_pitch" && $3 == "Fx_N" { x = $4 } $2 == "vane_pitch" && $3 == "Fz_N" { z = $4 } END { exit !(x < 0 && z > 0) }' "$tmp/lift.csv"
truth $M "a component along the duct's axis is allowed and acts along the axis too" $?
# the reaction torque: shaft power over rotor speed (1800 W / 900 rad/s =
# 2 N m; the air's power, efficiency 0.65, would give 1.3)
claim $M "the shaft power's share, not the air's" 2 1e-12 \
    "$("$ev" --aircraft single-duct --state 0,0,0,0,0,0,0,0,0,0,0,-10,1800 --control 0,0,0,0.5 --breakdown --format csv 2> /dev/null \
       | awk -F, '$2 == "duct_fan_rotor_torque" && $3 == "Mz_Nm" { print ($4 < 0 ? -$4 : $4) }')"
# the mixer's units: 20 deg of pitch vane per unit of throttle at thr 0.5
# is eta = 10 deg; 0.01 of throttle per deg of eta at eta 0.1 rad is
# 0.0573 of throttle (the same loads, the same engine power rate)
sd=$src/studies/aircraft/single-duct.ini
X=0,0,0,0,0,0,0,0,0,0,0,-10,1800
sed 's/^pitch = eta$/pitch = eta + 20 * thr/' "$sd" > "$tmp/mixv.ini"
sed 's/^engine = thr$/engine = thr + 0.01 * eta/' "$sd" > "$tmp/mixe.ini"
a=$("$ev" --aircraft "$tmp/mixv.ini" --state $X --control 0,0,0,0.5 --breakdown --format csv 2> /dev/null | grep 'vane_pitch,F')
b=$("$ev" --aircraft single-duct --state $X --control 0,0.17453292519943295,0,0.5 --breakdown --format csv 2> /dev/null | grep 'vane_pitch,F')
c=$("$ev" --aircraft "$tmp/mixe.ini" --state $X --control 0,0.1,0,0.5 --format csv 2> /dev/null | cut -d, -f14)
d=$("$ev" --aircraft single-duct --state $X --control 0,0.1,0,0.5572957795130823 --format csv 2> /dev/null | cut -d, -f14)
[ -n "$a" ] && [ "$a" = "$b" ] && [ -n "$c" ] && [ "$c" = "$d" ]
truth $M "a vane row's coefficient of a fraction control (a throttle-like one) times pi/180, an engine row's coefficient of an angle control times 180/pi" $?

# the quick start: study installs what the study needs (no help2man,
# parallel, pandas, Octave: the tests' packages), test adds those, both
# without recommends; apt's output goes to a log shown when a step fails
# (an apt-get that fails its install, a dpkg-query that finds nothing and
# a sudo that runs its command, first on PATH: the quick start stops
# before it builds anything)
mkdir -p "$tmp/bin"
printf '#!/bin/sh\nexit 1\n' > "$tmp/bin/dpkg-query"
printf '#!/bin/sh\nexec "$@"\n' > "$tmp/bin/sudo"
printf '#!/bin/sh\necho "apt-get $*" >> "%s/apt.args"\necho "Reading package lists... (apt noise)"\n[ "$1" = update ] || { echo "E: Unable to locate package (apt noise)"; exit 100; }\n' "$tmp" > "$tmp/bin/apt-get"
chmod +x "$tmp/bin/dpkg-query" "$tmp/bin/sudo" "$tmp/bin/apt-get"
st=0
study=$(sh "$src/quickstart" packages study)
tst=$(sh "$src/quickstart" packages test)
for p in help2man parallel python3-pandas octave; do
    case " $study " in *" $p "*) st=1; echo "quickstart study installs $p" >&2 ;; esac
    case " $tst " in *" $p "*) ;; *) st=1; echo "quickstart test does not install $p" >&2 ;; esac
done
case " $study " in *" gnuplot-nox "*) ;; *) st=1 ;; esac
for w in study test; do
    rm -f "$tmp/apt.args"
    r=0; PATH="$tmp/bin:$PATH" TMPDIR="$tmp" sh "$src/quickstart" $w > "$tmp/qs.out" 2> "$tmp/qs.err" || r=$?
    want=$(sh "$src/quickstart" packages $w)
    [ "$r" -ne 0 ] && [ ! -s "$tmp/qs.out" ] \
        && [ "$(sed -n 1p "$tmp/qs.err")" = "quickstart: apt-get update" ] \
        && [ "$(sed -n 2p "$tmp/qs.err")" = "quickstart: installing $want" ] \
        && sed -n 3p "$tmp/qs.err" | grep -q "^quickstart: failed: installing .*kept in $tmp/quickstart-apt\." \
        && grep -q "Unable to locate package (apt noise)" "$tmp/qs.err" \
        && [ "$(grep -c 'apt noise' "$tmp/qs.err")" -eq 3 ] \
        && grep -q "^apt-get install -y -q --no-install-recommends $want\$" "$tmp/apt.args" \
        || { st=1; echo "quickstart $w: status $r, $(cat "$tmp/qs.err") $(cat "$tmp/apt.args")" >&2; }
done
truth README.md "\`./quickstart study\` installs only what the study needs" $st
# the study's p11-original table shows the saturated points (a table cut
# at 120 characters lost the status column)
sh "$src/studies/fig12/run.sh" "$build" "$tmp/fig12" > "$tmp/fig12.out" 2> /dev/null
sed -n '/^p11-original/,/^$/p' "$tmp/fig12.out" | awk '$1 == 12 { a = $NF } $1 == 13 { b = $NF } END { exit !(a == "converged" && b == "saturated") }'
truth README.md "p11-original (ducts high, where the pitch vane saturates)" $?

# the benchmark scripts refuse what they cannot time (bench/fit.sh run
# without its arguments printed timings of an empty command and exited 0)
st=0
for s in fit.sh outputs.sh; do
    sh "$src/bench/$s" > "$tmp/bench.out" 2> "$tmp/bench.err" </dev/null; r=$?
    [ "$r" -eq 2 ] && [ ! -s "$tmp/bench.out" ] && grep -q "usage" "$tmp/bench.err" || { st=1; echo "bench/$s without arguments: status $r" >&2; }
done
for a in "" "3" "x $trim" "2 false" "2 $trim --pitch 200"; do
    bash "$src/bench/process.sh" $a > "$tmp/bench.out" 2> /dev/null; r=$?
    [ "$r" -eq 2 ] && [ ! -s "$tmp/bench.out" ] || { st=1; echo "bench/process.sh $a: status $r" >&2; }
done
bash "$src/bench/compare.sh" 2 > /dev/null 2>&1; [ $? -eq 2 ] || st=1
truth README.md "each script refuses (status 2, no timing) when an argument is missing or a timed run fails" $st
finish
