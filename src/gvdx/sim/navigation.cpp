#include "gvdx/sim/navigation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>

#include "gvdx/grid/cell_loops.h"
#include "gvdx/grid/distance_transform.h"
#include "gvdx/grid/footprint.h"
#include "gvdx/grid/traversability.h"
#include "gvdx/sim/localization.h"

namespace gvdx {
namespace {

// Whether p lies within radius_m of any of points (the other robots a plan goes around).
bool nearAny(Point2 p, std::span<const Point2> points, double radius_m) {
  for (const Point2& q : points)
    if (distance(p, q) < radius_m) return true;
  return false;
}

// Calls visit(d) for every known obstacle cell within reach_m of p, with d = p minus the
// nearest point of the cell's square (not its centre, so the cell a disc nearly touches counts
// most).
template <class Visit>
void forEachKnownObstacleNear(const OccupancyGrid& map, Point2 p, double reach_m, Visit visit) {
  const GridGeometry& g = map.geometry();
  const double res = g.resolution();
  const Cell c = g.cellOf(p);
  const int r = g.cellsCeil(reach_m);
  forEachCellInSquare(c, r, [&](Cell n) {
    if (!g.contains(n) || !map.isOccupied(n)) return;
    const Point2 lo = g.centerOf(n) - Point2{0.5 * res, 0.5 * res};
    const Point2 d =
        p - Point2{std::clamp(p.x, lo.x, lo.x + res), std::clamp(p.y, lo.y, lo.y + res)};
    if (norm(d) <= reach_m) visit(d);
  });
}

// Distance from p to the nearest known obstacle cell's square, reach_m if none is nearer.
double knownClearance(const OccupancyGrid& map, Point2 p, double reach_m) {
  double clearance = reach_m;
  forEachKnownObstacleNear(map, p, reach_m,
                           [&](Point2 d) { clearance = std::min(clearance, norm(d)); });
  return clearance;
}

// The path the search's parents give from the start to cell `reached`, world points, start first
// (the exact start point, not its cell's centre).
std::vector<Point2> pathTo(const GridGeometry& g, const std::vector<std::int32_t>& parent,
                           std::int32_t reached, Point2 start_m) {
  std::vector<Point2> path;
  for (std::int32_t i = reached; i >= 0; i = parent[std::size_t(i)])
    path.push_back(g.centerOf(g.cellAt(std::size_t(i))));
  std::reverse(path.begin(), path.end());
  path.front() = start_m;
  return path;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// GridPlanner

void GridPlanner::setMap(const OccupancyGrid& map, const CellBox& changed) {
  const double cap =
      (options_.inflationRadius(robot_) + options_.cost_decay_m) / map.geometry().resolution() +
      2.0;
  if (!(geometry_ == map.geometry()) || clearance2_.size() != map.geometry().cellCount()) {
    geometry_ = map.geometry();
    cap2_ = float(cap * cap);
    clearance2_.assign(geometry_.cellCount(), cap2_);
    g_.assign(geometry_.cellCount(), 0.0f);
    parent_.assign(geometry_.cellCount(), -1);
    visited_.assign(geometry_.cellCount(), 0);
    search_id_ = 0;
    failures_.clear();
    updateClearance(map, CellBox::of(geometry_));
    return;
  }
  if (!changed.empty())
    updateClearance(map, changed.grown(int(std::ceil(cap))).clippedTo(geometry_));
}

// Exact squared distances for the cells of region: the nearest occupied cell within the cap
// lies within region grown by the cap, so a transform of that window suffices.
void GridPlanner::updateClearance(const OccupancyGrid& map, const CellBox& region) {
  const int cap = int(std::ceil(std::sqrt(cap2_)));
  const CellBox window = region.grown(cap).clippedTo(geometry_);
  const GridGeometry sub(window.width(), window.height(), 1.0);
  std::vector<std::uint8_t> occupied(sub.cellCount());
  for (int y = 0; y < window.height(); ++y)
    for (int x = 0; x < window.width(); ++x)
      occupied[sub.index({x, y})] = map.isOccupied({window.x0 + x, window.y0 + y});
  const auto d2 = squaredDistanceTransform(sub, occupied);
  bool changed = false;
  for (int y = region.y0; y < region.y1; ++y)
    for (int x = region.x0; x < region.x1; ++x) {
      float& c2 = clearance2_[geometry_.index({x, y})];
      const float now = std::min(cap2_, d2[sub.index({x - window.x0, y - window.y0})]);
      changed |= c2 != now;
      c2 = now;
    }
  // A search reads the map only through the clearance: failures stand while it is unchanged.
  if (changed) failures_.clear();
}

bool GridPlanner::passable(Cell c) const {
  if (!geometry_.contains(c)) return false;
  return Traversability(geometry_, robot_.radius_m, options_.inflationRadius(robot_), std::nullopt,
                        options_.margin_lethal)
      .passable(c, clearance2_[geometry_.index(c)]);
}

bool GridPlanner::standable(Cell c) const {
  if (!geometry_.contains(c)) return false;
  return !Traversability(geometry_, robot_.radius_m, options_.inflationRadius(robot_), std::nullopt,
                         options_.margin_lethal)
              .inflated(clearance2_[geometry_.index(c)]);
}

std::optional<std::vector<Point2>> GridPlanner::plan(Point2 start_m, Point2 goal_m,
                                                     double tolerance_m,
                                                     std::span<const Point2> avoid,
                                                     double avoid_radius_m) {
  Request request{geometry_.cellOf(start_m), goal_m, tolerance_m,
                  std::vector<Point2>(avoid.begin(), avoid.end()), avoid_radius_m};
  if (std::find(failures_.begin(), failures_.end(), request) != failures_.end())
    return std::nullopt;
  auto path = search(start_m, goal_m, tolerance_m, avoid, avoid_radius_m);
  if (!path) {
    if (failures_.size() == kMaxFailures) failures_.erase(failures_.begin());
    failures_.push_back(std::move(request));
  }
  return path;
}

// A* (Dijkstra without the heuristic) from the start cell to the goal disc.
std::optional<std::vector<Point2>> GridPlanner::search(Point2 start_m, Point2 goal_m,
                                                       double tolerance_m,
                                                       std::span<const Point2> avoid,
                                                       double avoid_radius_m) {
  ++searches_;
  const GridGeometry& g = geometry_;
  const Cell start = g.cellOf(start_m);
  const Cell goal = g.cellOf(goal_m);
  if (!g.contains(start) || !g.contains(goal)) return std::nullopt;
  const double res = g.resolution();
  const double inflation = options_.inflationRadius(robot_) / res;
  const double decay = std::max(options_.cost_decay_m / res, 1e-9);
  const double tol = tolerance_m / res;
  const bool astar = options_.planner == "astar";
  const Traversability rule(g, robot_.radius_m, options_.inflationRadius(robot_), start,
                            options_.margin_lethal);

  auto cellCost = [&](Cell c) -> double {  // < 0: impassable
    const float d2 = clearance2_[g.index(c)];
    if (!rule.passable(c, d2) || nearAny(g.centerOf(c), avoid, avoid_radius_m)) return -1.0;
    if (rule.inflated(d2)) return 1.0 + options_.margin_cost_weight;  // squeezing through
    const double d = std::sqrt(double(d2));
    return 1.0 + options_.cost_weight * std::max(0.0, 1.0 - (d - inflation) / decay);
  };
  auto heuristic = [&](Cell c) {
    if (!astar) return 0.0;
    const double dx = std::abs(c.x - goal.x), dy = std::abs(c.y - goal.y);
    const double octile = std::max(dx, dy) + (std::numbers::sqrt2 - 1.0) * std::min(dx, dy);
    return std::max(0.0, octile - tol);
  };
  auto inGoal = [&](Cell c) {
    const double dx = (c.x + 0.5) - (goal_m.x - g.origin().x) / res;
    const double dy = (c.y + 0.5) - (goal_m.y - g.origin().y) / res;
    return dx * dx + dy * dy <= tol * tol && !rule.inflated(clearance2_[g.index(c)]);
  };

  if (++search_id_ == 0) {
    std::fill(visited_.begin(), visited_.end(), 0);
    search_id_ = 1;
  }
  using Item = std::pair<double, std::int32_t>;  // f, index
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  const auto s = std::int32_t(g.index(start));
  g_[std::size_t(s)] = 0.0f;
  parent_[std::size_t(s)] = -1;
  visited_[std::size_t(s)] = search_id_;
  open.emplace(heuristic(start), s);
  std::int32_t reached = -1;
  while (!open.empty()) {
    auto [f, i] = open.top();
    open.pop();
    const Cell c = g.cellAt(std::size_t(i));
    if (f - heuristic(c) > g_[std::size_t(i)] + 1e-4) continue;  // stale entry
    if (inGoal(c)) {
      reached = i;
      break;
    }
    for (int k = 0; k < 8; ++k) {
      const Cell n = c + kNeighbours8[k];
      if (!g.contains(n)) continue;
      const double cost = cellCost(n);
      if (cost < 0.0) continue;
      if (k >= 4 && (cellCost({c.x + kNeighbours8[k].x, c.y}) < 0.0 ||
                     cellCost({c.x, c.y + kNeighbours8[k].y}) < 0.0))
        continue;  // no cutting corners past impassable cells
      const double step = (k < 4 ? 1.0 : std::numbers::sqrt2) * cost;
      const auto ni = std::size_t(g.index(n));
      const double gn = g_[std::size_t(i)] + step;
      if (visited_[ni] == search_id_ && g_[ni] <= gn) continue;
      visited_[ni] = search_id_;
      g_[ni] = float(gn);
      parent_[ni] = i;
      open.emplace(gn + heuristic(n), std::int32_t(ni));
    }
  }
  if (reached < 0) return std::nullopt;
  return pathTo(g, parent_, reached, start_m);
}

// ---------------------------------------------------------------------------------------------
// Navigator

Navigator::Navigator(NavOptions options, RobotOptions robot, int team_rank)
    : options_(options), robot_(robot), planner_(options, robot), team_rank_(team_rank) {}

void Navigator::cancel() {
  markPath(false);
  path_.clear();
  goal_.reset();
  state_ = NavState::kIdle;
}

void Navigator::setGoal(Point2 goal, std::optional<double> yaw, const OccupancyGrid& map,
                        Pose2 pose, double time_s) {
  cancel();
  goal_ = goal;
  goal_yaw_ = yaw;
  arrived_ = false;
  escape_until_s_ = -1.0;
  state_ = NavState::kActive;
  last_progress_time_s_ = time_s;
  best_remaining_m_ = std::numeric_limits<double>::infinity();
  closest_remaining_m_ = std::numeric_limits<double>::infinity();
  closest_time_s_ = time_s;
  detour_m_ = 0.0;
  longer_plans_ = 0;
  waiting_since_s_.reset();
  if (!replan(map, pose)) state_ = NavState::kFailed;
}

bool Navigator::replan(const OccupancyGrid& map, Pose2 pose, bool around_teammates_only) {
  const bool had_path = !path_.empty();
  const double old_remaining_m = had_path ? remainingAlongPath(pose.position()) : 0.0;
  markPath(false);
  ++plans_;
  planner_.setMap(map, dirty_);
  dirty_ = {};
  // Around the other robots where there is a way (move_base's obstacle layer sees them);
  // through them otherwise, to wait for them on the way, unless that is what failed.
  const double avoid_m = 2.0 * robot_.radius_m + options_.robot_gap_m;
  auto path =
      planner_.plan(pose.position(), *goal_, options_.goal_tolerance_m, teammates_, avoid_m);
  if (!path && !teammates_.empty() && !around_teammates_only)
    path = planner_.plan(pose.position(), *goal_, options_.goal_tolerance_m);
  replan_needed_ = false;
  if (!path) {
    path_.clear();
    return false;
  }
  path_ = std::move(*path);
  progress_ = 0;
  markPath(true);
  // Progress is measured along the current plan (as move_base does): the best remaining length
  // moves with the change in length of what is left, so a longer detour does not look like a lack
  // of progress. The timer is left alone and a robot that had fallen back keeps its deficit, so
  // one that oscillates, replanning as it goes, still fails after the timeout.
  if (had_path) {
    const double lengthened_m = remainingAlongPath(pose.position()) - old_remaining_m;
    best_remaining_m_ += lengthened_m;
    if (lengthened_m >= options_.longer_plan_min_m) ++longer_plans_;
  }
  return true;
}

bool Navigator::oscillating(double remaining_m, double time_s) {
  // The check above is measured along the current plan, so a robot whose plan swaps between two
  // routes (a door that map noise opens and closes) makes progress on each leg and never fails
  // it: soak plans drove back and forth for 400-1100 s. Here the reference is the closest the
  // robot ever got by any plan; a longer plan earns the time to drive its extra length back at
  // half speed.
  if (remaining_m < closest_remaining_m_ - options_.progress_min_m) {
    closest_remaining_m_ = remaining_m;
    closest_time_s_ = time_s;
    detour_m_ = 0.0;
    longer_plans_ = 0;
    return false;
  }
  if (options_.max_longer_plans > 0 && longer_plans_ >= options_.max_longer_plans) return true;
  detour_m_ = std::max(detour_m_, remaining_m - closest_remaining_m_);
  const double allowed_s =
      options_.progress_timeout_s + 2.0 * detour_m_ / std::max(robot_.max_linear_mps, 1e-3);
  return time_s - closest_time_s_ > allowed_s;
}

double Navigator::remainingAlongPath(Point2 here) {
  // The robot is at the nearest point among the next few; it never moves back along the path.
  const std::size_t window = std::min(path_.size(), progress_ + 20);
  for (std::size_t k = progress_ + 1; k < window; ++k)
    if (distance(path_[k], here) < distance(path_[progress_], here)) progress_ = k;
  double remaining_m = distance(here, path_[std::min(progress_ + 1, path_.size() - 1)]);
  for (std::size_t k = progress_ + 1; k + 1 < path_.size(); ++k)
    remaining_m += distance(path_[k], path_[k + 1]);
  return remaining_m;
}

// Stamps (or clears) every cell within the inflation radius of the path with the index of the
// last path point near it, so a newly occupied cell tells at once whether it blocks what is left.
void Navigator::markPath(bool on) {
  if (path_.empty()) return;
  const GridGeometry& g = planner_.geometry();
  if (!(marked_geometry_ == g) || path_mark_.size() != g.cellCount()) {
    path_mark_.assign(g.cellCount(), 0);
    marked_geometry_ = g;
  }
  const int r = g.cellsCeil(options_.inflationRadius(robot_));
  for (std::size_t k = 0; k < path_.size(); ++k) {
    forEachCellInDisc(g.cellOf(path_[k]), r, [&](Cell n) {
      if (!g.contains(n)) return;
      auto& m = path_mark_[g.index(n)];
      m = on ? std::max(m, std::int32_t(k + 1)) : 0;
    });
  }
}

void Navigator::onMapUpdate(const MapUpdate& update) {
  dirty_.unite(update.box);
  if (state_ != NavState::kActive || path_.empty()) return;
  for (std::size_t i : update.newly_occupied)
    if (i < path_mark_.size() && path_mark_[i] > std::int32_t(progress_)) {
      replan_needed_ = true;
      return;
    }
}

void Navigator::onPoseCorrection() {
  if (state_ == NavState::kActive) replan_needed_ = true;
}

bool Navigator::knownCollision(const OccupancyGrid& map, Point2 p) const {
  const GridGeometry& g = map.geometry();
  return discOverlaps(g, p, robot_.radius_m,
                      [&](Cell c) { return g.contains(c) && map.isOccupied(c); });
}

Twist Navigator::step(const OccupancyGrid& map, Pose2 pose, double time_s, double dt_s) {
  if (state_ != NavState::kActive) return {};
  const Point2 here = pose.position();
  if (arrived_ || distance(here, *goal_) <= options_.goal_tolerance_m) {
    if (!arrived_) markPath(false);
    arrived_ = true;
    const double error = goal_yaw_ ? wrapAngle(*goal_yaw_ - pose.yaw) : 0.0;
    if (std::abs(error) <= options_.yaw_tolerance_rad) {
      state_ = NavState::kReached;
      return {};
    }
    const double w =
        std::clamp(options_.heading_gain * error, -robot_.max_angular_rps, robot_.max_angular_rps);
    return {0.0, std::copysign(std::max(std::abs(w), 0.3), error)};
  }
  if ((replan_needed_ || path_.empty()) && !replan(map, pose)) {
    state_ = NavState::kFailed;
    return {};
  }
  const double remaining = remainingAlongPath(here);
  if (remaining < best_remaining_m_ - options_.progress_min_m) {
    best_remaining_m_ = remaining;
    last_progress_time_s_ = time_s;
  }
  const bool no_progress_along_plan = time_s - last_progress_time_s_ > options_.progress_timeout_s;
  if (no_progress_along_plan || oscillating(remaining, time_s)) {
    markPath(false);
    state_ = NavState::kFailed;
    return {};
  }

  if (time_s < escape_until_s_) {  // backing off a known obstacle until clear of it
    const GridGeometry& g = map.geometry();
    if (discOverlaps(g, here, robot_.radius_m + kEscapeClearance_m,
                     [&](Cell c) { return g.contains(c) && map.isOccupied(c); }))
      return escape(map, pose, dt_s);
    escape_until_s_ = -1.0;
  }

  // Pure pursuit towards the farthest path point within the lookahead that the robot can reach
  // in a straight line without touching a known obstacle.
  std::size_t target = std::min(progress_ + 1, path_.size() - 1);
  for (std::size_t k = target; k < path_.size(); ++k) {
    if (k > target && distance(path_[k], here) > options_.lookahead_m) break;
    if (!segmentClear(map, here, path_[k])) break;
    target = k;
  }
  const Point2 to = path_[target] - here;
  const double error = wrapAngle(std::atan2(to.y, to.x) - pose.yaw);
  Twist cmd;
  cmd.angular_rps =
      std::clamp(options_.heading_gain * error, -robot_.max_angular_rps, robot_.max_angular_rps);
  if (std::abs(error) < options_.rotate_in_place_rad) {
    const double slow_down = 1.0 - std::abs(error) / options_.rotate_in_place_rad;
    const double goal_dist = distance(here, *goal_);
    cmd.linear_mps = robot_.max_linear_mps * std::min(1.0, 0.3 + 0.7 * slow_down);
    cmd.linear_mps = std::min(cmd.linear_mps, std::max(0.05, goal_dist));
  }
  if (cmd.linear_mps > 0.0 &&
      closingOnTeammate(here, integrateUnicycle(pose, cmd, dt_s, robot_).position()))
    return waitForTeammate(cmd, map, pose, time_s);
  waiting_since_s_.reset();
  // Never drive into a known obstacle. A disc turns on the spot safely, so while still turning
  // towards the target, turn without driving (the curve, not the line to the target, touched
  // it); facing the target and still blocked, back away for a moment, then plan again.
  if (cmd.linear_mps > 0.0 &&
      knownCollision(map, integrateUnicycle(pose, cmd, dt_s, robot_).position())) {
    if (std::abs(error) > kAlignedHeading_rad) {
      cmd.linear_mps = 0.0;
      if (std::abs(cmd.angular_rps) < kMinTurn_rps)
        cmd.angular_rps = std::copysign(kMinTurn_rps, error);
      return cmd;
    }
    escape_until_s_ = time_s + kEscapeTime_s;
    replan_needed_ = true;
    return escape(map, pose, dt_s);
  }
  return cmd;
}

bool Navigator::closingOnTeammate(Point2 here, Point2 next) const {
  const double gap_m = 2.0 * robot_.radius_m + options_.robot_gap_m;
  for (const Point2& t : teammates_) {
    const double d = distance(next, t);
    if (d < gap_m && d < distance(here, t)) return true;
  }
  return false;
}

// Stands (turning is safe for a disc) until the way is clear; after the rank's share of waiting
// it plans around the teammates as obstacles: the lower rank waits less, so of two robots that
// block each other one turns away first and the other can pass.
Twist Navigator::waitForTeammate(Twist command, const OccupancyGrid& map, Pose2 pose,
                                 double time_s) {
  if (!waiting_since_s_) {
    waiting_since_s_ = time_s;
    ++waits_;
  }
  if (time_s - *waiting_since_s_ > options_.robot_wait_replan_s * (team_rank_ + 1)) {
    waiting_since_s_.reset();
    ++yields_;
    if (!replan(map, pose, true)) {
      state_ = NavState::kFailed;
      return {};
    }
  }
  command.linear_mps = 0.0;
  return command;
}

bool Navigator::segmentClear(const OccupancyGrid& map, Point2 a, Point2 b) const {
  const double step = 0.5 * map.geometry().resolution();
  const int n = int(std::ceil(distance(a, b) / step));
  for (int i = 1; i <= n; ++i)
    if (knownCollision(map, a + (double(i) / n) * (b - a))) return false;
  return true;
}

// Turns away from the known obstacles within reach and creeps off them: a disc robot can always
// turn on the spot, and moving straight away from what it touches is safe.
Twist Navigator::escape(const OccupancyGrid& map, Pose2 pose, double dt_s) const {
  const Point2 here = pose.position();
  const double reach = robot_.radius_m + 2.0 * map.geometry().resolution();
  Point2 away{};
  double clearance = reach;  // to the nearest known obstacle
  forEachKnownObstacleNear(map, here, reach, [&](Point2 d) {
    const double len = std::max(norm(d), 1e-6);
    away = away + (1.0 / (len * len * len)) * d;  // unit vector / len^2
    clearance = std::min(clearance, norm(d));
  });
  if (norm(away) < 1e-9) return {};
  const double error = wrapAngle(std::atan2(away.y, away.x) - pose.yaw);
  Twist cmd{0.0, std::clamp(options_.heading_gain * error, -robot_.max_angular_rps,
                            robot_.max_angular_rps)};
  if (std::abs(error) < 0.3) {
    cmd.linear_mps = 0.1;
    // A step that still touches a known obstacle is allowed if it moves away from the nearest
    // one: range noise can map a free cell inside the disc of a robot standing beside a wall's
    // end (the wall a cell thicker), every short step from there still touches it, and refusing
    // them all left the robot turning on the spot, failing every goal, for the rest of the run.
    const Point2 next = integrateUnicycle(pose, cmd, dt_s, robot_).position();
    if (knownCollision(map, next) && !(knownClearance(map, next, reach) > clearance))
      cmd.linear_mps = 0.0;
  }
  return cmd;
}

}  // namespace gvdx
