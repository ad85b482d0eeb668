#include "gvdx/frontier/information_gain.h"

#include <cmath>

namespace gvdx {
namespace {

// Calls visit(cell) for every cell whose centre lies within radius_m of centre.
template <class Visit>
void forCellsInDisc(const GridGeometry& g, Point2 centre, double radius_m, Visit&& visit) {
  if (!(radius_m >= 0.0)) return;
  const Point2 c = g.toGrid(centre);  // in cells; cell x has its centre at x + 0.5
  const double r = radius_m / g.resolution();
  const double r2 = r * r + 1e-9;
  const int y0 = int(std::ceil(c.y - r - 0.5)), y1 = int(std::floor(c.y + r - 0.5));
  for (int y = y0; y <= y1; ++y) {
    const double dy = (y + 0.5) - c.y;
    const double half = std::sqrt(std::max(0.0, r2 - dy * dy));
    const int x0 = int(std::ceil(c.x - half - 0.5)), x1 = int(std::floor(c.x + half - 0.5));
    for (int x = x0; x <= x1; ++x) {
      const double dx = (x + 0.5) - c.x;
      if (dx * dx + dy * dy <= r2) visit(Cell{x, y});
    }
  }
}

}  // namespace

int unknownCellsInDisc(const OccupancyGrid& map, Point2 centre, double radius_m) {
  const GridGeometry& g = map.geometry();
  int n = 0;
  forCellsInDisc(g, centre, radius_m, [&](Cell c) { n += g.contains(c) && map.isUnknown(c); });
  return n;
}

int unknownCellsInBothDiscs(const OccupancyGrid& map, Point2 a, Point2 b, double radius_m) {
  const GridGeometry& g = map.geometry();
  if (distance(a, b) > 2.0 * radius_m + 1e-9) return 0;
  // The same rule as forCellsInDisc, in cells.
  const Point2 bc = g.toGrid(b);
  const double r = radius_m / g.resolution(), r2 = r * r + 1e-9;
  int n = 0;
  forCellsInDisc(g, a, radius_m, [&](Cell c) {
    const double dx = (c.x + 0.5) - bc.x, dy = (c.y + 0.5) - bc.y;
    n += g.contains(c) && map.isUnknown(c) && dx * dx + dy * dy <= r2;
  });
  return n;
}

int cellsInDisc(const GridGeometry& g, Point2 centre, double radius_m) {
  int n = 0;
  forCellsInDisc(g, centre, radius_m, [&](Cell) { ++n; });
  return n;
}

}  // namespace gvdx
