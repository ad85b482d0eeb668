#include "gvdx/frontier/information_gain.h"

#include <cmath>

#include "gvdx/grid/cell_loops.h"

namespace gvdx {
int unknownCellsInDisc(const OccupancyGrid& map, Point2 centre, double radius_m) {
  const GridGeometry& g = map.geometry();
  int n = 0;
  forEachCellInDiscAround(g, centre, radius_m,
                          [&](Cell c) { n += g.contains(c) && map.isUnknown(c); });
  return n;
}

int unknownCellsInBothDiscs(const OccupancyGrid& map, Point2 a, Point2 b, double radius_m) {
  const GridGeometry& g = map.geometry();
  if (distance(a, b) > 2.0 * radius_m + 1e-9) return 0;
  // The same rule as forEachCellInDiscAround, in cells.
  const Point2 bc = g.toGrid(b);
  const double r = radius_m / g.resolution(), r2 = r * r + 1e-9;
  int n = 0;
  forEachCellInDiscAround(g, a, radius_m, [&](Cell c) {
    const double dx = (c.x + 0.5) - bc.x, dy = (c.y + 0.5) - bc.y;
    n += g.contains(c) && map.isUnknown(c) && dx * dx + dy * dy <= r2;
  });
  return n;
}

int cellsInDisc(const GridGeometry& g, Point2 centre, double radius_m) {
  int n = 0;
  forEachCellInDiscAround(g, centre, radius_m, [&](Cell) { ++n; });
  return n;
}

}  // namespace gvdx
