#!/usr/bin/env bash
# ros2/test.sh's checks, run inside the network namespace it creates. Usage: BIN WORK ROOT
set -euo pipefail
bin=$1 work=$2 root=$3
here=$root/ros2
ip link set lo up
export CYCLONEDDS_URI=file://$here/cyclonedds-loopback.xml
export ROS_DOMAIN_ID=42
config=$here/test-config.yaml

echo "== wire checks"
node "$here/wire/check.js" "$bin" "$work/wire"

echo "== live check"
# @foxglove/ros2 finds participants by multicast only: multicast on lo, inside this namespace.
ip link set lo multicast on
ip route add 224.0.0.0/4 dev lo
CYCLONEDDS_URI=file://$here/cyclonedds-live.xml "$bin" wire publish --seconds 30 &
publisher=$!
sleep 1  # the samples are written before the checker joins: it gets them as a late joiner
node "$here/wire/live_check.js" "$work/wire/index.json" "$ROS_DOMAIN_ID"
kill -TERM "$publisher" && wait "$publisher"

echo "== bad input"
# Bad maps and transforms from the network: each rejected with its reason, the explorer lives on.
"$bin" explore --config "$config" --set ros2.use_sim_time=false 2>"$work/robust.log" &
explorer=$!
"$bin" wire inject --config "$config" 2>"$work/inject.log"
sleep 1
kill -0 "$explorer" || { cat "$work/robust.log"; echo "FAIL: the explorer died on bad input"; exit 1; }
kill -TERM "$explorer"
wait "$explorer" || { cat "$work/robust.log"; echo "FAIL: the explorer did not exit cleanly"; exit 1; }
for reason in "width * height" "over ros2.max_map_cells" "resolution nan m" "not the map frame" \
              "the map shrank" "fraction of a cell" "rotated origin" "cell value 120" \
              "a value is not finite" "not a unit quaternion" "unknown frame 'map'"; do
  grep -qF "$reason" "$work/robust.log" ||
    { cat "$work/robust.log"; echo "FAIL: no rejection naming '$reason'"; exit 1; }
done
echo "bad input: 11 kinds rejected with their reason, explorer alive"

# One closed loop: the sim world and the explorer until the explorer reports finished.
closed_loop() {
  local name=$1 min_coverage=$2; shift 2
  "$bin" sim "$@" --config "$config" --real-time-factor 20 >"$work/$name.json" 2>"$work/$name-sim.log" &
  local sim=$!
  local rc=0
  "$bin" explore --method gvd --config "$config" --max-wall-s 150 2>"$work/$name-explore.log" || rc=$?
  kill -TERM "$sim" && wait "$sim"
  local metrics
  metrics=$(cat "$work/$name.json")
  echo "$name: explorer exit $rc; $(grep -F 'finished:' "$work/$name-explore.log" | tail -1); sim $metrics"
  if [ "$rc" != 0 ] || ! python3 -c "import json,sys; m=json.loads(sys.argv[1]); sys.exit(0 if m['coverage'] >= $min_coverage and m['collisions'] == 0 else 1)" "$metrics"; then
    tail -20 "$work/$name-explore.log"; tail -5 "$work/$name-sim.log"
    echo "FAIL: closed loop on $name (want exit 0, coverage >= $min_coverage, no collisions)"; exit 1
  fi
}
echo "== closed loop"
closed_loop env-1 0.9 --env env-1
closed_loop turtlebot3_world 0.9 --map "$root/maps/real/turtlebot3_world.yaml"
echo "ros2 checks passed"
