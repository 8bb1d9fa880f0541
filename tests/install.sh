#!/bin/sh
# An install into a temporary prefix (DESTDIR) works as a user gets it:
# the apps run without LD_LIBRARY_PATH (they carry the library's code),
# find the installed aircraft files (not the source tree's), say so in
# --help and in the message for an unknown name, and tell their version.
# The Python package (when built: PYTHON is its interpreter, else empty)
# imports from the installed site-packages in a clean environment and
# finds the installed aircraft files.
# Usage: install.sh BUILD_DIR VERSION [PYTHON]
build=$1
version=$2
python=${3:-}
. "$(dirname "$0")/testlib.sh"

DESTDIR="$tmp/root" meson install -C "$build" --no-rebuild --quiet > "$tmp/log" 2>&1 \
    && ok || bad "meson install: $(cat "$tmp/log")"
bin=$(find "$tmp/root" -type f -name jp-trim | head -n 1)
[ -x "$bin" ] && ok || bad "no installed jp-trim"
bindir=$(dirname "$bin")
data=$(find "$tmp/root" -type d -path '*/share/jetpack/aircraft' | head -n 1)
[ -f "$data/p11.ini" ] && ok || bad "no installed aircraft files"
for app in jp-eval jp-trim jp-lin jp-sweep jp-sim jp-fit jp-design; do
    env -u LD_LIBRARY_PATH -u JETPACK_AIRCRAFT_PATH "$bindir/$app" --version > "$tmp/v" 2>&1 \
        && grep -qx "$app (jetpack) $version" "$tmp/v" && ok || bad "$app --version: $(cat "$tmp/v")"
done
# what each installed app loads (ldd: the whole closure): LAPACK and its
# BLAS only in the apps that solve eigenproblems, and SLICOT (Fortran) in
# jp-design, which solves the Riccati equation (README, doc/
# architecture.md); none of them loads libjetpack.so, GSL, inih or libcsv (linked
# statically)
for app in jp-eval jp-trim jp-lin jp-sweep jp-sim jp-fit jp-design; do
    env -u LD_LIBRARY_PATH ldd "$bindir/$app" > "$tmp/ldd" 2>&1 || bad "ldd $app: $(cat "$tmp/ldd")"
    ! grep -q 'not found' "$tmp/ldd" && ! grep -Eq 'libjetpack|libgsl|libinih|libcsv' "$tmp/ldd" && ok \
        || bad "$app loads: $(cat "$tmp/ldd")"
    case $app in
    jp-lin|jp-sweep) grep -q 'liblapack' "$tmp/ldd" && ok || bad "$app does not load LAPACK: $(cat "$tmp/ldd")" ;;
    jp-design) grep -q 'liblapack' "$tmp/ldd" && grep -q 'libslicot' "$tmp/ldd" && ok \
        || bad "$app does not load LAPACK and SLICOT: $(cat "$tmp/ldd")" ;;
    *) ! grep -Eq 'liblapack|libopenblas|libblas|libgfortran' "$tmp/ldd" && ok \
        || bad "$app loads LAPACK or BLAS: $(grep -E 'lapack|blas|fortran' "$tmp/ldd")" ;;
    esac
done
# runs, from the installed data directory
env -u LD_LIBRARY_PATH -u JETPACK_AIRCRAFT_PATH "$bindir/jp-trim" --pitch 10 --format csv > "$tmp/t.csv" 2> "$tmp/err" \
    && grep -q '^10,' "$tmp/t.csv" && ok || bad "installed jp-trim: $(cat "$tmp/err")"
env -u LD_LIBRARY_PATH -u JETPACK_AIRCRAFT_PATH "$bindir/jp-trim" --help > "$tmp/help" 2>&1
real=$(cd "$data" && pwd -P)
grep -qF "$real" "$tmp/help" && ! grep -q "studies/aircraft" "$tmp/help" && ok || bad "--help directories: $(grep -A3 'in order' "$tmp/help")"
st=0; env -u LD_LIBRARY_PATH -u JETPACK_AIRCRAFT_PATH "$bindir/jp-trim" --aircraft no-such > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -qF "$real/no-such.ini" "$tmp/err" && ! grep -q "studies/aircraft" "$tmp/err" \
    && ok || bad "unknown name: $(cat "$tmp/err")"
# the man pages are installed and read
for app in jp-eval jp-trim jp-lin jp-sweep jp-sim jp-fit jp-design; do
    page=$(find "$tmp/root" -name "$app.1" | head -n 1)
    [ -n "$page" ] && man -l "$page" > "$tmp/man" 2>&1 && grep -q "$app" "$tmp/man" && ! grep -q "studies/aircraft" "$tmp/man" \
        && ok || bad "man page of $app: $page"
