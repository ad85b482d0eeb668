#pragma once
// ROS 2 names as DDS sees them (rmw_cyclonedds and rmw_fastrtps agree): topic /map is the DDS
// topic rt/map, message type nav_msgs/msg/OccupancyGrid the DDS type
// nav_msgs::msg::dds_::OccupancyGrid_.

#include <string>

namespace gvdx {

/// The DDS topic of a ROS 2 topic name (absolute, or relative to the root namespace: gvdx runs
/// in no namespace). InputError for a name ROS 2 rejects (empty, "//", a trailing '/', a
/// character other than [A-Za-z0-9_/], a token starting with a digit, '~' or '{}' substitutions).
std::string ddsTopicName(const std::string& ros_topic);

/// The DDS type name of "pkg/msg/Name" (InputError for anything else).
std::string ddsTypeName(const std::string& ros_type);

}  // namespace gvdx
