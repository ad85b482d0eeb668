#pragma once
// Frontiers onto enclosed unknown regions. A frontier whose unknown side is a small region closed
// on every side by known cells, free or occupied (the inside of a box or of furniture whose outline
// was seen but for a corner, the gap between a box and the wall) can map no more than that region,
// and often nothing: an obstacle's inside is never seen. FrontierOptions::max_enclosed_unknown_m2
// makes such frontiers no frontiers, for the explorer and for the check of its "finished" alike. A
// frontier onto open unknown (an unmapped room, a dead-end corridor seen at a slant: unknown
// beyond the area, or reaching the map's edge) stays one however short it is. The bound is what
// a method may leave per frontier unseen: a room whose walls were all seen from outside is
// closed too, so the option takes areas up to 4 m^2 only.

#include <vector>

#include "gvdx/grid/occupancy_grid.h"

namespace gvdx {

/// Whether the unknown cells 8-connected to seeds (unknown cells; others are skipped) form
/// regions that touch no cell on the map's edge and number max_cells or fewer in all (false when
/// no seed is unknown).
bool enclosedUnknown(const OccupancyGrid& map, const std::vector<Cell>& seeds, int max_cells);

/// The unknown 4-neighbours of a classic frontier's cells: the side it opens onto.
std::vector<Cell> unknownSide(const OccupancyGrid& map, const std::vector<Cell>& frontier_cells);

/// max_area_m2 in whole cells of the resolution (0, the test off, for an area under one cell).
int enclosedCells(double max_area_m2, double resolution_m);

}  // namespace gvdx
