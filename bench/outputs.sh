#!/bin/sh
# The writers as a whole process, best of N runs (process.sh), each into
# a new directory (replacing files is the file system's slower path: ext4
# writes a file renamed over another back at once), the last run's files
# removed and synced outside the time: issue 14's two commands,
#   jp-lin -o DIR --speed 0:28:0.1          (281 points, 1,128 files)
#   jp-sim --controller attitude --command fig13 --duration 60
#          --output-step 0.01 -o h.csv      (6,001 rows of 35 columns)
# Usage: outputs.sh N JP_LIN JP_SIM COMMAND_CSV
set -eu
[ $# -eq 4 ] || { echo "outputs.sh: expected 4 arguments, got $# (usage: outputs.sh N JP_LIN JP_SIM COMMAND_CSV)" >&2; exit 2; }
n=$1 lin=$2 sim=$3 cmd=$4
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
here=$(dirname "$0")
export PREP="rm -rf '$dir/out' && mkdir '$dir/out' && sync"
bash "$here/process.sh" "$n" "$lin" -o "$dir/out/lin" --speed 0:28:0.1
bash "$here/process.sh" "$n" "$sim" --controller attitude --command "$cmd" --duration 60 \
    --output-step 0.01 -o "$dir/out/h.csv"
echo "(60 s of flight: the real-time factor is 60 s over the jp-sim time)"
