#!/usr/bin/env bash
# Installs the Debian 12 (bookworm) ROS 1 packages that ros/gvdx_ros needs to build and test.
# Idempotent: apt-get install skips what is already there. Run as root (or with sudo).
#   ros/install-deps.sh            build + test dependencies
#   ros/install-deps.sh --rviz     also rviz (large: Qt + OGRE), only for looking at a run
# Debian packages ros_comm 1.15 (Noetic generation). move_base, map_server and costmap_2d are
# NOT packaged: the gvdx sim node serves the move_base action itself.
set -euo pipefail

packages=(
  # build system and C++ client library
  catkin python3-catkin-pkg libroscpp-dev librosconsole-dev libroscpp-msg-dev
  ros-message-generation ros-message-runtime python3-genmsg python3-gencpp python3-genpy
  # messages: C++ headers (lib*-dev) + definitions (ros-*), needed for catkin's message deps
  libstd-msgs-dev ros-std-msgs libstd-srvs-dev ros-std-srvs
  libgeometry-msgs-dev ros-geometry-msgs libsensor-msgs-dev ros-sensor-msgs
  libnav-msgs-dev ros-nav-msgs libmap-msgs-dev ros-map-msgs
  libvisualization-msgs-dev ros-visualization-msgs
  libactionlib-msgs-dev ros-actionlib-msgs libmove-base-msgs-dev ros-move-base-msgs
  libros-rosgraph-msgs-dev ros-rosgraph-msgs libtf2-msgs-dev ros-tf2-msgs
  # libraries
  libactionlib-dev libtf2-dev libtf2-ros-dev libtf2-geometry-msgs-dev
  # master, launch and test tools
  python3-rosmaster rosout python3-roslaunch python3-rostest librostest-dev python3-rosunit
  python3-rospy python3-rostopic python3-rosnode python3-rosservice python3-rosparam
  python3-rosgraph python3-roslib rospack-tools rosbash
  # python message modules (rostopic, python tests)
  python3-std-msgs python3-std-srvs python3-geometry-msgs python3-sensor-msgs
  python3-nav-msgs python3-map-msgs python3-visualization-msgs python3-actionlib-msgs
  python3-move-base-msgs python3-rosgraph-msgs python3-actionlib python3-tf2-ros
  # C++ unit tests (also used by the core)
  libgtest-dev
)
if [[ "${1:-}" == "--rviz" ]]; then packages+=(rviz); fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi
echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
# Other users may hold the apt lock for a moment: wait for it instead of failing.
apt_opts=(-o DPkg::Lock::Timeout=300)
apt-get "${apt_opts[@]}" update
apt-get "${apt_opts[@]}" install -y --no-install-recommends "${missing[@]}"
