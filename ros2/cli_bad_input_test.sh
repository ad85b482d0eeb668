#!/usr/bin/env bash
# Bad input to gvdx-ros2 that it rejects before any DDS traffic: exit code 2 and a message
# naming the input. Usage: cli_bad_input_test.sh path/to/gvdx-ros2
set -u
bin=$1
out=$(mktemp)
trap 'rm -f "$out"' EXIT
fail=0
# expect PATTERN -- ARGS...: wants exit 2 and PATTERN on stderr.
expect() {
  local pattern=$1; shift 2
  "$bin" "$@" >/dev/null 2>"$out" </dev/null; local rc=$?
  if [ "$rc" != 2 ] || ! grep -qF -- "$pattern" "$out"; then
    fail=1; echo "FAIL: gvdx-ros2 $* -> exit $rc, stderr: $(head -c 300 "$out")"
  fi
}
expect "unknown config key 'ros2.nope'" -- config --set ros2.nope=1
expect "topic '/1map'" -- explore --set ros2.map_topic=/1map
expect "topic 'a//b'" -- sim --set ros2.goal_topic=a//b
expect "no/such.yaml" -- explore --config no/such.yaml
expect "ros2.domain_id" -- explore --set ros2.domain_id=300
expect "unknown method" -- explore --method nope
ROS_DOMAIN_ID=x expect "ROS_DOMAIN_ID 'x'" -- explore
expect "wire decode: unknown type" -- wire decode std_msgs/msg/String /dev/null
exit $fail
