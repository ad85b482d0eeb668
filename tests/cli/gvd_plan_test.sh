#!/usr/bin/env bash
# gvdx gvd / gvdx plan / the map written by gvdx explore: outputs on good input; exit 2 with a
# message on bad input; exit 1 (no path) on an unreachable goal; never a crash.
# usage: gvd_plan_test.sh path/to/gvdx
set -u
G="$1"
T="$(mktemp -d)"; trap 'rm -rf "$T"' EXIT
pass=0; fail=0
# check CODE STREAM PATTERN -- ARGS...: runs gvdx ARGS, wants exit CODE and PATTERN in STREAM.
check() {
  local code="$1" stream="$2" pattern="$3"; shift 4
  "$G" "$@" >"$T/stdout" 2>"$T/stderr" </dev/null; local rc=$?
  if [ "$rc" = "$code" ] && grep -qiE -- "$pattern" "$T/$stream"; then
    pass=$((pass + 1))
  else
    fail=$((fail + 1)); echo "FAIL: gvdx $* -> exit $rc, stdout: $(head -c 200 "$T/stdout") stderr: $(head -c 200 "$T/stderr")"
  fi
}
yaml() { printf 'image: %s\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n' "$1"; }
# a 60 x 40 room; and the same with a full wall at x = 30 (two sealed halves)
room() {
  { printf 'P5\n60 40\n255\n'; python3 -c "
import sys
for y in range(40):
  sys.stdout.buffer.write(bytes(0 if x in (0, 59) or y in (0, 39) or ($1 and x == 30) else 254 for x in range(60)))"; }
}
room False > "$T/room.pgm"; yaml room.pgm > "$T/room.yaml"
room True > "$T/sealed.pgm"; yaml sealed.pgm > "$T/sealed.yaml"

check 0 stdout 'gvd_cells: [1-9]' -- gvd --map "$T/room.yaml" --repeat 2
check 0 stdout '"components": 1' -- gvd --map "$T/room.yaml" --json --out "$T/gvd.png"
check 0 stdout '"diagram_cells_unexplained": 0' -- gvd --map "$T/room.yaml" --json
check 0 stdout 'diagram_far_reach_max_cells: [0-9.]+' -- gvd --map "$T/room.yaml" --algo pooling
[ -s "$T/gvd.png" ] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: no gvd.png"; }
check 0 stdout 'total_ms' -- gvd --map "$T/room.yaml" --algo pooling
check 2 stderr 'none.yaml' -- gvd --map "$T/none.yaml"
check 2 stderr 'repeat' -- gvd --map "$T/room.yaml" --repeat 0
check 2 stderr 'algo' -- gvd --map "$T/room.yaml" --algo nosuch
check 0 stdout 'success: true' -- plan --map "$T/room.yaml" --from 1,1 --to 5,3
check 0 stdout '"build_ms"' -- plan --map "$T/room.yaml" --from 1,1 --to 5,3 --json --out "$T/plan.png"
check 0 stdout 'success: true' -- plan --map "$T/room.yaml" --from 1,1 --to 5,3 --planner astar
check 2 stderr 'outside' -- plan --map "$T/room.yaml" --from 100,1 --to 5,3
check 2 stderr 'obstacle' -- plan --map "$T/room.yaml" --from 0.05,1 --to 5,3
check 2 stderr 'from' -- plan --map "$T/room.yaml" --from nan,1 --to 5,3
check 2 stderr 'to' -- plan --map "$T/room.yaml" --from 1,1 --to 5
check 2 stderr 'samples' -- plan --map "$T/room.yaml" --from 1,1 --to 5,3 --samples 0
check 1 stderr 'no path' -- plan --map "$T/sealed.yaml" --from 1,2 --to 5,2
check 1 stderr 'no path' -- plan --map "$T/sealed.yaml" --from 1,2 --to 5,2 --planner astar
check 0 stdout '"ratio_p95"' -- plan --map "$T/room.yaml" --random-pairs 5 --seed 3 --json
check 0 stdout 'query_ms_median: ' -- plan --map "$T/room.yaml" --random-pairs 5 --from 1,1
check 2 stderr 'random-pairs' -- plan --map "$T/room.yaml" --random-pairs -1
check 2 stderr 'random-pairs' -- plan --map "$T/room.yaml" --random-pairs x
check 2 stderr 'to' -- plan --map "$T/room.yaml" --random-pairs 5 --to 5,3
check 2 stderr 'planner' -- plan --map "$T/room.yaml" --random-pairs 5 --planner astar
check 2 stderr 'obstacle' -- plan --map "$T/room.yaml" --random-pairs 5 --from 0.05,1
check 2 stderr 'required' -- plan --map "$T/room.yaml" --from 1,1
# A whole gvd exploration of env-6 on the patched graph (a stale output id once crashed it).
check 0 stdout 'finished' -- explore --env env-6 --method gvd --deterministic
# Path quality on shipped maps (issue targets): every pair planned on the GVD graph, GVD length
# over A*'s median <= 1.02 and 95th percentile <= 1.10.
for m in env-4 real/willow-full_closed; do
  "$G" plan --map "$(dirname "$0")/../../maps/$m.yaml" --random-pairs 100 --seed 1 --json \
    >"$T/pairs.json" 2>"$T/stderr"
  if python3 -c "
import json, sys
j = json.load(open(sys.argv[1]))
ok = j['pairs'] == 100 and j['success'] == 100 and j['ratio_median'] <= 1.02 and j['ratio_p95'] <= 1.10
sys.exit(0 if ok else 1)" "$T/pairs.json"; then pass=$((pass + 1)); else
    fail=$((fail + 1)); echo "FAIL: path quality on $m: $(cat "$T/pairs.json" "$T/stderr")"; fi
done
"$G" plan --map "$T/room.yaml" --from 1,1 --to 5,3 --planner informed-rrt --samples 200 --repeat 1 \
  >"$T/stdout" 2>"$T/stderr"; rc=$?
if [ "$rc" = 0 ] || [ "$rc" = 1 ] || { [ "$rc" = 2 ] && grep -q OMPL "$T/stderr"; }; then pass=$((pass + 1)); else
  fail=$((fail + 1)); echo "FAIL: informed-rrt -> exit $rc"; fi
# explore --out writes the robot's final map as map_server files that load back: the explored
# room's interior mapped free, in the ground truth's geometry.
check 0 stdout 'finished' -- explore --map "$T/room.yaml" --deterministic --out "$T/explored"
check 0 stdout 'gvd_cells: [1-9]' -- gvd --map "$T/explored/map.yaml" --repeat 1
if python3 - "$T/explored/map.pgm" <<'PY'
import re, sys
data = re.sub(rb"#[^\n]*\n", b"", open(sys.argv[1], "rb").read(), count=1)  # map_saver's comment
head = data.split(maxsplit=4)  # P5, width, height, maxval, pixels (trinary: 0, 205, 254)
free = head[4].count(254)
sys.exit(0 if head[:3] == [b"P5", b"60", b"40"] and free >= 0.99 * 58 * 38 else 1)
PY
then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: explore's map.pgm is not the explored room"; fi
echo "gvd/plan CLI: $pass passed, $fail failed"
[ "$fail" = 0 ]
