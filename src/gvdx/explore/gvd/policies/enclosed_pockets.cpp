#include "gvdx/explore/gvd/policies/enclosed_pockets.h"

#include <algorithm>
#include <array>
#include <cmath>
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
  // candidate of every decision. The verdict is the union's, whatever order the cells come in.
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

std::vector<Cell> frontierUnknownCells(const OccupancyGrid& map, const HeuristicFrontier& f,
                                       double margin_cells) {
  const GridGeometry& g = map.geometry();
  const auto unknown = [&](Cell c) { return g.contains(c) && map.isUnknown(c); };
  const auto freeCell = [&](Cell c) { return g.contains(c) && map.isFree(c); };
  const auto edgeNeighbours = [](Cell c) {
    return std::array<Cell, 4>{c + kNeighbours8[0], c + kNeighbours8[1], c + kNeighbours8[2],
                               c + kNeighbours8[3]};
  };
  std::vector<Cell> out;
  for (Cell c : f.cells)  // a classic frontier: its free cells' unknown edge neighbours
    for (Cell n : edgeNeighbours(c))
      if (unknown(n)) out.push_back(n);
  if (!f.cells.empty()) return out;
  // A GVD node: the unknown cells beside free space in its disc grown by the margin.
  forEachCellInDisc(f.cell, f.radius_m / g.resolution() + margin_cells, [&](Cell u) {
    const auto n = edgeNeighbours(u);
    if (unknown(u) && std::any_of(n.begin(), n.end(), freeCell)) out.push_back(u);
  });
  return out;
}

EnclosedPockets::EnclosedPockets(double max_area_m2, double resolution_m, double margin_cells)
    : max_cells_(int(std::floor(max_area_m2 / (resolution_m * resolution_m)))),
      margin_cells_(margin_cells) {}

bool EnclosedPockets::contains(const OccupancyGrid& map, const HeuristicFrontier& f) const {
  if (!enabled()) return false;
  return enclosedUnknown(map, frontierUnknownCells(map, f, margin_cells_), max_cells_);
}

}  // namespace gvdx
