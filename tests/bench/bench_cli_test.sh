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
printf 'x' >"$tmp/a-file"
expect 2 "not a folder" --maps "$tmp/a-file" --methods nearest
expect 2 "exclude" --maps "$tmp/empty" --envs env-1 --methods nearest
# A list of maps: its entry and problem are named.
printf -- '- {name: a, map: nosuch.yaml, start: [1, 1, 0]}\n' >"$tmp/list.yaml"
expect 2 "list.yaml: entry 1 (a): map file" --maps "$tmp/list.yaml" --methods nearest
printf -- '- {name: a, map: list.yaml, start: [1, 1, 0], robot: x}\n' >"$tmp/list.yaml"
expect 2 "unknown key 'robot'" --maps "$tmp/list.yaml" --methods nearest
printf -- '- {name: a, map: list.yaml, start: [1, 1, 0], config: none.yaml}\n' >"$tmp/list.yaml"
expect 2 "config file" --maps "$tmp/list.yaml" --methods nearest
expect 2 "nosuch" --envs env-1 --methods nearest --set nosuch.key=1
expect 2 "--planning-pairs" --envs env-1 --methods nearest --planning-pairs -1
expect 2 "--planning-pairs" --envs env-1 --methods nearest --planning-pairs abc
expect 2 "--planning-pairs" --envs env-1 --methods nearest --planning-pairs 1.5
for bad in 3/3 1/0 -1/2 a/b 2 0/2x 0/ /2 " 0/2" 0/100001; do
  expect 2 "--shard" --envs env-1 --methods nearest --shard "$bad"
done
expect 2 "--results-md" --envs env-1 --methods nearest --shard 0/2 --results-md "$tmp/r.md"
# An unreadable folder: root reads every folder, so only a non-root user can check this.
if [ "$(id -u)" != 0 ]; then
  mkdir -p "$tmp/locked" && chmod 000 "$tmp/locked"
  expect 2 "cannot read" --maps "$tmp/locked" --methods nearest
  chmod 700 "$tmp/locked"
fi
[ -e "$tmp/out/runs.csv" ] && { echo "FAIL: bad input wrote runs.csv"; fail=1; }

# A map that fails to load among good ones: exit 1, an error row (run and planning), the good
# map's results all there.
mkdir -p "$tmp/maps"
{ printf 'P5\n30 20\n255\n'; python3 -c "
import sys
for y in range(20):
  sys.stdout.buffer.write(bytes(0 if x in (0,29) or y in (0,19) else 254 for x in range(30)))"; } > "$tmp/maps/room.pgm"
printf 'image: room.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n' > "$tmp/maps/a-room.yaml"
printf 'image: missing.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n' > "$tmp/maps/b-broken.yaml"
"$gvdx" bench --maps "$tmp/maps" --methods nearest --trials 1 --planning-pairs 1 --deterministic \
  --no-reference --quiet --out "$tmp/mixed" >"$tmp/stdout" 2>"$tmp/stderr"
rc=$?
if [ "$rc" != 1 ] || ! grep -q "missing.pgm" "$tmp/stderr" ||
   ! grep -q "^b-broken,nearest,0,1,,error," "$tmp/mixed/runs.csv" ||
   ! grep -q "^a-room,nearest,0,1,.*,finished," "$tmp/mixed/runs.csv" ||
   ! grep -q "^a-room,0,1,.*,gvd,,1," "$tmp/mixed/planning.csv" ||
   ! grep -q "^b-broken,0,.*missing.pgm" "$tmp/mixed/planning.csv" ||
   [ ! -s "$tmp/mixed/runs/a-room/nearest/trial-0/result.json" ]; then
  echo "FAIL: a broken map among good ones: exit $rc (want 1), stderr:"; cat "$tmp/stderr"
  cat "$tmp/mixed/runs.csv" "$tmp/mixed/planning.csv"
  fail=1
fi
# --record: every run's folder holds its ROS 2 recording (an MCAP file, magic at both ends).
"$gvdx" bench --maps "$tmp/maps" --methods nearest --trials 1 --planning-pairs 0 --no-reference \
  --deterministic --quiet --record --out "$tmp/rec" >/dev/null 2>&1
mcap="$tmp/rec/runs/a-room/nearest/trial-0/run.mcap"
if [ ! -s "$mcap" ] || [ "$(head -c 5 "$mcap" | tail -c 4)" != "MCAP" ] ||
   [ "$(tail -c 7 "$mcap" | head -c 4)" != "MCAP" ]; then
  echo "FAIL: gvdx bench --record wrote no recording at $mcap"
  fail=1
fi
exit $fail
