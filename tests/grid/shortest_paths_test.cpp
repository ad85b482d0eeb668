#include "gvdx/grid/shortest_paths.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace gvdx {
namespace {

TEST(ShortestPaths, OctileLengthsWithoutCuttingCorners) {
  const GridGeometry g(4, 3, 0.1);
  std::vector<std::uint8_t> passable(g.cellCount(), 1);
  std::vector<double> d = shortestPaths(g, passable, g.index({0, 0}));
  EXPECT_NEAR(d[g.index({2, 2})], 0.2 * std::numbers::sqrt2, 1e-12);
  EXPECT_NEAR(d[g.index({3, 1})], 0.2 + 0.1 * std::numbers::sqrt2, 1e-12);
  // Cell (1, 0) blocked: (1, 1) is reached by two straight steps, since the diagonal from
  // (0, 0) needs both side cells, (1, 0) and (0, 1), passable.
  passable[g.index({1, 0})] = 0;
  d = shortestPaths(g, passable, g.index({0, 0}));
  EXPECT_NEAR(d[g.index({1, 1})], 0.2, 1e-12);
  EXPECT_TRUE(std::isinf(d[g.index({1, 0})]));
}

}  // namespace
}  // namespace gvdx
