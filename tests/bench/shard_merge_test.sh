#!/usr/bin/env bash
# gvdx bench --shard K/N and gvdx bench merge: the merge of 3 shards (two sharing a folder, one
# in its own) is the unsharded bench, byte for byte where the bench is deterministic; a missing
# shard or a broken run is named, exit 1, and the rest is still written.
# What is compared, and why the rest cannot be: compare_bench.py.
# usage: shard_merge_test.sh path/to/gvdx
set -u
G="$1"
T="$(mktemp -d)"; trap 'rm -rf "$T"' EXIT
A=(--envs env-1,env-2 --methods gvd,nearest --trials 2 --deterministic --jobs 2
   --planning-pairs 2 --quiet)
fail() { echo "FAIL: $*"; exit 1; }
"$G" bench "${A[@]}" --out "$T/whole" || fail "unsharded bench"
"$G" bench "${A[@]}" --shard 0/3 --out "$T/shared" || fail "shard 0/3"
"$G" bench "${A[@]}" --shard 1/3 --out "$T/shared" || fail "shard 1/3"
"$G" bench "${A[@]}" --shard 2/3 --out "$T/own" || fail "shard 2/3"
[ -e "$T/shared/runs.csv" ] && fail "a shard wrote the whole bench's runs.csv"
for k in 0 1; do
  [ -s "$T/shared/bench-shard-$k-of-3.log" ] || fail "shard $k/3's log is missing (clobbered?)"
done
# 8 runs over 3 shards: 3, 3 and 2, run i in shard i mod 3.
python3 - "$T" <<'PY' || exit 1
import json, sys
t = sys.argv[1]
counts = [len(json.load(open(f"{t}/{d}/shard-{k}-of-3.json"))["runs"])
          for k, d in ((0, "shared"), (1, "shared"), (2, "own"))]
if counts != [3, 3, 2]:
    sys.exit(f"FAIL: runs per shard {counts}, want [3, 3, 2]")
PY
"$G" bench merge "$T/merged" "$T/shared" "$T/own" --quiet || fail "merge of all shards"

python3 "$(dirname "$0")/compare_bench.py" "$T/whole" "$T/merged" || exit 1
grep -q "^env-2,nearest,1,2,.*,finished," "$T/merged/runs.csv" || fail "runs.csv lacks a row"
[ -s "$T/merged/runs/env-2/nearest/trial-1/result.json" ] || fail "the merge did not copy the runs"

# A missing shard: named, exit 1, the other shards' runs still there and error rows for its own.
"$G" bench merge "$T/partial" "$T/shared" --quiet 2>"$T/stderr"
rc=$?
[ "$rc" = 1 ] || fail "merge without shard 2/3: exit $rc, want 1"
grep -q "shard 2/3 missing" "$T/stderr" || { cat "$T/stderr"; fail "stderr does not name shard 2/3"; }
grep -q "^env-1,gvd,0,1,.*,finished," "$T/partial/runs.csv" || fail "shard 0/3's run is not there"
grep -q "^env-1,gvd,2,.*error,.*shard 2/3 missing\|^env-1,nearest,0,1,.*,error,.*shard 2/3 missing" \
  "$T/partial/runs.csv" || { cat "$T/partial/runs.csv"; fail "no error row for shard 2/3's run"; }
[ -s "$T/partial/table.md" ] && [ -s "$T/partial/summary.json" ] || fail "partial reports missing"

# A run whose result.json is broken: named with its folder, exit 1.
cp -r "$T/own" "$T/broken"
printf '{' >"$T/broken/runs/env-1/nearest/trial-0/result.json"
"$G" bench merge "$T/m2" "$T/shared" "$T/broken" --quiet 2>"$T/stderr"
rc=$?
[ "$rc" = 1 ] || fail "merge with a broken run: exit $rc, want 1"
grep -q "env-1 nearest trial 0 failed: .*broken/runs/env-1/nearest/trial-0/result.json" "$T/stderr" ||
  { cat "$T/stderr"; fail "stderr does not name the broken run"; }

# Bad input is exit 2 naming it: shards of different benches, the same shard twice, no record.
"$G" bench "${A[@]/--deterministic/--seed=7}" --shard 2/3 --out "$T/other" ||
  fail "shard of another bench"
expect2() {  # expect2 NEEDLE ARGS...
  needle=$1; shift
  "$G" bench merge "$T/bad" "$@" --quiet 2>"$T/stderr"; rc=$?
  [ "$rc" = 2 ] && grep -q -- "$needle" "$T/stderr" ||
    { cat "$T/stderr"; fail "bench merge $*: exit $rc, want 2 naming '$needle'"; }
}
expect2 "another bench" "$T/shared" "$T/other"
expect2 "in both" "$T/own" "$T/broken"
expect2 "no shard record" "$T/whole"
expect2 "no such folder" "$T/nosuch"
echo "merge of 3 shards equals the unsharded bench; missing and broken shards named"
