#pragma once
// G, the path cost of the paper's Eq. 1: the GVD path distance from the robot (or, as an
// ablation, the straight line).

#include <limits>
#include <vector>

#include "gvdx/explore/heuristic_frontiers.h"
#include "gvdx/frontier/standing.h"
#include "gvdx/gvd/planner.h"

namespace gvdx {

/// The planner for path costs and the tour matrix. It keeps the robot's radius of clearance,
/// not the navigation's inflation radius: the GVD's distances count unknown cells as obstacles
/// and the navigation does not, so the inflation radius cut off frontiers navigation reaches
/// (5 to 10 % more time on env-5, env-6 and env-b). A frontier behind a gap only the GVD passes
/// fails and is blacklisted instead.
GvdPlanner costPlanner(const Gvd& gvd, Footprint footprint);

/// The cost gvdPathCosts gives a frontier it did not reach within the path it was asked to
/// measure: farther, or not connected at all; a search without a bound tells which.
inline constexpr double kFartherCost_m = GvdPlanner::kBeyond;

/// GVD path distance from robot to each frontier (+inf where the diagram does not connect them).
/// The robot's own cell may lack clearance (unknown cells right behind it at the start, a wall it
/// brushes): the path then starts from the nearest traversable cell within a metre. With
/// within_m, when every frontier lies on a GVD node (else every cost is measured), a frontier
/// not within within_m of graph path from where the robot's path starts costs kFartherCost_m,
/// and the search ends there; the others cost what they cost without it, to the bit.
std::vector<double> gvdPathCosts(const Gvd& gvd, Footprint footprint, Point2 robot,
                                 const std::vector<HeuristicFrontier>& frontiers,
                                 double within_m = std::numeric_limits<double>::infinity());

/// Straight-line distance from robot to each frontier (the euclidean ablation).
std::vector<double> straightLineCosts(Point2 robot,
                                      const std::vector<HeuristicFrontier>& frontiers);

}  // namespace gvdx
