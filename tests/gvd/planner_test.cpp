#include "gvdx/gvd/planner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "test_maps.h"

namespace gvdx {
namespace {

// Independent check: dense samples along each segment lie in cells with clearance >= r.
void expectSafe(const Gvd& gvd, const GvdPath& path, double r) {
  ASSERT_TRUE(path.success) << path.failure;
  ASSERT_GE(path.points.size(), 2u);
  double len = 0.0;
  for (std::size_t i = 1; i < path.points.size(); ++i) {
    const Point2 a = path.points[i - 1], b = path.points[i];
    len += distance(a, b);
    const int n = int(std::ceil(distance(a, b) / 0.01)) + 1;
    for (int k = 0; k <= n; ++k) {
      const Point2 p = a + (double(k) / n) * (b - a);
      const Cell c = gvd.geometry().cellOf(p);
      ASSERT_TRUE(gvd.geometry().contains(c));
      ASSERT_FALSE(gvd.isObstacle(c)) << "crosses an obstacle at " << p.x << "," << p.y;
      ASSERT_GE(gvd.clearance(c) + 1e-9, r) << "too close at " << p.x << "," << p.y;
    }
  }
  EXPECT_NEAR(len, path.length_m, 1e-6);
}

TEST(GvdPlanner, PathsKeepClearanceAndNeverCrossObstacles) {
  const OccupancyGrid map = makeRoomMap(220, 180, 4);
  Gvd gvd;
  gvd.build(map);
  GvdPlannerOptions opt;
  opt.robot_radius_m = 0.2;
  GvdPlanner planner(gvd, opt);
  SeededRng rng(3);
  int planned = 0;
  for (int it = 0; it < 400 && planned < 40; ++it) {
    const Cell s{rng.uniform(0, 219), rng.uniform(0, 179)},
        t{rng.uniform(0, 219), rng.uniform(0, 179)};
    if (!planner.traversable(s) || !planner.traversable(t)) continue;
    const GvdPath p = planner.plan(map.geometry().centerOf(s), map.geometry().centerOf(t));
    expectSafe(gvd, p, opt.robot_radius_m);
    EXPECT_FALSE(p.via_free_space);  // the room map is connected through wide doors
    const GvdPath a = planner.planFreeSpace(p.points.front(), p.points.back());
    expectSafe(gvd, a, opt.robot_radius_m);
    EXPECT_LE(a.length_m, p.length_m * 1.25 + 0.3);
    EXPECT_GE(p.length_m + 1e-9, distance(p.points.front(), p.points.back()));
    ++planned;
  }
  EXPECT_EQ(planned, 40);
}

TEST(GvdPlanner, OneToManyAndMatrixAgreeWithPlans) {
  const OccupancyGrid map = makeRoomMap(200, 150, 9);
  Gvd gvd;
  gvd.build(map);
  GvdPlannerOptions opt;
  opt.smooth = false;
  GvdPlanner planner(gvd, opt);
  const Point2 from = map.geometry().centerOf({100, 75});
  ASSERT_TRUE(planner.traversable({100, 75}));
  const std::vector<double> d = planner.distancesToNodes(from);
  ASSERT_EQ(d.size(), gvd.graph().nodeCount());
  std::size_t finite = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (!std::isfinite(d[i])) continue;
    ++finite;
    EXPECT_GE(d[i] + 1e-9, distance(from, gvd.graph().nodes()[i].position));
  }
  EXPECT_GT(finite, d.size() * 9 / 10);
  std::vector<Point2> pts;
  SeededRng rng(1);
  while (pts.size() < 6) {
    const Cell c{rng.uniform(0, 199), rng.uniform(0, 149)};
    if (planner.traversable(c)) pts.push_back(map.geometry().centerOf(c));
  }
  const auto m = planner.distanceMatrix(pts);
  const auto row = planner.distances(pts[0], pts);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    EXPECT_EQ(m[i][i], 0.0);
    for (std::size_t j = 0; j < pts.size(); ++j) {
      EXPECT_EQ(m[i][j], m[j][i]);
      EXPECT_TRUE(std::isfinite(m[i][j]));
      EXPECT_GE(m[i][j] + 1e-9, distance(pts[i], pts[j]));
    }
    if (i > 0) {
      EXPECT_LE(m[0][i], row[i] + 1e-9);
      const GvdPath p = planner.plan(pts[0], pts[i]);
      ASSERT_TRUE(p.success);
      EXPECT_NEAR(p.length_m, row[i], 0.5);  // unsmoothed path vs graph distance
    }
  }
}

