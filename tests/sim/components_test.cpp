// The simulator's parts: laser, mapper, robot, world, planner and navigator.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "gvdx/grid/distance_transform.h"
#include "gvdx/grid/footprint.h"
#include "gvdx/sim/laser.h"
#include "gvdx/sim/mapper.h"
#include "gvdx/sim/navigation.h"
#include "gvdx/sim/robot.h"
#include "gvdx/sim/world.h"
#include "test_maps.h"

namespace gvdx {
namespace {

// Reference range: march in tiny steps until a blocked cell.
double marchedRange(const World& w, Point2 o, double a, double max_m) {
  const double step = 1e-4;
  for (double t = 0.0; t < max_m; t += step) {
    const Point2 p{o.x + t * std::cos(a), o.y + t * std::sin(a)};
    if (w.blocked(w.geometry().cellOf(p))) return t;
  }
  return std::numeric_limits<double>::infinity();
}

OccupancyGrid randomClutter(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  OccupancyGrid map = testing::boxWorld(80, 60);
  for (int k = 0; k < 60; ++k) {
    const int x = 2 + int(rng() % 76), y = 2 + int(rng() % 56);
    map.at({x, y}) = kOccupied;
  }
  return map;
}

// The beams are cast four, two or one at a time: beam counts of every remainder by four.
TEST(Laser, RangesMatchAFineRayMarchOnClutteredMaps) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const OccupancyGrid map = randomClutter(seed);
    const World world(map);
    LaserOptions opt;
    opt.beams = 180 + int(seed);
    opt.range_max_m = 6.0;
    const Laser laser(opt);
    std::mt19937_64 rng(seed);
    const Pose2 pose{1.05 + 0.37 * double(seed), 2.93, 0.3 * double(seed)};
    ASSERT_FALSE(world.blocked(world.geometry().cellOf(pose.position())));
    LaserScan scan;
    laser.scan(world, pose, rng, scan);
    for (int i = 0; i < opt.beams; ++i) {
      const double a = pose.yaw + scan.angle_min + i * scan.angle_increment;
      const double expect = marchedRange(world, pose.position(), a, opt.range_max_m);
      if (std::isinf(expect)) {
        EXPECT_TRUE(std::isinf(scan.ranges[std::size_t(i)])) << "beam " << i;
      } else {
        EXPECT_NEAR(scan.ranges[std::size_t(i)], expect, 2e-4) << "seed " << seed << " beam " << i;
      }
    }
  }
}

TEST(Laser, BeamsSpanTheFieldOfView) {
  LaserOptions opt;
  EXPECT_NEAR(opt.angleMin(), -135.0 * M_PI / 180.0, 1e-12);
  EXPECT_NEAR(opt.angleMin() + (opt.beams - 1) * opt.angleIncrement(), 135.0 * M_PI / 180.0, 1e-12);
}

TEST(Laser, NoiseIsSeededAndOffByDefault) {
  const World world(testing::twoRooms());
  LaserOptions opt;
  opt.noise_stddev_m = 0.02;
  const Laser noisy(opt), clean{LaserOptions{}};
  std::mt19937_64 a(5), b(5), c(6);
  LaserScan sa, sb, sc, s0;
  const Pose2 pose{2.0, 5.0, 0.0};
  noisy.scan(world, pose, a, sa);
  noisy.scan(world, pose, b, sb);
  noisy.scan(world, pose, c, sc);
  clean.scan(world, pose, a, s0);
  EXPECT_EQ(sa.ranges, sb.ranges);
  EXPECT_NE(sa.ranges, sc.ranges);
  EXPECT_NE(sa.ranges, s0.ranges);
}

TEST(Mapper, MarksWallsOccupiedAndSpaceFreeAfterTwoScans) {
  const OccupancyGrid truth = testing::boxWorld(60, 40);
  const World world(truth);
  const Laser laser(LaserOptions{});
  LogOddsMapper mapper(truth.geometry(), MapperOptions{});
  std::mt19937_64 rng(1);
  LaserScan scan;
  const Pose2 pose{3.0, 2.0, 0.0};
  laser.scan(world, pose, rng, scan);
  const MapUpdate& first = mapper.integrate(pose, scan);
  EXPECT_FALSE(first.newly_occupied.empty());      // one hit suffices
  EXPECT_EQ(mapper.map().at({40, 20}), kUnknown);  // one miss does not
  mapper.integrate(pose, scan);
  EXPECT_EQ(mapper.map().at({40, 20}), kFree);
  EXPECT_EQ(mapper.map().at({59, 20}), kOccupied);  // the wall ahead
  // No free ground-truth cell was ever marked occupied, and walls never free.
  for (std::size_t i = 0; i < truth.data().size(); ++i) {
    if (truth[i] == kFree) {
      EXPECT_NE(mapper.map()[i], kOccupied) << i;
    } else {
      EXPECT_NE(mapper.map()[i], kFree) << i;
    }
  }
}

