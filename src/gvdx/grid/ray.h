#pragma once
// Exact grid ray traversal (Amanatides and Woo 1987): visits every cell a ray segment passes
// through, in order, in grid coordinates (cell c spans [c.x, c.x + 1) x [c.y, c.y + 1)).

#include <cmath>
#include <limits>

#include "gvdx/grid/geometry.h"

namespace gvdx {

/// Walks the cells pierced by the segment from `start` along unit direction `dir` for `length`
/// (all in cells). visit(Cell, double t_enter) returns false to stop. Returns the parameter t at
/// which the walk stopped: the entry distance of the cell where visit returned false, or length.
template <class Visit>
double traverseRay(Point2 start, Point2 dir, double length, Visit&& visit) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Cell c{int(std::floor(start.x)), int(std::floor(start.y))};
  const int step_x = dir.x > 0 ? 1 : -1;
  const int step_y = dir.y > 0 ? 1 : -1;
  const double delta_x = dir.x != 0.0 ? std::abs(1.0 / dir.x) : kInf;
  const double delta_y = dir.y != 0.0 ? std::abs(1.0 / dir.y) : kInf;
  double next_x = dir.x != 0.0 ? (dir.x > 0 ? (c.x + 1 - start.x) : (start.x - c.x)) * delta_x : kInf;
  double next_y = dir.y != 0.0 ? (dir.y > 0 ? (c.y + 1 - start.y) : (start.y - c.y)) * delta_y : kInf;
  double t = 0.0;
  while (t <= length) {
    if (!visit(c, t)) return t;
    if (next_x < next_y) {
      t = next_x;
      next_x += delta_x;
      c.x += step_x;
    } else {
      t = next_y;
      next_y += delta_y;
      c.y += step_y;
    }
  }
  return length;
}

}  // namespace gvdx
