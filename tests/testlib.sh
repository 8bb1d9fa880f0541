# Shared by the shell tests: counters, a scratch directory removed on exit,
# and the closing line that meson and CI read ("N passed, N failed").
pass=0
fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*" >&2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
finish() {
    echo "$pass passed, $fail failed"
    [ "$fail" -eq 0 ]
}
