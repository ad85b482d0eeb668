#include "gvdx/explore/classic_frontier_explorer.h"

#include <cmath>
#include <limits>

namespace gvdx {

void ClassicFrontierOptions::visit(OptionVisitor& v) {
  v.section("frontier", frontier, "classic frontier detection");
  v.field("blacklist_radius_m", blacklist_radius_m, "a failed goal blocks goals this close [m]",
          kPositive);
  v.field("blacklist_strikes", blacklist_strikes,
          "failures at one place before it is given up for good", {1, 1000});
  v.field("replan_on_frontier_gone", replan_on_frontier_gone,
          "choose a new goal as soon as the target frontier has been observed");
}

ClassicFrontierExplorer::ClassicFrontierExplorer(std::string name, Footprint footprint,
                                                 ClassicFrontierOptions options, FrontierCost cost)
    : name_(std::move(name)),
      options_(options),
      cost_(std::move(cost)),
      detector_(footprint, options.frontier),
      blacklist_(options.blacklist_radius_m, options.blacklist_strikes) {}

bool ClassicFrontierExplorer::observe(const OccupancyGrid& map, const MapChange& change, Pose2,
                                      double, Profiler*) {
  if (change.geometry_changed) target_cells_.clear();
  if (!options_.replan_on_frontier_gone || target_cells_.empty()) return false;
  for (Cell c : target_cells_)
    if (map.geometry().contains(c) && WavefrontFrontierDetector::isFrontierCell(map, c))
      return false;
  target_cells_.clear();
  return true;  // the frontier we were heading for has been observed
}

Decision ClassicFrontierExplorer::decide(const DecisionContext& context, Profiler* profiler) {
  const OccupancyGrid& map = context.map;
  if (context.previous_goal && context.reason == DecisionReason::kGoalFailed)
    blacklist_.addFailedGoal(map, *context.previous_goal);
  if (context.previous_goal && context.reason == DecisionReason::kGoalReached &&
      !target_cells_.empty())  // observe() clears them once the frontier is seen
    blacklist_.addUnresolvedFrontier(map, *context.previous_goal, target_centroid_);

  std::vector<Frontier> frontiers;
  {
    ScopedStage stage(profiler, "frontiers");
    frontiers = detector_.detect(map, context.robot.position());
  }
  ScopedStage stage(profiler, "assignment");
  const Frontier* best = nullptr;
  double best_cost = std::numeric_limits<double>::infinity();
  picture_ = {};
  for (const Frontier& f : frontiers) {
    if (blacklist_.contains(map, f.goal_m, f.centroid_m)) continue;
    picture_.global_frontiers.push_back(f.goal_m);
    const double c = cost_(map, f, context.robot);
    if (c < best_cost) {
      best_cost = c;
      best = &f;
    }
  }
  if (!best) {
    target_cells_.clear();
    return Decision::finished();
  }
  target_cells_ = best->cells;
  target_centroid_ = best->centroid_m;
  return Decision::goTo(best->goal_m, headingTowards(best->goal_m, best->centroid_m), name_);
}

std::optional<double> headingTowards(Point2 from, Point2 to) {
  const Point2 d = to - from;
  if (norm(d) < 1e-6) return std::nullopt;
  return std::atan2(d.y, d.x);
}

double nearestFrontierCost(const OccupancyGrid&, const Frontier& f, Pose2 robot) {
  return distance(f.goal_m, robot.position());
}

}  // namespace gvdx
