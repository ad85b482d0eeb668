#pragma once
// The Explorer interface: every exploration method (gvd, nearest, greedy, rrt, mexplore)
// implements it, and every front end (simulator, benchmark, ROS node) drives it the same way.
//
// Contract:
//  - observe() is called after every map update with the cells that changed. It must be cheap
//    (incremental bookkeeping only). It returns true to ask for a decision now (for example when
//    the current goal stopped being worth reaching, or new real-time frontiers appeared).
//  - decide() is the one main method: given the map and the robot pose it returns a goal, or
//    kFinished when nothing reachable is left to explore. It is called at the start, when the
//    previous goal was reached or failed, and when observe() asked for it. A goal must lie in
//    known free space with clearance for the robot; the caller plans and drives to it.
//  - kKeepGoal keeps the active goal; with no active goal it means "wait": the robot stands,
//    and the explorer is asked again after a short while (loop.idle_retry_s,
//    explore/decision_loop.h) or when observe() asks, for methods whose frontiers take time to
//    appear (the RRT detectors).
//  - The explorer is told why it is asked (DecisionReason) and which goal failed, so it can
//    blacklist unreachable goals. It keeps no reference to the map between calls.
//  - kFinished is a claim the front end checks (frontierRule()): a method that gives up
//    with reachable frontiers left has stopped early, whatever its own rules say.
//  - Explorers are deterministic given their seed and inputs, and never print or do I/O.

#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "gvdx/common/profiler.h"
#include "gvdx/frontier/frontier_rule.h"
#include "gvdx/grid/geometry.h"
#include "gvdx/grid/occupancy_grid.h"

namespace gvdx {

/// What changed in the map at one update (for example one laser scan).
struct MapChange {
  CellBox box;                              ///< bounding box of cells whose state changed
  const std::vector<std::size_t>* cells{};  ///< indices of those cells (may be null: use box)
  bool geometry_changed = false;            ///< the grid was resized or moved: start over
};

enum class DecisionReason { kStart, kGoalReached, kGoalFailed, kRequested };

/// Another robot of the team, as the deciding robot knows it (docs/multi-robot.md).
struct Teammate {
  Point2 position;
  std::optional<Point2> goal;  ///< the goal it drives to, if any
};

struct DecisionContext {
  const OccupancyGrid& map;
  Pose2 robot;
  double time_s = 0.0;
  DecisionReason reason = DecisionReason::kStart;
  std::optional<Point2> previous_goal;  ///< the goal that was reached, failed or is active
  /// The other robots sharing this map (empty for a robot alone). Methods that coordinate use
  /// it to divide the work; the others ignore it.
  std::span<const Teammate> team = {};
};

struct Decision {
  enum class Kind { kGoal, kFinished, kKeepGoal };
  Kind kind = Kind::kFinished;
  Point2 goal{};
  /// Heading to turn to on arrival (as a move_base goal's orientation): explorers face the
  /// frontier they chose, so that it falls in the laser's field of view.
  std::optional<double> goal_yaw;
  std::string_view strategy;  ///< which rule chose it (for per-strategy counts), may be empty

  static Decision goTo(Point2 p, std::optional<double> yaw, std::string_view strategy = {}) {
    return {Kind::kGoal, p, yaw, strategy};
  }
  static Decision finished() { return {Kind::kFinished, {}, {}, {}}; }
  static Decision keepGoal() { return {Kind::kKeepGoal, {}, {}, {}}; }
};

/// The heading from `from` towards `to`; nothing if they (almost) coincide.
std::optional<double> headingTowards(Point2 from, Point2 to);

/// What an explorer can show of its state (drawn in trajectory.png and ROS markers).
struct ExplorerPicture {
  std::vector<Cell> gvd_cells;
  std::vector<Point2> local_frontiers;
  std::vector<Point2> global_frontiers;
  std::vector<Point2> tour;
};

class Explorer {
 public:
  virtual ~Explorer() = default;
  virtual std::string_view name() const = 0;
  virtual bool observe(const OccupancyGrid& map, const MapChange& change, Pose2 robot,
                       double time_s, Profiler* profiler) = 0;
  virtual Decision decide(const DecisionContext& context, Profiler* profiler) = 0;
  /// The classic frontiers (frontier/wavefront.h) this method still explores. When it says
  /// finished, the front end checks its map for reachable frontiers the rule counts: any left
  /// make the run an early stop, not a finish.
  virtual FrontierRule frontierRule() const = 0;
  virtual ExplorerPicture picture() const { return {}; }
};

}  // namespace gvdx