// A room map, its diagram, and planners for a robot some doors are too narrow for (0.3 m).
struct WideRobotRooms {
  WideRobotRooms() { gvd.build(map); }
  GvdPlanner planner() const { return GvdPlanner(gvd, GvdPlannerOptions{.robot_radius_m = 0.3}); }
  const OccupancyGrid map = makeRoomMap(200, 150, 9);
  Gvd gvd;
};

// The searches that stop at the nodes they need (and the matrix's over the compact arcs) give
// the full graph search's distances to the bit; a robot radius some edges are too narrow for
// checks that both leave out the same edges.
TEST(GvdPlanner, SearchesStoppedAtTheirNodesGiveTheFullSearchsDistances) {
  const WideRobotRooms rooms;
  const OccupancyGrid& map = rooms.map;
  const GvdPlanner planner = rooms.planner();
  SeededRng rng(4);
  std::vector<Point2> pts;
  while (pts.size() < 8) {
    const Cell c{rng.uniform(0, 199), rng.uniform(0, 149)};
    if (planner.traversable(c)) pts.push_back(map.geometry().centerOf(c));
  }
  const std::vector<double> all = planner.distancesToNodes(pts[0]);
  std::vector<int> nodes;
  for (int k = 0; k < 12; ++k) nodes.push_back(rng.uniform(0, int(all.size()) - 1));
  nodes.push_back(nodes.front());  // a node listed twice
  const std::vector<double> listed = planner.distancesToNodes(pts[0], nodes);
  ASSERT_EQ(listed.size(), nodes.size());
  std::size_t finite = 0;
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    EXPECT_EQ(listed[k], all[std::size_t(nodes[k])]);
    finite += std::isfinite(listed[k]) ? 1 : 0;
  }
  EXPECT_GT(finite, nodes.size() / 2);
  const auto m = planner.distanceMatrix(pts);
  std::vector<std::vector<double>> rows;
  for (const Point2& p : pts) rows.push_back(planner.distances(p, pts));
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (std::size_t j = 0; j < pts.size(); ++j)
      if (i != j) {
        EXPECT_EQ(m[i][j], std::min(rows[i][j], rows[j][i])) << i << "," << j;
      }
}

// Out to its radius the bounded search gives each listed node the full search's distance to the
// bit; every other node gets kBeyond, the farther ones and those the graph does not reach (for
// the wide robot some doors are too narrow: parts of the rooms are cut off). Every node listed,
// or a few (the search may then end once it has settled them).
TEST(GvdPlanner, ASearchWithinARadiusGivesTheFullDistancesInsideIt) {
  const WideRobotRooms rooms;
  const OccupancyGrid& map = rooms.map;
  const Gvd& gvd = rooms.gvd;
  const GvdPlanner planner = rooms.planner();
  SeededRng rng(8);
  const int last = int(gvd.graph().nodeCount()) - 1;
  std::size_t inside = 0, farther = 0, unreachable = 0;
  for (int trial = 0; trial < 16; ++trial) {
    Cell from{rng.uniform(0, 199), rng.uniform(0, 149)};
    while (!planner.traversable(from)) from = {rng.uniform(0, 199), rng.uniform(0, 149)};
    const Point2 p = map.geometry().centerOf(from);
    const std::vector<double> full = planner.distancesToNodes(p);
    std::vector<int> nodes;
    if (trial % 2)
      for (int i = 0; i <= last; ++i) nodes.push_back(i);
    else
      for (int k = 0; k < 12; ++k) nodes.push_back(rng.uniform(0, last));
    const double radius_m = 1.0 + 6.0 * rng.uniform01();
    const std::vector<double> within = planner.distancesToNodesWithin(p, nodes, radius_m);
    ASSERT_EQ(within.size(), nodes.size());
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      const double d = full[std::size_t(nodes[k])];
      if (d <= radius_m) {
        ASSERT_EQ(within[k], d) << "node " << nodes[k];
        ++inside;
      } else {
        ASSERT_EQ(within[k], GvdPlanner::kBeyond) << "node " << nodes[k];
        ++(std::isfinite(d) ? farther : unreachable);
      }
    }
  }
  EXPECT_GT(inside, 100u);
  EXPECT_GT(farther, 100u);
  EXPECT_GT(unreachable, 0u);
}

