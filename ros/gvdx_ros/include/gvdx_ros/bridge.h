#pragma once
// The firewall between the ROS nodes and the gvdx core.
//
// ROS 1's generated message headers (gencpp, Noetic generation) use
// std::allocator<void>::rebind, which C++20 removed: with g++ 12 they compile only as C++17. The
// core is C++20 and its headers need it. So the nodes (C++17, ROS headers) and the core (C++20,
// no ROS) never meet in one translation unit: the bridge (src/bridge/*.cpp, C++20, no ROS
// headers) implements this header, which is plain C++17 with standard types only.

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace gvdx_ros {

/// An occupancy grid as nav_msgs/OccupancyGrid stores it: row-major, row 0 first, -1 unknown,
/// 0..100 occupancy in percent, origin = the lower-left corner of cell (0, 0), axis-aligned.
struct Grid {
  int width = 0;
  int height = 0;
  double resolution = 0.05;
  double origin_x = 0.0;
  double origin_y = 0.0;
  std::vector<std::int8_t> data;
};

/// A half-open box of cells [x0, x1) x [y0, y1), as gvdx::CellBox.
struct Box {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x0 >= x1 || y0 >= y1; }
  int width() const { return empty() ? 0 : x1 - x0; }
  int height() const { return empty() ? 0 : y1 - y0; }
};

struct Pose {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};

/// Configuration for the core: a YAML file (may be empty), then "section.key=value" settings.
/// Validation (unknown keys, types, bounds) is the core's own; failures throw BridgeInputError.
struct ConfigRequest {
  std::string file;
  std::vector<std::string> settings;
};

/// A bad input (file, parameter, message) with a message ready to show; gvdx::InputError mapped.
class BridgeInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Every key of the core configuration tree, as "section.key" (nested: "explorer.gvd.delta").
std::vector<std::string> configKeys();

/// The ground-truth world, robot, laser, mapper and navigation, stepped by the sim node.
class SimCore {
 public:
  struct Options {
    std::string map_yaml;  // a map_server YAML; empty: the placeholder room (until gvdx::sim)
    double room_width = 8.0, room_height = 6.0, resolution = 0.1;  // placeholder room only
    bool has_start = false;
    Pose start;
    double dt = 0.05;  // seconds per step
    double max_speed = 0.3, max_turn_rate = 2.0, goal_tolerance = 0.15;
    double scan_period = 0.1;
    double laser_range = 10.0, laser_fov = 4.71238898038469, laser_range_min = 0.05;
    int laser_rays = 271;
    ConfigRequest config;
  };
  struct Scan {
    double angle_min = 0.0, angle_increment = 0.0, range_min = 0.0, range_max = 0.0;
    std::vector<float> ranges;
  };
  enum class GoalState { kNone, kActive, kSucceeded, kAborted };
  struct Step {
    GoalState goal = GoalState::kNone;
    std::string goal_message;  // why a goal was aborted
    bool scanned = false;      // a scan was taken (and integrated) in this step
  };
  struct Metrics {
    double coverage = 0.0;
    double path_length = 0.0;
    unsigned collisions = 0;
  };

  /// Throws BridgeInputError for bad options or an unreadable map.
  static std::unique_ptr<SimCore> create(const Options& options);
  virtual ~SimCore() = default;

  virtual void setGoal(const Pose& goal) = 0;
  virtual void cancelGoal() = 0;
  /// Advances the simulation by dt.
  virtual Step step() = 0;

  virtual double time() const = 0;  // simulated seconds since the start
  virtual Pose pose() const = 0;
  virtual double velocity() const = 0;
  virtual double turnRate() const = 0;
  virtual const Scan& lastScan() const = 0;
  /// The mapper's current map.
  virtual void copyMap(Grid& out) const = 0;
  /// Cells changed since the last call (empty: none); geometryChanged: the map was resized.
  virtual Box takeChanged(bool& geometry_changed) = 0;
  virtual Metrics metrics() const = 0;
};

}  // namespace gvdx_ros
