#pragma once
// `gvdx-ros2 sim`: the gvdx simulator as a ROS 2 world for tests (docs/ros2.md). It publishes
// what slam_toolbox and a robot base would (/map, /tf, /tf_static, /clock) and stands in for
// Nav2: goals on /goal_pose start a navigation whose NavigateToPose status it publishes.

#include <cstdint>
#include <string>

#include "gvdx/ros2/ros2_config.h"

namespace gvdx_ros2 {

struct SimRequest {
  std::string env;       ///< a built-in environment; or
  std::string map_yaml;  ///< a map_server YAML (both empty: the default environment)
  std::uint64_t seed = 1;
  gvdx::Ros2Config config;  ///< run sections and the ros2 frames and topics
  std::string odom_frame = "odom";
  double real_time_factor = 10.0;  ///< simulated seconds per wall second
  double map_period_s = 1.0;       ///< simulated seconds between maps (slam_toolbox: 5 s)
};

/// Runs until a stop signal, then prints the run's metrics as JSON on stdout. Throws
/// gvdx_ros::BridgeInputError for a bad map or configuration, DdsError when DDS fails.
int simulate(const SimRequest& request);

}  // namespace gvdx_ros2
