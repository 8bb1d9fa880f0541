#!/bin/sh
# The paper's attitude controller against jp-design's LQR schedule (Bryson's
# rule weights, the default design; doc/controller-files.md), on p11 from
# hover to 28 m/s and on the quad from hover to 20 m/s: the closed-loop
# roots across the envelope (jp-lin --closed-loop, the derivatives
# excluded), the ADS-33E-PRF-defined bandwidth, phase delay and heave fit
# (jp-lin --hq), and the Figure-13 pitch command (studies/fig13/command.csv)
# flown by each: tracking error theta - theta_cmd (RMS, peak) and the peak
# pitch control (p11: eta, deg; the quad: the throttle differential dpitch).
# Usage: sh studies/control-design/run.sh [BUILD_DIR] [OUT_DIR]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-build}
out=${2:-$build/studies/control-design}
mkdir -p "$out"
apps="$build/apps"
cmd="$here/../fig13/command.csv"
for a in p11 quad; do
    if [ $a = p11 ]; then speeds=0:28:2; else speeds=0:20:2; fi
    "$apps/jp-design" --aircraft $a --speed $speeds -o "$out/$a-lqr.ini" --json "$out/$a-lqr.json" > "$out/$a-lqr.txt"
    for c in attitude lqr; do
        if [ $c = lqr ]; then ctl="$out/$a-lqr.ini"; else ctl=attitude; fi
        "$apps/jp-lin" --aircraft $a --closed-loop "$ctl" --speed $speeds --print modes --format csv > "$out/$a-$c-modes.csv"
        "$apps/jp-lin" --aircraft $a --closed-loop "$ctl" --hq --speed $speeds --format csv > "$out/$a-$c-hq.csv"
        "$apps/jp-sim" --aircraft $a --controller "$ctl" --command "$cmd" --duration 60 --output-step 0.01 \
            -o "$out/$a-$c-fig13.csv" > "$out/$a-$c-fig13.txt" 2>&1
    done
done
# the takeoff (studies/takeoff, its options) with the LQR schedule: the file
# has no climb-rate channel (README); the status line says how it ends
for a in p11 quad; do
    "$apps/jp-sim" --aircraft $a --controller "$out/$a-lqr.ini" --on-ground --command "$here/../takeoff/command.csv" \
        --duration 60 --tolerance 1e-6 -o "$out/$a-lqr-takeoff.csv" > "$out/$a-lqr-takeoff.txt" 2>&1 || true
done
# per aircraft, controller and airspeed: the least stable closed-loop root
# and its mode
{
    echo "aircraft,controller,airspeed_mps,max_re_1ps,mode"
    for a in p11 quad; do
        for c in attitude lqr; do
            awk -F, -v a=$a -v c=$c 'NR > 1 { v = $1; if (!(v in best) || $6 > best[v]) { best[v] = $6; mode[v] = $3 }
                                              if (!(v in seen)) { seen[v] = 1; order[++n] = v } }
                END { for (i = 1; i <= n; i++) printf "%s,%s,%s,%.6g,%s\n", a, c, order[i], best[order[i]], mode[order[i]] }' \
                "$out/$a-$c-modes.csv"
        done
    done
} > "$out/roots.csv"
# the summary: the envelope's least stable root, the hover's and the top
# speed's pitch bandwidth and phase delay, the hover's heave fit, the
# Figure-13 flight's tracking error (RMS and peak over the 60 s, peak over
# the slow commands of the first 30 s), the time to 63 % of the -15 deg
# step at 44.2 s, and the peak pitch control
{
    echo "aircraft,controller,envelope_max_re_1ps,pitch_bw_hover_radps,pitch_bw_top_radps,pitch_tau_p_hover_s,roll_bw_hover_radps,heave_T_hover_s,heave_tau_hover_s,fig13_status,fig13_rms_err_deg,fig13_peak_err_deg,fig13_slow_peak_err_deg,fig13_t63_s,fig13_peak_pitch_control,pitch_control"
    for a in p11 quad; do
        for c in attitude lqr; do
            env=$(awk -F, -v a=$a -v c=$c 'NR > 1 && $1 == a && $2 == c { if (m == "" || $4 > m) m = $4 } END { print m }' "$out/roots.csv")
            hq=$(awk -F, 'NR == 1 { for (k = 1; k <= NF; k++) i[$k] = k; next }
                { if (!h) { h = 1; bw0 = $i["pitch_bw_radps"]; tp = $i["pitch_tau_p_s"]; rb = $i["roll_bw_radps"]; T = $i["heave_T_s"]; tau = $i["heave_tau_s"] }
                  bwn = $i["pitch_bw_radps"] }
                END { printf "%.4g,%.4g,%.4g,%.4g,%.4g,%.4g", bw0, bwn, tp, rb, T, tau }' "$out/$a-$c-hq.csv")
            st=$(sed -n 's/^\([a-z]*\): .*/\1/p' "$out/$a-$c-fig13.txt" | head -1)
            fl=$(awk -F, 'NR == 1 { for (k = 1; k <= NF; k++) i[$k] = k; pc = ("eta_deg" in i) ? i["eta_deg"] : i["dpitch"]; name = $pc; next }
                { e = $i["theta_deg"] - $i["cmd_pitch_deg"]; s += e * e; n++; if (e < 0) e = -e; if (e > pk) pk = e
                  if ($1 <= 30 && e > ps) ps = e
                  if ($1 >= 44.2 && t63 == "" && $i["theta_deg"] <= -15 * (1 - exp(-1))) t63 = $1 - 44.2
                  x = $pc; if (x < 0) x = -x; if (x > px) px = x }
                END { printf "%.4g,%.4g,%.4g,%.3g,%.4g,%s", sqrt(s / n), pk, ps, t63, px, name }' "$out/$a-$c-fig13.csv")
            echo "$a,$c,$env,$hq,$st,$fl"
        done
    done
} > "$out/summary.csv"
. "$here/../draw.sh"
draw "$here/control-design.gp" "$out/control-design" 1500,1100 10 "dir='$out'"
echo "Written: $out/ (AIRCRAFT-lqr.{ini,json,txt}, AIRCRAFT-CONTROLLER-{modes,hq,fig13}.csv, AIRCRAFT-lqr-takeoff.{csv,txt}, roots.csv, summary.csv, control-design.{png,svg})"
