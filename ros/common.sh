# Sourced by ros/build.sh and ros/test.sh: where the workspace lives and whether ROS is here.
GVDX_REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
GVDX_ROS_WS=${GVDX_ROS_WS:-$GVDX_REPO/build-ros}
# catkin's scripts and rostest run on the system python (ROS modules live only there); a pyenv
# python3 earlier on PATH would shadow it.
export PATH=/usr/bin:/bin:$PATH

# Prints which of the ROS pieces the build needs are missing (nothing when ROS is complete).
ros_missing() {
  [[ -f /usr/share/catkin/cmake/toplevel.cmake ]] || echo -n "catkin "
  [[ -d /usr/share/roscpp ]] || echo -n "roscpp "
  command -v rostest >/dev/null || echo -n "rostest "
  command -v roscore >/dev/null || echo -n "roscore "
}
# 0: complete, 1: absent (nothing at all), 2: partial.
ros_state() {
  local missing
  missing=$(ros_missing)
  if [[ -z "$missing" ]]; then return 0; fi
  if [[ "$missing" == "catkin roscpp rostest roscore " ]]; then return 1; fi
  return 2
}