// One beam along +x from (1.05, 2.05) that ends in cell (20, 20) when range_m is 1.0 and
// passes through it when 2.0: a cell that a noisy range sometimes hits and sometimes misses.
LaserScan oneBeam(double range_m) {
  LaserScan scan;
  scan.range_max = 10.0;
  scan.ranges = {float(range_m)};
  return scan;
}

// Log-odds in 0.01 units: a hit gives 85 (occupied at >= 62), then misses of -40 give 45, 5,
// -35 (all inside the band) and -75 (free at <= -62).
std::vector<std::int8_t> publishedAfterHitThenMisses(bool hysteresis) {
  const GridGeometry geometry(60, 40, 0.1);
  MapperOptions options;
  options.hysteresis = hysteresis;
  LogOddsMapper mapper(geometry, options);
  const Pose2 pose{1.05, 2.05, 0.0};
  std::vector<std::int8_t> published;
  mapper.integrate(pose, oneBeam(1.0));
  published.push_back(mapper.map().at({20, 20}));
  for (int k = 0; k < 4; ++k) {
    mapper.integrate(pose, oneBeam(2.0));
    published.push_back(mapper.map().at({20, 20}));
  }
  return published;
}

TEST(Mapper, ACellBetweenTheThresholdsKeepsItsLastClass) {
  EXPECT_EQ(publishedAfterHitThenMisses(true),
            (std::vector<std::int8_t>{kOccupied, kOccupied, kOccupied, kOccupied, kFree}));
}

TEST(Mapper, WithoutHysteresisACellBetweenTheThresholdsIsUnknown) {
  EXPECT_EQ(publishedAfterHitThenMisses(false),
            (std::vector<std::int8_t>{kOccupied, kUnknown, kUnknown, kUnknown, kFree}));
}

TEST(Mapper, EntropyStartsAtOneBitPerCellAndFalls) {
  const OccupancyGrid truth = testing::boxWorld(30, 30);
  LogOddsMapper mapper(truth.geometry(), MapperOptions{});
  EXPECT_NEAR(mapper.entropyBits(), 900.0, 1e-6);
  const World world(truth);
  std::mt19937_64 rng(1);
  LaserScan scan;
  Laser(LaserOptions{}).scan(world, {1.5, 1.5, 0.7}, rng, scan);
  const MapUpdate& u = mapper.integrate({1.5, 1.5, 0.7}, scan);
  EXPECT_LT(mapper.entropyBits(), 900.0);
  EXPECT_EQ(u.changed.size(), u.previous.size());
  for (std::size_t i : u.changed) EXPECT_TRUE(u.box.contains(truth.geometry().cellAt(i)));
}

// The mapper replays the laser's recorded walks (ScanTrace) and skips the cells a beam shares
// with the previous one; it must produce exactly what walking every beam itself produces. Random
// clutter, random poses (some on cell corners at yaw 0, where the walk's ties decide), range
// noise (noisy beams reach past the recorded walk) and a map with free edges, so that beams leave
// it and the walks are clipped; beam counts of every remainder by four (the laser casts beams
// four, two or one at a time).
TEST(Mapper, ReplayingTheLaserWalksGivesTheSameMapAsWalking) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    std::mt19937_64 rng(seed);
    const bool free_edges = seed % 2 == 0;
    OccupancyGrid truth =
        free_edges ? OccupancyGrid(GridGeometry(80, 60, 0.1), kFree) : randomClutter(seed);
    for (int k = 0; k < 60 && free_edges; ++k)
      truth.at({int(rng() % 80), int(rng() % 60)}) = kOccupied;
    const World world(truth);
    LaserOptions opt;
    opt.range_max_m = 4.0 + double(seed);
    opt.beams = 181 + 201 * int(seed);
    opt.noise_stddev_m = seed <= 3 ? 0.0 : 0.03;
    const Laser laser(opt);
    LogOddsMapper replaying(truth.geometry(), MapperOptions{});
    LogOddsMapper walking(truth.geometry(), MapperOptions{});
    std::uniform_real_distribution<double> ux(0.0, 8.0), uy(0.0, 6.0), ua(-M_PI, M_PI);
    int scans = 0;
    for (int k = 0; scans < 40; ++k) {
      Pose2 pose{ux(rng), uy(rng), ua(rng)};
      if (k % 4 == 0) pose = {std::round(pose.x), std::round(pose.y), 0.0};  // a cell corner
      if (world.blocked(world.geometry().cellOf(pose.position()))) continue;
      ++scans;
      LaserScan scan;
      ScanTrace trace;
      laser.scan(world, pose, rng, scan, &trace);
      const MapUpdate& a = replaying.integrate(pose, scan, &trace);
      const MapUpdate& b = walking.integrate(pose, scan);
      ASSERT_EQ(a.changed, b.changed) << "seed " << seed << " scan " << scans;
      ASSERT_EQ(a.previous, b.previous);
      ASSERT_EQ(a.newly_occupied, b.newly_occupied);
      ASSERT_EQ(a.box, b.box);
      ASSERT_EQ(replaying.map().data(), walking.map().data());
      ASSERT_EQ(replaying.entropyBits(), walking.entropyBits());
    }
  }
}

