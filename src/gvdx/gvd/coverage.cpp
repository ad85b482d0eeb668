#include "gvdx/gvd/coverage.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace gvdx {

namespace {

constexpr double kNotReached = std::numeric_limits<double>::infinity();

// The 8 neighbours of cell i inside the map, as f(j, step length in cells).
template <class F>
void forNeighbours8(const GridGeometry& g, std::size_t i, F&& f) {
  const int x = int(i % std::size_t(g.width())), y = int(i / std::size_t(g.width()));
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const int nx = x + dx, ny = y + dy;
      if ((dx == 0 && dy == 0) || !g.contains(Cell{nx, ny})) continue;
      f(g.index(Cell{nx, ny}), dx != 0 && dy != 0 ? M_SQRT2 : 1.0);
    }
}

// 1 on every cell with a node or edge cell in its 3 x 3 neighbourhood.
std::vector<std::uint8_t> nearMask(const GridGeometry& g, const GvdGraph& graph) {
  std::vector<std::uint8_t> near(g.cellCount(), 0);
  auto mark = [&](std::size_t i) {
    near[i] = 1;
    forNeighbours8(g, i, [&](std::size_t j, double) { near[j] = 1; });
  };
  for (const GvdNode& n : graph.nodes()) mark(g.index(n.cell));
  for (const GvdEdge& e : graph.edges())
    for (std::int32_t c : graph.edgeCells(e)) mark(std::size_t(c));
  return near;
}

// Distance along the diagram (8-connected steps) from the nearest near diagram cell, on far cells.
std::vector<double> reachAlongDiagram(const GridGeometry& g, const std::vector<std::uint8_t>& mask,
                                      const std::vector<std::uint8_t>& near) {
  std::vector<double> reach(mask.size(), kNotReached);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  for (std::size_t i = 0; i < mask.size(); ++i)
    if (mask[i] && near[i]) reach[i] = 0.0, open.push({0.0, i});
  while (!open.empty()) {
    const double d = open.top().first;
    const std::size_t i = open.top().second;
    open.pop();
    if (d > reach[i]) continue;
    // Plain locals, not a structured binding: clang 14 cannot capture bindings in a lambda.
    forNeighbours8(g, i, [&](std::size_t j, double step) {
      if (mask[j] && d + step < reach[j]) reach[j] = d + step, open.push({d + step, j});
    });
  }
  return reach;
}

struct Piece {
  std::vector<std::size_t> cells, feet;  // feet: cells next to a near diagram cell
  double reach_cells = 0.0;
};

// The 8-connected piece of far cells containing `seed` (piece_of marks them).
Piece collectPiece(const GridGeometry& g, const std::vector<std::uint8_t>& mask,
                   const std::vector<std::uint8_t>& near, const std::vector<double>& reach,
                   std::size_t seed, std::vector<std::uint8_t>& seen) {
  Piece p;
  seen[seed] = 1;
  p.cells.push_back(seed);
  for (std::size_t k = 0; k < p.cells.size(); ++k) {
    const std::size_t i = p.cells[k];
    if (reach[i] < kNotReached) p.reach_cells = std::max(p.reach_cells, reach[i]);
    bool foot = false;
    forNeighbours8(g, i, [&](std::size_t j, double) {
      if (!mask[j]) return;
      if (near[j])
        foot = true;
      else if (!seen[j])
        seen[j] = 1, p.cells.push_back(j);
    });
    if (foot) p.feet.push_back(i);
  }
  return p;
}

// The largest radius (cells) of the graph nodes within kBaseSearchCells of a foot.
double baseRadiusCells(const GridGeometry& g, const GvdGraph& graph, std::size_t foot) {
  const Cell c = g.cellAt(foot);
  const int r = int(kBaseSearchCells);
  double best = 0.0;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      const Cell n{c.x + dx, c.y + dy};
      if (!g.contains(n) || dx * dx + dy * dy > kBaseSearchCells * kBaseSearchCells) continue;
      const int v = graph.nodeAtIndex(std::int32_t(g.index(n)));
      if (v >= 0) best = std::max(best, graph.nodes()[std::size_t(v)].radius_m / g.resolution());
    }
  return best;
}

bool explained(const GridGeometry& g, const GvdGraph& graph, const Piece& p, double spur_factor) {
  if (p.feet.empty()) return false;  // a piece of diagram with no graph at all
  if (p.reach_cells <= kArtefactReachCells) return true;
  double radius_cells = 0.0;
  for (std::size_t f : p.feet) radius_cells = std::max(radius_cells, baseRadiusCells(g, graph, f));
  return p.reach_cells <= spur_factor * radius_cells + kSpurSlackCells;
}

}  // namespace

GvdCoverage measureGraphCoverage(const GridGeometry& geometry,
                                 const std::vector<std::uint8_t>& mask, const GvdGraph& graph,
                                 double spur_factor) {
  GvdCoverage out;
  if (mask.size() != geometry.cellCount()) return out;
  const std::vector<std::uint8_t> near = nearMask(geometry, graph);
  const std::vector<double> reach = reachAlongDiagram(geometry, mask, near);
  std::vector<std::uint8_t> seen(mask.size(), 0);
  for (std::size_t i = 0; i < mask.size(); ++i) {
    if (!mask[i]) continue;
    ++out.diagram_cells;
    if (near[i] || seen[i]) continue;
    const Piece p = collectPiece(geometry, mask, near, reach, i, seen);
    ++out.far_pieces;
    out.far_cells += p.cells.size();
    out.far_reach_max_cells = std::max(out.far_reach_max_cells, p.reach_cells);
    if (!explained(geometry, graph, p, spur_factor)) {
      ++out.unexplained_pieces;
      out.unexplained_cells += p.cells.size();
    }
  }
  return out;
}

}  // namespace gvdx
