#pragma once
// Explorers over classic wavefront frontiers that differ only in how they rank them:
// nearest (Yamauchi 1997), greedy (Moorehead et al. 2001) and mexplore (explore_lite).

#include <functional>
#include <optional>
#include <string>

#include "gvdx/explore/explorer.h"
#include "gvdx/frontier/goal_blacklist.h"
#include "gvdx/frontier/wavefront.h"

namespace gvdx {

struct ClassicFrontierOptions {
  FrontierOptions frontier;
  double blacklist_radius_m = 0.5;      ///< a failed goal blocks goals this close to it
  int blacklist_strikes = 3;            ///< failures at one place before it is given up for good
  bool replan_on_frontier_gone = true;  ///< re-decide as soon as the target frontier is seen
  /// Re-rank the frontiers this often while driving (explore_lite's 1 / planner_frequency);
  /// the goal changes only when another frontier wins. 0: only on arrival, failure or when
  /// the target frontier is gone.
  double replan_period_s = 0.0;
  /// Blacklist the goal when the target frontier's distance to the robot has not shrunk for
  /// this long (explore_lite's progress_timeout). 0: off (the navigation's own timeout only).
  double progress_timeout_s = 0.0;
  /// Rank by the path length through known free cells from the robot instead of the cost's own
  /// distance (method nearest-team; unreachable frontiers rank last).
  bool path_distance = false;
  /// Teams, Burgard et al. 2005's coordination (method nearest-team): a frontier near another
  /// robot's goal is worth less, by the chance that robot sees it. Its cost grows by
  /// team_reduction_m x (1 - d / team_reduction_radius_m) per teammate goal d < the radius away.
  /// 0: off, each robot on its own (uncoordinated).
  double team_reduction_m = 0.0;
  double team_reduction_radius_m = 10.0;  ///< the laser's range: what it may see from its goal
  void visit(OptionVisitor& v);
};

/// Ranks a frontier: the lowest cost wins.
using FrontierCost = std::function<double(const OccupancyGrid&, const Frontier&, Pose2 robot)>;

class ClassicFrontierExplorer : public Explorer {
 public:
  ClassicFrontierExplorer(std::string name, Footprint footprint, ClassicFrontierOptions options,
                          FrontierCost cost);

  std::string_view name() const override { return name_; }
  FrontierRule frontierRule() const override {
    return {options_.frontier.min_size_m, options_.frontier.max_enclosed_unknown_m2};
  }
  bool observe(const OccupancyGrid& map, const MapChange& change, Pose2 robot, double time_s,
               Profiler* profiler) override;
  Decision decide(const DecisionContext& context, Profiler* profiler) override;
  ExplorerPicture picture() const override { return picture_; }

 private:
  /// The cost of each frontier (lowest first): the method's own, or the path length, plus the
  /// team reduction.
  std::vector<double> rank(const DecisionContext& context, const std::vector<Frontier>& frontiers);

  std::string name_;
  ClassicFrontierOptions options_;
  FrontierCost cost_;
  WavefrontFrontierDetector detector_;
  GoalBlacklist blacklist_;
  std::vector<Cell> target_cells_;   // the frontier being driven to
  std::optional<Cell> target_goal_;  // its goal
  double last_decision_t_ = 0.0;
  double last_progress_t_ = 0.0;      // when the target frontier last came closer
  double progress_distance_m_ = 0.0;  // its distance then
  ExplorerPicture picture_;
  std::vector<std::uint8_t> free_;  // scratch: known free cells, for path_distance
};

/// Nearest: the frontier whose goal is closest to the robot in Euclidean distance.
double nearestFrontierCost(const OccupancyGrid& map, const Frontier& f, Pose2 robot);

/// Greedy (Moorehead et al. 2001): the frontier of largest information gain, the unknown cells
/// within information_radius_m of its goal (unknownCellsInDisc); ties go to the nearer goal.
FrontierCost greedyFrontierCost(double information_radius_m);

/// explore_lite's frontier cost: potential_scale * distance - gain_scale * size, both in metres
/// (distance: Euclidean, robot to the frontier's nearest cell; size: cells x resolution).
/// explore_lite multiplies its distance, already in metres, by the resolution once more; gvdx
/// does not (docs/baselines.md).
/// explore_lite's cost: potential_scale x distance - gain_scale x size, both in metres. With
/// original_weighting, the distance is multiplied by the map resolution once more, as
/// explore_lite's frontierCost does (its min_distance is already in metres): at 0.1 m cells the
/// distance then weighs a tenth of what its scale says.
FrontierCost mexploreFrontierCost(double potential_scale, double gain_scale,
                                  bool original_weighting = false);

/// explore_lite (m-explore) as gvdx runs it: classic frontiers with its cost and defaults.
struct MexploreOptions {
  ClassicFrontierOptions classic = defaults();
  double potential_scale = 3.0;  ///< explore.launch's potential_scale
  double gain_scale = 1.0;       ///< explore.launch's gain_scale
  /// The distance multiplied by the resolution a second time, as explore_lite's code does
  /// (the preset mexplore-original).
  bool original_weighting = false;
  void visit(OptionVisitor& v);
  /// explore.launch: min_frontier_size 0.75 m, planner_frequency 0.33 Hz, progress_timeout 30 s.
  static ClassicFrontierOptions defaults();
};

}  // namespace gvdx
