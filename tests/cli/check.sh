# Sourced by the CLI tests: a temporary folder $T removed on exit, pass/fail counters, and
# check DESCRIPTION COMMAND...: the command must succeed. End a test with `check_summary`.
T="$(mktemp -d)"; trap 'rm -rf "$T"' EXIT
pass=0; fail=0
check() {
  local what="$1"; shift
  if "$@"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: $what"; fi
}
check_summary() {
  echo "$pass passed, $fail failed"
  [ "$fail" = 0 ]
}
