#pragma once
// The configuration of `gvdx-ros2` (docs/ros2.md): the whole run configuration tree (robot,
// nav, loop, explorer, ... as `gvdx config` prints it) plus a `ros2` section with the frames,
// topics and DDS domain of the robot. ROS-free and DDS-free: plain names and numbers.

#include <string>
#include <vector>

#include "gvdx/config/run_config.h"

namespace gvdx {

struct Ros2Options {
  int domain_id = -1;  ///< -1: $ROS_DOMAIN_ID, or 0 when that is unset (as ROS 2 does)
  std::string map_frame = "map";
  std::string base_frame = "base_link";
  std::string map_topic = "/map";
  std::string tf_topic = "/tf";
  std::string tf_static_topic = "/tf_static";
  std::string goal_topic = "/goal_pose";
  std::string nav_status_topic = "/navigate_to_pose/_action/status";
  std::string markers_topic = "/gvdx/markers";
  std::string plan_topic = "/gvdx/plan";
  std::string clock_topic = "/clock";
  bool use_sim_time = false;  ///< time from clock_topic (a simulator) instead of the wall clock
  double rate_hz = 4.0;       ///< how often the explorer looks at tf, the goal and the loop
  double tf_timeout_s = 2.0;  ///< a map -> base transform older than this is no pose
  double markers_period_s = 1.0;
  int max_map_cells = 100'000'000;  ///< a larger map is rejected (100 MB of int8 cells)
  void visit(OptionVisitor& v);
};

/// The run configuration and the ros2 section, loaded from one file.
struct Ros2Config final : Configurable {
  RunConfig run;
  Ros2Options ros2;
  void visit(OptionVisitor& v) override;
};

/// A YAML file (may be empty), then "section.key=value" settings; InputError naming the key,
/// a topic name ROS 2 rejects or an empty frame name.
Ros2Config loadRos2Config(const std::string& file, const std::vector<std::string>& settings);

}  // namespace gvdx
