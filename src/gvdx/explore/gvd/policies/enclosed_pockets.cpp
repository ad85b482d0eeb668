#include "gvdx/explore/gvd/policies/enclosed_pockets.h"

#include "gvdx/frontier/enclosed_unknown.h"

namespace gvdx {

EnclosedPockets::EnclosedPockets(double max_area_m2, double resolution_m, double margin_cells)
    : max_cells_(enclosedCells(max_area_m2, resolution_m)), margin_cells_(margin_cells) {}

bool EnclosedPockets::contains(const OccupancyGrid& map, const Gvd& gvd,
                               const HeuristicFrontier& f) const {
  if (!enabled()) return false;
  const std::vector<Cell> side =
      f.cells.empty() ? boundaryUnknownCells(gvd, f.cell, f.radius_m / map.geometry().resolution(),
                                             margin_cells_)
                      : unknownSide(map, f.cells);
  return enclosedUnknown(map, side, max_cells_);
}

}  // namespace gvdx
