#!/usr/bin/env bash
# Sensor profiles and the finish check from the command line: --sensor applies a named profile
# (recorded in result.json's config); an explorer that says finished with reachable frontiers
# left, or well below the map's coverage bound, ends as an early stop with exit code 1; bad sensor
# input exits 2 naming the input.
# usage: sensors_test.sh path/to/gvdx
set -u
G="$1"
source "$(dirname "$0")/check.sh"
key() {  # key FILE EXPRESSION: prints a value of result.json
  python3 -c "import json, sys; d = json.load(open(sys.argv[1])); print($2)" "$1"
}
# The paper's method on the pooling GVD leaves frontiers out of reach of its diagram (pooling.h).
"$G" explore --env env-2 --method gvd-paper --set explorer.gvd_paper.gvd.engine=pooling \
  --deterministic --quiet --out "$T/early" >/dev/null 2>&1; rc=$?
check "an early stop exits 1 (got $rc)" [ "$rc" = 1 ]
check "termination early_stop" [ "$(key "$T/early/result.json" "d['termination']")" = early_stop ]
check "an early stop is not completed" [ "$(key "$T/early/result.json" "d['completed']")" = False ]
check "frontiers_left lists them" [ "$(key "$T/early/result.json" "len(d['frontiers_left']) > 0")" = True ]
check "known_coverage is recorded" \
  [ "$(key "$T/early/result.json" "0 < d['known_coverage'] < 0.99")" = True ]
# explore_lite ignoring every frontier under 4 m says finished with half of env-1 unseen and no
# frontier of its own minimum left: the coverage bound makes it an early stop.
"$G" explore --env env-1 --method mexplore --set explorer.mexplore.frontier.min_size_m=4 \
  --deterministic --quiet --out "$T/short" >/dev/null 2>&1; rc=$?
check "a finish below the coverage bound exits 1 (got $rc)" [ "$rc" = 1 ]
check "it is an early stop below the bound" [ "$(key "$T/short/result.json" \
  "(d['termination'], d['stopped_below_bound'], d['frontiers_left'])")" = "('early_stop', True, [])" ]
check "its known coverage is more than 0.02 below the bound" \
  [ "$(key "$T/short/result.json" "d['known_coverage'] < d['coverage_bound'] - 0.02")" = True ]
"$G" explore --env env-1 --method nearest --sensor turtlebot3-lds --deterministic --quiet \
  --out "$T/lds" >/dev/null 2>&1; rc=$?
check "env-1 with the LDS profile finishes (exit $rc)" [ "$rc" = 0 ]
check "the profile is in the recorded config" \
  [ "$(key "$T/lds/result.json" "d['config']['laser']['range_max_m']")" = 3.5 ]
check "a finished run has no frontiers left" [ "$(key "$T/lds/result.json" "d['frontiers_left']")" = "[]" ]
check "and is not below its bound" [ "$(key "$T/lds/result.json" "d['stopped_below_bound']")" = False ]
# expect_bad PATTERN ARGS...: exit 2 and PATTERN in stderr.
expect_bad() {
  local pattern="$1"; shift
  "$G" "$@" >/dev/null 2>"$T/err"; local rc=$?
  check "gvdx $* exits 2 naming '$pattern' (got $rc: $(head -c 200 "$T/err"))" \
    bash -c "[ $rc = 2 ] && grep -q -- '$pattern' '$T/err'"
}
expect_bad nope explore --env env-1 --sensor nope --out "$T/x"
expect_bad nope soak --maps 1 --sensors ideal,nope --out "$T/x"
expect_bad no_return explore --env env-1 --set laser.no_return=sometimes --out "$T/x"
expect_bad range_min explore --env env-1 --set laser.range_min_m=20 --out "$T/x"
expect_bad jitter_m explore --env env-1 --set localization.jitter_m=-1 --out "$T/x"
expect_bad drift_m_per_m explore --env env-1 --set localization.drift_m_per_m=-0.1 --out "$T/x"
expect_bad correction_interval_s explore --env env-1 --set localization.correction_interval_s=0 --out "$T/x"
expect_bad noisy_hit_logodds explore --env env-1 --set mapper.noisy_hit_logodds=0 --out "$T/x"
check_summary
