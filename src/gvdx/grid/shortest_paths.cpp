#include "gvdx/grid/shortest_paths.h"

#include <functional>
#include <limits>
#include <numbers>
#include <queue>
#include <utility>

namespace gvdx {

std::vector<double> shortestPaths(const GridGeometry& g, const std::vector<std::uint8_t>& passable,
                                  std::size_t source) {
  std::vector<double> dist(g.cellCount(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[source] = 0.0;
  open.push({0.0, source});
  const double straight = g.resolution(), diagonal = g.resolution() * std::numbers::sqrt2;
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > dist[i]) continue;
    const Cell c = g.cellAt(i);
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (!dx && !dy) continue;
        const Cell n{c.x + dx, c.y + dy};
        if (!g.contains(n)) continue;
        const std::size_t j = g.index(n);
        if (!passable[j]) continue;
        // No corner cutting: a diagonal step needs both side cells passable.
        if (dx && dy &&
            (!passable[g.index({c.x + dx, c.y})] || !passable[g.index({c.x, c.y + dy})]))
          continue;
        const double nd = d + (dx && dy ? diagonal : straight);
        if (nd < dist[j]) {
          dist[j] = nd;
          open.push({nd, j});
        }
      }
  }
  return dist;
}

}  // namespace gvdx
