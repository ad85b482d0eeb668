#!/usr/bin/env bash
# The ROS 2 checks of gvdx-ros2 (docs/ros2.md): installs Cyclone DDS (Debian) and the npm
# reference implementations (ros2/wire/package-lock.json), builds gvdx and gvdx-ros2 into
# BUILD_DIR (default build/; an existing build is reused). Checks a recording of
# `gvdx explore --record` with @mcap/core, then runs the DDS checks inside a private network
# namespace with Cyclone on the loopback interface only: the wire checks, the bad-input checks
# and the closed loop (sim + explorer) on env-1 and a real map.
# Usage: bash ros2/test.sh [BUILD_DIR]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
build=$(realpath -m "${1:-$root/build}")

if ! command -v idlc >/dev/null || ! dpkg -s cyclonedds-dev >/dev/null 2>&1; then
  apt-get update -qq && apt-get install -y -qq cyclonedds-dev cyclonedds-tools >/dev/null
fi
command -v npm >/dev/null || { apt-get update -qq && apt-get install -y -qq nodejs npm >/dev/null; }
(cd "$here/wire" && npm ci --no-audit --no-fund --silent)

cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DGVDX_WERROR=ON >/dev/null
cmake --build "$build" -j"$(nproc)" --target gvdx gvdx-ros2 ros2_tests
bin=$build/bin/gvdx-ros2

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "== bad input before DDS, and the ROS-free unit tests"
(cd "$build" && ctest --output-on-failure -R '^ros2\.|^Ros2|^FrameTree|^MapGate|^NavGoalTracker|^CdrWriter|^Mcap|^MessageDefinition|^Markers|^OfferedQos')
echo "== recording"
"$build/bin/gvdx" explore --env env-1 --out "" --quiet --record "$work/run.mcap"
node "$here/wire/mcap_check.js" "$work/run.mcap"
# unshare -n: a network namespace of its own, holding only a loopback interface, so no DDS
# packet can leave this machine whatever Cyclone is told.
unshare -n bash "$here/netns_checks.sh" "$bin" "$work" "$root"
