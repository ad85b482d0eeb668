// View poses: where the robot stands to look at a frontier it cannot reach (view_pose.h).

#include "gvdx/frontier/view_pose.h"

#include <gtest/gtest.h>

#include "../sim/test_maps.h"
#include "gvdx/frontier/wavefront.h"

namespace gvdx {
namespace {

const Footprint kFootprint{0.18, 0.25};

using testing::frontierCells;

StandingMap standingFor(const OccupancyGrid& map, Point2 robot_m) {
  StandingMap s;
  s.compute(map, kFootprint, robot_m);
  return s;
}

// How many targets the single cell c sees (every other cell rejected).
int visibleFrom(const OccupancyGrid& map, const StandingMap& s, Cell c,
                const ViewPoseOptions& o = {}) {
  const auto only_c = bestViewPose(map, s, frontierCells(map), o, [&](Cell x) { return x != c; });
  return only_c ? only_c->visible : 0;
}

TEST(ViewPose, LineOfSightCrossesUnknownCellsButNotOccupiedOnes) {
  OccupancyGrid map(GridGeometry(10, 3, 0.1), kUnknown);
  EXPECT_TRUE(lineOfSight(map, {0, 1}, {9, 1}));
  map.at({5, 1}) = kFree;
  EXPECT_TRUE(lineOfSight(map, {0, 1}, {9, 1}));
  map.at({5, 1}) = kOccupied;
  EXPECT_FALSE(lineOfSight(map, {0, 1}, {9, 1}));
  EXPECT_TRUE(lineOfSight(map, {0, 0}, {9, 0}));
  // The end cells themselves do not block.
  EXPECT_TRUE(lineOfSight(map, {5, 1}, {9, 1}));
  EXPECT_TRUE(lineOfSight(map, {0, 1}, {5, 1}));
}

TEST(ViewPose, TheBestPoseSeesMoreOfTheUnknownThanTheLookThatMappedTheStrip) {
  const OccupancyGrid map = testing::roomAboveASlot();
  const StandingMap s = standingFor(map, {1.0, 5.0});
  const auto pose = bestViewPose(map, s, frontierCells(map), {});
  ASSERT_TRUE(pose);
  EXPECT_TRUE(s.standing(pose->cell));
  EXPECT_GE(pose->visible, ViewPoseOptions{}.min_visible);
  // From 1.5 m above the slot the robot sees down the strip it mapped from there, and of the
  // unknown beside it only the little the slot's edges let through.
  const Cell mapped_from{30, 46};
  ASSERT_TRUE(s.standing(mapped_from));
  EXPECT_GT(pose->visible, visibleFrom(map, s, mapped_from));
  // It faces the targets it sees: below the wall.
  EXPECT_LT(pose->look_at_m.y, 3.0);
  // With the column above the slot ruled out, a pose to one side looks through the slot at a
  // slant.
  const auto aside =
      bestViewPose(map, s, frontierCells(map), {}, [](Cell c) { return c.x >= 28 && c.x <= 31; });
  ASSERT_TRUE(aside);
  EXPECT_GE(aside->visible, ViewPoseOptions{}.min_visible);
  EXPECT_LT(aside->look_at_m.y, 3.0);
  // Deterministic.
  const auto again = bestViewPose(map, s, frontierCells(map), {});
  ASSERT_TRUE(again);
  EXPECT_EQ(again->cell, pose->cell);
}

TEST(ViewPose, NoPoseWhenTheWallHidesEveryTarget) {
  const OccupancyGrid closed = testing::roomAboveASlot(false);
  const StandingMap s = standingFor(closed, {1.0, 5.0});
  ASSERT_FALSE(frontierCells(closed).empty());
  EXPECT_FALSE(bestViewPose(closed, s, frontierCells(closed), {}));
}

TEST(ViewPose, RejectedCellsAreNeverChosen) {
  const OccupancyGrid map = testing::roomAboveASlot();
  const StandingMap s = standingFor(map, {1.0, 5.0});
  const auto best = bestViewPose(map, s, frontierCells(map), {});
  ASSERT_TRUE(best);
  const auto next =
      bestViewPose(map, s, frontierCells(map), {}, [&](Cell c) { return c == best->cell; });
  ASSERT_TRUE(next);
  EXPECT_NE(next->cell, best->cell);
  EXPECT_LE(next->visible, best->visible);
}

TEST(ViewPose, SplitIntoTilesCountsTilesFromTheCellsLowestCorner) {
  const std::vector<Cell> cells{{-5, 0}, {34, 0}, {35, 0}, {-5, 41}, {0, -2}, {1, 1}};
  // Tiles of 40 from (-5, -2): x in [-5, 35) and [35, 75), y in [-2, 38) and [38, 78).
  const auto tiles = splitIntoTiles(cells, 40);
  ASSERT_EQ(tiles.size(), 3u);
  EXPECT_EQ(tiles[0], (std::vector<Cell>{{-5, 0}, {34, 0}, {0, -2}, {1, 1}}));
  EXPECT_EQ(tiles[1], (std::vector<Cell>{{35, 0}}));
  EXPECT_EQ(tiles[2], (std::vector<Cell>{{-5, 41}}));
  // Cells spanning less than a tile stay together wherever they lie.
  EXPECT_EQ(splitIntoTiles({{39, 39}, {41, 41}}, 40).size(), 1u);
  EXPECT_TRUE(splitIntoTiles({}, 40).empty());
}

TEST(ViewPose, TargetsBeyondTheRangeAreNotCredited) {
  const OccupancyGrid map = testing::roomAboveASlot();
  const StandingMap s = standingFor(map, {1.0, 5.0});
  ViewPoseOptions near;
  near.range_m = 0.5;  // the nearest standing cell is 0.6 m above the slot's far end
  EXPECT_FALSE(bestViewPose(map, s, frontierCells(map), near));
}

TEST(ViewPose, OnlyLatticeCellsAreCandidates) {
  const OccupancyGrid map = testing::roomAboveASlot();
  const StandingMap s = standingFor(map, {1.0, 5.0});
  for (int stride : {1, 2, 3}) {
    ViewPoseOptions o;
    o.stride_cells = stride;
    const auto pose = bestViewPose(map, s, frontierCells(map), o);
    ASSERT_TRUE(pose) << stride;
    EXPECT_EQ(pose->cell.x % stride, 0) << stride;
    EXPECT_EQ(pose->cell.y % stride, 0) << stride;
  }
}

TEST(WavefrontFrontiers, AFrontierWithNowhereToStandNearItIsReportedUnstandable) {
  // A passage 0.3 m wide (the robot is 0.36 m) and 0.8 m long leads to a patch of free space
  // with unknown around it: no standing cell lies within the goal search radius (1 m) of the
  // patch's frontier.
  OccupancyGrid map(GridGeometry(40, 60, 0.1), kUnknown);
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < 40; ++x) {
      if (y >= 28) map.at({x, y}) = (x == 0 || x == 39 || y == 59) ? kOccupied : kFree;
      if (y >= 20 && y < 28) map.at({x, y}) = (x >= 19 && x <= 21) ? kFree : kOccupied;
      if (y >= 12 && y < 20 && x >= 14 && x < 26) map.at({x, y}) = kFree;
    }
  WavefrontFrontierDetector detector(kFootprint, FrontierOptions{0.3, 1.0});
  const auto reachable = detector.detect(map, {1.0, 5.0});
  EXPECT_TRUE(reachable.empty());
  ASSERT_EQ(detector.unstandable().size(), 1u);
  for (Cell c : detector.unstandable().front()) {
    EXPECT_TRUE(WavefrontFrontierDetector::isFrontierCell(map, c));
    EXPECT_LT(c.y, 20);
  }
  // Its view pose stands above the passage and looks down it. Few rays pass a tube 3 cells wide
  // and 8 long (the best pose sees 17 targets): the default's 24 would find none.
  ViewPoseOptions o;
  EXPECT_FALSE(bestViewPose(map, detector.standing(), detector.unstandable().front(), o));
  o.min_visible = 8;
  const auto pose = bestViewPose(map, detector.standing(), detector.unstandable().front(), o);
  ASSERT_TRUE(pose);
  EXPECT_GE(pose->cell.y, 28);
  EXPECT_LT(pose->look_at_m.y, 2.0);
}

}  // namespace
}  // namespace gvdx