// Two beams mirrored about the y axis take the same steps (along_x), but their x steps go in
// opposite directions: they share only the cells before the first x step.
TEST(Mapper, MirroredBeamsShareOnlyTheCellsBeforeTheirFirstStepAcross) {
  const OccupancyGrid truth = testing::boxWorld(40, 120);
  const World world(truth);
  LaserOptions opt;
  opt.beams = 2;
  opt.fov_deg = 2.0 * 0.01 * 180.0 / M_PI;  // beams at +-0.01 rad about the heading
  const Laser laser(opt);
  const Pose2 pose{2.05, 0.55, M_PI / 2.0};  // a cell centre, heading along +y
  std::mt19937_64 rng(1);
  LaserScan scan;
  ScanTrace trace;
  laser.scan(world, pose, rng, scan, &trace);
  const std::uint8_t* steps = trace.along_x.data();
  ASSERT_EQ(trace.begin[1] - trace.begin[0], trace.begin[2] - trace.begin[1]);
  ASSERT_TRUE(std::equal(steps + trace.begin[0], steps + trace.begin[1], steps + trace.begin[1]));
  LogOddsMapper replaying(truth.geometry(), MapperOptions{}), walking(truth.geometry(), {});
  for (int k = 0; k < 2; ++k) {
    replaying.integrate(pose, scan, &trace);
    walking.integrate(pose, scan);
  }
  EXPECT_EQ(walking.map().at({19, 80}), kFree);  // left of the start column, far up
  EXPECT_EQ(walking.map().at({21, 80}), kFree);
  EXPECT_EQ(replaying.map().data(), walking.map().data());
}

// A trace is only used for the scan and pose it was recorded for: another one is ignored.
TEST(Mapper, ATraceOfAnotherPoseIsIgnored) {
  const OccupancyGrid truth = randomClutter(7);
  const World world(truth);
  const Laser laser(LaserOptions{});
  std::mt19937_64 rng(1);
  LaserScan scan, other_scan;
  ScanTrace trace, other;
  const Pose2 pose{2.05, 3.1, 0.4};
  laser.scan(world, pose, rng, scan, &trace);
  laser.scan(world, {5.2, 2.3, -1.0}, rng, other_scan, &other);
  LogOddsMapper with_other(truth.geometry(), MapperOptions{}), plain(truth.geometry(), {});
  with_other.integrate(pose, scan, &other);
  plain.integrate(pose, scan);
  EXPECT_EQ(with_other.map().data(), plain.map().data());
}

TEST(Robot, UnicycleRespectsLimitsAndIntegratesArcs) {
  RobotOptions limits;
  Pose2 p = integrateUnicycle({0, 0, 0}, {1.0, 0.0}, 1.0, limits);  // clamped to 0.3 m/s
  EXPECT_NEAR(p.x, 0.3, 1e-12);
  p = integrateUnicycle({0, 0, 0}, {0.0, 5.0}, 0.5, limits);  // clamped to 2 rad/s
  EXPECT_NEAR(p.yaw, 1.0, 1e-12);
  EXPECT_NEAR(p.x, 0.0, 1e-12);
  // A quarter circle of radius v/w = 0.15 m.
  p = integrateUnicycle({0, 0, 0}, {0.3, 2.0}, M_PI / 4.0, limits);
  EXPECT_NEAR(p.x, 0.15, 1e-9);
  EXPECT_NEAR(p.y, 0.15, 1e-9);
  EXPECT_NEAR(p.yaw, M_PI / 2.0, 1e-9);
}

TEST(World, DiscCollisionIsExactAtTheWall) {
  const World world(testing::boxWorld(20, 20));  // wall cells span [0, 0.1] m
  EXPECT_TRUE(world.discCollides({0.27, 1.0}, 0.18));
  EXPECT_FALSE(world.discCollides({0.29, 1.0}, 0.18));
  EXPECT_TRUE(world.discCollides({-1.0, 1.0}, 0.18));  // outside the map blocks
  EXPECT_EQ(largestClearancePose(testing::boxWorld(21, 21)).position(), (Point2{1.05, 1.05}));
}

