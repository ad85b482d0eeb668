#include "gvdx/explore/gvd/policies/approach.h"

#include <algorithm>
#include <cmath>

#include "gvdx/grid/cell_loops.h"

namespace gvdx {
namespace {

// Known free with no occupied cell (unknown ones aside) within the inflation radius + 1 cell:
// where the robot could stand (traversability.h's goal clearance, a cell to spare) were the
// unknown cells around it free, so the approach may walk towards the unknown it looks at.
bool clearOfWalls(const Gvd& gvd, Footprint footprint, Cell c) {
  const GridGeometry& g = gvd.geometry();
  if (!g.contains(c) || !gvd.isFree(c)) return false;
  const double r = footprint.inflation_m / g.resolution() + 1.0;
  return !anyCellInDisc(c, r, [&](Cell n) {
    return !g.contains(n) || (gvd.isObstacle(n) && !gvd.isUnknown(n));  // outside or occupied
  });
}

}  // namespace

Point2 approachGoal(const Gvd& gvd, Footprint footprint, const HeuristicFrontier& f, double max_m) {
  if (max_m <= 0.0 || f.node < 0 || gvd.empty()) return f.position;
  const GridGeometry& g = gvd.geometry();
  const Point2 d = f.look_at - f.position;
  const double len = norm(d);
  if (len < 1e-6) return f.position;
  const double step = 0.5 * g.resolution();
  const double reach = std::min(max_m, len - g.resolution());
  Point2 best = f.position;
  for (double s = step; s <= reach; s += step) {
    const Point2 p = f.position + (s / len) * d;
    if (!clearOfWalls(gvd, footprint, g.cellOf(p))) break;
    best = g.centerOf(g.cellOf(p));
  }
  return best;
}

}  // namespace gvdx
