#include "gvdx/explore/gvd/policies/enclosed_pockets.h"

#include <algorithm>
#include <array>

#include "gvdx/frontier/enclosed_unknown.h"
#include "gvdx/grid/cell_loops.h"

namespace gvdx {
namespace {

// A GVD node's unknown side: the unknown cells beside free space in its disc grown by the
// margin. (Algorithm 1's boundary cells, countBoundaryUnknown, read the diagram's view of the
// map and skip the disc's inside; judged on them, 5 of the 48 runs of the 24-map set at
// 0.5 m^2 went otherwise, untested by the soak.)
std::vector<Cell> nodeUnknownSide(const OccupancyGrid& map, const HeuristicFrontier& f,
                                  double margin_cells) {
  const GridGeometry& g = map.geometry();
  const auto freeCell = [&](Cell c) { return g.contains(c) && map.isFree(c); };
  std::vector<Cell> out;
  forEachCellInDisc(f.cell, f.radius_m / g.resolution() + margin_cells, [&](Cell u) {
    if (!g.contains(u) || !map.isUnknown(u)) return;
    const bool beside_free =
        std::any_of(kNeighbours8, kNeighbours8 + 4, [&](Cell d) { return freeCell(u + d); });
    if (beside_free) out.push_back(u);
  });
  return out;
}

}  // namespace

EnclosedPockets::EnclosedPockets(double max_area_m2, double resolution_m, double margin_cells)
    : max_cells_(enclosedCells(max_area_m2, resolution_m)), margin_cells_(margin_cells) {}

bool EnclosedPockets::contains(const OccupancyGrid& map, const HeuristicFrontier& f) const {
  if (!enabled()) return false;
  const std::vector<Cell> side =
      f.cells.empty() ? nodeUnknownSide(map, f, margin_cells_) : unknownSide(map, f.cells);
  return enclosedUnknown(map, side, max_cells_);
}

}  // namespace gvdx
