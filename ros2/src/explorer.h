#pragma once
// `gvdx-ros2 explore`: the explorer on a ROS 2 robot, over DDS (docs/ros2.md).

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "gvdx/ros2/ros2_config.h"

namespace gvdx_ros2 {

struct ExploreRequest {
  std::string method = "gvd";
  std::uint64_t seed = 1;
  gvdx::Ros2Config config;
  double max_wall_s = 0.0;  ///< give up after this long (0: never); exit code 1
};

/// Explores until the method finishes (exit code 0), a stop signal (0) or max_wall_s (1).
/// Throws gvdx_ros::BridgeInputError for a bad method or configuration, DdsError when DDS fails.
int explore(const ExploreRequest& request);

/// The explorer's readers and writers, as Cyclone reports them (describeEndpoint), by role.
nlohmann::json explorerEndpoints(const ExploreRequest& request);

}  // namespace gvdx_ros2
