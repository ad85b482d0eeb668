#include "gvdx/sim/finish_check.h"

#include <algorithm>

namespace gvdx {

std::vector<Frontier> frontiersLeft(const OccupancyGrid& map, const Footprint& footprint,
                                    Point2 robot_m, FrontierRule rule,
                                    double goal_search_radius_m) {
  WavefrontFrontierDetector detector(
      footprint, {rule.min_size_m, goal_search_radius_m, rule.max_enclosed_unknown_m2});
  std::vector<Frontier> frontiers = detector.detect(map, robot_m);
  // A frontier seen through a gap the robot does not fit has a goal on the robot's side of the
  // gap, but the robot can never get to it: that one is out of reach, not left.
  const StandingMap& standing = detector.standing();
  std::erase_if(frontiers, [&](const Frontier& f) {
    return std::none_of(f.cells.begin(), f.cells.end(),
                        [&](Cell c) { return standing.reachable(c); });
  });
  return frontiers;
}

}  // namespace gvdx
