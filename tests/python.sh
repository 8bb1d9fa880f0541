#!/bin/sh
# The Python package's tests (tests/python/, pytest) with the interpreter
# the package is built for, the package from the build tree, and every
# file the tests write in this run's scratch directory.
# Usage: python.sh PYTHON BUILD_DIR SOURCE_DIR [pytest arguments]
py=$1
build=$2
src=$3
shift 3
. "$(dirname "$0")/testlib.sh"
cd "$tmp" || exit 1
# a sanitizer build's extension: its runtimes first (tests/meson.build)
if [ -n "${JETPACK_PY_PRELOAD:-}" ]; then
    export LD_PRELOAD="$JETPACK_PY_PRELOAD" ASAN_OPTIONS=detect_leaks=0
fi
PYTHONPATH="$build/python" PYTHONDONTWRITEBYTECODE=1 JETPACK_BUILD="$build" JETPACK_SOURCE="$src" \
    MPLBACKEND=Agg MPLCONFIGDIR="$tmp/mpl" HOME="$tmp" \
    "$py" -m pytest -q -p no:cacheprovider --basetemp "$tmp/pytest" --rootdir "$src/tests/python" \
    "$src/tests/python" "$@"
