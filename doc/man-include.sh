#!/bin/sh
# The help2man include file of an app's man page: its EXAMPLES, taken from
# the "Examples:" section of its --help, one unbroken line each in a no-fill
# block (help2man would fill them into one paragraph and the man reader
# hyphenate them: a command copied from the page would be wrong), and SEE
# ALSO (the other apps, the documentation).  Usage: man-include.sh APP OUT
set -eu
app=$1
out=$2
name=$(basename "$app")
tmp="$out.tmp.$$"
trap 'rm -f "$tmp"' EXIT
{
    echo "[=EXAMPLES]"
    echo ".nf"
    # the section's lines less their indent; roff escapes: a backslash as
    # \e, a minus as \- (a copyable ASCII minus, never a hyphen), \& before
    # a line's leading . or '
    "$app" --help | awk '/^Examples?:$/ { on = 1; next } on && /^  / { print substr($0, 3); next } on { exit }' |
        sed -e 's/\\/\\e/g' -e 's/-/\\-/g' -e "s/^\\([.']\\)/\\\\\\&\\1/"
    echo ".fi"
    echo "[SEE ALSO]"
    first=1
    for a in jp-eval jp-trim jp-lin jp-sweep jp-sim jp-fit jp-design; do
        [ "$a" = "$name" ] && continue
        [ $first -eq 1 ] || printf ',\n'
        printf '.BR %s (1)' "$(echo "$a" | sed 's/-/\\-/g')"
        first=0
    done
    printf '\n.PP\n'
    echo "The model, the aircraft files, the outputs and the architecture:"
    echo "\\%doc/model.md, \\%doc/aircraft\\-files.md, \\%doc/outputs.md and \\%doc/architecture.md"
    echo "of the jetpack sources, and their README.md."
} > "$tmp"
grep -q '^jp' "$tmp" || { echo "man-include.sh: $app --help has no Examples section" >&2; exit 1; }
mv "$tmp" "$out"
trap - EXIT
