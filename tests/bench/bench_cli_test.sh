#!/bin/sh
# gvdx bench: bad input is exit 2 with a message naming the option; nothing is written.
gvdx="$1"
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
fail=0
expect() {  # expect CODE NEEDLE ARGS...
  code=$1 needle=$2
  shift 2
  "$gvdx" bench --out "$tmp/out" --no-reference "$@" >"$tmp/stdout" 2>"$tmp/stderr"
  rc=$?
  if [ "$rc" != "$code" ] || ! grep -q -- "$needle" "$tmp/stderr"; then
    echo "FAIL: gvdx bench $*: exit $rc (want $code), stderr:"; cat "$tmp/stderr"
    fail=1
  fi
}
mkdir -p "$tmp/empty"
expect 2 "no-such-env" --envs no-such-env --methods nearest
expect 2 "no-such-method" --envs env-1 --methods nearest,no-such-method
expect 2 "--trials" --envs env-1 --methods nearest --trials 0
expect 2 "--jobs" --envs env-1 --methods nearest --jobs 0
expect 2 "--trials" --envs env-1 --methods nearest --trials abc
expect 2 "no \*.yaml" --maps "$tmp/empty" --methods nearest
expect 2 "no such folder" --maps "$tmp/missing" --methods nearest
expect 2 "exclude" --maps "$tmp/empty" --envs env-1 --methods nearest
expect 2 "nosuch" --envs env-1 --methods nearest --set nosuch.key=1
[ -e "$tmp/out/runs.csv" ] && { echo "FAIL: bad input wrote runs.csv"; fail=1; }
exit $fail
