#pragma once
// ROS 2 messages (idlc's C types) as JSON, field for field as the .msg definitions name them, so
// a decoded message compares with what an independent implementation decodes or was given.

#include <nlohmann/json.hpp>

#include "messages.h"

namespace gvdx_ros2::wire {

nlohmann::json toJson(const geometry_msgs_msg_dds__PoseStamped_& m);
nlohmann::json toJson(const nav_msgs_msg_dds__Path_& m);
nlohmann::json toJson(const nav_msgs_msg_dds__OccupancyGrid_& m);
nlohmann::json toJson(const tf2_msgs_msg_dds__TFMessage_& m);
nlohmann::json toJson(const action_msgs_msg_dds__GoalStatusArray_& m);
nlohmann::json toJson(const visualization_msgs_msg_dds__MarkerArray_& m);
nlohmann::json toJson(const rosgraph_msgs_msg_dds__Clock_& m);

}  // namespace gvdx_ros2::wire
