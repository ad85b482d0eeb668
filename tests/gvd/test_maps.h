#pragma once
// Small map builders shared by the GVD tests.

#include <cstdint>

#include "gvdx/grid/occupancy_grid.h"
#include "gvdx/gvd/synthetic.h"

namespace gvdx::test {

inline OccupancyGrid randomMap(int w, int h, double obstacle_p, double unknown_p,
                               std::uint64_t seed) {
  OccupancyGrid g(GridGeometry(w, h, 0.1), kFree);
  SeededRng rng(seed);
  for (std::size_t i = 0; i < g.data().size(); ++i) {
    const double u = rng.uniform01();
    g[i] = u < obstacle_p ? kOccupied : (u < obstacle_p + unknown_p ? kUnknown : kFree);
  }
  return g;
}

inline void rect(OccupancyGrid& g, int x0, int y0, int x1, int y1, std::int8_t v) {
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      if (g.geometry().contains(Cell{x, y})) g.at({x, y}) = v;
}

/// A walled room w x h (walls 1 cell thick on the border).
inline OccupancyGrid room(int w, int h) {
  OccupancyGrid g(GridGeometry(w, h, 0.1), kFree);
  rect(g, 0, 0, w, 1, kOccupied);
  rect(g, 0, h - 1, w, h, kOccupied);
  rect(g, 0, 0, 1, h, kOccupied);
  rect(g, w - 1, 0, w, h, kOccupied);
  return g;
}

}  // namespace gvdx::test