// The rows split between threads, more threads than rows among them, make the same matrix to
// the bit; a point outside the map keeps its row and column unreachable.
TEST(GvdPlanner, TheMatrixIsTheSameOnAnyNumberOfThreads) {
  const OccupancyGrid map = makeRoomMap(200, 150, 9);
  Gvd gvd;
  gvd.build(map);
  const GvdPlanner planner(gvd);
  SeededRng rng(6);
  std::vector<Point2> pts;
  while (pts.size() < 7) {
    const Cell c{rng.uniform(0, 199), rng.uniform(0, 149)};
    if (planner.traversable(c)) pts.push_back(map.geometry().centerOf(c));
  }
  pts.push_back({-5.0, -5.0});
  const auto one = planner.distanceMatrix(pts, 1);
  std::size_t finite = 0;
  for (const auto& row : one)
    finite += std::size_t(
        std::count_if(row.begin(), row.end(), [](double d) { return std::isfinite(d); }));
  EXPECT_EQ(finite, 7u * 7u);
  for (int threads : {2, 3, 16}) EXPECT_EQ(planner.distanceMatrix(pts, threads), one) << threads;
}

TEST(GvdPlanner, NarrowPassagesDoNotMakeReachableGoalsUnreachable) {
  // Two rooms joined by a passage 2 cells wide: it carries no diagram.
  OccupancyGrid map = test::room(101, 41);
  test::rect(map, 50, 0, 52, 41, kOccupied);
  test::rect(map, 50, 20, 52, 22, kFree);
  Gvd gvd;
  gvd.build(map);
  EXPECT_GE(gvd.graph().componentCount(), 2);
  GvdPlannerOptions opt;
  opt.robot_radius_m = 0.0;  // a point robot fits through
  GvdPlanner planner(gvd, opt);
  const Point2 a = map.geometry().centerOf({20, 20}), b = map.geometry().centerOf({80, 20});
  const GvdPath p = planner.plan(a, b);
  expectSafe(gvd, p, 0.0);
  EXPECT_TRUE(p.via_free_space);
  // A robot of radius 0.18 m (2 cells) does not fit: correctly no path.
  opt.robot_radius_m = 0.18;
  const GvdPath q = GvdPlanner(gvd, opt).plan(a, b);
  EXPECT_FALSE(q.success);
  EXPECT_FALSE(q.failure.empty());
}

TEST(GvdPlanner, BadInputGivesNoPathNotACrash) {
  OccupancyGrid map = test::room(60, 40);
  test::rect(map, 30, 0, 31, 40, kOccupied);  // sealed halves
  Gvd gvd;
  gvd.build(map);
  GvdPlanner planner(gvd);
  const GridGeometry& g = map.geometry();
  EXPECT_FALSE(planner.plan({-1.0, 1.0}, g.centerOf({10, 10})).success);           // outside
  EXPECT_FALSE(planner.plan(g.centerOf({10, 10}), {100.0, 1.0}).success);          // outside
  EXPECT_FALSE(planner.plan(g.centerOf({0, 0}), g.centerOf({10, 10})).success);    // in obstacle
  EXPECT_FALSE(planner.plan(g.centerOf({10, 10}), g.centerOf({30, 10})).success);  // in obstacle
  const GvdPath u = planner.plan(g.centerOf({10, 20}), g.centerOf({45, 20}));      // unreachable
  EXPECT_FALSE(u.success);
  EXPECT_NE(u.failure.find("no path"), std::string::npos);
  EXPECT_FALSE(planner.plan({std::nan(""), 0.0}, g.centerOf({10, 10})).success);
  const GvdPath same = planner.plan(g.centerOf({10, 20}), g.centerOf({10, 20}));
  EXPECT_TRUE(same.success);
  EXPECT_NEAR(same.length_m, 0.0, 1e-9);
  for (double d : planner.distances(g.centerOf({10, 20}), {g.centerOf({45, 20})}))
    EXPECT_TRUE(std::isinf(d));

  Gvd empty;
  empty.build(OccupancyGrid{});
  GvdPlanner ep(empty);
  EXPECT_FALSE(ep.plan({0, 0}, {1, 1}).success);
  EXPECT_TRUE(ep.distancesToNodes({0, 0}).empty());
  Gvd unknown;
  unknown.build(OccupancyGrid(GridGeometry(20, 20, 0.1), kUnknown));
  EXPECT_FALSE(GvdPlanner(unknown).plan({0.5, 0.5}, {1.5, 1.5}).success);
  Gvd thin;
  thin.build(OccupancyGrid(GridGeometry(1, 30, 0.1), kFree));
  GvdPlannerOptions zero;
  zero.robot_radius_m = 0.0;
  const GvdPath t = GvdPlanner(thin, zero).plan({0.05, 0.05}, {0.05, 2.95});
  EXPECT_TRUE(t.success);
}

}  // namespace
}  // namespace gvdx
