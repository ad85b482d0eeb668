#include "gvdx/explore/classic_frontier_explorer.h"

#include <cmath>
#include <limits>

#include "gvdx/frontier/information_gain.h"
#include "gvdx/grid/shortest_paths.h"

namespace gvdx {

void ClassicFrontierOptions::visit(OptionVisitor& v) {
  v.section("frontier", frontier, "classic frontier detection");
  v.field("blacklist_radius_m", blacklist_radius_m, "a failed goal blocks goals this close [m]",
          kPositive);
  v.field("blacklist_strikes", blacklist_strikes,
          "failures at one place before it is given up for good", {1, 1000});
  v.field("replan_on_frontier_gone", replan_on_frontier_gone,
          "choose a new goal as soon as the target frontier has been observed");
  v.field("replan_period_s", replan_period_s,
          "re-rank the frontiers this often while driving [s] (0: never)", kNonNegative);
  v.field("progress_timeout_s", progress_timeout_s,
          "blacklist a goal whose frontier came no closer for this long [s] (0: off)",
          kNonNegative);
  v.field("path_distance", path_distance,
          "rank by path length through known free cells, not the method's own distance");
  v.field("team_reduction_m", team_reduction_m,
          "teams: cost added to a frontier at another robot's goal, fading to 0 at "
          "team_reduction_radius_m (Burgard et al. 2005; 0: uncoordinated) [m]",
          kNonNegative);
  v.field("team_reduction_radius_m", team_reduction_radius_m,
          "teams: how far from another robot's goal a frontier is worth less [m]", kPositive);
}

ClassicFrontierExplorer::ClassicFrontierExplorer(std::string name, Footprint footprint,
                                                 ClassicFrontierOptions options, FrontierCost cost)
    : name_(std::move(name)),
      options_(options),
      cost_(std::move(cost)),
      detector_(footprint, options.frontier),
      blacklist_(options.blacklist_radius_m, options.blacklist_strikes) {}

bool ClassicFrontierExplorer::observe(const OccupancyGrid& map, const MapChange& change, Pose2,
                                      double time_s, Profiler*) {
  if (change.geometry_changed) target_cells_.clear();
  if (options_.replan_period_s > 0.0 && target_goal_ &&
      time_s - last_decision_t_ >= options_.replan_period_s)
    return true;
  if (!options_.replan_on_frontier_gone || target_cells_.empty()) return false;
  for (Cell c : target_cells_)
    if (map.geometry().contains(c) && WavefrontFrontierDetector::isFrontierCell(map, c))
      return false;
  target_cells_.clear();
  return true;  // the frontier we were heading for has been observed
}

std::vector<double> ClassicFrontierExplorer::rank(const DecisionContext& context,
                                                  const std::vector<Frontier>& frontiers) {
  const OccupancyGrid& map = context.map;
  const GridGeometry& g = map.geometry();
  std::vector<double> paths_m;
  if (options_.path_distance && g.contains(context.robot.position())) {
    free_.assign(g.cellCount(), 0);
    for (std::size_t i = 0; i < g.cellCount(); ++i) free_[i] = map[i] == kFree;
    free_[g.index(g.cellOf(context.robot.position()))] = 1;
    paths_m = shortestPaths(g, free_, g.index(g.cellOf(context.robot.position())));
  }
  // Unreachable through known free cells: after every reachable one, nearest first.
  const double unreachable_m = 1e6;
  std::vector<double> costs;
  for (const Frontier& f : frontiers) {
    double c = cost_(map, f, context.robot);
    if (!paths_m.empty()) {
      const double p = paths_m[g.index(f.goal)];
      c = std::isfinite(p) ? p : unreachable_m + c;
    }
    for (const Teammate& t : context.team)
      if (t.goal && options_.team_reduction_m > 0.0)
        c += options_.team_reduction_m *
             std::max(0.0, 1.0 - distance(f.goal_m, *t.goal) / options_.team_reduction_radius_m);
    costs.push_back(c);
  }
  return costs;
}

Decision ClassicFrontierExplorer::decide(const DecisionContext& context, Profiler* profiler) {
  const OccupancyGrid& map = context.map;
  if (context.previous_goal && (context.reason == DecisionReason::kGoalFailed ||
                                context.reason == DecisionReason::kGoalReached))
    blacklist_.add(map, *context.previous_goal);

  std::vector<Frontier> frontiers;
  {
    ScopedStage stage(profiler, "frontiers");
    frontiers = detector_.detect(map, context.robot.position(),
                                 [&](Point2 goal) { return blacklist_.contains(map, goal); });
  }
  ScopedStage stage(profiler, "assignment");
  const std::vector<double> costs = rank(context, frontiers);
  last_decision_t_ = context.time_s;
  const double now = context.time_s;
  for (;;) {
    // The best frontier whose goal is not blacklisted; failing that, the best whose goal is
    // blacklisted but not given up for good (a retry: the map may not have changed around a
    // goal that failed for a passing reason), so exploration never stops while a frontier that
    // might still be reached is left.
    const Frontier* best = nullptr;
    const Frontier* retry = nullptr;
    double best_cost = std::numeric_limits<double>::infinity();
    double retry_cost = best_cost;
    picture_ = {};
    for (std::size_t k = 0; k < frontiers.size(); ++k) {
      const Frontier& f = frontiers[k];
      const double c = costs[k];
      if (blacklist_.contains(map, f.goal_m)) {
        if (!blacklist_.permanentlyContains(f.goal_m) && c < retry_cost) {
          retry_cost = c;
          retry = &f;
        }
        continue;
      }
      picture_.global_frontiers.push_back(f.goal_m);
      if (c < best_cost) {
        best_cost = c;
        best = &f;
      }
    }
    if (!best) best = retry;
    if (!best) {
      target_cells_.clear();
      target_goal_.reset();
      return Decision::finished();
    }
    const bool same_goal = target_goal_ && *target_goal_ == best->goal;
    if (options_.progress_timeout_s > 0.0) {
      // explore_lite's rule: progress is the chosen frontier coming closer to the robot.
      if (!same_goal || best->min_distance_m < progress_distance_m_) {
        last_progress_t_ = now;
        progress_distance_m_ = best->min_distance_m;
      }
      if (now - last_progress_t_ > options_.progress_timeout_s) {
        blacklist_.add(map, best->goal_m);
        target_goal_.reset();
        continue;  // choose among the others
      }
    }
    target_cells_ = best->cells;
    target_goal_ = best->goal;
    if (same_goal && context.reason == DecisionReason::kRequested) return Decision::keepGoal();
    return Decision::goTo(best->goal_m, headingTowards(best->goal_m, best->centroid_m), name_);
  }
}

std::optional<double> headingTowards(Point2 from, Point2 to) {
  const Point2 d = to - from;
  if (norm(d) < 1e-6) return std::nullopt;
  return std::atan2(d.y, d.x);
}

double nearestFrontierCost(const OccupancyGrid&, const Frontier& f, Pose2 robot) {
  return distance(f.goal_m, robot.position());
}

FrontierCost greedyFrontierCost(double information_radius_m) {
  return [information_radius_m](const OccupancyGrid& map, const Frontier& f, Pose2 robot) {
    // Gain dominates; the distance (far below one cell's worth) only breaks ties.
    return -double(unknownCellsInDisc(map, f.goal_m, information_radius_m)) +
           1e-6 * distance(f.goal_m, robot.position());
  };
}

FrontierCost mexploreFrontierCost(double potential_scale, double gain_scale,
                                  bool original_weighting) {
  return [potential_scale, gain_scale, original_weighting](const OccupancyGrid& map,
                                                           const Frontier& f, Pose2) {
    const double distance_m =
        original_weighting ? f.min_distance_m * map.geometry().resolution() : f.min_distance_m;
    return potential_scale * distance_m - gain_scale * f.size_m;
  };
}

ClassicFrontierOptions MexploreOptions::defaults() {
  ClassicFrontierOptions o;
  o.frontier.min_size_m = 0.75;
  o.replan_period_s = 1.0 / 0.33;
  o.progress_timeout_s = 30.0;
  o.replan_on_frontier_gone = false;  // explore_lite re-ranks on its timer only
  return o;
}

void MexploreOptions::visit(OptionVisitor& v) {
  classic.visit(v);
  v.field("potential_scale", potential_scale, "weight of the frontier's distance [1/m]",
          kNonNegative);
  v.field("gain_scale", gain_scale, "weight of the frontier's size [1/m]", kNonNegative);
  v.field("original_weighting", original_weighting,
          "multiply the distance by the map resolution a second time, as explore_lite's code does");
}

}  // namespace gvdx
