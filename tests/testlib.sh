# Shared by the shell tests: counters, a scratch directory removed on exit,
# and the closing line that meson and CI read ("N passed, N failed").
pass=0
fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*" >&2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# bounded BIN ARGS...: BIN run in at most 1 GB of memory and 20 s, for the
# endless inputs (/dev/zero): by ulimit -v, or for a build with
# AddressSanitizer (whose terabytes of reserved address space ulimit -v
# would stop at its start) by its own limits on the resident size and on
# one allocation
bounded() {
    if grep -q __asan_init "$1" 2> /dev/null; then
        ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}hard_rss_limit_mb=1000:malloc_limit_mb=1000" \
            timeout 20 "$@"
    else
        (ulimit -v 1000000; exec timeout 20 "$@")
    fi
}
finish() {
    echo "$pass passed, $fail failed"
    [ "$fail" -eq 0 ]
}
# csv_near A B TOL: the same lines and fields, the numbers within TOL of
# max(1, |a|, |b|) (the text fields, and the line and field counts, equal).
# For two computations of the same trims by different paths, as a sweep's
# (its curve started from the base aircraft's trim) and jp-trim's (cold):
# both stop at residuals of at most 1e-9, so they agree to about that, not
# bit for bit.
csv_near() {
    awk -F, -v tol="$3" 'function num(s) { return s ~ /^-?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$/ }
        FNR == NR { a[FNR] = $0; n = FNR; next }
        { if (!(FNR in a)) { bad = 1; exit } m = split(a[FNR], f, ",")
          if (m != NF) { bad = 1; exit }
          for (k = 1; k <= NF; k++) {
              if (f[k] == $k) continue
              if (!num(f[k]) || !num($k)) { bad = 1; exit }
              s = 1; x = f[k] + 0; y = $k + 0
              if (x > s) s = x; if (-x > s) s = -x; if (y > s) s = y; if (-y > s) s = -y
              d = x - y; if (d < 0) d = -d
              if (d > tol * s) { bad = 1; exit } } }
        END { exit bad || FNR != n }' "$1" "$2"
}
