#pragma once
// ROS 2 messages gvdx writes without DDS (recordings, gvdx explore --record): their CDR bytes
// from gvdx types, their ros2msg definitions (MCAP schemas), and the one set of markers every
// front end shows (the GVD, the frontiers, the tour, the goal and the robot).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gvdx/grid/geometry.h"
#include "gvdx/grid/occupancy_grid.h"
#include "gvdx/sim/laser.h"

namespace gvdx {

/// One visualization_msgs/Marker.
struct MarkerSpec {
  std::string ns;
  std::int32_t type = 0;  ///< ARROW 0, SPHERE 2, LINE_STRIP 4, SPHERE_LIST 7, POINTS 8
  float r = 1.0f, g = 1.0f, b = 1.0f;
  double scale = 0.1;
  std::vector<Point2> points;  ///< for lists and strips
  Pose2 pose;                  ///< for single shapes
  bool remove = false;         ///< DELETE instead of ADD
};

/// What an explorer shows, in world coordinates.
struct ExplorationPicture {
  std::vector<Point2> gvd, local_frontiers, global_frontiers, tour;
};

/// The markers of a picture, the goal (removed when there is none) and the robot.
std::vector<MarkerSpec> explorationMarkers(const ExplorationPicture& picture,
                                           const std::optional<Pose2>& goal, Pose2 robot);

using CdrBytes = std::vector<std::uint8_t>;

/// nav_msgs/msg/OccupancyGrid.
CdrBytes occupancyGridCdr(const OccupancyGrid& map, const std::string& frame, double stamp_s);
/// tf2_msgs/msg/TFMessage with one transform.
CdrBytes transformCdr(const std::string& parent, const std::string& child, double stamp_s,
                      Pose2 pose);
/// sensor_msgs/msg/LaserScan (REP 117: +inf where no return).
CdrBytes laserScanCdr(const LaserScan& scan, const std::string& frame, double stamp_s,
                      double scan_time_s);
/// geometry_msgs/msg/PoseStamped.
CdrBytes poseStampedCdr(const std::string& frame, double stamp_s, Pose2 pose);
/// visualization_msgs/msg/MarkerArray.
CdrBytes markerArrayCdr(const std::string& frame, double stamp_s,
                        const std::vector<MarkerSpec>& markers);

/// The ros2msg definition of a type gvdx writes ("nav_msgs/msg/OccupancyGrid"): its .msg
/// text, then each type it uses after a line of '=' and "MSG: pkg/msg/Name", as rosbag2 writes
/// MCAP schemas. InputError for a type gvdx does not write.
std::string messageDefinition(const std::string& ros_type);

}  // namespace gvdx
