#pragma once
// The check behind "finished": when an explorer says it is done, its own map must hold no
// frontier it could still go to. Every method runs under the same check, with its own minimum
// frontier rule (Explorer::frontierRule()), so that a run which gives up with a frontier
// in sight (blacklisted goals, a finish rule, a map that misleads the method) is reported as an
// early stop instead of a finish.

#include <vector>

#include "gvdx/frontier/wavefront.h"
#include "gvdx/grid/occupancy_grid.h"

namespace gvdx {

/// The classic frontiers of map (frontier/wavefront.h) that rule counts (at least min_size_m
/// long, not onto a closed unknown region of at most max_enclosed_unknown_m2) with a goal within
/// goal_search_radius_m and a cell the robot at robot_m can put its centre on: the frontiers a
/// finished exploration must not leave.
std::vector<Frontier> frontiersLeft(const OccupancyGrid& map, const Footprint& footprint,
                                    Point2 robot_m, FrontierRule rule,
                                    double goal_search_radius_m = 1.0);

}  // namespace gvdx
