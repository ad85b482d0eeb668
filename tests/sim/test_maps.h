#pragma once
// Small constructed ground-truth maps for simulator and explorer tests.

#include <string>
#include <vector>

#include "gvdx/grid/occupancy_grid.h"

namespace gvdx::testing {

/// A map from rows of text, top row first (as an image): '#' occupied, '.' free, '?' unknown.
inline OccupancyGrid mapFromText(const std::vector<std::string>& rows, double resolution = 0.1) {
  const int h = int(rows.size()), w = int(rows.front().size());
  OccupancyGrid map(GridGeometry(w, h, resolution));
  for (int r = 0; r < h; ++r)
    for (int x = 0; x < w; ++x) {
      const char ch = rows[std::size_t(r)][std::size_t(x)];
      map.at({x, h - 1 - r}) = ch == '#' ? kOccupied : (ch == '.' ? kFree : kUnknown);
    }
  return map;
}

/// A closed rectangle of free space with walls of one cell, plus optional interior walls given
/// as boxes of cells (x0, y0, x1, y1 half-open).
inline OccupancyGrid boxWorld(int w, int h, const std::vector<CellBox>& walls = {},
                              double resolution = 0.1) {
  OccupancyGrid map(GridGeometry(w, h, resolution), kFree);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (x == 0 || y == 0 || x == w - 1 || y == h - 1) map.at({x, y}) = kOccupied;
  for (const CellBox& b : walls)
    for (int y = b.y0; y < b.y1; ++y)
      for (int x = b.x0; x < b.x1; ++x) map.at({x, y}) = kOccupied;
  return map;
}

/// Two 5 x 10 m rooms side by side joined by a 1 m door: 100 x 100 cells at 0.1 m.
inline OccupancyGrid twoRooms() {
  return boxWorld(100, 100, {{49, 0, 51, 45}, {49, 55, 51, 100}});
}

}  // namespace gvdx::testing
