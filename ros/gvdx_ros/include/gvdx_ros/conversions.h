#pragma once
// Conversions between the bridge types (gvdx_ros/bridge.h) and ROS messages. C++17, like every
// translation unit that includes ROS message headers.

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Quaternion.h>
#include <geometry_msgs/Transform.h>
#include <map_msgs/OccupancyGridUpdate.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/time.h>

#include <string>

#include "gvdx_ros/bridge.h"

namespace gvdx_ros {

/// The grid of a nav_msgs/OccupancyGrid. Cell values are copied unchanged (SLAM maps with
/// probabilities 0..100 stay probabilities: the core classifies them by its thresholds).
/// Throws BridgeInputError when the message is inconsistent (data size, resolution) or when the
/// origin is rotated (gvdx grids are axis-aligned with their frame).
Grid fromMsg(const nav_msgs::OccupancyGrid& msg);

nav_msgs::OccupancyGrid toMsg(const Grid& grid, const std::string& frame_id,
                              const ros::Time& stamp);

/// Writes an update (map_msgs/OccupancyGridUpdate, as costmap_2d and the sim node publish it)
/// into grid and returns the box of cells it covered, clipped to the grid (empty when the update
/// lies outside). Throws BridgeInputError when data does not match width * height.
Box applyUpdate(const map_msgs::OccupancyGridUpdate& update, Grid& grid);

/// The cells of box (clipped to grid) as an update message.
map_msgs::OccupancyGridUpdate toUpdateMsg(const Grid& grid, Box box, const std::string& frame_id,
                                          const ros::Time& stamp);

double yawOf(const geometry_msgs::Quaternion& q);
geometry_msgs::Quaternion quaternionOfYaw(double yaw);
Pose toPose(const geometry_msgs::Pose& pose);
Pose toPose(const geometry_msgs::Transform& transform);
geometry_msgs::Pose toPoseMsg(const Pose& pose);
geometry_msgs::Transform toTransformMsg(const Pose& pose);

}  // namespace gvdx_ros
