#pragma once
// Exact shortest paths over a grid mask, as the robot moves: 8-connected, a diagonal step
// sqrt(2) cells long and allowed only with both side cells passable (no corner cutting).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "gvdx/grid/geometry.h"

namespace gvdx {

/// Path lengths [m] from cell index source through the cells where passable (by cell index) is
/// non-zero (Dijkstra); +inf where no path leads.
std::vector<double> shortestPaths(const GridGeometry& g, const std::vector<std::uint8_t>& passable,
                                  std::size_t source);

}  // namespace gvdx
