#!/usr/bin/env bash
# Builds the ROS package ros/gvdx_ros (and the gvdx core it links) in a catkin workspace under
# build-ros/, apart from the plain CMake build. Usage: ros/build.sh [--no-tests]
# Environment: JOBS (default 2), GVDX_ROS_WS (default <repo>/build-ros), BUILD_TYPE (Release),
# GVDX_WERROR (ON: warnings are errors, in the nodes and in the core).
set -euo pipefail
source "$(dirname "$0")/common.sh"
set +e; ros_state; state=$?; set -e
if [[ $state -ne 0 ]]; then
  echo "ros/build.sh: ROS is missing: $(ros_missing)(run ros/install-deps.sh)" >&2
  exit 3
fi
ws=$GVDX_ROS_WS
mkdir -p "$ws/src"
ln -sfn /usr/share/catkin/cmake/toplevel.cmake "$ws/src/CMakeLists.txt"
ln -sfn "$GVDX_REPO/ros/gvdx_ros" "$ws/src/gvdx_ros"
# Configure when the options change or nothing is configured yet; otherwise `cmake --build`
# reconfigures by itself when a CMakeLists changes.
options=(-DCATKIN_DEVEL_PREFIX="$ws/devel" -DCMAKE_INSTALL_PREFIX="$ws/install"
  -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}"
  -DCATKIN_ENABLE_TESTING=ON -DGVDX_WERROR="${GVDX_WERROR:-ON}")
if [[ ! -f "$ws/build/CMakeCache.txt" || ! -f "$ws/devel/setup.bash" ||
      "$(cat "$ws/options" 2>/dev/null)" != "${options[*]}" ]]; then
  cmake -S "$ws/src" -B "$ws/build" "${options[@]}" >"$ws/cmake.log" 2>&1 ||
    { cat "$ws/cmake.log" >&2; exit 1; }
  echo "${options[*]}" >"$ws/options"
fi
cmake --build "$ws/build" -j "${JOBS:-2}"
if [[ "${1:-}" != "--no-tests" ]]; then
  # catkin builds test executables only through the `tests` target.
  cmake --build "$ws/build" -j "${JOBS:-2}" --target tests
fi
echo "ros/build.sh: built in $ws (source $ws/devel/setup.bash to use it)"
