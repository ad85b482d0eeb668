#include "gvdx_ros/conversions.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace gvdx_ros {
namespace {

Box clipped(Box b, const Grid& g) {
  b.x0 = std::max(b.x0, 0);
  b.y0 = std::max(b.y0, 0);
  b.x1 = std::min(b.x1, g.width);
  b.y1 = std::min(b.y1, g.height);
  return b.empty() ? Box{} : b;
}

}  // namespace

Grid fromMsg(const nav_msgs::OccupancyGrid& msg) {
  const auto& info = msg.info;
  const std::size_t expected = std::size_t(info.width) * std::size_t(info.height);
  if (msg.data.size() != expected) {
    throw BridgeInputError("map: data has " + std::to_string(msg.data.size()) +
                           " cells, width * height = " + std::to_string(expected));
  }
  if (!(std::isfinite(info.resolution) && info.resolution > 0.0f)) {
    throw BridgeInputError("map: resolution must be finite and > 0");
  }
  if (!std::isfinite(info.origin.position.x) || !std::isfinite(info.origin.position.y)) {
    throw BridgeInputError("map: origin must be finite");
  }
  if (std::abs(yawOf(info.origin.orientation)) > 1e-6) {
    throw BridgeInputError("map: rotated origins are not supported (origin yaw " +
                           std::to_string(yawOf(info.origin.orientation)) + " rad)");
  }
  Grid grid;
  grid.width = int(info.width);
  grid.height = int(info.height);
  grid.resolution = double(info.resolution);
  grid.origin_x = info.origin.position.x;
  grid.origin_y = info.origin.position.y;
  grid.data.assign(msg.data.begin(), msg.data.end());
  return grid;
}

nav_msgs::OccupancyGrid toMsg(const Grid& grid, const std::string& frame_id,
                              const ros::Time& stamp) {
  nav_msgs::OccupancyGrid msg;
  msg.header.frame_id = frame_id;
  msg.header.stamp = stamp;
  msg.info.map_load_time = stamp;
  msg.info.resolution = float(grid.resolution);
  msg.info.width = std::uint32_t(grid.width);
  msg.info.height = std::uint32_t(grid.height);
  msg.info.origin.position.x = grid.origin_x;
  msg.info.origin.position.y = grid.origin_y;
  msg.info.origin.orientation.w = 1.0;
  msg.data.assign(grid.data.begin(), grid.data.end());
  return msg;
}

Box applyUpdate(const map_msgs::OccupancyGridUpdate& u, Grid& grid) {
  if (u.data.size() != std::size_t(u.width) * std::size_t(u.height)) {
    throw BridgeInputError(
        "map_updates: data has " + std::to_string(u.data.size()) +
        " cells, width * height = " + std::to_string(std::size_t(u.width) * std::size_t(u.height)));
  }
  const Box box = clipped({u.x, u.y, u.x + int(u.width), u.y + int(u.height)}, grid);
  for (int y = box.y0; y < box.y1; ++y) {
    for (int x = box.x0; x < box.x1; ++x) {
      grid.data[std::size_t(y) * std::size_t(grid.width) + std::size_t(x)] =
          u.data[std::size_t(y - u.y) * u.width + std::size_t(x - u.x)];
    }
  }
  return box;
}

map_msgs::OccupancyGridUpdate toUpdateMsg(const Grid& grid, Box box, const std::string& frame_id,
                                          const ros::Time& stamp) {
  box = clipped(box, grid);
  map_msgs::OccupancyGridUpdate u;
  u.header.frame_id = frame_id;
  u.header.stamp = stamp;
  u.x = box.x0;
  u.y = box.y0;
  u.width = std::uint32_t(box.width());
  u.height = std::uint32_t(box.height());
  u.data.reserve(std::size_t(box.width()) * std::size_t(box.height()));
  for (int y = box.y0; y < box.y1; ++y) {
    const auto row = grid.data.begin() + std::ptrdiff_t(y) * grid.width;
    u.data.insert(u.data.end(), row + box.x0, row + box.x1);
  }
  return u;
}

double yawOf(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

geometry_msgs::Quaternion quaternionOfYaw(double yaw) {
  geometry_msgs::Quaternion q;
  q.z = std::sin(yaw / 2.0);
  q.w = std::cos(yaw / 2.0);
  return q;
}

Pose toPose(const geometry_msgs::Pose& p) {
  return {p.position.x, p.position.y, yawOf(p.orientation)};
}

Pose toPose(const geometry_msgs::Transform& t) {
  return {t.translation.x, t.translation.y, yawOf(t.rotation)};
}

geometry_msgs::Pose toPoseMsg(const Pose& pose) {
  geometry_msgs::Pose p;
  p.position.x = pose.x;
  p.position.y = pose.y;
  p.orientation = quaternionOfYaw(pose.yaw);
  return p;
}

geometry_msgs::Transform toTransformMsg(const Pose& pose) {
  geometry_msgs::Transform t;
  t.translation.x = pose.x;
  t.translation.y = pose.y;
  t.rotation = quaternionOfYaw(pose.yaw);
  return t;
}

}  // namespace gvdx_ros
