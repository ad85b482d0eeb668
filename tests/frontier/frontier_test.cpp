#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "../sim/test_maps.h"
#include "gvdx/frontier/enclosed_unknown.h"
#include "gvdx/frontier/goal_blacklist.h"
#include "gvdx/frontier/wavefront.h"
#include "gvdx/grid/cell_loops.h"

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

// A known room (x < 1.5 m) and, through a 0.4 m door in its east wall, an unknown room of
// which only a 0.3 m wide strip straight through the door has been seen: no cell of the strip
// is the inflation radius from unknown space. Robot: the 0.105 m TurtleBot3 Burger, 0.205 m
// inflation; it fits the door (its disc touches nothing there) but cannot stand in it.
OccupancyGrid roomSeenThroughANarrowDoor() {
  OccupancyGrid map = testing::boxWorld(60, 40, {{15, 0, 17, 40}});
  for (int y = 18; y < 22; ++y) map.at({15, y}) = map.at({16, y}) = kFree;  // the door
  for (int y = 1; y < 39; ++y)
    for (int x = 17; x < 59; ++x)
      if (y < 19 || y > 21 || x > 45) map.at({x, y}) = kUnknown;  // all but the strip
  return map;
}
const Footprint kBurger{0.105, 0.205};

TEST(WavefrontFrontiers, AnotherGoalIsFoundWhenTheNearestIsRejected) {
  const OccupancyGrid map = roomSeenThroughANarrowDoor();
  WavefrontFrontierDetector detector(kBurger, FrontierOptions{});
  const auto plain = detector.detect(map, {0.75, 2.0});
  ASSERT_EQ(plain.size(), 1u);
  EXPECT_LT(plain[0].goal_m.x, 1.5);  // stands in the known room, looking through the door
  // That place has been tried: the robot must drive in, beside the unknown, to see more.
  const auto in_room = [](Point2 p) { return p.x < 1.5; };
  const auto retry = detector.detect(map, {0.75, 2.0}, in_room);
  ASSERT_EQ(retry.size(), 1u);
  const Point2 goal = retry[0].goal_m;
  EXPECT_GT(goal.x, 1.7);
  EXPECT_TRUE(map.isFree(retry[0].goal));
  const GridGeometry& g = map.geometry();
  for (std::size_t i = 0; i < map.data().size(); ++i) {
    if (map.isOccupied(g.cellAt(i))) {
      EXPECT_GE(distance(g.centerOf(g.cellAt(i)), goal), kBurger.inflation_m);
    }
  }
}

TEST(WavefrontFrontiers, KeepsTheNearestGoalWhenEveryCandidateIsRejected) {
  const OccupancyGrid map = roomSeenThroughANarrowDoor();
  WavefrontFrontierDetector detector(kBurger, FrontierOptions{});
  const auto plain = detector.detect(map, {0.75, 2.0});
  const auto all_rejected = detector.detect(map, {0.75, 2.0}, [](Point2) { return true; });
  ASSERT_EQ(plain.size(), 1u);
  ASSERT_EQ(all_rejected.size(), 1u);
  EXPECT_EQ(all_rejected[0].goal, plain[0].goal);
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

// The frontiers come in the order of the flood from the robot (first in, first out,
// kNeighbours8's order; the order decides ties downstream): each frontier's first cell, its
// seed, is the first of its cells that flood meets, and the seeds come in flood order. The
// robot stands on an occupied cell once (its flood still starts there).
// The standing map and the flood side by side on two threads (a map of 2^16 cells or more) give
// the frontiers, goals and step counts of one thread, robot on a free cell or an occupied one.
TEST(WavefrontFrontiers, TheSameOnOneThreadAndOnTwo) {
  OccupancyGrid map = testing::scatteredCells(300, 240, 5, 0.75, 0.1);
  const GridGeometry& g = map.geometry();
  ASSERT_GE(g.cellCount(), std::size_t(1) << 16);
  for (const std::int8_t robot_cell : {kFree, kOccupied}) {
    const Cell robot{150, 120};
    map.at(robot) = robot_cell;
    FrontierOptions options;
    options.min_size_m = 0.0;
    options.search_threads = 1;
    WavefrontFrontierDetector one(Footprint{0.05, 0.05}, options);
    options.search_threads = 2;
    WavefrontFrontierDetector two(Footprint{0.05, 0.05}, options);
    const std::vector<Frontier> a = one.detect(map, g.centerOf(robot));
    const std::vector<Frontier> b = two.detect(map, g.centerOf(robot));
    ASSERT_GT(a.size(), 5u);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].cells, b[i].cells) << i;
      EXPECT_EQ(a[i].goal, b[i].goal) << i;
      EXPECT_EQ(one.steps(a[i].goal), two.steps(b[i].goal)) << i;
    }
  }
}

