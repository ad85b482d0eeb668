// The pieces the baselines are built from: information gain, mean shift, the RRT's nearest
// vertex, the frontier costs.

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>

#include "../sim/test_maps.h"
#include "gvdx/explore/classic_frontier_explorer.h"
#include "gvdx/explore/rrt_explorer.h"
#include "gvdx/frontier/information_gain.h"

namespace gvdx {
namespace {

TEST(InformationGain, CountsUnknownCellsWhoseCentreLiesWithinTheRadius) {
  OccupancyGrid map(GridGeometry(21, 21, 0.1));  // all unknown
  const Point2 centre = map.geometry().centerOf({10, 10});
  // Radius one cell: the centre cell and its four 4-neighbours (diagonals lie at 1.41 cells).
  EXPECT_EQ(unknownCellsInDisc(map, centre, 0.1), 5);
  EXPECT_EQ(unknownCellsInDisc(map, centre, 0.0), 1);
  EXPECT_EQ(unknownCellsInDisc(map, centre, 0.15), 9);
  EXPECT_EQ(cellsInDisc(map.geometry(), centre, 0.5), unknownCellsInDisc(map, centre, 0.5));
  map.at({10, 11}) = kFree;
  map.at({9, 9}) = kOccupied;
  EXPECT_EQ(unknownCellsInDisc(map, centre, 0.15), 7);
  EXPECT_NEAR(unknownAreaInDisc(map, centre, 0.15), 0.07, 1e-12);
}

TEST(InformationGain, CellsOutsideTheGridCountAsNothing) {
  OccupancyGrid map(GridGeometry(10, 10, 0.1));
  const Point2 corner = map.geometry().centerOf({0, 0});
  EXPECT_EQ(unknownCellsInDisc(map, corner, 0.1), 3);
  EXPECT_EQ(cellsInDisc(map.geometry(), corner, 0.1), 5);
}

TEST(InformationGain, TheOverlapOfTwoDiscsIsCountedOnce) {
  OccupancyGrid map(GridGeometry(41, 41, 0.1));
  const auto& g = map.geometry();
  EXPECT_EQ(unknownCellsInBothDiscs(map, g.centerOf({20, 20}), g.centerOf({20, 20}), 0.5),
            unknownCellsInDisc(map, g.centerOf({20, 20}), 0.5));
  EXPECT_EQ(unknownCellsInBothDiscs(map, g.centerOf({10, 20}), g.centerOf({30, 20}), 0.5), 0);
  EXPECT_EQ(unknownCellsInBothDiscs(map, g.centerOf({15, 20}), g.centerOf({25, 20}), 0.5), 1);
}

TEST(MeanShift, MergesEachTightGroupIntoOneCentre) {
  std::vector<Point2> points;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  for (Point2 c : {Point2{1.0, 1.0}, Point2{3.0, 1.0}, Point2{2.0, 4.0}})
    for (int k = 0; k < 20; ++k) points.push_back({c.x + jitter(rng), c.y + jitter(rng)});
  const auto centres = meanShiftCentres(points, 0.3);
  ASSERT_EQ(centres.size(), 3u);
  for (Point2 c : {Point2{1.0, 1.0}, Point2{3.0, 1.0}, Point2{2.0, 4.0}}) {
    double best = 1e9;
    for (Point2 m : centres) best = std::min(best, distance(m, c));
    EXPECT_LT(best, 0.05);
  }
}

TEST(MeanShift, KeepsALonePointAndIsIdempotentOnItsOwnCentres) {
  EXPECT_EQ(meanShiftCentres({{2.0, 3.0}}, 0.3).size(), 1u);
  const std::vector<Point2> spaced = {{0.0, 0.0}, {1.0, 0.0}, {2.0, 0.0}};
  auto centres = meanShiftCentres(spaced, 0.3);
  std::sort(centres.begin(), centres.end(), [](Point2 a, Point2 b) { return a.x < b.x; });
  EXPECT_EQ(centres, spaced);
}

TEST(RrtTree, NearestVertexMatchesBruteForce) {
  const GridGeometry g(300, 200, 0.1, {-5.0, 2.0});
  RrtTree tree;
  std::vector<Point2> all{{0.0, 5.0}};
  tree.reset(g, all.front(), 0.5);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ux(-5.0, 25.0), uy(2.0, 22.0);
  for (int i = 0; i < 500; ++i) {
    const Point2 p{ux(rng), uy(rng)};
    tree.add(p);
    all.push_back(p);
  }
  EXPECT_EQ(tree.size(), all.size());
  for (int i = 0; i < 300; ++i) {
    const Point2 q{ux(rng), uy(rng)};
    double best = 1e9;
    for (Point2 p : all) best = std::min(best, distance(p, q));
    EXPECT_DOUBLE_EQ(distance(tree.nearest(q), q), best);
  }
}

Frontier frontierAt(double distance_m, double size_m) {
  Frontier f;
  f.min_distance_m = distance_m;
  f.size_m = size_m;
  return f;
}

// When an RRT explorer standing in a fully known room (nothing left to find) says finished.
double rrtFinishTime_s(const OccupancyGrid& room, const RrtOptions& options) {
  RrtExplorer rrt(Footprint{0.18, 0.28}, options, 1.0, 1);
  const Pose2 robot{1.0, 1.0, 0.0};
  const MapChange nothing{};
  DecisionReason reason = DecisionReason::kStart;
  for (double t = 0.0; t < 1000.0; t += 0.5) {
    rrt.observe(room, nothing, robot, t, nullptr);
    const Decision d = rrt.decide({room, robot, t, reason, {}, {}}, nullptr);
    if (d.kind == Decision::Kind::kFinished) return t;
    EXPECT_EQ(d.kind, Decision::Kind::kKeepGoal) << "t " << t;
    reason = DecisionReason::kRequested;
  }
  return std::numeric_limits<double>::infinity();
}

TEST(RrtExplorer, TheFinishGraceGrowsWithTheAreaTheDetectorsSample) {
  // 2.5 samples per m^2 at 100 per second: 2.5 s on a 10 x 10 m room, so the 10 s floor
  // holds; 90 s on 60 x 60 m.
  const RrtOptions defaults;
  EXPECT_EQ(rrtFinishTime_s(testing::boxWorld(100, 100), defaults), 10.0);
  EXPECT_EQ(rrtFinishTime_s(testing::boxWorld(600, 600), defaults), 90.0);
  RrtOptions seconds_only = defaults;
  seconds_only.finish_samples_per_m2 = 0.0;
  EXPECT_EQ(rrtFinishTime_s(testing::boxWorld(600, 600), seconds_only), 10.0);
}

TEST(FrontierCosts, ExploreLiteWeighsDistanceAgainstSizeInMetres) {
  const auto cost = mexploreFrontierCost(3.0, 1.0);
  OccupancyGrid map(GridGeometry(10, 10, 0.1));
  EXPECT_DOUBLE_EQ(cost(map, frontierAt(1.0, 1.0), {}), 2.0);
  // 3 m more size outweighs 1 m more distance
  EXPECT_DOUBLE_EQ(cost(map, frontierAt(2.0, 5.0), {}), 1.0);
}

TEST(FrontierCosts, ExploreLitesOriginalWeighingCountsTheDistanceAtTheResolutionAgain) {
  // explore_lite multiplies its distance, already in metres, by the resolution: at 0.1 m cells
  // a frontier 10 m away costs what one 1 m away costs in the corrected weighting, so a large
  // frontier far away beats a small one nearby that the corrected cost prefers.
  const auto original = mexploreFrontierCost(3.0, 1.0, true);
  const auto corrected = mexploreFrontierCost(3.0, 1.0);
  OccupancyGrid map(GridGeometry(10, 10, 0.1));
  const Frontier near_small = frontierAt(1.0, 0.5), far_large = frontierAt(10.0, 4.0);
  EXPECT_DOUBLE_EQ(original(map, far_large, {}), 3.0 - 4.0);
  EXPECT_DOUBLE_EQ(original(map, near_small, {}), 0.3 - 0.5);
  EXPECT_LT(original(map, far_large, {}), original(map, near_small, {}));
  EXPECT_LT(corrected(map, near_small, {}), corrected(map, far_large, {}));
}

TEST(FrontierCosts, GreedyPrefersTheGoalWithMoreUnknownAround) {
  auto map = testing::boxWorld(60, 30);
  for (int y = 1; y < 29; ++y)
    for (int x = 40; x < 59; ++x) map.at({x, y}) = kUnknown;  // the east part is unseen
  const auto cost = greedyFrontierCost(1.0);
  Frontier inside, edge;
  inside.goal_m = {1.5, 1.5};
  edge.goal_m = {3.9, 1.5};
  EXPECT_LT(cost(map, edge, {}), cost(map, inside, {}));
}

}  // namespace
}  // namespace gvdx
