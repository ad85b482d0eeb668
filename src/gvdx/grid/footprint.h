#pragma once
// The exact disc-versus-cells overlap test used for collisions.

#include <algorithm>
#include <cmath>

#include "gvdx/grid/geometry.h"

namespace gvdx {

/// Whether a disc (centre and radius in world metres) overlaps a cell for which blocked(Cell)
/// is true: the distance from the centre to the cell's square is below the radius.
template <class Blocked>
bool discOverlaps(const GridGeometry& g, Point2 centre_m, double radius_m, Blocked&& blocked) {
  const Point2 c = g.toGrid(centre_m);
  const double r = radius_m / g.resolution();
  for (int y = int(std::floor(c.y - r)); y <= int(std::floor(c.y + r)); ++y)
    for (int x = int(std::floor(c.x - r)); x <= int(std::floor(c.x + r)); ++x) {
      const double dx = std::max({double(x) - c.x, 0.0, c.x - double(x + 1)});
      const double dy = std::max({double(y) - c.y, 0.0, c.y - double(y + 1)});
      if (dx * dx + dy * dy < r * r && blocked(Cell{x, y})) return true;
    }
  return false;
}

}  // namespace gvdx
