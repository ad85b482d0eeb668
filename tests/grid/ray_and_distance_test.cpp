#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "gvdx/grid/distance_transform.h"
#include "gvdx/grid/footprint.h"
#include "gvdx/grid/ray.h"

namespace gvdx {
namespace {

TEST(DistanceTransform, EqualsBruteForceOnRandomMaps) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const int w = 1 + int(rng() % 40), h = 1 + int(rng() % 40);
    GridGeometry g(w, h, 0.1);
    std::vector<std::uint8_t> src(g.cellCount());
    const double density = double(rng() % 100) / 400.0;
    for (auto& s : src) s = std::uniform_real_distribution<>(0, 1)(rng) < density;
    const auto d2 = squaredDistanceTransform(g, src);
    for (std::size_t i = 0; i < src.size(); ++i) {
      float best = std::numeric_limits<float>::infinity();
      for (std::size_t j = 0; j < src.size(); ++j)
        if (src[j]) best = std::min(best, float(squaredNorm(g.cellAt(i) - g.cellAt(j))));
      ASSERT_EQ(d2[i], best) << "trial " << trial << " cell " << i;
    }
  }
}

TEST(TraverseRay, VisitsExactlyTheCellsTheSegmentCrosses) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<> u(0.0, 20.0), angle(-M_PI, M_PI);
  for (int trial = 0; trial < 200; ++trial) {
    const Point2 start{u(rng), u(rng)};
    const double a = angle(rng), length = u(rng);
    const Point2 dir{std::cos(a), std::sin(a)};
    std::vector<Cell> visited;
    traverseRay(start, dir, length, [&](Cell c, double) {
      visited.push_back(c);
      return true;
    });
    // Consecutive cells are 4-neighbours and every densely sampled point lies in a visited cell.
    for (std::size_t k = 1; k < visited.size(); ++k)
      ASSERT_EQ(
          std::abs(visited[k].x - visited[k - 1].x) + std::abs(visited[k].y - visited[k - 1].y), 1);
    std::set<std::pair<int, int>> cells;
    for (Cell c : visited) cells.insert({c.x, c.y});
    for (double t = 0.0; t < length; t += 1e-3) {
      const Cell c{int(std::floor(start.x + t * dir.x)), int(std::floor(start.y + t * dir.y))};
      ASSERT_TRUE(cells.count({c.x, c.y})) << "trial " << trial << " t " << t;
    }
  }
}

TEST(TraverseRay, StopsWhenTheVisitorSaysSo) {
  int count = 0;
  const double t = traverseRay({0.5, 0.5}, {1.0, 0.0}, 10.0, [&](Cell c, double) {
    ++count;
    return c.x < 3;
  });
  EXPECT_EQ(count, 4);
  EXPECT_DOUBLE_EQ(t, 2.5);
}

TEST(DiscOverlaps, IsTheExactDiscSquareTest) {
  GridGeometry g(10, 10, 1.0);
  auto only = [](Cell target) { return [target](Cell c) { return c == target; }; };
  // Disc of radius 0.5 centred 0.6 from the square's edge: no overlap; 0.4 away: overlap.
  EXPECT_FALSE(discOverlaps(g, {4.4, 5.5}, 0.5, only({5, 5})));
  EXPECT_TRUE(discOverlaps(g, {4.6, 5.5}, 0.5, only({5, 5})));
  EXPECT_FALSE(discOverlaps(g, {4.6, 5.5}, 0.5, only({6, 5})));
  // Diagonal: the corner (5, 5) is at distance sqrt(0.18) ~ 0.424 from (4.7, 4.7).
  EXPECT_TRUE(discOverlaps(g, {4.7, 4.7}, 0.43, only({5, 5})));
  EXPECT_FALSE(discOverlaps(g, {4.7, 4.7}, 0.42, only({5, 5})));
}

}  // namespace
}  // namespace gvdx
