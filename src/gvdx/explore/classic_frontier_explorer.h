#pragma once
// Explorers over classic wavefront frontiers that differ only in how they rank them:
// nearest (Yamauchi 1997), greedy (Moorehead et al. 2001) and mexplore (explore_lite).

#include <functional>
#include <string>

#include "gvdx/explore/explorer.h"
#include "gvdx/frontier/goal_blacklist.h"
#include "gvdx/frontier/wavefront.h"

namespace gvdx {

struct ClassicFrontierOptions {
  FrontierOptions frontier;
  double blacklist_radius_m = 0.5;    ///< a failed goal blocks goals this close to it
  int blacklist_strikes = 3;          ///< failures at one place before it is given up for good
  bool replan_on_frontier_gone = true;  ///< re-decide as soon as the target frontier is seen
  void visit(OptionVisitor& v);
};

/// Ranks a frontier: the lowest cost wins.
using FrontierCost = std::function<double(const OccupancyGrid&, const Frontier&, Pose2 robot)>;

class ClassicFrontierExplorer : public Explorer {
 public:
  ClassicFrontierExplorer(std::string name, Footprint footprint, ClassicFrontierOptions options,
                          FrontierCost cost);

  std::string_view name() const override { return name_; }
  bool observe(const OccupancyGrid& map, const MapChange& change, Pose2 robot, double time_s,
               Profiler* profiler) override;
  Decision decide(const DecisionContext& context, Profiler* profiler) override;
  ExplorerPicture picture() const override { return picture_; }

 private:
  std::string name_;
  ClassicFrontierOptions options_;
  FrontierCost cost_;
  WavefrontFrontierDetector detector_;
  GoalBlacklist blacklist_;
  std::vector<Cell> target_cells_;  // the frontier being driven to, until it is observed
  Point2 target_centroid_;
  ExplorerPicture picture_;
};

/// Nearest: the frontier whose goal is closest to the robot in Euclidean distance.
double nearestFrontierCost(const OccupancyGrid& map, const Frontier& f, Pose2 robot);

}  // namespace gvdx
