#pragma once
// Where the robot may put its centre, as the navigation plans and as explorers choose goals: one
// rule, so that every goal an explorer finds reachable the planner can reach.
//
// A cell is passable when its centre is at least the inflation radius (robot radius plus a
// margin) from every occupied cell centre. Near the start the robot may already sit inside the
// inflation, so there a cell is passable as long as the disc at its centre touches nothing
// (centre-to-centre distance >= radius + sqrt(2)/2 cells). Diagonal moves need both side cells
// passable, so no path squeezes between two obstacles' corners.

#include <cmath>

#include "gvdx/grid/geometry.h"

namespace gvdx {

class Traversability {
 public:
  /// Radii in metres; start is the cell the robot is in.
  Traversability(const GridGeometry& g, double robot_radius_m, double inflation_radius_m,
                 Cell start)
      : start_(start),
        inflation2_(sq(inflation_radius_m / g.resolution())),
        touch_free2_(sq(robot_radius_m / g.resolution() + 0.5 * std::sqrt(2.0))),
        escape2_(sq(2.0 * inflation_radius_m / g.resolution())) {}

  /// clearance2: squared distance (cells^2) from c's centre to the nearest occupied cell centre.
  bool passable(Cell c, float clearance2) const {
    if (clearance2 >= inflation2_ || c == start_) return true;
    return clearance2 >= touch_free2_ && double(squaredNorm(c - start_)) <= escape2_;
  }
  /// Inside the inflation: passable only as a way out from the start.
  bool inflated(float clearance2) const { return clearance2 < inflation2_; }
  double inflation2() const { return inflation2_; }

 private:
  static double sq(double v) { return v * v; }
  Cell start_;
  double inflation2_, touch_free2_, escape2_;
};

}  // namespace gvdx