TEST(GridPlanner, FindsAPathThroughTheDoorWithClearance) {
  const OccupancyGrid map = testing::twoRooms();
  GridPlanner planner(NavOptions{}, RobotOptions{});
  planner.setMap(map, CellBox::of(map.geometry()));
  auto path = planner.plan({2.0, 5.0}, {8.0, 5.0}, 0.3);
  ASSERT_TRUE(path.has_value());
  const World world(map);
  for (Point2 p : *path) EXPECT_FALSE(world.discCollides(p, 0.27)) << p.x << "," << p.y;
  EXPECT_LE(distance(path->back(), {8.0, 5.0}), 0.3);
}

TEST(GridPlanner, ReportsNoPathWhenTheDoorIsClosedOrTheGoalIsOutside) {
  const OccupancyGrid closed = testing::boxWorld(100, 100, {{49, 0, 51, 100}});
  GridPlanner planner(NavOptions{}, RobotOptions{});
  planner.setMap(closed, CellBox::of(closed.geometry()));
  EXPECT_FALSE(planner.plan({2.0, 5.0}, {8.0, 5.0}, 0.3).has_value());
  EXPECT_FALSE(planner.plan({2.0, 5.0}, {80.0, 5.0}, 0.3).has_value());
}

TEST(GridPlanner, RepeatsAFailedSearchOnlyOnceTheMapChanged) {
  OccupancyGrid map = testing::boxWorld(100, 100, {{49, 0, 51, 100}});
  GridPlanner planner(NavOptions{}, RobotOptions{});
  planner.setMap(map, CellBox::of(map.geometry()));
  EXPECT_FALSE(planner.plan({2.0, 5.0}, {8.0, 5.0}, 0.3).has_value());
  EXPECT_EQ(planner.searches(), 1);
  // The same request on an unchanged clearance (a free cell becoming unknown leaves it as it
  // was), from elsewhere in the same start cell: the answer without a search.
  map.at({10, 90}) = kUnknown;
  planner.setMap(map, CellBox{10, 90, 11, 91});
  EXPECT_FALSE(planner.plan({2.01, 5.02}, {8.0, 5.0}, 0.3).has_value());
  EXPECT_EQ(planner.searches(), 1);
  // Another request is searched: another start cell, goal, tolerance or robots to avoid.
  EXPECT_FALSE(planner.plan({2.2, 5.0}, {8.0, 5.0}, 0.3).has_value());
  EXPECT_FALSE(planner.plan({2.0, 5.0}, {8.0, 5.1}, 0.3).has_value());
  EXPECT_FALSE(planner.plan({2.0, 5.0}, {8.0, 5.0}, 0.4).has_value());
  const std::vector<Point2> robot{{3.0, 3.0}};
  EXPECT_FALSE(planner.plan({2.0, 5.0}, {8.0, 5.0}, 0.3, robot, 0.5).has_value());
  EXPECT_EQ(planner.searches(), 5);
  // A door opens: the first request is searched again and now succeeds.
  for (int y = 40; y < 60; ++y) map.at({49, y}) = map.at({50, y}) = kFree;
  planner.setMap(map, CellBox{49, 40, 51, 60});
  EXPECT_TRUE(planner.plan({2.0, 5.0}, {8.0, 5.0}, 0.3).has_value());
  EXPECT_EQ(planner.searches(), 6);
}

// A wall across a 10 x 5 m room with one 0.5 m door (free cells 22..26, jambs at 21 and 27):
// its middle cells are 0.3 m from the jambs' centres, so with a 0.15 m margin the 0.18 m robot
// fits only inside the margin. Further doors are given as free row ranges [y0, y1).
OccupancyGrid wallWithDoors(const std::vector<std::pair<int, int>>& more_doors = {}) {
  OccupancyGrid map = testing::boxWorld(100, 50, {{49, 0, 51, 50}});
  for (int y = 22; y < 27; ++y) map.at({49, y}) = map.at({50, y}) = kFree;
  for (auto [y0, y1] : more_doors)
    for (int y = y0; y < y1; ++y) map.at({49, y}) = map.at({50, y}) = kFree;
  return map;
}

NavOptions wideMargin(bool lethal) {
  NavOptions o;
  o.inflation_margin_m = 0.15;
  o.margin_lethal = lethal;
  return o;
}

TEST(GridPlanner, SqueezesThroughADoorTheFootprintFitsUnlessTheMarginIsLethal) {
  const OccupancyGrid map = wallWithDoors();
  const World world(map);
  GridPlanner squeeze(wideMargin(false), RobotOptions{}), strict(wideMargin(true), RobotOptions{});
  squeeze.setMap(map, CellBox::of(map.geometry()));
  strict.setMap(map, CellBox::of(map.geometry()));
  EXPECT_TRUE(squeeze.passable({49, 24}));
  EXPECT_FALSE(squeeze.standable({49, 24}));
  EXPECT_FALSE(strict.passable({49, 24}));
  const auto path = squeeze.plan({2.5, 2.45}, {7.5, 2.45}, 0.3);
  ASSERT_TRUE(path.has_value());
  for (Point2 p : *path) EXPECT_FALSE(world.discCollides(p, 0.18)) << p.x << "," << p.y;
  EXPECT_FALSE(strict.plan({2.5, 2.45}, {7.5, 2.45}, 0.3).has_value());
}

