#pragma once
// Enclosed pockets (not in the paper; off by default, issue 29). A frontier whose unknown side
// is a small region closed on every side by known cells (the inside of a box or of furniture
// whose outline was seen but for a corner, the gap between a box and the wall) can map no more
// than that region, and often nothing: an obstacle's inside is never seen. Each such frontier
// was a trip, often across the map at the end of a run, for a few cells. With the policy on,
// a frontier is no goal when the unknown cells 8-connected to it, within the map, number no
// more than max_area_m2: the loss is bounded by that area per pocket, where a frontier onto
// an unmapped room or a dead-end corridor (unknown beyond the area, or reaching the map's
// edge) stays a goal whatever its length. The finish check (sim/finish_check.h) does not know
// the policy: a run that leaves such a frontier of classic.min_size_m or more is reported as an
// early stop.

#include <vector>

#include "gvdx/explore/heuristic_frontiers.h"
#include "gvdx/grid/occupancy_grid.h"

namespace gvdx {

/// Whether the unknown cells 8-connected to seeds (unknown cells; others are skipped) form
/// regions that touch no cell on the map's edge and number max_cells or fewer in all.
bool enclosedUnknown(const OccupancyGrid& map, const std::vector<Cell>& seeds, int max_cells);

/// The unknown cells a frontier borders: a classic frontier's unknown 4-neighbours, a GVD
/// node's unknown cells next to free space within its disc grown by margin_cells.
std::vector<Cell> frontierUnknownCells(const OccupancyGrid& map, const HeuristicFrontier& f,
                                       double margin_cells);

/// The pocket test the gvd explorer applies to every candidate frontier (disabled: max_cells 0).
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
