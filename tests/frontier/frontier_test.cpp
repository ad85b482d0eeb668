#include <gtest/gtest.h>

#include "../sim/test_maps.h"
#include "gvdx/frontier/goal_blacklist.h"
#include "gvdx/frontier/wavefront.h"

namespace gvdx {
namespace {

// A known free room (left) whose door opens onto unknown space (right).
OccupancyGrid roomOpeningOntoUnknown() {
  return testing::mapFromText({
      "##########????????",
      "#........#????????",
      "#........#????????",
      "#........#????????",
      "#.........????????",
      "#.........????????",
      "#.........????????",
      "#.........????????",
      "#........#????????",
      "#........#????????",
      "##########????????",
  });
}

TEST(WavefrontFrontiers, FindsTheOpeningAndAGoalWithClearance) {
  OccupancyGrid map = roomOpeningOntoUnknown();
  // Unknown cells right of the door become the frontier's other side.
  WavefrontFrontierDetector detector({0.18, 0.25}, FrontierOptions{});
  const auto frontiers = detector.detect(map, {0.25, 0.55});
  ASSERT_EQ(frontiers.size(), 1u);
  const Frontier& f = frontiers.front();
  EXPECT_GE(f.cells.size(), 4u);
  for (Cell c : f.cells) EXPECT_TRUE(WavefrontFrontierDetector::isFrontierCell(map, c));
  // The goal is free, at least the inflation radius from every occupied cell.
  const GridGeometry& g = map.geometry();
  EXPECT_TRUE(map.isFree(f.goal));
  for (std::size_t i = 0; i < map.data().size(); ++i) {
    if (map.isOccupied(g.cellAt(i))) {
      EXPECT_GE(distance(g.centerOf(g.cellAt(i)), f.goal_m), 0.25);
    }
  }
}

TEST(WavefrontFrontiers, IgnoresFrontiersTheRobotCannotReach) {
  // The same room, but the opening is only two cells wide: narrower than the robot.
  OccupancyGrid map = testing::mapFromText({
      "##########????????",
      "#........#????????",
      "#........#????????",
      "#........#????????",
      "#........#????????",
      "#.................",
      "#.................",
      "#........#????????",
      "#........#????????",
      "#........#????????",
      "##########????????",
  });
  WavefrontFrontierDetector detector({0.18, 0.25}, FrontierOptions{});
  for (const Frontier& f : detector.detect(map, {0.45, 0.55}))
    EXPECT_LT(f.goal_m.x, 0.9) << "a goal beyond the narrow gap";
}

TEST(WavefrontFrontiers, NoFrontierInAFullyKnownRoom) {
  const OccupancyGrid map = testing::boxWorld(30, 30);
  WavefrontFrontierDetector detector({0.18, 0.25}, FrontierOptions{});
  EXPECT_TRUE(detector.detect(map, {1.5, 1.5}).empty());
}

TEST(WavefrontFrontiers, DropsFrontiersShorterThanTheMinimumSize) {
  OccupancyGrid map = testing::boxWorld(30, 30);
  map.at({15, 15}) = kUnknown;  // a one-cell hole: four frontier cells around it
  FrontierOptions small;
  small.min_size_m = 0.0;
  EXPECT_EQ(WavefrontFrontierDetector({0.18, 0.25}, small).detect(map, {0.5, 0.5}).size(), 1u);
  FrontierOptions big;
  big.min_size_m = 0.6;
  EXPECT_TRUE(WavefrontFrontierDetector({0.18, 0.25}, big).detect(map, {0.5, 0.5}).empty());
}

TEST(GoalBlacklist, AFailedGoalIsBlockedUntilTheMapAroundItChanges) {
  OccupancyGrid map = testing::boxWorld(40, 40);
  map.at({20, 20}) = kUnknown;
  GoalBlacklist blacklist(0.5, 3);
  blacklist.add(map, {2.0, 2.0});
  EXPECT_TRUE(blacklist.contains(map, {2.1, 2.0}));
  EXPECT_FALSE(blacklist.contains(map, {2.8, 2.0}));
  map.at({20, 20}) = kFree;  // a cell near the goal became known
  EXPECT_FALSE(blacklist.contains(map, {2.0, 2.0}));
}

TEST(GoalBlacklist, GivesUpForGoodAfterRepeatedFailures) {
  OccupancyGrid map = testing::boxWorld(40, 40);
  GoalBlacklist blacklist(0.5, 2);
  map.at({20, 20}) = kUnknown;
  blacklist.add(map, {2.0, 2.0});
  EXPECT_FALSE(blacklist.permanentlyContains({2.0, 2.0}));
  map.at({20, 20}) = kFree;
  EXPECT_FALSE(blacklist.contains(map, {2.0, 2.0}));
  blacklist.add(map, {2.0, 2.0});  // second strike: permanent
  map.at({21, 21}) = kUnknown;
  EXPECT_TRUE(blacklist.contains(map, {2.0, 2.0}));
  EXPECT_TRUE(blacklist.permanentlyContains({2.0, 2.0}));
}

// Two goals 0.45 m apart fail in turn: each must stay blocked. (The entry used to move to the
// newer goal, uncovering the older one once they were more than the radius from each other's
// frontiers: gvd alternated between two such goals 8895 times on turtlebot3_house_native.)
TEST(GoalBlacklist, EveryGoalAddedStaysBlockedWhenNeighboursFailToo) {
  const OccupancyGrid map = testing::boxWorld(40, 40);
  GoalBlacklist blacklist(0.5, 3);
  const Point2 a{2.0, 2.0}, b{2.45, 2.0}, c{2.9, 2.0};
  blacklist.add(map, a);
  blacklist.add(map, b);  // within the radius of a: a second strike there
  blacklist.add(map, c);  // beyond a's radius: an entry of its own
  for (const Point2 p : {a, b, c}) EXPECT_TRUE(blacklist.contains(map, p)) << p.x;
}

}  // namespace
}  // namespace gvdx
