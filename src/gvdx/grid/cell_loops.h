#pragma once
// The loops over cells every module needs, written once: the 8 neighbours, a square window and a
// disc around a cell, and a breadth-first flood. Each visits its cells in a fixed, documented
// order, so that callers whose results depend on the order (the first cell found, ties) stay
// deterministic.

#include <algorithm>
#include <cmath>
#include <deque>
#include <vector>

#include "gvdx/grid/geometry.h"

namespace gvdx {

/// The 8 neighbours: the 4 edge neighbours (+x, -x, +y, -y), then the diagonals.
inline constexpr Cell kNeighbours8[8] = {{1, 0}, {-1, 0}, {0, 1},  {0, -1},
                                         {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};

/// visit(cell) for the (2 r + 1)^2 cells of the square centred on c, bottom row first, each row
/// left to right. Cells outside the grid are visited too: callers check contains().
template <class Visit>
void forEachCellInSquare(Cell c, int r_cells, Visit&& visit) {
  for (int dy = -r_cells; dy <= r_cells; ++dy)
    for (int dx = -r_cells; dx <= r_cells; ++dx) visit(Cell{c.x + dx, c.y + dy});
}

/// visit(cell) for the cells whose offset from c is at most r_cells long (dx^2 + dy^2 <= r^2,
/// centre to centre), in forEachCellInSquare's order.
template <class Visit>
void forEachCellInDisc(Cell c, double r_cells, Visit&& visit) {
  const int ri = int(std::ceil(r_cells));
  const double r2 = r_cells * r_cells;
  for (int dy = -ri; dy <= ri; ++dy)
    for (int dx = -ri; dx <= ri; ++dx)
      if (double(dx * dx + dy * dy) <= r2) visit(Cell{c.x + dx, c.y + dy});
}

/// visit(cell) for every cell whose centre lies within radius_m of the point centre_m (world
/// metres; the point, not the centre of the cell holding it), row by row from the bottom, each
/// row left to right. Cells outside the grid are visited too.
template <class Visit>
void forEachCellInDiscAround(const GridGeometry& g, Point2 centre_m, double radius_m,
                             Visit&& visit) {
  if (!(radius_m >= 0.0)) return;
  const Point2 c = g.toGrid(centre_m);  // in cells; cell x has its centre at x + 0.5
  const double r = radius_m / g.resolution();
  const double r2 = r * r + 1e-9;
  const int y0 = int(std::ceil(c.y - r - 0.5)), y1 = int(std::floor(c.y + r - 0.5));
  for (int y = y0; y <= y1; ++y) {
    const double dy = (y + 0.5) - c.y;
    const double half = std::sqrt(std::max(0.0, r2 - dy * dy));
    const int x0 = int(std::ceil(c.x - half - 0.5)), x1 = int(std::floor(c.x + half - 0.5));
    for (int x = x0; x <= x1; ++x) {
      const double dx = (x + 0.5) - c.x;
      if (dx * dx + dy * dy <= r2) visit(Cell{x, y});
    }
  }
}

/// Whether pred(cell) holds for any cell of the disc (forEachCellInDisc's cells and order),
/// stopping at the first.
template <class Pred>
bool anyCellInDisc(Cell c, double r_cells, Pred&& pred) {
  const int ri = int(std::ceil(r_cells));
  const double r2 = r_cells * r_cells;
  for (int dy = -ri; dy <= ri; ++dy)
    for (int dx = -ri; dx <= ri; ++dx)
      if (double(dx * dx + dy * dy) <= r2 && pred(Cell{c.x + dx, c.y + dy})) return true;
  return false;
}

/// Breadth-first flood, 8-connected (kNeighbours8's order), from seeds: a cell inside the grid
/// whose mark is not `value` joins when step(from, cell) accepts it (step(seed, seed) for the
/// seeds), and gets the mark. visit(cell) is called on each cell in first-in first-out order and
/// returns false to stop the flood. Marks of any integer type; a fresh value per flood spares
/// clearing them.
template <class Mark, class Step, class Visit>
void floodCells(const GridGeometry& g, const std::vector<Cell>& seeds, std::vector<Mark>& mark,
                Mark value, Step&& step, Visit&& visit) {
  std::deque<Cell> queue;
  for (Cell s : seeds) {
    if (!g.contains(s) || mark[g.index(s)] == value || !step(s, s)) continue;
    mark[g.index(s)] = value;
    queue.push_back(s);
  }
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop_front();
    if (!visit(c)) return;
    for (Cell d : kNeighbours8) {
      const Cell n = c + d;
      if (!g.contains(n)) continue;
      Mark& m = mark[g.index(n)];
      if (m == value || !step(c, n)) continue;
      m = value;
      queue.push_back(n);
    }
  }
}

}  // namespace gvdx
