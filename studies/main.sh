#!/bin/sh
# The main study of the quick start: the evaluation of the model at the
# closed-form hover point of p11 (all 13 derivatives ~0).
# Usage: sh studies/main.sh [BUILD_DIR]
set -eu
build=${1:-build}
echo "p11 at the closed-form hover point (10 m above ground): the 13 state derivatives"
"$build/apps/jp-eval" --aircraft p11 --hover 10
