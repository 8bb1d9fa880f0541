#!/bin/sh
# Runs every libFuzzer harness of tests/fuzz: first over its committed
# corpus (the reproducers of every bug found so far: a regression test),
# then for SECONDS of fuzzing from those seeds and the aircraft files.
# Nothing is written outside a temporary directory.  Exits non-zero on the
# first crash, hang, sanitizer report or accepted garbage.
# Usage: sh tests/fuzz/run.sh BUILD_FUZZ_DIR [SECONDS]   (default 30 s each)
# A longer run: sh tests/fuzz/run.sh build-fuzz 3600
set -eu
build=$(cd "$1" && pwd)
secs=${2:-30}
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
status=0
for h in aircraft set range eval simcmd numfmt datafile hq_criteria; do
    bin="$build/tests/fuzz/fuzz_$h"
    [ -x "$bin" ] || { echo "run.sh: $bin not built (configure with -Dfuzz=true, CC=clang)" >&2; exit 2; }
    work="$tmp/$h"
    mkdir -p "$work/corpus"
    cp "$here/corpus/$h"/* "$work/corpus/"
    [ "$h" = aircraft ] && cp "$src"/studies/aircraft/*.ini "$src"/tests/aircraft/*.ini "$work/corpus/"
    echo "== fuzz_$h: regression over $(ls "$here/corpus/$h" | wc -l) committed inputs"
    if ! (cd "$work" && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
            "$bin" -artifact_prefix="$work/" "$here/corpus/$h"/* > "$work/regress.log" 2>&1); then
        tail -n 30 "$work/regress.log"
        status=1
        continue
    fi
    echo "== fuzz_$h: $secs s"
    if ! (cd "$work" && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
            "$bin" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 -max_len=8192 \
            -artifact_prefix="$work/" "$work/corpus" > "$work/fuzz.log" 2>&1); then
        tail -n 40 "$work/fuzz.log"
        for a in "$work"/crash-* "$work"/timeout-* "$work"/leak-* "$work"/oom-*; do
            [ -f "$a" ] && { echo "reproducer $(basename "$a"):"; od -c "$a" | head -n 20; }
        done
        status=1
    else
        grep -E '^#[0-9]+.*DONE|stat::number_of_executed_units' "$work/fuzz.log" | tail -n 1
    fi
done
exit $status
