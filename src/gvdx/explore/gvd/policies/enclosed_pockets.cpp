#include "gvdx/explore/gvd/policies/enclosed_pockets.h"

#include <algorithm>
#include <array>

#include "gvdx/frontier/enclosed_unknown.h"
#include "gvdx/grid/cell_loops.h"

namespace gvdx {

std::vector<Cell> frontierUnknownCells(const OccupancyGrid& map, const HeuristicFrontier& f,
                                       double margin_cells) {
  if (!f.cells.empty()) return unknownSide(map, f.cells);
  const GridGeometry& g = map.geometry();
  const auto unknown = [&](Cell c) { return g.contains(c) && map.isUnknown(c); };
  const auto freeCell = [&](Cell c) { return g.contains(c) && map.isFree(c); };
  const auto edgeNeighbours = [](Cell c) {
    return std::array<Cell, 4>{c + kNeighbours8[0], c + kNeighbours8[1], c + kNeighbours8[2],
                               c + kNeighbours8[3]};
  };
  std::vector<Cell> out;
  // A GVD node: the unknown cells beside free space in its disc grown by the margin.
  forEachCellInDisc(f.cell, f.radius_m / g.resolution() + margin_cells, [&](Cell u) {
    const auto n = edgeNeighbours(u);
    if (unknown(u) && std::any_of(n.begin(), n.end(), freeCell)) out.push_back(u);
  });
  return out;
}

EnclosedPockets::EnclosedPockets(double max_area_m2, double resolution_m, double margin_cells)
    : max_cells_(enclosedCells(max_area_m2, resolution_m)), margin_cells_(margin_cells) {}

bool EnclosedPockets::contains(const OccupancyGrid& map, const HeuristicFrontier& f) const {
  if (!enabled()) return false;
  return enclosedUnknown(map, frontierUnknownCells(map, f, margin_cells_), max_cells_);
}

}  // namespace gvdx
