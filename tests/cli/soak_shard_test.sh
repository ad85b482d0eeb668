#!/usr/bin/env bash
# gvdx soak --shard K/N and gvdx soak merge: the merge of 3 shards (two sharing a folder) is the
# unsharded soak, exactly where the soak is deterministic (compare_soak.py says what that is);
# rerun.sh and plans/ byte for byte. A missing shard is named, exit 1, and the rest is written.
# usage: soak_shard_test.sh path/to/gvdx
set -u
G="$1"
T="$(mktemp -d)"; trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
A=(--maps 2 --seed 3 --max-side 14 --methods nearest,gvd --sensors ideal,paper --jobs 2
   --time-cap-base 20 --time-cap-per-m2 0.0137 --quiet)
"$G" soak "${A[@]}" --out "$T/whole" >/dev/null
rc=$?; [ "$rc" -le 1 ] || fail "unsharded soak: exit $rc"
for k in 0 1; do "$G" soak "${A[@]}" --shard $k/3 --out "$T/shared" >/dev/null; done
"$G" soak "${A[@]}" --shard 2/3 --out "$T/own" >/dev/null
[ -e "$T/shared/soak.json" ] && fail "a shard wrote the whole soak's soak.json"
"$G" soak merge "$T/merged" "$T/shared" "$T/own" --quiet
rc=$?; [ "$rc" -le 1 ] || fail "merge: exit $rc"
python3 "$(dirname "$0")/../bench/compare_soak.py" "$T/whole" "$T/merged" || exit 1
diff -r "$T/whole/plans" "$T/merged/plans" >/dev/null && cmp -s "$T/whole/rerun.sh" "$T/merged/rerun.sh" ||
  fail "plans/ or rerun.sh of the merge differ"
"$G" soak merge "$T/partial" "$T/shared" --quiet 2>"$T/stderr"
rc=$?
[ "$rc" = 1 ] && grep -q "shard 2/3 missing" "$T/stderr" ||
  { cat "$T/stderr"; fail "merge without shard 2/3: exit $rc, want 1 naming it"; }
[ "$(python3 -c "import json,sys; print(len(json.load(open(sys.argv[1]))['runs']))" "$T/partial/soak.json")" = 6 ] ||
  fail "the partial merge does not hold shards 0 and 1's 6 runs"
"$G" soak "${A[@]}" --shard 0/2 >/dev/null 2>"$T/stderr"
[ $? = 2 ] && grep -q -- "--shard" "$T/stderr" || fail "--shard without --out is not exit 2"
"$G" soak "${A[@]}" --shard 2/2 --out "$T/x" >/dev/null 2>"$T/stderr"
[ $? = 2 ] && grep -q -- "--shard" "$T/stderr" || fail "--shard 2/2 is not exit 2"
"$G" soak "${A[@]/14/13}" --shard 2/3 --out "$T/other" >/dev/null  # --max-side 13
"$G" soak merge "$T/bad" "$T/shared" "$T/other" --quiet 2>"$T/stderr"
[ $? = 2 ] && grep -q "another soak" "$T/stderr" || fail "shards of two soaks are not exit 2"
echo "merge of 3 soak shards equals the unsharded soak; a missing shard is named"
