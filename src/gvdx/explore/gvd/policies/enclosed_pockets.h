#pragma once
// The classic frontiers' rule for enclosed unknown regions (frontier/enclosed_unknown.h,
// classic.max_enclosed_unknown_m2) applied to every frontier the gvd explorer finds: a GVD
// node's frontier opens onto the unknown cells beside free space in its disc; a classic one found
// in a window onto its cells' unknown 4-neighbours, judged on the whole map.

#include <vector>

#include "gvdx/explore/heuristic_frontiers.h"
#include "gvdx/grid/occupancy_grid.h"

namespace gvdx {

/// The unknown cells a frontier borders: a classic frontier's unknown 4-neighbours, a GVD
/// node's unknown cells next to free space within its disc grown by margin_cells.
std::vector<Cell> frontierUnknownCells(const OccupancyGrid& map, const HeuristicFrontier& f,
                                       double margin_cells);

/// The test the gvd explorer applies to every candidate frontier (disabled: max_cells 0).
class EnclosedPockets {
 public:
  EnclosedPockets() = default;
  EnclosedPockets(double max_area_m2, double resolution_m, double margin_cells);
  bool enabled() const { return max_cells_ > 0; }
  /// Whether f opens onto an enclosed pocket (always false when disabled).
  bool contains(const OccupancyGrid& map, const HeuristicFrontier& f) const;

 private:
  int max_cells_ = 0;
  double margin_cells_ = 0.0;
};

}  // namespace gvdx
