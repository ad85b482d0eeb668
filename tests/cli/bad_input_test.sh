#!/usr/bin/env bash
# Bad input to the gvdx command line: exit code 2 and a message naming the input, never a crash.
# usage: bad_input_test.sh path/to/gvdx
set -u
G="$1"
T="$(mktemp -d)"; trap 'rm -rf "$T"' EXIT
pass=0; fail=0
# expect CODE PATTERN -- ARGS...: runs gvdx ARGS, wants exit CODE and PATTERN in stderr.
expect() {
  local code="$1" pattern="$2"; shift 3
  "$G" "$@" --out "$T/out" --quiet >"$T/stdout" 2>"$T/stderr" </dev/null; local rc=$?
  if [ "$rc" = "$code" ] && grep -qiE -- "$pattern" "$T/stderr"; then
    pass=$((pass + 1))
  else
    fail=$((fail + 1)); echo "FAIL: gvdx $* -> exit $rc, stderr: $(head -c 300 "$T/stderr")"
  fi
}
good_yaml() { printf 'image: %s\nresolution: %s\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n' "$1" "${2:-0.1}"; }
# a valid 20x20 room
{ printf 'P5\n20 20\n255\n'; python3 -c "
import sys
for y in range(20):
  sys.stdout.buffer.write(bytes(0 if x in (0,19) or y in (0,19) else 254 for x in range(20)))"; } > "$T/room.pgm"

expect 2 'none.yaml' -- explore --map "$T/none.yaml"
good_yaml room.pgm > "$T/ok.yaml"
good_yaml missing.pgm > "$T/noimage.yaml";       expect 2 'missing.pgm' -- explore --map "$T/noimage.yaml"
good_yaml room.pgm 0 > "$T/zero.yaml";           expect 2 'resolution' -- explore --map "$T/zero.yaml"
good_yaml room.pgm -0.1 > "$T/neg.yaml";         expect 2 'resolution' -- explore --map "$T/neg.yaml"
printf 'image: room.pgm\nresolution: [oops\n' > "$T/bad.yaml"; expect 2 'bad.yaml' -- explore --map "$T/bad.yaml"
head -c 30 "$T/room.pgm" > "$T/trunc.pgm"; good_yaml trunc.pgm > "$T/trunc.yaml"
expect 2 'trunc.pgm' -- explore --map "$T/trunc.yaml"
printf '\x89PNG\r\n\x1a\nnot really' > "$T/bad.png"; good_yaml bad.png > "$T/png.yaml"
expect 2 'bad.png' -- explore --map "$T/png.yaml"
expect 2 'cells|large|limit' -- explore --map "$T/ok.yaml" --set sim.max_map_cells=100
expect 2 'outside' -- explore --map "$T/ok.yaml" --start 5,5,0
expect 2 'obstacle' -- explore --map "$T/ok.yaml" --start 0.05,1.0,0
expect 2 'start' -- explore --map "$T/ok.yaml" --start nan,1,0
expect 2 'start' -- explore --map "$T/ok.yaml" --start 1,1,0,4
expect 2 'start' -- explore --map "$T/ok.yaml" --start 1,x,0
expect 2 'nonexistent-dir/run.mcap' -- explore --map "$T/ok.yaml" --record "$T/nonexistent-dir/run.mcap"
expect 2 'method' -- explore --map "$T/ok.yaml" --method no-such-method
expect 2 'no.such.key' -- explore --map "$T/ok.yaml" --set no.such.key=1
expect 2 'robot.radius_m' -- explore --map "$T/ok.yaml" --set robot.radius_m=-1
expect 2 'explorer.gvd.view_poses.search.range_m' -- explore --map "$T/ok.yaml" --set explorer.gvd.view_poses.search.range_m=50
expect 2 'explorer.gvd.view_poses.search.depth_m' -- explore --map "$T/ok.yaml" --set explorer.gvd.view_poses.search.depth_m=0
expect 2 'explorer.gvd.view_poses.search.stride_cells' -- explore --map "$T/ok.yaml" --set explorer.gvd.view_poses.search.stride_cells=0
expect 2 'explorer.gvd.last_look.min_new_cells' -- explore --map "$T/ok.yaml" --set explorer.gvd.last_look.min_new_cells=-1
expect 2 'explorer.gvd.finish.on_return' -- explore --map "$T/ok.yaml" --set explorer.gvd.finish.on_return=maybe
expect 2 'explorer.gvd.goal_keeping.keep_global_goal' -- explore --map "$T/ok.yaml" --set explorer.gvd.goal_keeping.keep_global_goal=2
expect 2 'explorer.gvd.view_poses.min_distance_m' -- explore --map "$T/ok.yaml" --set explorer.gvd.view_poses.min_distance_m=-0.1
expect 2 'explorer.gvd.finish.min_new_cells' -- explore --map "$T/ok.yaml" --set explorer.gvd.finish.min_new_cells=-1
expect 2 'nav.max_longer_plans' -- explore --map "$T/ok.yaml" --set nav.max_longer_plans=-1
expect 2 'config' -- explore --map "$T/ok.yaml" --config "$T/none-config.yaml"
expect 2 'env' -- explore --env env-99
expect 2 'exclude' -- explore --env env-1 --map "$T/ok.yaml"
expect 2 'max-time' -- explore --map "$T/ok.yaml" --max-time -5
expect 2 'maps' -- soak --maps 0
expect 2 'time-cap' -- soak --maps 1 --time-cap-base -1
expect 2 'time-cap-gvd-drives' -- soak --maps 1 --time-cap-gvd-drives -1
expect 2 'time-cap-gvd-drives' -- soak --maps 1 --time-cap-gvd-drives nan
expect 2 'time-cap-gvd-drives' -- soak --maps 1 --time-cap-gvd-drives 2000
expect 2 'stuck-transits' -- soak --maps 1 --stuck-transits -1
expect 2 'stuck-transits' -- soak --maps 1 --stuck-transits nan
expect 2 'unknown command' -- no-such-command
# and the good map explores
"$G" explore --map "$T/ok.yaml" --method nearest --deterministic --out "$T/good" --quiet; rc=$?
if [ "$rc" = 0 ] && [ -s "$T/good/result.json" ]; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: good map exit $rc"; fi
echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
