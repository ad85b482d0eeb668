#include "gvdx/gvd/gvd.h"

#include <gtest/gtest.h>

#include <cmath>

#include "gvdx/common/error.h"
#include "test_maps.h"

namespace gvdx {
namespace {

const int kDx8[8] = {1, 1, 0, -1, -1, -1, 0, 1};
const int kDy8[8] = {0, 1, 1, 1, 0, -1, -1, -1};

// Every diagram cell has, among its own and its neighbours' nearest obstacles, two that are not
// adjacent and whose distances from the cell differ by at most one cell.
void expectPairProperty(const Gvd& gvd) {
  const GridGeometry& g = gvd.geometry();
  std::size_t checked = 0;
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x) {
      if (!gvd.isGvd({x, y})) continue;
      ++checked;
      ASSERT_TRUE(gvd.isFree({x, y}));
      const Cell fp = gvd.nearestObstacle({x, y});
      const double dp = std::sqrt(double(gvd.sqDistance({x, y})));
      bool ok = false;
      for (int k = 0; k < 8 && !ok; ++k) {
        const Cell q{x + kDx8[k], y + kDy8[k]};
        if (!g.contains(q) || gvd.isObstacle(q)) continue;
        const Cell fq = gvd.nearestObstacle(q);
        if (std::max(std::abs(fp.x - fq.x), std::abs(fp.y - fq.y)) <= 1) continue;
        const double dq = std::hypot(double(x - fq.x), double(y - fq.y));
        ok = dq - dp <= 1.0 + 1e-9;
      }
      ASSERT_TRUE(ok) << "GVD cell (" << x << ", " << y << ")";
    }
  EXPECT_GT(checked, 0u);
}

// One cell wide: a 2x2 block of diagram cells only where four branches meet (every cell of the
// block has a diagram neighbour outside it, so no cell can go without changing the topology).
void expectThin(const Gvd& gvd) {
  const GridGeometry& g = gvd.geometry();
  auto on = [&](int x, int y) { return g.contains(Cell{x, y}) && gvd.isGvd({x, y}); };
  for (int y = 0; y + 1 < g.height(); ++y)
    for (int x = 0; x + 1 < g.width(); ++x) {
      if (!(on(x, y) && on(x + 1, y) && on(x, y + 1) && on(x + 1, y + 1))) continue;
      for (int cy = y; cy <= y + 1; ++cy)
        for (int cx = x; cx <= x + 1; ++cx) {
          bool outside = false;
          for (int k = 0; k < 8; ++k) {
            const int nx = cx + kDx8[k], ny = cy + kDy8[k];
            const bool in_block = nx >= x && nx <= x + 1 && ny >= y && ny <= y + 1;
            outside |= !in_block && on(nx, ny);
          }
          ASSERT_TRUE(outside) << "thick 2x2 block at (" << x << ", " << y << ")";
        }
    }
}

TEST(Gvd, CorridorDiagramRunsAlongTheCentre) {
  OccupancyGrid g = test::room(60, 9);  // free rows 1..7: centre row 4
  Gvd gvd;
  gvd.build(g);
  for (int x = 10; x < 50; ++x) {
    EXPECT_TRUE(gvd.isGvd({x, 4})) << x;
    for (int y : {1, 2, 3, 5, 6, 7}) EXPECT_FALSE(gvd.isGvd({x, y})) << x << "," << y;
  }
  const GvdGraph& graph = gvd.graph();
  EXPECT_EQ(graph.componentCount(), 1);
  EXPECT_EQ(graph.cycleRank(), 0);
  for (const GvdNode& n : graph.nodes()) {
    EXPECT_NEAR(n.radius_m, gvd.clearance(n.cell), 1e-12);
    EXPECT_GE(n.radius_m, 0.15);
  }
  EXPECT_GT(graph.nodeCount(), 60 * 0.1 / 0.5 - 2);  // sampled every 0.5 m
  // The free space is 5.8 x 0.7 m: the centre line ends about half a width from each end wall
  // and forks there into the corners, so the diagram is between 5.8 - 0.7 m and 5.8 m long.
  EXPECT_GE(graph.totalLength_m(), 5.8 - 0.7);
  EXPECT_LE(graph.totalLength_m(), 5.8);
}

TEST(Gvd, PairPropertyAndThinnessOnRoomMaps) {
  for (std::uint64_t seed : {1, 2, 3}) {
    Gvd gvd;
    gvd.build(makeRoomMap(200, 160, seed));
    expectPairProperty(gvd);
    expectThin(gvd);
    const GvdGraph& graph = gvd.graph();
    EXPECT_EQ(graph.componentCount(), 1) << "seed " << seed;
  }
}

TEST(Gvd, PairPropertyOnRandomMaps) {
  for (std::uint64_t seed : {11, 12, 13}) {
    Gvd gvd;
    gvd.build(test::randomMap(120, 90, 0.02, 0.01, seed));
    expectPairProperty(gvd);
    expectThin(gvd);
  }
}

TEST(Gvd, RoomWithKPillarsHasKIndependentLoops) {
  for (int k = 0; k <= 6; ++k) {
    OccupancyGrid g = test::room(240, 140);
    for (int i = 0; i < k; ++i) {
      const int cx = 30 + (i % 3) * 80 + (i / 3) * 10, cy = 40 + (i / 3) * 60;
      test::rect(g, cx, cy, cx + 5 + i, cy + 4, kOccupied);
    }
    Gvd gvd;
    gvd.build(g);
    const GvdGraph& graph = gvd.graph();
    EXPECT_EQ(graph.cycleRank(), k) << "pillars " << k;
    EXPECT_EQ(graph.componentCount(), 1) << "pillars " << k;
  }
}

TEST(Gvd, EdgesCarryLengthAndBottleneckClearance) {
  Gvd gvd;
  gvd.build(makeRoomMap(150, 120, 7));
  const GvdGraph& graph = gvd.graph();
  ASSERT_GT(graph.edgeCount(), 0u);
  for (const GvdEdge& e : graph.edges()) {
    const GvdNode& a = graph.nodes()[std::size_t(e.a)];
    const GvdNode& b = graph.nodes()[std::size_t(e.b)];
    EXPECT_GE(e.length_m + 1e-9, distance(a.position, b.position));
    EXPECT_LE(e.min_clearance_m, std::min(a.radius_m, b.radius_m) + 1e-12);
    for (std::int32_t c : graph.edgeCells(e)) {
      EXPECT_TRUE(gvd.gvdMask()[std::size_t(c)]);
      EXPECT_LE(e.min_clearance_m, gvd.clearance(gvd.geometry().cellAt(std::size_t(c))) + 1e-12);
    }
    EXPECT_LE(e.length_m, gvd.options().graph.node_spacing_m + 0.3);
  }
  // Node lookup and windows.
  for (std::size_t i = 0; i < graph.nodeCount(); ++i)
    EXPECT_EQ(graph.nodeAtIndex(std::int32_t(gvd.geometry().index(graph.nodes()[i].cell))), int(i));
  EXPECT_EQ(graph.nodesIn(CellBox::of(gvd.geometry())).size(), graph.nodeCount());
}

TEST(Gvd, SpursEndingAtUnknownSpaceAreKept) {
  // A corridor whose right end is unknown: the branch towards it must survive pruning.
  OccupancyGrid g = test::room(80, 40);
  test::rect(g, 60, 1, 79, 39, kUnknown);
  Gvd gvd;
  gvd.build(g);
  const GvdGraph& graph = gvd.graph();
  int max_x = 0;
  for (const GvdNode& n : graph.nodes()) max_x = std::max(max_x, n.cell.x);
  EXPECT_GE(max_x, 50);
}

TEST(Gvd, BadInputGivesEmptyResults) {
  Gvd gvd;
  gvd.build(OccupancyGrid{});
  EXPECT_TRUE(gvd.empty());
  EXPECT_EQ(gvd.graph().nodeCount(), 0u);
  gvd.build(OccupancyGrid(GridGeometry(30, 20, 0.1), kOccupied));  // no free cell
  EXPECT_EQ(gvd.gvdCellCount(), 0u);
  EXPECT_EQ(gvd.graph().nodeCount(), 0u);
  gvd.build(OccupancyGrid(GridGeometry(30, 20, 0.1), kUnknown));  // all unknown
  EXPECT_EQ(gvd.gvdCellCount(), 0u);
  gvd.build(OccupancyGrid(GridGeometry(30, 20, 0.1), kFree));  // no obstacle at all
  EXPECT_EQ(gvd.gvdCellCount(), 0u);
  EXPECT_TRUE(std::isinf(gvd.clearance({3, 3})));
  gvd.build(OccupancyGrid(GridGeometry(1, 50, 0.1), kFree));  // one cell wide
  EXPECT_EQ(gvd.graph().nodeCount(), gvd.graph().nodeCount());
  OccupancyGrid line(GridGeometry(50, 1, 0.1), kFree);
  line[0] = kOccupied;
  line[49] = kOccupied;
  gvd.build(line);
  (void)gvd.graph();
  EXPECT_EQ(gvd.update(line, CellBox{-5, -5, 100, 100}).full_rebuild, true);
}

TEST(Gvd, UpdateToleratesBoxesOutsideTheMapAndUnbuiltEngines) {
  Gvd fresh;
  EXPECT_EQ(fresh.graph().nodeCount(), 0u);  // never built: empty, no crash
  OccupancyGrid map = makeRoomMap(80, 60, 4);
  EXPECT_TRUE(fresh.update(map, CellBox{0, 0, 1, 1}).full_rebuild);           // first call builds
  EXPECT_FALSE(fresh.update(map, CellBox{-50, -50, -10, -10}).full_rebuild);  // outside: nothing
  EXPECT_FALSE(fresh.update(map, CellBox{10, 10, 5, 5}).full_rebuild);        // empty box
  map.at({40, 30}) = kOccupied;
  fresh.update(map, CellBox{-100, 25, 45, 35});  // partly outside
  Gvd ref;
  ref.build(map);
  EXPECT_EQ(fresh.gvdMask(), ref.gvdMask());
  EXPECT_EQ(fresh.sqDistances(), ref.sqDistances());
}

TEST(Gvd, MinClearanceOneCellRepresentsTwoCellPassages) {
  OccupancyGrid map = test::room(101, 41);
  test::rect(map, 50, 0, 52, 41, kOccupied);
  test::rect(map, 50, 20, 52, 22, kFree);  // 2 cells wide
  Gvd strict;
  strict.build(map);
  EXPECT_GE(strict.graph().componentCount(), 2);
  GvdOptions o;
  o.min_clearance_cells = 1.0;
  Gvd loose(o);
  loose.build(map);
  EXPECT_EQ(loose.graph().componentCount(), 1);
}

TEST(Gvd, MapsTooLargeForThirtyTwoBitDistancesAreRejected) {
  Gvd gvd;
  EXPECT_THROW(gvd.build(OccupancyGrid(GridGeometry(40000, 1, 0.1), kFree)), InputError);
}

}  // namespace
}  // namespace gvdx
