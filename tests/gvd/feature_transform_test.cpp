// grid/feature_transform.h against brute force, on the GVD tests' synthetic maps.
#include "gvdx/grid/feature_transform.h"

#include <gtest/gtest.h>

#include "test_maps.h"

namespace gvdx {
namespace {

// Brute force with the documented canonical tie-break: smallest column, then lowest row.
void bruteForce(const std::vector<std::uint8_t>& obst, int w, int h, std::vector<std::int32_t>& sq,
                std::vector<std::int32_t>& fx, std::vector<std::int32_t>& fy) {
  const std::size_t n = std::size_t(w) * std::size_t(h);
  sq.assign(n, kInfiniteSqDistance);
  fx.assign(n, kNoObstacle);
  fy.assign(n, kNoObstacle);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
      for (int qx = 0; qx < w; ++qx)
        for (int qy = 0; qy < h; ++qy) {
          if (!obst[std::size_t(qy) * std::size_t(w) + std::size_t(qx)]) continue;
          const std::int32_t d = (x - qx) * (x - qx) + (y - qy) * (y - qy);
          if (d < sq[i]) {  // column-major scan order: first minimum = smallest column, lowest row
            sq[i] = d;
            fx[i] = qx;
            fy[i] = qy;
          }
        }
    }
}

std::vector<std::uint8_t> binary(const OccupancyGrid& g) {
  std::vector<std::uint8_t> o(g.data().size());
  for (std::size_t i = 0; i < o.size(); ++i) o[i] = g[i] != kFree;
  return o;
}

TEST(DistanceTransform, EqualsBruteForceExactlyOnRandomMaps) {
  const int sizes[][2] = {{1, 1}, {1, 17}, {23, 1}, {7, 5}, {31, 29}, {64, 40}, {50, 73}};
  const double densities[] = {0.0005, 0.01, 0.05, 0.3, 0.9};
  std::uint64_t seed = 1;
  for (const auto& s : sizes)
    for (double p : densities) {
      const OccupancyGrid g = test::randomMap(s[0], s[1], p, p / 2, seed++);
      const auto o = binary(g);
      std::vector<std::int32_t> sq, fx, fy, bsq, bfx, bfy;
      exactFeatureTransform(o.data(), s[0], s[1], sq, fx, fy);
      bruteForce(o, s[0], s[1], bsq, bfx, bfy);
      ASSERT_EQ(sq, bsq) << s[0] << "x" << s[1] << " p=" << p;
      ASSERT_EQ(fx, bfx) << s[0] << "x" << s[1] << " p=" << p;
      ASSERT_EQ(fy, bfy) << s[0] << "x" << s[1] << " p=" << p;
    }
}

TEST(DistanceTransform, TiesAreCanonicalOnSymmetricMaps) {
  // Obstacles in a symmetric pattern: many exact ties.
  const int w = 21, h = 21;
  std::vector<std::uint8_t> o(std::size_t(w * h), 0);
  for (int k : {0, 10, 20})
    for (int j : {0, 10, 20}) o[std::size_t(k * w + j)] = 1;
  std::vector<std::int32_t> sq, fx, fy, bsq, bfx, bfy;
  exactFeatureTransform(o.data(), w, h, sq, fx, fy);
  bruteForce(o, w, h, bsq, bfx, bfy);
  EXPECT_EQ(sq, bsq);
  EXPECT_EQ(fx, bfx);
  EXPECT_EQ(fy, bfy);
}

TEST(DistanceTransform, NoObstacleGivesInfinity) {
  std::vector<std::uint8_t> o(12, 0);
  std::vector<std::int32_t> sq, fx, fy;
  exactFeatureTransform(o.data(), 4, 3, sq, fx, fy);
  for (std::size_t i = 0; i < o.size(); ++i) {
    EXPECT_EQ(sq[i], kInfiniteSqDistance);
    EXPECT_EQ(fx[i], kNoObstacle);
  }
  exactFeatureTransform(o.data(), 0, 0, sq, fx, fy);
  EXPECT_TRUE(sq.empty());
}

// The whole-grid row passes (bounded direct search where clearances are small, the envelope
// elsewhere) against the envelope on every row, on maps large enough for brute force to be slow:
// room maps (near and far searches), sparse obstacles (rows that fall back to the envelope), and
// widths that leave a partial last block.
TEST(DistanceTransform, BoundedRowPassesEqualTheEnvelopeOnEveryRow) {
  std::vector<OccupancyGrid> maps;
  maps.push_back(makeRoomMap(300, 300, 42));
  maps.push_back(makeRoomMap(257, 190, 7));
  for (double p : {0.00002, 0.0003, 0.002, 0.02, 0.3})
    maps.push_back(test::randomMap(613, 201, p, 0.0, std::uint64_t(p * 1e6) + 3));
  OccupancyGrid open = test::room(700, 300);  // a hall wider than the far search reaches
  test::rect(open, 300, 120, 306, 126, kOccupied);
  maps.push_back(open);
  for (const OccupancyGrid& g : maps) {
    const int w = g.width(), h = g.height();
    const auto o = binary(g);
    std::vector<std::int32_t> sq, fx, fy;
    exactFeatureTransform(o.data(), w, h, sq, fx, fy);
    std::vector<std::int32_t> nr(o.size()), rsq(o.size()), rfx(o.size()), rfy(o.size());
    nearestObstacleInColumns(o.data(), w, h, nr.data());
    RowPass pass;
    for (int y = 0; y < h; ++y) {
      const std::size_t off = std::size_t(y) * std::size_t(w);
      pass.run(nr.data() + off, y, w, rsq.data() + off, rfx.data() + off, rfy.data() + off);
    }
    ASSERT_EQ(sq, rsq) << w << "x" << h;
    ASSERT_EQ(fx, rfx) << w << "x" << h;
    ASSERT_EQ(fy, rfy) << w << "x" << h;
  }
}

// Row updates (BoundedRowPasses::runRow, as Gvd::update uses them) after random rectangle edits,
// rows top to bottom, each given only its changed columns: the rows computed, the rest left as it
// was, must equal a full transform. Room maps (near searches), sparse obstacles and an open hall
// (far searches, unbounded rows that take the envelope), edits that add and remove obstacles.
TEST(DistanceTransform, RowUpdatesEqualTheFullTransform) {
  std::vector<OccupancyGrid> maps;
  maps.push_back(makeRoomMap(257, 190, 7));
  maps.push_back(test::randomMap(301, 97, 0.002, 0.0, 11));
  OccupancyGrid open = test::room(700, 120);
  test::rect(open, 300, 50, 306, 56, kOccupied);
  maps.push_back(open);
  SeededRng rng(17);
  for (const OccupancyGrid& g : maps) {
    const int w = g.width(), h = g.height();
    auto o = binary(g);
    std::vector<std::int32_t> nr(o.size()), sq, fx, fy, rsq, rfx, rfy;
    nearestObstacleInColumns(o.data(), w, h, nr.data());
    exactFeatureTransform(o.data(), w, h, sq, fx, fy);
    const std::size_t row_len = std::size_t(w);
    std::vector<std::int32_t> row_sq(row_len), row_fx(row_len), row_fy(row_len);
    BoundedRowPasses rows;
    for (int it = 0; it < 40; ++it) {
      const int x0 = rng.uniform(0, w - 1), y0 = rng.uniform(0, h - 1);
      const int x1 = std::min(w - 1, x0 + rng.uniform(0, 30)),
                y1 = std::min(h - 1, y0 + rng.uniform(0, 30));
      const double p_obstacle = rng.uniform01() < 0.5 ? 0.02 : 0.9;
      std::vector<int> lo(std::size_t(h), w), hi(std::size_t(h), -1);
      for (int x = x0; x <= x1; ++x) {
        for (int y = y0; y <= y1; ++y) o[std::size_t(y * w + x)] = rng.uniform01() < p_obstacle;
        updateNearestObstacleInColumn(o.data(), w, h, x, y0, y1, nr.data(), [&](int y) {
          lo[std::size_t(y)] = std::min(lo[std::size_t(y)], x);
          hi[std::size_t(y)] = std::max(hi[std::size_t(y)], x);
        });
      }
      for (int y = 0; y < h; ++y) {
        if (hi[std::size_t(y)] < 0) continue;
        const std::size_t off = std::size_t(y) * std::size_t(w);
        int xb = 0, xe = 0;
        rows.runRow(nr.data() + off, y > 0 ? sq.data() + off - std::size_t(w) : nullptr, y, w, h,
                    lo[std::size_t(y)], hi[std::size_t(y)], row_sq.data(), row_fx.data(),
                    row_fy.data(), &xb, &xe);
        ASSERT_LE(xb, lo[std::size_t(y)]);
        ASSERT_GT(xe, hi[std::size_t(y)]);
        std::copy(row_sq.begin() + xb, row_sq.begin() + xe, sq.begin() + std::ptrdiff_t(off) + xb);
        std::copy(row_fx.begin() + xb, row_fx.begin() + xe, fx.begin() + std::ptrdiff_t(off) + xb);
        std::copy(row_fy.begin() + xb, row_fy.begin() + xe, fy.begin() + std::ptrdiff_t(off) + xb);
      }
      exactFeatureTransform(o.data(), w, h, rsq, rfx, rfy);
      ASSERT_EQ(sq, rsq) << w << "x" << h << " edit " << it;
      ASSERT_EQ(fx, rfx) << w << "x" << h << " edit " << it;
      ASSERT_EQ(fy, rfy) << w << "x" << h << " edit " << it;
    }
  }
}

TEST(DistanceTransform, ColumnSegmentUpdateEqualsFullColumnPass) {
  OccupancyGrid g = test::randomMap(40, 60, 0.05, 0.0, 99);
  auto o = binary(g);
  std::vector<std::int32_t> nr(o.size()), ref(o.size());
  nearestObstacleInColumns(o.data(), 40, 60, nr.data());
  SeededRng rng(5);
  for (int it = 0; it < 500; ++it) {
    const int x = rng.uniform(0, 39), y0 = rng.uniform(0, 59),
              y1 = std::min(59, y0 + rng.uniform(0, 5));
    for (int y = y0; y <= y1; ++y) o[std::size_t(y * 40 + x)] = rng.uniform01() < 0.5;
    updateNearestObstacleInColumn(o.data(), 40, 60, x, y0, y1, nr.data(), [](int) {});
    nearestObstacleInColumns(o.data(), 40, 60, ref.data());
    ASSERT_EQ(nr, ref) << "iteration " << it;
  }
}

}  // namespace
}  // namespace gvdx
