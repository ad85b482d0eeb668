#pragma once
// Navigation standing in for move_base: a global grid planner on the current map inflated by
// the robot radius plus a margin, the margin passable at a high cost as move_base's inscribed
// band is (gvdx/grid/traversability.h; unknown cells traversable, as with allow_unknown),
// a path follower within the robot's limits, replanning when newly seen obstacles block the
// path, and goal outcomes: reached within a tolerance, or failed when no path exists or no
// progress is made for a while.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "gvdx/config/sim_options.h"
#include "gvdx/grid/occupancy_grid.h"
#include "gvdx/sim/mapper.h"
#include "gvdx/sim/robot.h"

namespace gvdx {

/// A* or Dijkstra on an 8-connected grid with an inflation cost.
class GridPlanner {
 public:
  GridPlanner(NavOptions options, RobotOptions robot) : options_(options), robot_(robot) {}
  /// Brings the obstacle clearance up to date with map, where cells in `changed` may differ
  /// from the last call (everything is recomputed when the geometry changed). Clearance is
  /// exact up to the distance the costs look at and recomputed only near the changes.
  void setMap(const OccupancyGrid& map, const CellBox& changed);
  /// A path (world points, start first) from start to any passable cell within tolerance of
  /// goal, or nothing if there is none. Cells within avoid_radius_m of a point of avoid are
  /// impassable (other robots, as they stand). A request that failed before, from the same start
  /// cell, with no clearance changed since, fails again without a search.
  std::optional<std::vector<Point2>> plan(Point2 start, Point2 goal, double tolerance_m,
                                          std::span<const Point2> avoid = {},
                                          double avoid_radius_m = 0.0);
  /// Whether the robot may pass through cell c (traversability.h, away from the start).
  bool passable(Cell c) const;
  /// Whether the robot may stand at cell c, as a goal (clearance >= the inflation radius).
  bool standable(Cell c) const;
  const GridGeometry& geometry() const { return geometry_; }
  /// Searches run so far (requests answered from the failures seen do not count).
  std::int64_t searches() const { return searches_; }

 private:
  // What a search depends on besides the clearance: the same request fails the same way.
  struct Request {
    Cell start;
    Point2 goal_m;
    double tolerance_m;
    std::vector<Point2> avoid;
    double avoid_radius_m;
    friend bool operator==(const Request&, const Request&) = default;
  };
  static constexpr std::size_t kMaxFailures = 16;  // enough for a goal retried from a few cells

  NavOptions options_;
  RobotOptions robot_;
  GridGeometry geometry_;
  void updateClearance(const OccupancyGrid& map, const CellBox& region);
  std::optional<std::vector<Point2>> search(Point2 start_m, Point2 goal_m, double tolerance_m,
                                            std::span<const Point2> avoid, double avoid_radius_m);

  std::vector<float> clearance2_;  // squared distance to the nearest occupied cell [cells^2],
                                   // capped at cap2_
  float cap2_ = 0.0f;
  std::vector<float> g_;
  std::vector<std::int32_t> parent_;
  std::vector<std::uint32_t> visited_;
  std::uint32_t search_id_ = 0;
  std::int64_t searches_ = 0;
  // Requests that found no path since the clearance last changed: a goal the explorer picks
  // again at once (gvd-paper keeps no blacklist) would otherwise be searched at every tick, each
  // search flooding everything the robot can reach.
  std::vector<Request> failures_;
};

enum class NavState { kIdle, kActive, kReached, kFailed };

class Navigator {
 public:
  /// team_rank: the robot's place in its team (0 for a robot alone), which orders who gives way.
  Navigator(NavOptions options, RobotOptions robot, int team_rank = 0);

  /// Where the other robots of the team stand now (the same footprint as this one). Plans go
  /// around them where there is a way; the robot waits rather than come within robot_gap_m of
  /// one, and after waiting nav.robot_wait_replan_s x (team_rank + 1) plans around them with no
  /// way through, failing the goal when there is none.
  void setTeammates(std::span<const Point2> positions) {
    teammates_.assign(positions.begin(), positions.end());
  }

