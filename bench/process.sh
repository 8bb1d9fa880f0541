#!/bin/bash
# Whole-process wall time of an app run, best of N runs, in ms, and the
# same for a process that does nothing (/bin/true: what starting any
# process costs on this machine, part of every figure).  bash's
# $EPOCHREALTIME: no clock process inside the interval.
# Usage: process.sh N COMMAND [ARGS...]
# PREP, when set, is a shell command run before each run, outside its time.
n=$1
shift
best_of() { # the best of n runs of "$@", in us
    local best= i dt t0 t1
    for ((i = 0; i < n; i++)); do
        [ -z "${PREP:-}" ] || sh -c "$PREP"
        t0=$EPOCHREALTIME
        "$@" > /dev/null 2>&1
        t1=$EPOCHREALTIME
        dt=$(( 10#${t1/./} - 10#${t0/./} ))
        if [ -z "$best" ] || [ "$dt" -lt "$best" ]; then best=$dt; fi
    done
    echo "$best"
}
ms() { printf '%d.%03d' $(( $1 / 1000 )) $(( $1 % 1000 )); }
b=$(best_of "$@")
t=$(PREP= best_of /bin/true)
echo "$(basename "$1") ${*:2}: $(ms "$b") ms (best of $n runs, whole process; /bin/true: $(ms "$t") ms)"
