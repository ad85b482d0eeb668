#include "gvdx/sim/world.h"

#include <algorithm>
#include <cmath>

#include "gvdx/common/error.h"
#include "gvdx/grid/cell_loops.h"
#include "gvdx/grid/distance_transform.h"
#include "gvdx/grid/footprint.h"

namespace gvdx {

World::World(const OccupancyGrid& truth) : geometry_(truth.geometry()) {
  blocked_.resize(geometry_.cellCount());
  for (std::size_t i = 0; i < blocked_.size(); ++i)
    blocked_[i] = !truth.isFree(geometry_.cellAt(i));
  clearance_ = gvdx::clearanceCells(geometry_, blocked_);
  padded_blocked_.assign(std::size_t(paddedWidth()) * std::size_t(geometry_.height() + 2), 1);
  for (int y = 0; y < geometry_.height(); ++y)
    for (int x = 0; x < geometry_.width(); ++x)
      padded_blocked_[std::size_t(y + 1) * std::size_t(paddedWidth()) + std::size_t(x + 1)] =
          blocked_[geometry_.index({x, y})];
  coverage_mask_.assign(geometry_.cellCount(), 0);
}

bool World::discCollides(Point2 centre_m, double radius_m) const {
  const Cell c = geometry_.cellOf(centre_m);
  // Far from everything: a cell centre is within sqrt(2)/2 cells of any point in its cell.
  if (!blocked(c) && clearanceCells(c) > radius_m / geometry_.resolution() + 1.5) return false;
  return discOverlaps(geometry_, centre_m, radius_m, [&](Cell n) { return blocked(n); });
}

std::size_t World::setCoverageStart(Point2 start_m) {
  std::fill(coverage_mask_.begin(), coverage_mask_.end(), 0);
  coverage_cells_ = 0;
  const Cell start = geometry_.cellOf(start_m);
  if (blocked(start)) return 0;
  floodCells(
      geometry_, {start}, coverage_mask_, std::uint8_t(1),
      [&](Cell, Cell n) { return !blocked(n); },
      [&](Cell) {
        ++coverage_cells_;
        return true;
      });
  return coverage_cells_;
}

}  // namespace gvdx