TEST(GridPlanner, NeverPlansWhereTheFootprintTouchesAWall) {
  // A 0.4 m door (jambs 0.25 m from its middle cells' centres): the 0.18 m disc touches a jamb.
  OccupancyGrid map = testing::boxWorld(100, 50, {{49, 0, 51, 50}});
  for (int y = 22; y < 26; ++y) map.at({49, y}) = map.at({50, y}) = kFree;
  GridPlanner planner(wideMargin(false), RobotOptions{});
  planner.setMap(map, CellBox::of(map.geometry()));
  EXPECT_FALSE(planner.plan({2.5, 2.45}, {7.5, 2.45}, 0.3).has_value());
}

TEST(GridPlanner, PrefersAShortDetourThroughAWideDoorToSqueezing) {
  const OccupancyGrid map = wallWithDoors({{34, 44}});  // a 1 m door 1.5 m further north
  GridPlanner planner(wideMargin(false), RobotOptions{});
  planner.setMap(map, CellBox::of(map.geometry()));
  const auto path = planner.plan({2.5, 2.45}, {7.5, 2.45}, 0.3);
  ASSERT_TRUE(path.has_value());
  for (Point2 p : *path) {
    if (map.geometry().cellOf(p).x == 50) {
      EXPECT_GE(p.y, 3.4) << "crossed the wall at " << p.y;
    }
  }
}

TEST(GridPlanner, IncrementalClearanceEqualsAFullRecompute) {
  OccupancyGrid map = testing::twoRooms();
  GridPlanner incremental(NavOptions{}, RobotOptions{}), full(NavOptions{}, RobotOptions{});
  incremental.setMap(map, CellBox::of(map.geometry()));
  std::mt19937_64 rng(9);
  for (int k = 0; k < 30; ++k) {
    const Cell c{2 + int(rng() % 96), 2 + int(rng() % 96)};
    map.at(c) = map.at(c) == kOccupied ? kFree : kOccupied;
    incremental.setMap(map, CellBox{c.x, c.y, c.x + 1, c.y + 1});
  }
  full.setMap(map, CellBox::of(map.geometry()));
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 100; ++x) ASSERT_EQ(incremental.passable({x, y}), full.passable({x, y}));
  auto a = incremental.plan({2.0, 2.0}, {8.0, 8.0}, 0.3),
       b = full.plan({2.0, 2.0}, {8.0, 8.0}, 0.3);
  ASSERT_EQ(a.has_value(), b.has_value());
  if (a) {
    EXPECT_EQ(a->size(), b->size());
  }
}

TEST(Navigator, DrivesToAGoalAndTurnsToItsHeading) {
  const OccupancyGrid map = testing::twoRooms();
  const World world(map);
  Navigator nav(NavOptions{}, RobotOptions{});
  Pose2 pose{2.0, 5.0, 0.0};
  nav.setGoal({8.0, 5.0}, M_PI / 2, map, pose, 0.0);
  ASSERT_EQ(nav.state(), NavState::kActive);
  double t = 0.0;
  for (; t < 120.0 && nav.state() == NavState::kActive; t += 0.05) {
    pose = integrateUnicycle(pose, nav.step(map, pose, t, 0.05), 0.05, RobotOptions{});
    ASSERT_FALSE(world.discCollides(pose.position(), 0.18));
  }
  EXPECT_EQ(nav.state(), NavState::kReached);
  EXPECT_LE(distance(pose.position(), {8.0, 5.0}), 0.3);
  EXPECT_NEAR(wrapAngle(pose.yaw - M_PI / 2), 0.0, 0.2);
}

