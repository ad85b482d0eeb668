#include <gtest/gtest.h>

#include "gvdx/gvd/gvd.h"
#include "test_maps.h"

namespace gvdx {
namespace {

void expectSame(const Gvd& inc, const OccupancyGrid& map, const std::string& where) {
  Gvd ref(inc.options());
  ref.build(map);
  ASSERT_EQ(inc.sqDistances(), ref.sqDistances()) << where;
  for (int y = 0; y < map.height(); ++y)
    for (int x = 0; x < map.width(); ++x)
      ASSERT_EQ(inc.nearestObstacle({x, y}), ref.nearestObstacle({x, y})) << where;
  ASSERT_EQ(inc.candidateMask(), ref.candidateMask()) << where;
  ASSERT_EQ(inc.gvdMask(), ref.gvdMask()) << where;
  ASSERT_EQ(inc.gvdCellCount(), ref.gvdCellCount()) << where;
  ASSERT_EQ(inc.graph().nodeCount(), ref.graph().nodeCount()) << where;
  ASSERT_EQ(inc.graph().edgeCount(), ref.graph().edgeCount()) << where;
}

TEST(GvdIncremental, LongRandomEditSequencesEqualRebuild) {
  for (std::uint64_t seed : {1, 2}) {
    OccupancyGrid map = makeRoomMap(160, 120, seed);
    Gvd gvd;
    gvd.build(map);
    SeededRng rng(seed * 77);
    for (int it = 0; it < 300; ++it) {
      CellBox box;
      const int kind = rng.uniform(0, 9);
      const int x = rng.uniform(0, map.width() - 1), y = rng.uniform(0, map.height() - 1);
      const int bw = kind < 7 ? rng.uniform(1, 3) : rng.uniform(4, 25);
      const int bh = kind < 7 ? rng.uniform(1, 3) : rng.uniform(4, 25);
      const std::int8_t v =
          rng.uniform01() < 0.45 ? kOccupied : (rng.uniform01() < 0.7 ? kFree : kUnknown);
      for (int yy = y; yy < std::min(map.height(), y + bh); ++yy)
        for (int xx = x; xx < std::min(map.width(), x + bw); ++xx) {
          map.at({xx, yy}) = v;
          box.extend({xx, yy});
        }
      gvd.update(map, box);
      if (it % 10 == 0 || it > 290)
        expectSame(gvd, map, "seed " + std::to_string(seed) + " edit " + std::to_string(it));
    }
  }
}

TEST(GvdIncremental, ExplorationSequenceEqualsRebuild) {
  const OccupancyGrid truth = makeRoomMap(200, 150, 5);
  ExplorationReplay replay(truth, 40, 3);
  Gvd gvd;
  gvd.build(replay.known());
  CellBox changed;
  int steps = 0;
  while (replay.step(&changed) && steps < 400) {
    const GvdUpdateStats st = gvd.update(replay.known(), changed);
    (void)st;
    if (steps % 25 == 0) expectSame(gvd, replay.known(), "scan " + std::to_string(steps));
    ++steps;
  }
  EXPECT_GT(steps, 50);
  expectSame(gvd, replay.known(), "end");
}

TEST(GvdIncremental, NewGeometryRebuilds) {
  OccupancyGrid a = makeRoomMap(100, 80, 3);
  Gvd gvd;
  gvd.build(a);
  OccupancyGrid b = makeRoomMap(120, 80, 3);
  EXPECT_TRUE(gvd.update(b, CellBox{0, 0, 5, 5}).full_rebuild);
  expectSame(gvd, b, "grown");
  OccupancyGrid c(GridGeometry(120, 80, 0.1, {1.0, 0.0}));
  c.data() = b.data();
  EXPECT_TRUE(gvd.update(c, CellBox{}).full_rebuild);
  expectSame(gvd, c, "shifted");
  EXPECT_FALSE(gvd.update(c, CellBox{}).full_rebuild);  // nothing changed
}

}  // namespace
}  // namespace gvdx
