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
#include <optional>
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
  std::string sensor;  ///< a sensor profile (gvdx/io/sensor_profiles.h), applied after the file
  std::vector<std::string> settings;
};

/// A bad input (file, parameter, message) with a message ready to show; gvdx::InputError mapped.
class BridgeInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Every key of the core configuration tree (`gvdx config`), as "section.key" (nested:
/// "explorer.nearest.min_frontier_cells").
std::vector<std::string> configKeys();

/// The ground-truth world, robot, laser, log-odds mapper and navigation of the gvdx simulator,
/// stepped by the sim node (which owns time and talks ROS). No explorer: goals come from outside.
/// A team (configuration key sim.robots > 1, docs/multi-robot.md) is a gvdx::SimulatedTeam: one
/// shared map, each robot its own laser, navigation and unicycle, the others as obstacles. The
/// methods that take a robot (0 to robots() - 1) default to the first, a robot alone.
class SimCore {
 public:
  struct Options {
    std::string env;       // a built-in environment (maps/envs.yaml); both empty: the default
    std::string map_yaml;  // or a map_server YAML
    bool has_start = false;
    Pose start;  // default: the environment's start, or the free cell of largest clearance; a
                 // team's first robot: the others start where sim.team_starts puts them
    std::uint64_t seed = 1;  // laser noise (and the far team starts)
    ConfigRequest config;    // robot, laser, mapper, nav, sim sections
  };
  struct Scan {
    double angle_min = 0.0, angle_increment = 0.0, range_min = 0.0, range_max = 0.0;
    double period = 0.0;        // seconds between scans
    std::vector<float> ranges;  // +inf: no return within range_max (REP 117)
  };
  enum class GoalState { kNone, kActive, kSucceeded, kAborted };
  struct Step {
    GoalState goal = GoalState::kNone;
    std::string goal_message;  // why a goal was aborted
    bool scanned = false;      // a scan was taken and integrated in this step
  };
  struct Metrics {
    double coverage = 0.0;     // against the ground truth (docs/simulator.md), of the shared map
    double path_length = 0.0;  // summed over the robots
    unsigned collisions = 0;   // moves into a true obstacle, summed over the robots
    unsigned robot_collisions = 0;  // moves refused because they would overlap another robot
  };

  /// Throws BridgeInputError for a bad configuration, map or start (or a team that does not fit).
  static std::unique_ptr<SimCore> create(const Options& options);
  virtual ~SimCore() = default;

  virtual int robots() const = 0;
  /// Plans to goal on the current map; an optional yaw is turned to on arrival.
  virtual void setGoal(const Pose& goal, bool use_yaw, int robot = 0) = 0;
  virtual void cancelGoal(int robot = 0) = 0;
  /// Advances the robot by dt() seconds. A team steps each robot once per tick, in order, as
  /// gvdx::Simulation does; the others stand as they are meanwhile.
  virtual Step step(int robot = 0) = 0;

  virtual double dt() const = 0;
  virtual double time() const = 0;  // simulated seconds since the start (the first robot's clock)
  /// Where the robot believes it is in the map frame (its SLAM pose: the true pose plus the
  /// simulated drift, localization.drift_*), which goals are planned from.
  virtual Pose pose(int robot = 0) const = 0;
  virtual double velocity(int robot = 0) const = 0;
  virtual double turnRate(int robot = 0) const = 0;
  virtual const Scan& lastScan(int robot = 0) const = 0;
  virtual std::vector<Pose> path(int robot = 0) const = 0;  // the navigation's current plan
  /// The mapper's current map: trinary (-1, 0, 100) as the core publishes it, or with
  /// probabilities (0..100 for every observed cell, -1 never observed) as some SLAM systems do.
  virtual void copyMap(Grid& out, bool probabilities = false) const = 0;
  /// Cells changed since the last call (empty: none).
  virtual Box takeChanged() = 0;
  virtual Metrics metrics() const = 0;
  virtual double robotRadius() const = 0;
};

/// An exploration method of the core (gvd, nearest, ...) fed with maps from outside, driven by
/// the core's decision loop (gvdx/explore/decision_loop.h), the one the simulator runs: the node
/// reports maps and goal outcomes and acts on the decisions poll() returns.
/// A team (configuration key sim.robots > 1: one central node assigns every robot, as
/// rrt_exploration's assigner does) holds one map and, per robot, its own explorer, decision loop
/// and progress watch; each robot's decisions see the others as gvdx::Teammate (their poses and
/// active goals), as gvdx::Simulation's do. The methods that take a robot (0 to robots() - 1)
/// default to the first, a robot alone; poses come one per robot.
class ExplorerCore {
 public:
  struct Options {
    std::string method = "gvd";
    std::uint64_t seed = 1;
    ConfigRequest config;  // robot (footprint), nav (inflation), loop, explorer sections
  };
  /// How move_base ended the goal the loop handed out.
  enum class Outcome { kReached, kFailed, kPreempted };
  struct Decision {
    enum class Kind { kGoal, kFinished, kKeepGoal };
    Kind kind = Kind::kFinished;
    Pose goal;  // valid for kGoal
    bool has_yaw = false;
    std::string strategy;
    double wall_ms = 0.0;  // compute time of the decision
  };
  struct Point {
    double x = 0.0, y = 0.0;
  };
  struct Picture {
    std::vector<Point> gvd, local_frontiers, global_frontiers, tour;
  };

  /// The method names the core knows.
  static std::vector<std::string> methods();
  /// Throws BridgeInputError for an unknown method (naming the known ones) or a bad config.
  static std::unique_ptr<ExplorerCore> create(const Options& options);
  virtual ~ExplorerCore() = default;

  virtual int robots() const = 0;
  /// A whole map (the first, a republished one, or one resized or moved). Throws
  /// std::invalid_argument unless there is one pose per robot.
  virtual void setMap(const Grid& grid, const std::vector<Pose>& robots, double time_s) = 0;
  void setMap(const Grid& grid, const Pose& robot, double time_s) {
    setMap(grid, std::vector<Pose>{robot}, time_s);
  }
  /// An update of box: data has box.width() * box.height() cells, row-major. Cells outside the
  /// current map are ignored.
  virtual void updateMap(const Box& box, const std::vector<std::int8_t>& data,
                         const std::vector<Pose>& robots, double time_s) = 0;
  void updateMap(const Box& box, const std::vector<std::int8_t>& data, const Pose& robot,
                 double time_s) {
    updateMap(box, data, std::vector<Pose>{robot}, time_s);
  }
  virtual bool hasMap() const = 0;
  /// Known cells / all cells of the current map.
  virtual double knownFraction() const = 0;

  /// (Re)starts exploring at time_s: the first decision comes after loop.warmup_s.
  virtual void start(double time_s, int robot = 0) = 0;
  virtual bool warmingUp(double time_s, int robot = 0) const = 0;
  /// A decision at the next poll, reason requested (as if the explorer had asked).
  virtual void request(int robot = 0) = 0;
  /// move_base ended the goal the last decision handed out.
  virtual void goalEnded(Outcome outcome, int robot = 0) = 0;
  /// The robot's decision due now, if one is (needs a map): a goal to send (it replaces the
  /// active one), keep, or finished. robots: every robot's pose, the others' as its teammates.
  virtual std::optional<Decision> poll(const std::vector<Pose>& robots, double time_s,
                                       int robot) = 0;
  std::optional<Decision> poll(const Pose& robot, double time_s) {
    return poll(std::vector<Pose>{robot}, time_s, 0);
  }

  /// The no-progress check for a goal sent to move_base (loop.stall_timeout_s and
  /// loop.stall_progress_m): watch a new goal from where the robot is, restart the clock (time
  /// without a pose does not count), ask whether it stalled.
  virtual void watchProgress(const Pose& goal, const Pose& pose, double time_s, int robot = 0) = 0;
  virtual void restartProgressClock(double time_s, int robot = 0) = 0;
  virtual bool progressStalled(const Pose& pose, double time_s, int robot = 0) = 0;
  virtual double progressTimeout() const = 0;

  virtual Picture picture(int robot = 0) const = 0;
};

}  // namespace gvdx_ros