// Willow Garage, 0.105 m robot, nearest: the robot stopped in clutter with its disc a
// millimetre below an obstacle cell and its path leading west. Driving while still turning
// touched the cell, and the back-off went sideways (obstacles above and below cancelled out)
// into the same cell, so the robot stood still and failed every goal from there for 260 s.
// Here the same cells (the known map around it then) and pose, with a goal it failed.
TEST(Navigator, LeavesATightSpotWithoutStandingStill) {
  OccupancyGrid map = testing::boxWorld(80, 40);
  const Cell robot_cell{20, 20};
  for (Cell d : std::vector<Cell>{
           {5, -6}, {6, -6}, {-1, -5}, {5, -5}, {-1, -4}, {-6, -3}, {-1, -3}, {-1, -2}, {0, -2},
           {1, -2}, {2, -2}, {4, -1},  {5, -1}, {6, -1},  {4, 0},   {5, 1},   {0, 2},   {-4, 3},
           {-3, 3}, {-2, 3}, {-1, 3},  {0, 3},  {6, 3},   {-2, 4},  {0, 4},   {6, 4},   {-2, 5},
           {-1, 5}, {0, 5},  {1, 5},   {2, 5},  {3, 5},   {4, 5},   {5, 5},   {6, 5},   {1, 6}})
    map.at(robot_cell + d) = kOccupied;
  const World world(map);
  RobotOptions robot;
  robot.radius_m = 0.105;
  Navigator nav(NavOptions{}, robot);
  Pose2 pose{2.070, 2.094, 0.221};
  ASSERT_FALSE(world.discCollides(pose.position(), robot.radius_m));
  const Point2 goal{pose.x + 3.18, pose.y - 0.644};
  nav.setGoal(goal, std::nullopt, map, pose, 0.0);
  ASSERT_EQ(nav.state(), NavState::kActive);
  double t = 0.0;
  for (; t < 60.0 && nav.state() == NavState::kActive; t += 1.0 / 30.0) {
    pose = integrateUnicycle(pose, nav.step(map, pose, t, 1.0 / 30.0), 1.0 / 30.0, robot);
    ASSERT_FALSE(world.discCollides(pose.position(), robot.radius_m)) << "t=" << t;
  }
  EXPECT_EQ(nav.state(), NavState::kReached) << "t=" << t;
}

// Soak plan 325 with 0.02 m range noise (mexplore): the robot stopped beside a wall's end, and
// the next scan mapped the free cell at the corner, 0.17 m from the robot's centre, occupied:
// inside its 0.18 m disc. Every step from there still touched that cell, the escape refused
// them all, and the robot turned on the spot for 1400 s while 59 goals failed. Here the known
// map holds that cell, the ground truth does not.
TEST(Navigator, LeavesAMappedCellThatNoiseMarkedInsideItsFootprint) {
  const OccupancyGrid truth = testing::boxWorld(80, 40);
  OccupancyGrid known = truth;
  known.at(Cell{30, 18}) = kOccupied;  // the square [3.0, 3.1] x [1.8, 1.9]
  const World world(truth);
  Navigator nav(NavOptions{}, RobotOptions{});
  Pose2 pose{2.86, 1.99, 0.0};  // its nearest corner (3.0, 1.9) is 0.166 m away
  ASSERT_TRUE(discOverlaps(known.geometry(), pose.position(), RobotOptions{}.radius_m,
                           [&](Cell c) { return known.isOccupied(c); }));
  const Point2 goal{1.0, 2.0};
  nav.setGoal(goal, std::nullopt, known, pose, 0.0);
  ASSERT_EQ(nav.state(), NavState::kActive);
  double t = 0.0;
  for (; t < 60.0 && nav.state() == NavState::kActive; t += 1.0 / 30.0) {
    pose =
        integrateUnicycle(pose, nav.step(known, pose, t, 1.0 / 30.0), 1.0 / 30.0, RobotOptions{});
    ASSERT_FALSE(world.discCollides(pose.position(), RobotOptions{}.radius_m)) << "t=" << t;
  }
  EXPECT_EQ(nav.state(), NavState::kReached) << "t=" << t;
}

TEST(Navigator, FailsAnUnreachableGoal) {
  const OccupancyGrid closed = testing::boxWorld(100, 100, {{49, 0, 51, 100}});
  Navigator nav(NavOptions{}, RobotOptions{});
  nav.setGoal({8.0, 5.0}, std::nullopt, closed, {2.0, 5.0, 0.0}, 0.0);
  EXPECT_EQ(nav.state(), NavState::kFailed);
}

TEST(Navigator, ReplansWhenANewObstacleBlocksThePath) {
  OccupancyGrid map = testing::twoRooms();
  Navigator nav(NavOptions{}, RobotOptions{});
  const Pose2 pose{2.0, 5.0, 0.0};
  nav.setGoal({8.0, 5.0}, std::nullopt, map, pose, 0.0);
  const int plans = nav.plans();
  MapUpdate update;  // the door closes
  for (int y = 45; y < 55; ++y)
    for (int x = 49; x < 51; ++x) {
      map.at({x, y}) = kOccupied;
      update.newly_occupied.push_back(map.geometry().index({x, y}));
      update.box.extend({x, y});
    }
  nav.onMapUpdate(update);
  nav.step(map, pose, 0.1, 0.05);
  EXPECT_GT(nav.plans(), plans);
  EXPECT_EQ(nav.state(), NavState::kFailed);
}

