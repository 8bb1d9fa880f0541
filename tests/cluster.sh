#!/bin/sh
# The GNU parallel recipe of studies/cluster runs a sharded sweep on the
# local cores and its merge equals the unsharded sweep byte for byte.
# Usage: cluster.sh JP_SWEEP SOURCE_DIR
sweep=$1
src=$2
. "$(dirname "$0")/testlib.sh"
command -v parallel > /dev/null || { bad "GNU parallel is not installed (the quick start installs it)"; finish; exit 1; }
args="--param duct.position.z=-0.2:0.2:0.1 --param vane.pitch.area=0.04,0.06,0.08 --pitch 0:30:5"
"$sweep" $args -o "$tmp/whole" > /dev/null 2>&1 && ok || bad "unsharded sweep"
sh "$src/studies/cluster/parallel.sh" "$sweep" 4 "$tmp/par" -- $args > "$tmp/log" 2>&1 && ok || bad "parallel.sh: $(cat "$tmp/log")"
for f in summary.csv trims.csv; do
    cmp -s "$tmp/whole/$f" "$tmp/par/$f" && ok || bad "merged $f differs from the unsharded sweep"
done
[ "$(wc -l < "$tmp/par/summary.csv")" -eq 16 ] && ok || bad "15 designs and a header expected"
# every shard 1..N exactly once, all of one N: a shard given twice, shard 1
# left out, or the shards of a 4-way split given as 3 are errors (merged
# silently into doubled or short tables before)
merge_err() { # expected text, shard directories
    want=$1; shift
    st=0; sh "$src/studies/cluster/merge.sh" "$tmp/m3" "$@" 2> "$tmp/err" || st=$?
    [ "$st" -eq 2 ] && grep -qF -- "$want" "$tmp/err" && [ ! -e "$tmp/m3/summary.csv" ] && ok || bad "merge $*: exit $st, $(cat "$tmp/err")"
}
merge_err "design 2 is in $tmp/par/shard2/summary.csv and in $tmp/par/shard2/summary.csv (a shard given twice?)"     "$tmp/par/shard1" "$tmp/par/shard2" "$tmp/par/shard2" "$tmp/par/shard3" "$tmp/par/shard4"
merge_err "0 of the shards carry the header: expected shard 1 exactly once" "$tmp/par/shard2" "$tmp/par/shard3" "$tmp/par/shard4"
merge_err "shard1/summary.csv holds designs 1 and 5: not a shard of 3" "$tmp/par/shard1" "$tmp/par/shard2" "$tmp/par/shard3"
merge_err "shard4/summary.csv starts at design 4: not a shard K <= N of 3 shards" "$tmp/par/shard4" "$tmp/par/shard2" "$tmp/par/shard1"
# the shards in any order merge the same
sh "$src/studies/cluster/merge.sh" "$tmp/m4" "$tmp/par/shard3" "$tmp/par/shard1" "$tmp/par/shard4" "$tmp/par/shard2" > /dev/null 2>&1 \
    && cmp -s "$tmp/whole/trims.csv" "$tmp/m4/trims.csv" && ok || bad "shards in another order"
# a missing shard is an error, not a short result
rm -rf "$tmp/par/shard3"
st=0; sh "$src/studies/cluster/merge.sh" "$tmp/m2" "$tmp/par/shard1" "$tmp/par/shard2" "$tmp/par/shard3" 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -q "shard3/summary.csv is missing" "$tmp/err" && ok || bad "missing shard: $st $(cat "$tmp/err")"
finish