done
# the Python package, installed beside the apps, in a clean environment
# (no PYTHONPATH of the build, no JETPACK_AIRCRAFT_PATH, another directory;
# a sanitizer build's runtimes kept preloaded, tests/meson.build)
if [ -n "$python" ]; then
    init=$(find "$tmp/root" -path '*/jetpack/__init__.py' | head -n 1)
    [ -f "$init" ] && ok || bad "no installed Python package jetpack"
    ext=$(find "$tmp/root" -path '*/jetpack/_jetpack*.so' | head -n 1)
    [ -f "$ext" ] && ok || bad "no installed extension module _jetpack"
    case $init in */site-packages/jetpack/__init__.py|*/dist-packages/jetpack/__init__.py) ok ;;
    *) bad "the package is not in a site-packages directory: $init" ;; esac
    site=$(dirname "$(dirname "$init")")
    mkdir "$tmp/elsewhere"
    (cd "$tmp/elsewhere" && env -i PATH=/usr/bin:/bin PYTHONPATH="$site" PYTHONDONTWRITEBYTECODE=1 \
        ${JETPACK_PY_PRELOAD:+LD_PRELOAD=$JETPACK_PY_PRELOAD ASAN_OPTIONS=detect_leaks=0} "$python" -c '
import jetpack, numpy as np
ac = jetpack.load("p11")
print(ac.path)
print(jetpack.__file__)
t = ac.trim_level(pitch_down_deg=[10])
print(t.status[0], repr(t.airspeed_mps[0]))
try:
    jetpack.load("no-such")
except FileNotFoundError as e:
    print(e)
') > "$tmp/py.out" 2>&1 && ok || bad "installed package: $(cat "$tmp/py.out")"
    sed -n 1p "$tmp/py.out" | grep -qxF "$real/p11.ini" && ok || bad "installed package's p11: $(cat "$tmp/py.out")"
    sed -n 2p "$tmp/py.out" | grep -qF "$site/jetpack/" && ok || bad "imported from: $(sed -n 2p "$tmp/py.out")"
    sed -n 3p "$tmp/py.out" | grep -q '^converged ' && ok || bad "installed trim: $(cat "$tmp/py.out")"
    grep -qF "$real/no-such.ini" "$tmp/py.out" && ! grep -q "studies/aircraft" "$tmp/py.out" && ok \
        || bad "installed package, unknown name: $(cat "$tmp/py.out")"
fi
# the figures' styles installed with the apps (share/jetpack/plots): every
# apps/plots/*.gp of the source, the same bytes; the installed jp-sweep
# draws with them (its DIR/plots.gp a copy of the installed style); one
# missing is a clear error before any work: status 2, the directories
# searched named (the installed one, not the source tree's), nothing
# written (skipped if a real installation at the configured place has it)
src=$(cd "$(dirname "$0")/.." && pwd)
plots=$(find "$tmp/root" -type d -path '*/share/jetpack/plots' | head -n 1)
[ -n "$plots" ] && [ "$(cd "$plots" && ls)" = "$(cd "$src/apps/plots" && ls *.gp)" ] && ok \
    || bad "installed styles: $(ls "$plots" 2>&1 | tr '\n' ' ') (apps/plots: $(cd "$src/apps/plots" && ls *.gp | tr '\n' ' '))"
for f in "$src"/apps/plots/*.gp; do
    cmp -s "$f" "$plots/$(basename "$f")" && ok || bad "installed style $(basename "$f") differs from apps/plots'"
done
run_inst() { env -u LD_LIBRARY_PATH -u JETPACK_AIRCRAFT_PATH -u JETPACK_PLOT_PATH "$@"; }
if command -v gnuplot > /dev/null; then
    run_inst "$bindir/jp-sweep" --param duct.position.z=0.1,0.3 --pitch 0:20:10 -o "$tmp/isw" --plot > /dev/null 2> "$tmp/err" \
        && [ -s "$tmp/isw/summary.png" ] && grep -q "a copy of sweep-maps.gp" "$tmp/isw/plots.gp" \
        && ok || bad "installed jp-sweep --plot: $(cat "$tmp/err")"
fi
realplots=$(cd "$plots" && pwd -P)
if [ ! -e "${plots#"$tmp/root"}/sweep-maps.gp" ]; then
    rm "$plots/sweep-maps.gp" "$plots/sim-history.gp" "$plots/lin-bode.gp"
    st=0; run_inst "$bindir/jp-sweep" --param duct.position.z=0.1,0.3 --pitch 0:20:10 -o "$tmp/isw2" --plot > /dev/null 2> "$tmp/err" || st=$?
    [ "$st" -eq 2 ] && [ ! -e "$tmp/isw2" ] && [ -z "$(ls "$tmp" | grep '^isw2')" ] \
        && grep -qF -- "--plot: the figure's style sweep-maps.gp is in none of the directories searched (" "$tmp/err" \
        && grep -qF "$realplots" "$tmp/err" && ! grep -q "apps/plots" "$tmp/err" \
        && ok || bad "installed jp-sweep --plot, no style: $st $(cat "$tmp/err")"
    st=0; run_inst "$bindir/jp-sim" --duration 1 -o "$tmp/ih.csv" --plot theta_deg > /dev/null 2> "$tmp/err" || st=$?
    [ "$st" -eq 2 ] && [ -z "$(ls "$tmp" | grep '^ih')" ] && grep -qF "sim-history.gp is in none" "$tmp/err" \
        && ok || bad "installed jp-sim --plot, no style: $st $(cat "$tmp/err")"
    st=0; run_inst "$bindir/jp-lin" --closed-loop attitude --hq --speed 0 -o "$tmp/il" > /dev/null 2> "$tmp/err" || st=$?
    [ "$st" -eq 2 ] && [ -z "$(ls "$tmp" | grep '^il')" ] && grep -qF -- "--hq: the figure's style lin-bode.gp is in none" "$tmp/err" \
        && ok || bad "installed jp-lin --hq, no style: $st $(cat "$tmp/err")"
fi
# the build tree's apps search the source tree
"$build/apps/jp-trim" --help | grep -q "studies/aircraft" && ok || bad "the build's jp-trim does not search the source tree"
finish
