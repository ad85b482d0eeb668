#include "gvdx/ros2/ros2_config.h"

#include "gvdx/common/error.h"
#include "gvdx/io/config.h"
#include "gvdx/ros2/names.h"

namespace gvdx {

void Ros2Options::visit(OptionVisitor& v) {
  v.field("domain_id", domain_id, "DDS domain (ROS_DOMAIN_ID); -1: $ROS_DOMAIN_ID or 0", {-1, 232});
  v.field("map_frame", map_frame, "the frame of the map and of the goals sent");
  v.field("base_frame", base_frame, "the robot's frame (tf map_frame -> base_frame)");
  v.field("map_topic", map_topic, "nav_msgs/OccupancyGrid from SLAM (transient local)");
  v.field("tf_topic", tf_topic, "tf2_msgs/TFMessage, dynamic transforms");
  v.field("tf_static_topic", tf_static_topic, "tf2_msgs/TFMessage, static transforms");
  v.field("goal_topic", goal_topic, "geometry_msgs/PoseStamped goals (Nav2's bt_navigator)");
  v.field("nav_status_topic", nav_status_topic,
          "action_msgs/GoalStatusArray of the NavigateToPose action");
  v.field("markers_topic", markers_topic, "visualization_msgs/MarkerArray: frontiers, GVD, goal");
  v.field("plan_topic", plan_topic, "nav_msgs/Path: the explorer's planned tour");
  v.field("clock_topic", clock_topic, "rosgraph_msgs/Clock, read when use_sim_time");
  v.field("use_sim_time", use_sim_time, "take time from clock_topic instead of the wall clock");
  v.field("rate_hz", rate_hz, "how often tf, the goal and the decision loop are looked at",
          {0.1, 1000.0});
  v.field("tf_timeout_s", tf_timeout_s, "a map -> base transform older than this is no pose",
          kPositive);
  v.field("markers_period_s", markers_period_s, "seconds between marker and plan messages",
          kPositive);
  v.field("max_map_cells", max_map_cells, "maps with more cells are rejected", {1, 1e9});
}

void Ros2Config::visit(OptionVisitor& v) {
  run.visit(v);
  v.section("ros2", ros2, "the ROS 2 topic interface (gvdx-ros2, docs/ros2.md)");
}

Ros2Config loadRos2Config(const std::string& file, const std::vector<std::string>& settings) {
  Ros2Config config;
  if (!file.empty()) applyConfigFile(config, file);
  for (const auto& s : settings) applyConfigSetting(config, s);
  const Ros2Options& o = config.ros2;
  for (const std::string* topic :
       {&o.map_topic, &o.tf_topic, &o.tf_static_topic, &o.goal_topic, &o.nav_status_topic,
        &o.markers_topic, &o.plan_topic, &o.clock_topic}) {
    ddsTopicName(*topic);  // InputError naming a topic ROS 2 would reject
  }
  if (o.map_frame.empty() || o.base_frame.empty()) throw InputError("ros2: empty frame name");
  return config;
}

}  // namespace gvdx