// Marks cells occupied in map and tells the navigator, as a scan that just saw them would.
void reveal(Navigator& nav, OccupancyGrid& map, const std::vector<Cell>& cells) {
  MapUpdate update;
  for (Cell c : cells) {
    map.at(c) = kOccupied;
    update.newly_occupied.push_back(map.geometry().index(c));
    update.box.extend(c);
  }
  nav.onMapUpdate(update);
}

double pathLength_m(const std::vector<Point2>& path) {
  double length_m = 0.0;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) length_m += distance(path[k], path[k + 1]);
  return length_m;
}

// The goal lies behind a wall the robot only sees on approach (unknown, hence planned through,
// until then): the replan onto the detour through the far gap is far longer than what was left,
// so measured against the old plan the robot could not look closer within the timeout, although
// it drives steadily along the new one.
TEST(Navigator, ReachesAGoalWhenANewlySeenWallForcesALongerDetour) {
  const CellBox wall{39, 0, 41, 70};  // 8 m tall map, the gap at the top (y 7.0 to 7.9 m)
  const World world(testing::boxWorld(100, 80, {wall}));
  OccupancyGrid map = testing::boxWorld(100, 80);
  std::vector<Cell> wall_cells;
  for (int y = wall.y0; y < wall.y1; ++y)
    for (int x = wall.x0; x < wall.x1; ++x) {
      map.at({x, y}) = kUnknown;
      wall_cells.push_back({x, y});
    }
  const NavOptions options;
  const RobotOptions robot;
  Navigator nav(options, robot);
  Pose2 pose{2.0, 1.0, 0.0};
  const Point2 goal{5.0, 1.0};
  nav.setGoal(goal, std::nullopt, map, pose, 0.0);
  ASSERT_EQ(nav.state(), NavState::kActive);
  bool seen = false;
  for (double t = 0.0; t < 120.0 && nav.state() == NavState::kActive; t += 0.05) {
    if (!seen && pose.x >= 2.9) {  // 1 m from the wall
      const double remaining_m =
          pathLength_m(nav.path()) - distance(nav.path().front(), pose.position());
      reveal(nav, map, wall_cells);
      seen = true;
      nav.step(map, pose, t, 0.0);  // replans
      // The scenario only tests something if the old reference is out of reach in time.
      ASSERT_GT(pathLength_m(nav.path()) - remaining_m,
                options.progress_timeout_s * robot.max_linear_mps);
    }
    pose = integrateUnicycle(pose, nav.step(map, pose, t, 0.05), 0.05, robot);
    ASSERT_FALSE(world.discCollides(pose.position(), robot.radius_m));
  }
  EXPECT_TRUE(seen);
  EXPECT_EQ(nav.state(), NavState::kReached);
  EXPECT_LE(distance(pose.position(), goal), options.goal_tolerance_m);
}

// The protection the progress timeout exists for: a robot that does not move, or one that is
// driven back as far as it advanced while its path keeps being replanned, fails once the timeout
// has passed since it last got closer.
TEST(Navigator, FailsAfterTheTimeoutWhenStuckOrOscillating) {
  const NavOptions options;
  const RobotOptions robot;
  const Pose2 start{2.0, 5.0, 0.0};
  const Point2 goal{8.0, 5.0};
  {  // stuck: the wheels turn but the robot stays put
    const OccupancyGrid map = testing::boxWorld(100, 100);
    Navigator nav(options, robot);
    nav.setGoal(goal, std::nullopt, map, start, 0.0);
    double t = 0.0;
    for (; t < 60.0 && nav.state() == NavState::kActive; t += 0.05) nav.step(map, start, t, 0.05);
    EXPECT_EQ(nav.state(), NavState::kFailed);
    EXPECT_NEAR(t, options.progress_timeout_s, 0.2);
  }
  {  // oscillating: every 3 s back to the start, and an obstacle on the path forces a replan
    OccupancyGrid map = testing::boxWorld(100, 100);
    Navigator nav(options, robot);
    nav.setGoal(goal, std::nullopt, map, start, 0.0);
    Pose2 pose = start;
    const double period_s = 3.0;
    double t = 0.0, next_reset_s = period_s;
    for (; t < 120.0 && nav.state() == NavState::kActive; t += 0.05) {
      if (t >= next_reset_s) {
        next_reset_s += period_s;
        pose = start;
        const std::vector<Point2>& path = nav.path();
        reveal(nav, map, {map.geometry().cellOf(path[2 * path.size() / 3])});
      }
      pose = integrateUnicycle(pose, nav.step(map, pose, t, 0.05), 0.05, robot);
    }
    EXPECT_EQ(nav.state(), NavState::kFailed);
    EXPECT_GT(nav.plans(), 5);  // replanned on every cycle
    // The last progress was made in the first cycle.
    EXPECT_LE(t, period_s + options.progress_timeout_s + 0.2);
  }
}

