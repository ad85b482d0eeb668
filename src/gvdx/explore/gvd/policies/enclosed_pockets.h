#pragma once
// The classic frontiers' rule for enclosed unknown regions (frontier/enclosed_unknown.h,
// classic.max_enclosed_unknown_m2) applied to every frontier the gvd explorer finds: a GVD
// node's frontier opens onto the unknown boundary cells Algorithm 1 counted for it
// (boundaryUnknownCells); a classic one found in a window onto its cells' unknown 4-neighbours,
// judged on the whole map.

#include "gvdx/explore/heuristic_frontiers.h"
#include "gvdx/grid/occupancy_grid.h"

namespace gvdx {

/// The test the gvd explorer applies to every candidate frontier (max_area_m2 0: none).
class EnclosedPockets {
 public:
  EnclosedPockets(double max_area_m2, double resolution_m, double margin_cells);
  bool enabled() const { return max_cells_ > 0; }
  /// Whether f opens onto an enclosed pocket of map (always false when disabled); gvd: map's
  /// diagram, whose disc counts made f.
  bool contains(const OccupancyGrid& map, const Gvd& gvd, const HeuristicFrontier& f) const;

 private:
  int max_cells_ = 0;
  double margin_cells_ = 0.0;
};

}  // namespace gvdx
