#pragma once
// Where the robot may put its centre, as the navigation plans and as explorers choose goals: one
// rule, so that every goal an explorer finds reachable the planner can reach.
//
// Two zones around each occupied cell, as move_base's costmap has them:
//   lethal: the disc at the cell's centre may touch the occupied cell (centre-to-centre distance
//           below radius + sqrt(2)/2 cells, the worst case over the cell's square);
//   margin: closer than the inflation radius (robot radius plus a margin), but touching nothing.
// Margin cells are passable at a high cost (the planner prefers any sensible detour), so a robot
// squeezes through a gap that its footprint fits, and never sits trapped in a room whose door
// turned out narrower than it looked. Nobody stands in the margin: goals need the full
// inflation radius of clearance. With margin_lethal (the stricter rule), the margin is lethal
// too, except within twice the inflation radius of the start, where the robot may already sit
// inside it. Diagonal moves need both side cells passable, so no path squeezes between two
// obstacles' corners.

#include <cmath>
#include <optional>

#include "gvdx/grid/geometry.h"

namespace gvdx {

class Traversability {
 public:
  /// Radii in metres; start is the cell the robot is in (none: judging cells away from it).
  Traversability(const GridGeometry& g, double robot_radius_m, double inflation_radius_m,
                 std::optional<Cell> start, bool margin_lethal = false)
      : start_(start),
        margin_lethal_(margin_lethal),
        inflation2_(sq(inflation_radius_m / g.resolution())),
        touch_free2_(sq(robot_radius_m / g.resolution() + 0.5 * std::sqrt(2.0))),
        escape2_(sq(2.0 * inflation_radius_m / g.resolution())) {}

  /// clearance2: squared distance (cells^2) from c's centre to the nearest occupied cell centre.
  bool passable(Cell c, float clearance2) const {
    if (clearance2 >= inflation2_ || c == start_) return true;
    if (clearance2 < touch_free2_) return false;
    return !margin_lethal_ || (start_ && double(squaredNorm(c - *start_)) <= escape2_);
  }
  /// Inside the inflation (the margin or the lethal zone): nobody stands there.
  bool inflated(float clearance2) const { return clearance2 < inflation2_; }
  double inflation2() const { return inflation2_; }

 private:
  static double sq(double v) { return v * v; }
  std::optional<Cell> start_;
  bool margin_lethal_;
  double inflation2_, touch_free2_, escape2_;
};

}  // namespace gvdx
