#!/usr/bin/env bash
# Teams from the command line (docs/multi-robot.md): `explore --robots K` writes per-robot
# metrics and trajectories, `bench --robots 1,2` adds the team table and the speedup figure, and
# bad team input exits 2 naming the input.
# usage: team_test.sh path/to/gvdx
set -u
G="$1"
source "$(dirname "$0")/check.sh"
key() {  # key FILE EXPRESSION: prints a value of result.json
  python3 -c "import json, sys; d = json.load(open(sys.argv[1])); print($2)" "$1"
}
"$G" explore --env env-1 --robots 2 --deterministic --quiet --out "$T/team" >/dev/null 2>&1; rc=$?
R="$T/team/result.json"
check "two robots finish env-1 (exit $rc)" [ "$rc" = 0 ]
check "result.json lists two robots" [ "$(key "$R" "len(d['robots'])")" = 2 ]
check "each robot has path_m, coverage, start and waits" \
  [ "$(key "$R" "all({'path_m', 'coverage', 'start', 'waits'} <= set(r) for r in d['robots'])")" = True ]
check "no robot-robot collision" [ "$(key "$R" "d['robot_collisions']")" = 0 ]
check "the team's path is the robots' sum" \
  [ "$(key "$R" "abs(d['path_m'] - sum(r['path_m'] for r in d['robots'])) < 1e-6")" = True ]
check "sim.robots is recorded" [ "$(key "$R" "d['config']['sim']['robots']")" = 2 ]
check "trajectory.csv has a robot column" [ "$(head -1 "$T/team/trajectory.csv")" = robot,x,y,yaw ]
check "trajectory.csv holds both robots" \
  [ "$(tail -n +2 "$T/team/trajectory.csv" | cut -d, -f1 | sort -u | tr '\n' ' ')" = "1 2 " ]
"$G" explore --env env-1 --deterministic --quiet --out "$T/alone" >/dev/null 2>&1
check "a robot alone writes no robots key" [ "$(key "$T/alone/result.json" "'robots' in d")" = False ]
"$G" bench --envs env-1 --methods nearest --robots 1,2 --trials 1 --jobs 2 --deterministic \
  --no-reference --planning-pairs 0 --quiet --out "$T/bench" >/dev/null 2>&1; rc=$?
check "bench --robots 1,2 runs (exit $rc)" [ "$rc" = 0 ]
check "table.md has the team table" grep -q '^## Teams' "$T/bench/table.md"
check "the team row has a speedup" grep -q '^| env-1 | nearest | 2 | 1/1 |' "$T/bench/table.md"
check "the speedup figure is written" [ -s "$T/bench/figures/speedup.png" ]
check "runs.csv labels the team runs" grep -q 'nearest@2' "$T/bench/runs.csv"
"$G" soak --maps 1 --sensors ideal --methods nearest --robots 2 --max-side 12 --jobs 2 \
  --out "$T/soak" --quiet >/dev/null 2>&1; rc=$?
check "soak --robots 2 runs without a collision (exit $rc)" [ "$rc" = 0 ]
check "soak.md has the team's row" grep -q '^| nearest@2 | ideal | 1 |' "$T/soak/soak.md"
expect_bad() {  # expect_bad PATTERN ARGS...: exit 2 and PATTERN in stderr.
  local pattern="$1"; shift
  "$G" "$@" >/dev/null 2>"$T/err"; local rc=$?
  check "gvdx $* exits 2 naming '$pattern' (got $rc: $(head -c 200 "$T/err"))" \
    bash -c "[ $rc = 2 ] && grep -q -- '$pattern' '$T/err'"
}
expect_bad robots explore --env env-1 --robots 9 --out "$T/x"
expect_bad robots explore --env env-1 --robots 0 --out "$T/x"
expect_bad robots explore --env env-1 --set sim.robots=9 --out "$T/x"
expect_bad team_starts explore --env env-1 --set sim.team_starts=middle --out "$T/x"
expect_bad robots bench --envs env-1 --robots 1,x --out "$T/x"
expect_bad 'gvd@9' bench --envs env-1 --methods gvd@9 --out "$T/x"
expect_bad robots soak --maps 1 --robots 2,9 --out "$T/x"
check_summary