TEST(WavefrontFrontiers, ComeInTheOrderOfTheFloodFromTheRobot) {
  OccupancyGrid map = testing::scatteredCells(61, 47, 5, 0.75, 0.1);
  const GridGeometry& g = map.geometry();
  FrontierOptions options;
  options.min_size_m = 0.0;
  for (const std::int8_t robot_cell : {kFree, kOccupied}) {
    const Cell robot{30, 23};
    map.at(robot) = robot_cell;
    std::vector<int> marks(g.cellCount(), 0);
    std::vector<int> order(g.cellCount(), -1);  // place in the flood's visits
    int visits = 0;
    floodCells(
        g, {robot}, marks, 1, [&](Cell, Cell c) { return c == robot || map.isFree(c); },
        [&](Cell c) {
          order[g.index(c)] = visits++;
          return true;
        });
    WavefrontFrontierDetector detector(Footprint{0.05, 0.05}, options);
    const std::vector<Frontier> found = detector.detect(map, g.centerOf(robot));
    ASSERT_GT(found.size(), 5u);
    int previous_seed = -1;
    for (const Frontier& f : found) {
      const int seed = order[g.index(f.cells.front())];
      EXPECT_GT(seed, previous_seed);
      for (Cell c : f.cells)
        EXPECT_GE(order[g.index(c)], seed);  // every cell of it is reached (-1: not)
      previous_seed = seed;
    }
  }
}

// The detector's step counts of every cell of g, in index order.
std::vector<float> allSteps(const WavefrontFrontierDetector& detector, const GridGeometry& g) {
  std::vector<float> out;
  for (std::size_t i = 0; i < g.cellCount(); ++i) out.push_back(detector.steps(g.cellAt(i)));
  return out;
}

// The detector's steps() against relaxation to a fixed point (every free cell one more than its
// least 8-neighbour), on a map of free, occupied and unknown cells with the robot on a free cell
// and on an occupied one (its steps still start there).
TEST(WavefrontFrontiers, StepsAreTheLeastStepCountsThroughFreeCells) {
  OccupancyGrid map = testing::scatteredCells(37, 23, 11, 0.6, 0.2);
  const GridGeometry& g = map.geometry();
  for (const Cell robot : {Cell{5, 7}, Cell{30, 15}}) {
    map.at(robot) = robot.x == 5 ? kFree : kOccupied;
    WavefrontFrontierDetector detector({0.05, 0.05}, FrontierOptions{});
    detector.detect(map, g.centerOf(robot));
    const std::vector<float> steps = allSteps(detector, g);
    EXPECT_EQ(detector.steps({-1, 0}), std::numeric_limits<float>::infinity());  // off the map
    std::vector<float> expected(g.cellCount(), std::numeric_limits<float>::infinity());
    expected[g.index(robot)] = 0.0f;
    for (bool changed = true; changed;) {
      changed = false;
      for (std::size_t i = 0; i < g.cellCount(); ++i) {
        const Cell c = g.cellAt(i);
        if (c == robot || !map.isFree(c)) continue;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const Cell n{c.x + dx, c.y + dy};
            if (!g.contains(n) || !(expected[g.index(n)] + 1.0f < expected[i])) continue;
            expected[i] = expected[g.index(n)] + 1.0f;
            changed = true;
          }
      }
    }
    std::size_t reached = 0;
    for (std::size_t i = 0; i < g.cellCount(); ++i) {
      EXPECT_EQ(steps[i], expected[i]) << g.cellAt(i).x << "," << g.cellAt(i).y;
      reached += std::isfinite(steps[i]) ? 1 : 0;
    }
    EXPECT_GT(reached, g.cellCount() / 4);
  }
}

