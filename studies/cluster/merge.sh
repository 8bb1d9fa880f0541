#!/bin/sh
# Merges the shard directories of a sharded jp-sweep (--shard K/N -o DIR)
# into one summary.csv and trims.csv, byte for byte what the unsharded
# sweep writes: shard 1 carries the header, every row starts with its
# design number, and a stable numeric sort on it restores the order.
# The shards are checked first: every shard 1..N of one --shard K/N run
# exactly once, N the number of directories given (a shard missing, given
# twice, or of another split is an error, not a short or doubled result).
# Usage: sh merge.sh OUT_DIR SHARD_DIR...
set -eu
out=$1
shift
[ "$#" -ge 1 ] || { echo "merge.sh: give the output directory and the shard directories" >&2; exit 2; }
n=$#
for d in "$@"; do
    [ -f "$d/summary.csv" ] || { echo "merge.sh: $d/summary.csv is missing (did that shard fail?)" >&2; exit 2; }
done
# every shard K of one --shard K/N run, N the directories given, exactly
# once: shard 1 alone carries the header, shard K's designs are K, K + N,
# K + 2N ..., and together they are designs 1 to the last, each once
for d in "$@"; do set -- "$@" "$d/summary.csv"; shift; done
awk -F, -v n="$n" '
    function fail(msg) { print "merge.sh: " msg > "/dev/stderr"; exit 2 }
    FNR == 1 { f++; name[f] = FILENAME; first[f] = 0 }
    FNR == 1 && $1 == "design" { hdr++; hf = f; next }
    { d = $1 + 0
      if (d in seen) { if (!twice) twice = sprintf("design %d is in %s and in %s (a shard given twice?)", d, seen[d], FILENAME) }
      else seen[d] = FILENAME
      if (d > max) max = d
      if (!first[f]) first[f] = d
      else if (d - prev != n && !step) step = sprintf("%s holds designs %d and %d: not a shard of %d (give every shard of one --shard K/N run, N = %d here)", FILENAME, prev, d, n, n)
      prev = d }
    END { if (hdr != 1) fail(sprintf("%d of the shards carry the header: expected shard 1 exactly once", hdr + 0))
      if (first[hf] && first[hf] != 1) fail(sprintf("%s carries the header but starts at design %d: expected shard 1", name[hf], first[hf]))
      if (twice) fail(twice)
      for (k = 1; k <= f; k++) if (first[k] > n) fail(sprintf("%s starts at design %d: not a shard K <= N of %d shards (give every shard of one --shard K/N run)", name[k], first[k], n))
      if (step) fail(step)
      for (d = 1; d <= max; d++) if (!(d in seen)) fail(sprintf("design %d is in none of the shards: expected shards 1 to %d, each once", d, n)) }' "$@" || exit 2
for d in "$@"; do set -- "$@" "${d%/summary.csv}"; shift; done
mkdir -p "$out"
for f in summary.csv trims.csv; do
    for d in "$@"; do
        [ -f "$d/$f" ] || { echo "merge.sh: $d/$f is missing (did that shard fail?)" >&2; exit 2; }
    done
    # the header line (design,...) sorts first: a non-number is 0 to sort -n
    for d in "$@"; do cat "$d/$f"; done | LC_ALL=C sort -s -t, -k1,1n > "$out/$f.tmp.$$"
    mv "$out/$f.tmp.$$" "$out/$f"
done
echo "merged $# shards into $out/summary.csv and $out/trims.csv"
