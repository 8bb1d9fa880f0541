#!/bin/sh
# Four layouts of the same ducted-fan physics (doc/aircraft-files.md,
# "Explicit layouts"): the jetpack p11 (twin form), a single-duct UAV, a
# tandem twin and a quad of electric fans (studies/aircraft).  For each:
# the 6-DOF trim from hover to 20 m/s (every control solved, so that the
# asymmetric ones trim too), the modes at hover and 10 m/s, and a
# comparison table across the four.
# Usage: sh studies/layouts/run.sh [BUILD_DIR] [OUT_DIR]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-build}
out=${2:-$build/studies/layouts}
mkdir -p "$out"
layouts="p11 single-duct tandem quad"
for a in $layouts; do
    "$build/apps/jp-trim" --aircraft "$a" --speed 0:20:1 --climb 0 --format csv > "$out/$a-trim.csv"
    "$build/apps/jp-lin" --aircraft "$a" --speed 0:10:10 --climb 0 --print modes --format csv \
        > "$out/$a-modes.csv" 2> /dev/null
done
# The comparison: per layout its hover (throttle, power per mass, the
# least stable root and its mode) and 10 m/s (pitch-down, the pitch
# control by its trim column, eta_deg in deg or a throttle differential
# dpitch, the power, the least stable root).
{
    echo "layout,ducts,engines,vanes,mass_kg,hover_throttle,hover_power_W_per_kg,hover_max_re_1ps,hover_max_re_mode,pitch_down_10mps_deg,pitch_control,pitch_control_10mps,power_10mps_W_per_kg,max_re_10mps_1ps,max_re_10mps_mode"
    for a in $layouts; do
        list=$("$build/apps/jp-eval" --aircraft "$a" --list)
        nd=$(printf '%s\n' "$list" | sed -n 's/^# \([0-9]*\) ducts.*/\1/p')
        ne=$(printf '%s\n' "$list" | sed -n 's/^# \([0-9]*\) engines.*/\1/p')
        nv=$(printf '%s\n' "$list" | sed -n 's/^# \([0-9]*\) vanes.*/\1/p')
        mass=$(sed -n 's/^mass *= *\([0-9.]*\).*/\1/p' "$here/../aircraft/$a.ini")
        awk -F, -v a="$a" -v nd="$nd" -v ne="$ne" -v nv="$nv" -v mass="$mass" '
            FNR == 1 { file++; for (k = 1; k <= NF; k++) col[file, $k] = k; if (file == 1) cname = $3; next }
            file == 1 && $col[1, "airspeed_mps"] == 0 { thr0 = $col[1, "throttle"]; p0 = $col[1, "engine_power_kW"] }
            file == 1 && $col[1, "airspeed_mps"] == 10 { pd10 = $col[1, "pitch_down_deg"]; c10 = $3; p10 = $col[1, "engine_power_kW"] }
            file == 2 { v = $col[2, "airspeed_mps"]; re = $col[2, "re_1ps"]
                        if (!(v in best) || re > best[v]) { best[v] = re; mode[v] = $col[2, "mode"] } }
            END { printf "%s,%s,%s,%s,%s,%s,%.6g,%.6g,%s,%.6g,%s,%.6g,%.6g,%.6g,%s\n", a, nd, ne, nv, mass,
                         thr0, 1000 * p0 / mass, best[0], mode[0], pd10, cname, c10, 1000 * p10 / mass, best[10], mode[10] }
        ' "$out/$a-trim.csv" "$out/$a-modes.csv"
    done
} > "$out/compare.csv"
. "$here/../draw.sh"
draw "$here/layouts.gp" "$out/layouts" 1500,900 10 "dir='$out'"
echo "Written: $out/ (LAYOUT-trim.csv, LAYOUT-modes.csv, compare.csv, layouts.{png,svg})"