  /// Plans to goal on map; the state becomes kActive, or kFailed if there is no path. With a
  /// yaw, the robot turns to it on arrival before the goal counts as reached.
  void setGoal(Point2 goal, std::optional<double> yaw, const OccupancyGrid& map, Pose2 pose,
               double time_s);
  void cancel();
  /// Called after each map update: replans if newly occupied cells block the remaining path.
  void onMapUpdate(const MapUpdate& update);
  /// A loop closure moved the robot's believed pose (PoseDrift) in a map frame that stays put:
  /// the goal keeps its place on the map, and the path is planned again from the corrected pose
  /// at the next step.
  void onPoseCorrection();
  /// The velocity command for the next dt; detects arrival and lack of progress.
  Twist step(const OccupancyGrid& map, Pose2 pose, double time_s, double dt_s);

  NavState state() const { return state_; }
  std::optional<Point2> goal() const { return goal_; }
  const std::vector<Point2>& path() const { return path_; }
  int plans() const { return plans_; }
  int waits() const { return waits_; }    ///< times it stopped for another robot
  int yields() const { return yields_; }  ///< waits that ended in a plan around the other

 private:
  /// around_teammates_only: no plan through the other robots, even where there is no other.
  bool replan(const OccupancyGrid& map, Pose2 pose, bool around_teammates_only = false);
  /// Whether moving from here to next brings the robot within the gap of a teammate.
  bool closingOnTeammate(Point2 here, Point2 next) const;
  Twist waitForTeammate(Twist command, const OccupancyGrid& map, Pose2 pose, double time_s);
  /// True when the robot has not come closer than its closest approach (by any plan) for longer
  /// than the progress timeout plus the time to drive back the largest detour since, or when
  /// max_longer_plans replans have lengthened the path since.
  bool oscillating(double remaining_m, double time_s);
  /// Length of the path left from here; advances progress_.
  double remainingAlongPath(Point2 here);
  void markPath(bool on);
  bool knownCollision(const OccupancyGrid& map, Point2 p) const;
  bool segmentClear(const OccupancyGrid& map, Point2 a, Point2 b) const;
  Twist escape(const OccupancyGrid& map, Pose2 pose, double dt_s) const;

  static constexpr double kEscapeTime_s = 4.0;         // at most this long
  static constexpr double kEscapeClearance_m = 0.05;   // until this far from what it touched
  static constexpr double kAlignedHeading_rad = 0.05;  // facing the target: no more turning
  static constexpr double kMinTurn_rps = 0.3;          // turning on the spot, at least this

  NavOptions options_;
  RobotOptions robot_;
  GridPlanner planner_;
  NavState state_ = NavState::kIdle;
  std::optional<Point2> goal_;
  std::optional<double> goal_yaw_;
  bool arrived_ = false;  // at the goal position, turning to goal_yaw_
  std::vector<Point2> path_;
  std::size_t progress_ = 0;             // index of the path point the robot is at
  std::vector<std::int32_t> path_mark_;  // path point index + 1 for cells near the path
  GridGeometry marked_geometry_;
  bool replan_needed_ = false;
  double escape_until_s_ = -1.0;
  CellBox dirty_;                  // map changes the planner has not seen yet
  double best_remaining_m_ = 0.0;  // shortest remaining length, along the current plan
  // The shortest remaining length of any plan for this goal, unshifted by replans, when it was
  // reached, and the most the remaining length has exceeded it since (the detour to drive back).
  double closest_remaining_m_ = 0.0;
  double closest_time_s_ = 0.0;
  double detour_m_ = 0.0;
  int longer_plans_ = 0;  // replans that lengthened the path by longer_plan_min_m since then
  double last_progress_time_s_ = 0.0;
  int plans_ = 0;
  int team_rank_ = 0;
  std::vector<Point2> teammates_;
  std::optional<double> waiting_since_s_;  // stopped for a teammate since
  int waits_ = 0, yields_ = 0;
};

}  // namespace gvdx
