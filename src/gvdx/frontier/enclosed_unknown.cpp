#include "gvdx/frontier/enclosed_unknown.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_set>

#include "gvdx/grid/cell_loops.h"

namespace gvdx {
namespace {

bool onEdge(const GridGeometry& g, Cell c) {
  return c.x == 0 || c.y == 0 || c.x + 1 == g.width() || c.y + 1 == g.height();
}

}  // namespace

bool enclosedUnknown(const OccupancyGrid& map, const std::vector<Cell>& seeds, int max_cells) {
  const GridGeometry& g = map.geometry();
  // A set, not a map-sized mask: a search stops after max_cells + 1 cells, and runs for every
  // frontier of every decision. The verdict is the union's, whatever order the cells come in.
  std::unordered_set<std::size_t> seen;
  std::vector<Cell> stack;
  const auto push = [&](Cell c) {
    if (!g.contains(c) || !map.isUnknown(c) || !seen.insert(g.index(c)).second) return true;
    if (onEdge(g, c) || int(seen.size()) > max_cells) return false;  // open, or too large
    stack.push_back(c);
    return true;
  };
  for (Cell s : seeds)
    if (!push(s)) return false;
  while (!stack.empty()) {
    const Cell c = stack.back();
    stack.pop_back();
    for (Cell d : kNeighbours8)
      if (!push(c + d)) return false;
  }
  return !seen.empty();
}

std::vector<Cell> unknownSide(const OccupancyGrid& map, const std::vector<Cell>& frontier_cells) {
  const GridGeometry& g = map.geometry();
  std::vector<Cell> out;
  for (Cell c : frontier_cells)
    for (int k = 0; k < 4; ++k) {  // kNeighbours8 begins with the four edge neighbours
      const Cell n = c + kNeighbours8[k];
      if (g.contains(n) && map.isUnknown(n)) out.push_back(n);
    }
  return out;
}

int enclosedCells(double max_area_m2, double resolution_m) {
  // 1e-9: an area of whole cells (0.5 m^2 at 0.05 m) is that many cells, not one fewer.
  const double cells = std::floor(max_area_m2 / (resolution_m * resolution_m) + 1e-9);
  return int(std::clamp(cells, 0.0, double(std::numeric_limits<int>::max() - 1)));
}

}  // namespace gvdx
