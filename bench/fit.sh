#!/bin/sh
# Time of jp-fit (whole process, best of 3) on synthetic data of the true
# aircraft of studies/identification: the trim fit (3 free parameters, 31
# trims) and the flight fit (3 free parameters, the 60 s Figure-13 flight at
# 100 Hz) by output error, by equation error, and by output error from the
# equation-error start.  Usage: fit.sh JP_TRIM JP_SIM JP_FIT FIG13_COMMANDS
# (a missing or wrong argument, or a run that fails, is an error: status 2,
# never a timing of nothing)
set -eu
usage() { echo "fit.sh: $1 (usage: fit.sh JP_TRIM JP_SIM JP_FIT FIG13_COMMANDS)" >&2; exit 2; }
[ $# -eq 4 ] || usage "expected 4 arguments, got $#"
for a in "$1" "$2" "$3"; do [ -x "$a" ] && [ -f "$a" ] || usage "$a is no executable file"; done
[ -f "$4" ] && [ -r "$4" ] || usage "$4 is no readable command file"
trim=$1
sim=$2
fit=$3
cmd=$4
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
set_true="--set duct.position.z=0.30 --set vane.pitch.area=0.07 --set duct.cp_height_max=0.8"
free="--free duct.position.z --free vane.pitch.area --free duct.cp_height_max"
"$trim" $set_true --format csv -o "$tmp/t.csv" 2> /dev/null
"$sim" $set_true --command "$cmd" --duration 60 --output-step 0.01 -o "$tmp/f.csv" > /dev/null
bash "$(dirname "$0")/process.sh" 3 "$fit" $free --trim-data "$tmp/t.csv" --sigma eta_deg=0.5 --sigma airspeed_mps=0.3 --sigma throttle=0.005
bash "$(dirname "$0")/process.sh" 3 "$fit" $free --controller attitude --flight-data "$tmp/f.csv" --columns theta_deg,q_radps,eta_deg --sigma theta_deg=0.2 --sigma q_radps=0.01 --sigma eta_deg=0.5
# the same flight by equation error (every state recorded, no simulation),
# and output error started from it
bash "$(dirname "$0")/process.sh" 3 "$fit" $free --flight-data "$tmp/f.csv" --method equation-error
bash "$(dirname "$0")/process.sh" 3 "$fit" $free --controller attitude --flight-data "$tmp/f.csv" --columns theta_deg,q_radps,eta_deg --sigma theta_deg=0.2 --sigma q_radps=0.01 --sigma eta_deg=0.5 --method equation-error+output-error --sigma ee:u_dot_mps2=0.01 --sigma ee:w_dot_mps2=0.01 --sigma ee:q_dot_radps2=0.01
