#!/bin/sh
# The main study of the quick start: the paper's Figure 12 (level-flight
# trim of p11 and p11-original), table printed, CSV/PNG/SVG written.
# Usage: sh studies/main.sh [BUILD_DIR]
set -eu
exec sh "$(dirname "$0")/fig12/run.sh" "${1:-build}"