// A detect() on the same map from the same cell reuses the scan (standing map, flood, steps):
// its frontiers, goals, unstandable cells and steps are those of a detector that never scanned
// before, for another minimum size and goal filter too; a changed map or robot cell scans anew.
TEST(WavefrontFrontiers, ARepeatedDetectGivesAFreshDetectorsResult) {
  OccupancyGrid map = testing::scatteredCells(61, 47, 9, 0.8, 0.08);
  const GridGeometry& g = map.geometry();
  const FrontierOptions options{0.3, 1.0};
  const Footprint footprint{0.05, 0.1};
  const auto same = [&](const std::vector<Frontier>& a, const std::vector<Frontier>& b) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].cells, b[i].cells);
      EXPECT_EQ(a[i].goal, b[i].goal);
    }
  };
  WavefrontFrontierDetector reused(footprint, options);
  const Point2 robot = g.centerOf({30, 23});
  map.at({30, 23}) = kFree;
  const auto rejected = [&](Point2 p) { return p.x < 3.0; };
  for (const double min_size_m : {0.3, 0.0, 0.6}) {
    for (const bool filtered : {false, true}) {
      const WavefrontFrontierDetector::GoalFilter filter =
          filtered ? WavefrontFrontierDetector::GoalFilter(rejected) : nullptr;
      WavefrontFrontierDetector fresh(footprint, options);
      const auto expected = fresh.detect(map, robot, filter, min_size_m);
      ASSERT_GT(expected.size(), 2u);
      same(reused.detect(map, robot, filter, min_size_m), expected);
      EXPECT_EQ(reused.unstandable(), fresh.unstandable());
      EXPECT_EQ(allSteps(reused, g), allSteps(fresh, g));
    }
    map.at({10, 10}) = map.at({10, 10}) == kFree ? kUnknown : kFree;  // the next scans anew
  }
  WavefrontFrontierDetector fresh(footprint, options);
  const Point2 moved = g.centerOf({31, 23});
  map.at({31, 23}) = kFree;
  same(reused.detect(map, moved), fresh.detect(map, moved));
  EXPECT_EQ(allSteps(reused, g), allSteps(fresh, g));
}

TEST(EnclosedUnknown, ARegionIsEnclosedWhenClosedWithinTheMapAndSmall) {
  OccupancyGrid map{GridGeometry(20, 20, 0.1), kFree};
  for (int y = 5; y <= 9; ++y)
    for (int x = 5; x <= 9; ++x)
      map.at({x, y}) = (x == 5 || x == 9 || y == 5 || y == 9) ? kOccupied : kUnknown;
  EXPECT_TRUE(enclosedUnknown(map, {{7, 7}}, 9));   // 3 x 3 unknown inside the outline
  EXPECT_FALSE(enclosedUnknown(map, {{7, 7}}, 8));  // larger than the bound
  map.at({9, 9}) = kUnknown;                        // a diagonal leak: 8-connected, it joins
  map.at({10, 10}) = kUnknown;
  EXPECT_FALSE(enclosedUnknown(map, {{7, 7}}, 9));
  map.at({9, 9}) = map.at({10, 10}) = kOccupied;
  map.at({0, 7}) = kUnknown;  // a region on the map's edge is open
  EXPECT_FALSE(enclosedUnknown(map, {{0, 7}}, 9));
  EXPECT_FALSE(enclosedUnknown(map, {{12, 12}}, 9));  // no unknown seed: nothing enclosed
}

// A known room with a box whose inside is unknown, seen through a 0.3 m gap in its top side
// (x 10-12), and a door on the right onto unknown space that reaches the map's edge.
OccupancyGrid roomWithAnOpenBox() {
  return testing::mapFromText({
      "#####################?????",
      "#...................#?????",
      "#...................#?????",
      "#...................#?????",
      "#........#...#......#?????",
      "#........#???#...........?",
      "#........#???#...........?",
      "#........#???#...........?",
      "#........#####......#?????",
      "#...................#?????",
      "#...................#?????",
      "#####################?????",
  });
}

TEST(WavefrontFrontiers, AFrontierOntoASmallClosedUnknownRegionIsNoneUnderTheRule) {
  const OccupancyGrid map = roomWithAnOpenBox();
  const Footprint fp{0.1, 0.15};  // a small robot: the box stands 0.3 m below the wall
  const Point2 robot{0.5, 0.5};
  // Without the rule both frontiers count: the box's gap and the door.
  EXPECT_EQ(WavefrontFrontierDetector(fp, {0.3, 1.0}).detect(map, robot).size(), 2u);
  // With it, the gap (0.09 m^2 behind it) is none; the door, onto open unknown, stays.
  const std::vector<Frontier> ruled =
      WavefrontFrontierDetector(fp, {0.3, 1.0, 0.5}).detect(map, robot);
  ASSERT_EQ(ruled.size(), 1u);
  EXPECT_GT(ruled[0].centroid_m.x, 2.0);
  // A bound below the region's area keeps it.
  EXPECT_EQ(WavefrontFrontierDetector(fp, {0.3, 1.0, 0.05}).detect(map, robot).size(), 2u);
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
