#!/bin/sh
# The writers as a whole process, best of N runs, each into a new
# directory (replacing files is the file system's slower path: ext4
# writes a file renamed over another back at once) removed after the run
# and outside its time: issue 14's two commands,
#   jp-lin -o DIR --speed 0:28:0.1          (281 points, 1,128 files)
#   jp-sim --controller attitude --command fig13 --duration 60
#          --output-step 0.01 -o h.csv      (6,001 rows of 35 columns)
# Usage: outputs.sh N JP_LIN JP_SIM COMMAND_CSV
set -e
n=$1 lin=$2 sim=$3 cmd=$4
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
best() { # name, then the command with OUT where the output goes
    name=$1
    shift
    b=
    i=0
    while [ $i -lt "$n" ]; do
        rm -rf "$dir/out"
        mkdir "$dir/out"
        sync # the last run's files written back and removed: not in this run's time
        t0=$(date +%s%N)
        "$@" > /dev/null 2>&1
        t1=$(date +%s%N)
        dt=$(( (t1 - t0) / 1000 ))
        if [ -z "$b" ] || [ "$dt" -lt "$b" ]; then b=$dt; fi
        i=$((i + 1))
    done
    echo "$name: $((b / 1000)).$(printf '%03d' $((b % 1000))) ms (best of $n runs, whole process)"
}
best "jp-lin -o DIR --speed 0:28:0.1" "$lin" -o "$dir/out/lin" --speed 0:28:0.1
best "jp-sim --controller attitude (fig13, 60 s) --output-step 0.01 -o h.csv" \
    "$sim" --controller attitude --command "$cmd" --duration 60 --output-step 0.01 \
    -o "$dir/out/h.csv"
echo "(60 s of flight: the real-time factor is 60 s over the jp-sim time)"
