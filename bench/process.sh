#!/bin/sh
# Whole-process wall time of an app run, best of N runs, in ms.
# Usage: process.sh N COMMAND [ARGS...]
# PREP, when set, is a shell command run before each run, outside its time.
n=$1
shift
best=
i=0
while [ $i -lt "$n" ]; do
    [ -z "${PREP:-}" ] || sh -c "$PREP"
    t0=$(date +%s%N)
    "$@" > /dev/null 2>&1
    t1=$(date +%s%N)
    dt=$(( (t1 - t0) / 1000 ))
    if [ -z "$best" ] || [ "$dt" -lt "$best" ]; then best=$dt; fi
    i=$((i + 1))
done
echo "$(basename "$1") $(echo "$*" | cut -d' ' -f2-): $((best / 1000)).$(printf '%03d' $((best % 1000))) ms (best of $n runs, whole process)"