// Soak plans 82, 91 and 93 with range noise: a door cell that noise closes and opens again swaps
// the plan between the door and a long detour, and the robot drove back and forth for 400 to
// 1100 s. Each leg makes progress along its own plan, so only a reference across plans (the
// closest the robot ever got) sees that it never arrives. Here door A (direct) closes whenever
// the robot heads for it and opens, with a cell on the detour's path flickering to force the
// replan back, whenever it heads for door B; with swaps = false door A closes once, for good.
struct RouteSwapRun {
  NavState state = NavState::kIdle;
  double end_s = 0.0;
  int plans = 0;
};
RouteSwapRun driveThroughDoorsThatSwap(const NavOptions& options, bool swaps) {
  const RobotOptions robot;
  OccupancyGrid map = testing::boxWorld(100, 100, {{49, 0, 51, 45}, {49, 55, 51, 85}});
  std::vector<Cell> door_a;
  for (int y = 45; y < 55; ++y)
    for (int x = 49; x < 51; ++x) door_a.push_back({x, y});
  auto setCells = [&](Navigator& nav, const std::vector<Cell>& cells, std::int8_t value) {
    MapUpdate update;
    for (Cell c : cells) {
      map.at(c) = value;
      if (value == kOccupied) update.newly_occupied.push_back(map.geometry().index(c));
      update.box.extend(c);
    }
    nav.onMapUpdate(update);
  };
  Navigator nav(options, robot);
  Pose2 pose{2.0, 5.0, 0.0};
  nav.setGoal({8.0, 5.0}, std::nullopt, map, pose, 0.0);
  EXPECT_EQ(nav.state(), NavState::kActive);
  const double period_s = 4.0;
  double t = 0.0, next_swap_s = period_s;
  bool door_open = true;
  std::vector<Cell> flicker;
  for (; t < 600.0 && nav.state() == NavState::kActive; t += 0.05) {
    if (t >= next_swap_s && (swaps || door_open)) {
      next_swap_s += period_s;
      if (door_open) {
        setCells(nav, flicker, kFree);
        setCells(nav, door_a, kOccupied);
      } else {
        setCells(nav, door_a, kFree);
        const std::vector<Point2>& path = nav.path();
        flicker = {map.geometry().cellOf(path[path.size() / 2])};
        setCells(nav, flicker, kOccupied);
      }
      door_open = !door_open;
    }
    pose = integrateUnicycle(pose, nav.step(map, pose, t, 0.05), 0.05, robot);
  }
  return {nav.state(), t, nav.plans()};
}

NavOptions withoutALimitOnLongerPlans() {
  NavOptions options;
  options.max_longer_plans = 0;
  return options;
}

TEST(Navigator, FailsWhenItsPlanSwapsBetweenTwoRoutesForever) {
  // The closest-approach allowance alone, without the limit on longer plans, ends the goal.
  const RouteSwapRun run = driveThroughDoorsThatSwap(withoutALimitOnLongerPlans(), true);
  EXPECT_GT(run.plans, 10);  // the plan swapped routes again and again
  EXPECT_EQ(run.state, NavState::kFailed) << "t=" << run.end_s;
  EXPECT_LT(run.end_s, 300.0);
}

TEST(Navigator, WithALimitOnLongerPlansARouteSwapFailsWithinTwoSwaps) {
  NavOptions options;
  options.max_longer_plans = 2;
  const RouteSwapRun swapping = driveThroughDoorsThatSwap(options, true);
  EXPECT_EQ(swapping.state, NavState::kFailed);
  // Door A closes at 4, 12 and 20 s. Heading back for it after 8 s the robot gets closer than
  // ever (the count starts again), so the closings at 12 and 20 s end the goal: at the second
  // lengthening without progress, not when the closest-approach allowance runs out.
  EXPECT_LT(swapping.end_s, 21.0);
  const double without_limit_s =
      driveThroughDoorsThatSwap(withoutALimitOnLongerPlans(), true).end_s;
  EXPECT_GT(without_limit_s, swapping.end_s + 20.0);
  // The default limit (3) ends it at the closing at 28 s, the third lengthening since the count
  // started again, well before the allowance alone.
  const RouteSwapRun by_default = driveThroughDoorsThatSwap(NavOptions{}, true);
  EXPECT_EQ(by_default.state, NavState::kFailed);
  EXPECT_GT(by_default.end_s, swapping.end_s + 4.0);
  EXPECT_LT(by_default.end_s, 29.0);
  EXPECT_LT(by_default.end_s, without_limit_s - 10.0);
  // One detour, taken to the end, is no swap: the robot arrives by door B.
  EXPECT_EQ(driveThroughDoorsThatSwap(options, false).state, NavState::kReached);
}

}  // namespace
}  // namespace gvdx
