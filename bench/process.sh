#!/bin/bash
# Whole-process wall time of an app run, best of N runs, in ms, and the
# same for a process that does nothing (/bin/true: what starting any
# process costs on this machine, part of every figure).  bash's
# $EPOCHREALTIME: no clock process inside the interval.
# Usage: process.sh N COMMAND [ARGS...]
# PREP, when set, is a shell command run before each run, outside its time.
# A run that fails is no timing: it is an error (status 2), as are a
# missing N or COMMAND.
usage() { echo "process.sh: $1 (usage: process.sh N COMMAND [ARGS...])" >&2; exit 2; }
[ $# -ge 2 ] || usage "expected a run count and a command"
[[ $1 =~ ^[1-9][0-9]*$ ]] || usage "N must be a positive integer, got '$1'"
n=$1
shift
command -v "$1" > /dev/null || usage "no command '$1'"
best_of() { # the best of n runs of "$@", in us
    local best= i dt t0 t1 rc
    for ((i = 0; i < n; i++)); do
        [ -z "${PREP:-}" ] || sh -c "$PREP"
        t0=$EPOCHREALTIME
        rc=0
        "$@" > /dev/null 2>&1 || rc=$?
        t1=$EPOCHREALTIME
        if [ "$rc" -ne 0 ]; then
            echo "process.sh: $* exits $rc (not timed; run it alone to see why)" >&2
            return 2
        fi
        dt=$(( 10#${t1/./} - 10#${t0/./} ))
        if [ -z "$best" ] || [ "$dt" -lt "$best" ]; then best=$dt; fi
    done
    echo "$best"
}
ms() { printf '%d.%03d' $(( $1 / 1000 )) $(( $1 % 1000 )); }
b=$(best_of "$@") || exit 2
t=$(PREP= best_of /bin/true) || exit 2
echo "$(basename "$1") ${*:2}: $(ms "$b") ms (best of $n runs, whole process; /bin/true: $(ms "$t") ms)"
