// The sensor and pose models of a real robot (laser.h, localization.h), the mapper's rules that
// keep a map right under them (mapper.h), the named sensor profiles, and the finish check.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "gvdx/common/error.h"
#include "gvdx/config/run_config.h"
#include "gvdx/io/sensor_profiles.h"
#include "gvdx/sim/finish_check.h"
#include "gvdx/sim/laser.h"
#include "gvdx/sim/localization.h"
#include "gvdx/sim/mapper.h"
#include "gvdx/sim/navigation.h"
#include "gvdx/sim/simulated_robot.h"
#include "gvdx/sim/simulated_team.h"
#include "gvdx/sim/world.h"
#include "test_maps.h"

namespace gvdx {
namespace {

// A laser with one beam straight ahead.
LaserOptions oneBeamLaser() {
  LaserOptions o;
  o.beams = 1;
  o.fov_deg = 1.0;
  return o;
}

// Standard deviation of the reading of a beam straight at a wall range_m away over many scans.
double readingStddev(const LaserOptions& options, double range_m) {
  const World world(testing::boxWorld(200, 40));  // walls at x = 0.1 and 19.9 m
  const Laser laser(options);
  std::mt19937_64 rng(3);
  LaserScan scan;
  double sum = 0.0, sum2 = 0.0;
  const int n = 4000;
  const Pose2 pose{19.9 - range_m, 2.0, 0.0};
  for (int k = 0; k < n; ++k) {
    laser.scan(world, pose, rng, scan);
    const double e = scan.ranges[0] - range_m;
    sum += e;
    sum2 += e * e;
  }
  return std::sqrt(sum2 / n - (sum / n) * (sum / n));
}

TEST(Laser, RangeNoiseHasAConstantPartAndAPartThatGrowsWithRange) {
  LaserOptions o = oneBeamLaser();
  o.noise_stddev_m = 0.02;
  o.noise_range_fraction = 0.01;
  EXPECT_NEAR(readingStddev(o, 1.0), 0.03, 0.003);
  EXPECT_NEAR(readingStddev(o, 8.0), 0.10, 0.008);
}

// The share of scans in which a beam hitting a wall at incidence angle incidence_rad (from the
// wall's normal) has no return.
double lostShare(const LaserOptions& options, double incidence_rad) {
  const World world(testing::boxWorld(200, 200));
  const Laser laser(options);
  std::mt19937_64 rng(4);
  LaserScan scan;
  int lost = 0;
  const int n = 4000;
  // Towards the wall at x = 19.9 m from 5 m in front of it.
  const Pose2 pose{14.9, 10.0, incidence_rad};
  for (int k = 0; k < n; ++k) {
    laser.scan(world, pose, rng, scan);
    lost += !std::isfinite(scan.ranges[0]);
  }
  return double(lost) / n;
}

TEST(Laser, ReturnsAreLostAtTheDropoutRateAndMoreAtGlancingIncidence) {
  LaserOptions o = oneBeamLaser();
  o.dropout_rate = 0.1;
  EXPECT_NEAR(lostShare(o, 0.0), 0.1, 0.015);
  o.dropout_rate = 0.0;
  o.glancing_dropout_rate = 0.6;
  EXPECT_LT(lostShare(o, 0.0), 0.01);  // cos 0 = 1: none extra at normal incidence
  // 60 degrees from the normal: 0.6 x (1 - cos 60) = 0.3.
  EXPECT_NEAR(lostShare(o, std::numbers::pi / 3), 0.3, 0.03);
}

TEST(Laser, ABeamWithNoReturnIsReportedAsItsDriverReportsIt) {
  const World world(testing::boxWorld(400, 40));  // the far wall is beyond 10 m
  std::mt19937_64 rng(1);
  LaserScan scan;
  LaserOptions o = oneBeamLaser();
  const Pose2 pose{1.0, 2.0, 0.0};
  Laser(o).scan(world, pose, rng, scan);
  EXPECT_TRUE(std::isinf(scan.ranges[0]));
  o.no_return = "range_max";
  Laser(o).scan(world, pose, rng, scan);
  EXPECT_EQ(scan.ranges[0], float(o.range_max_m));
  o.no_return = "zero";
  o.range_min_m = 0.12;
  Laser(o).scan(world, pose, rng, scan);
  EXPECT_EQ(scan.ranges[0], 0.0f);
  EXPECT_EQ(scan.range_min, 0.12);
}

TEST(Laser, AMinimumRangeAtOrBeyondTheMaximumIsRefused) {
  LaserOptions o;
  o.range_min_m = o.range_max_m;
  EXPECT_THROW(Laser{o}, InputError);
}

// Cells in front of the wall at x = 59 (the first wall cell column) that the map holds occupied
// after scans from a robot 3 m away with range noise of noise_m: how far walls grew towards
// the robot, in cells, the mean over the rows straight ahead (0: not at all).
double wallGrowthCells(double noise_m, double scan_hit_share) {
  const OccupancyGrid truth = testing::boxWorld(60, 40);
  const World world(truth);
  LaserOptions lo;
  lo.noise_stddev_m = noise_m;
  const Laser laser(lo);
  MapperOptions mo;
  mo.scan_hit_share = scan_hit_share;
  LogOddsMapper mapper(truth.geometry(), mo);
  std::mt19937_64 rng(7);
  LaserScan scan;
  for (int k = 0; k < 150; ++k) {
    const Pose2 pose{2.95 + 0.01 * (k % 10), 1.5 + 0.01 * (k % 7), 0.0};
    laser.scan(world, pose, rng, scan);
    mapper.integrate(pose, scan);
  }
  int growth = 0;
  for (int y = 12; y < 28; ++y) {  // the wall straight ahead of the robot
    int row = 0;
    for (int x = 40; x < 59; ++x)
      if (mapper.map().at({x, y}) == kOccupied) row = std::max(row, 59 - x);
    growth += row;
  }
  return growth / 16.0;
}

// With a hit wherever any beam of a scan ended (share 0), the beams that noise ends short of the
// wall make the cells in front of it wall too, deeper as the noise grows (0.05 m: 1 cell, 0.1 m:
// 1.6, 0.2 m: 2.9): the doors of env-6 closed. With the vote walls stay put up to 0.02 m and
// grow by at most about a cell up to 0.2 m.
TEST(Mapper, UnderRangeNoiseWallsDoNotGrowTowardsTheRobot) {
  const double share = MapperOptions{}.scan_hit_share;
  EXPECT_EQ(wallGrowthCells(0.0, share), 0.0);
  EXPECT_EQ(wallGrowthCells(0.02, share), 0.0);
  EXPECT_LE(wallGrowthCells(0.05, share), 0.5);
  EXPECT_LE(wallGrowthCells(0.1, share), 1.25);
  EXPECT_LE(wallGrowthCells(0.2, share), 1.25);
  EXPECT_GE(wallGrowthCells(0.1, 0.0), 1.5);
  EXPECT_GE(wallGrowthCells(0.2, 0.0), 2.5);
}

// Three beams along +x, 0.005 rad apart, from (1.05, 2.05) on a 6 x 4 m map.
LaserScan threeBeams(float left, float middle, float right) {
  LaserScan scan;
  scan.angle_min = -0.005;
  scan.angle_increment = 0.005;
  scan.range_max = 10.0;
  scan.ranges = {left, middle, right};
  return scan;
}

constexpr float kNoReturn = std::numeric_limits<float>::infinity();

TEST(Mapper, ALostReturnBetweenTwoReturnsClearsOnlyUpToThem) {
  MapperOptions options;
  options.no_return_neighbours = 2;          // as the profiles of lidars that lose returns
  options.no_return_stops_at_walls = false;  // this rule alone
  const Pose2 pose{1.05, 2.05, 0.0};
  const LaserScan lost = threeBeams(2.0f, kNoReturn, 2.0f);
  LogOddsMapper mapper(GridGeometry(60, 40, 0.1), options);
  for (int k = 0; k < 3; ++k) mapper.integrate(pose, lost);
  EXPECT_EQ(mapper.map().at({25, 20}), kFree);
  EXPECT_EQ(mapper.map().at({40, 20}), kUnknown);  // the middle beam clears only 2 m
  // Off (the default), the middle beam clears its whole range.
  options.no_return_neighbours = 0;
  LogOddsMapper off(GridGeometry(60, 40, 0.1), options);
  for (int k = 0; k < 3; ++k) off.integrate(pose, lost);
  EXPECT_EQ(off.map().at({40, 20}), kFree);
  // In open space (no return either side) a beam with no return clears its whole range.
  options.no_return_neighbours = 2;
  LogOddsMapper open(GridGeometry(60, 40, 0.1), options);
  for (int k = 0; k < 3; ++k) open.integrate(pose, threeBeams(kNoReturn, kNoReturn, kNoReturn));
  EXPECT_EQ(open.map().at({55, 20}), kFree);
}

TEST(Mapper, ALostReturnDoesNotClearThroughAWallTheMapHolds) {
  MapperOptions stops;
  stops.no_return_stops_at_walls = true;  // as the profiles of lidars that lose returns
  LogOddsMapper mapper(GridGeometry(60, 40, 0.1), stops);
  const Pose2 pose{1.05, 2.05, 0.0};
  // A wall in cell x = 30 (its face 1.95 m ahead).
  for (int k = 0; k < 3; ++k) mapper.integrate(pose, threeBeams(1.955f, 1.955f, 1.955f));
  ASSERT_EQ(mapper.map().at({40, 20}), kUnknown);
  ASSERT_EQ(mapper.map().at({30, 20}), kOccupied);
  for (int k = 0; k < 5; ++k) mapper.integrate(pose, threeBeams(kNoReturn, kNoReturn, kNoReturn));
  EXPECT_EQ(mapper.map().at({30, 20}), kOccupied);
  EXPECT_EQ(mapper.map().at({40, 20}), kUnknown);
  // Without the rule (the default) the beams clear through the wall.
  LogOddsMapper old(GridGeometry(60, 40, 0.1), MapperOptions{});
  for (int k = 0; k < 3; ++k) old.integrate(pose, threeBeams(1.955f, 1.955f, 1.955f));
  for (int k = 0; k < 5; ++k) old.integrate(pose, threeBeams(kNoReturn, kNoReturn, kNoReturn));
  EXPECT_EQ(old.map().at({40, 20}), kFree);
}

// With noisy ranges one hit no longer publishes a cell occupied: a single noisy reading beside a
// door jamb closed the door. Two scans' hits do; with an ideal laser one still does.
TEST(Mapper, WithNoisyRangesACellNeedsHitsInTwoScansToBeOccupied) {
  const Pose2 pose{1.05, 2.05, 0.0};
  LaserOptions noisy;
  noisy.noise_stddev_m = 0.05;
  LogOddsMapper careful(GridGeometry(60, 40, 0.1), MapperOptions{}.forLaser(noisy));
  careful.integrate(pose, threeBeams(1.955f, 1.955f, 1.955f));
  EXPECT_EQ(careful.map().at({30, 20}), kUnknown);
  EXPECT_EQ(careful.map().at({29, 20}), kUnknown);  // one miss is not free either
  careful.integrate(pose, threeBeams(1.955f, 1.955f, 1.955f));
  EXPECT_EQ(careful.map().at({30, 20}), kOccupied);
  LogOddsMapper ideal(GridGeometry(60, 40, 0.1), MapperOptions{}.forLaser(LaserOptions{}));
  ideal.integrate(pose, threeBeams(1.955f, 1.955f, 1.955f));
  EXPECT_EQ(ideal.map().at({30, 20}), kOccupied);
}

TEST(Mapper, InvalidReadingsChangeNothing) {
  LogOddsMapper mapper(GridGeometry(60, 40, 0.1), MapperOptions{});
  LaserScan scan = threeBeams(0.0f, 0.05f, std::numeric_limits<float>::quiet_NaN());
  scan.range_min = 0.1;  // 0.05 is below it
  const MapUpdate& update = mapper.integrate({1.05, 2.05, 0.0}, scan);
  EXPECT_TRUE(update.changed.empty());
}

// The LDS driver reports a lost return as 0. slam_gmapping reads it as range_max, a beam with
// no return that clears its range; with the option the mapper does too, and otherwise the 0
// carries nothing. A NaN stays invalid either way.
TEST(Mapper, AShortReadingCanBeABeamWithNoReturnAsGmappingReadsIt) {
  MapperOptions gmapping;
  gmapping.short_reading_is_no_return = true;
  LogOddsMapper mapper(GridGeometry(60, 40, 0.1), gmapping);
  LaserScan scan = threeBeams(0.0f, 0.05f, std::numeric_limits<float>::quiet_NaN());
  scan.range_min = 0.1;
  scan.range_max = 3.0;
  for (int k = 0; k < 3; ++k) mapper.integrate({1.05, 2.05, 0.0}, scan);
  EXPECT_EQ(mapper.map().at({30, 20}), kFree);     // 1.95 m along the beams
  EXPECT_EQ(mapper.map().at({45, 20}), kUnknown);  // beyond the 3 m range
  LogOddsMapper plain(GridGeometry(60, 40, 0.1), MapperOptions{});
  for (int k = 0; k < 3; ++k) plain.integrate({1.05, 2.05, 0.0}, scan);
  EXPECT_EQ(plain.map().at({30, 20}), kUnknown);
  LaserScan nan =
      threeBeams(std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::quiet_NaN(),
                 std::numeric_limits<float>::quiet_NaN());
  LogOddsMapper nans(GridGeometry(60, 40, 0.1), gmapping);
  EXPECT_TRUE(nans.integrate({1.05, 2.05, 0.0}, nan).changed.empty());
}

TEST(Localization, JitterIsOffByDefaultSeededAndOfTheGivenSize) {
  const Pose2 truth{3.0, 4.0, 0.5};
  std::mt19937_64 rng(1);
  EXPECT_EQ(jittered(truth, scanJitter(LocalizationOptions{}, rng)), truth);
  LocalizationOptions o;
  o.jitter_m = 0.05;
  o.jitter_deg = 1.0;
  std::mt19937_64 a(2), b(2);
  EXPECT_EQ(scanJitter(o, a), scanJitter(o, b));
  double sx = 0.0, syaw = 0.0;
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    const Pose2 p = jittered(truth, scanJitter(o, a));
    sx += (p.x - truth.x) * (p.x - truth.x);
    syaw += (p.yaw - truth.yaw) * (p.yaw - truth.yaw);
  }
  EXPECT_NEAR(std::sqrt(sx / n), 0.05, 0.004);
  EXPECT_NEAR(std::sqrt(syaw / n) * 180.0 / std::numbers::pi, 1.0, 0.08);
}

LocalizationOptions drifting() {
  LocalizationOptions o;
  o.drift_m_per_m = 0.02;
  o.drift_deg_per_m = 0.5;
  o.correction_interval_s = 20.0;
  return o;
}

TEST(PoseDrift, IsOffByDefault) {
  PoseDrift off(LocalizationOptions{}, 1);
  for (int k = 0; k < 100; ++k) {
    const Pose2 truth{1.0 + k, 2.0, 0.3};
    const PoseDrift::Scan s = off.atScan(truth, 10.0 * k, 100.0 * k);
    EXPECT_EQ(s.pose, truth);
    EXPECT_FALSE(s.corrected);
  }
  EXPECT_EQ(off.corrections(), 0);
}

// The drift grows in proportion to the distance driven; a loop closure returns the true pose.
TEST(PoseDrift, GrowsWithTheDistanceDrivenAndACorrectionSnapsItBack) {
  PoseDrift drift(drifting(), 7), twin(drifting(), 7);  // twin: asked at time 0, never closes
  const Pose2 truth{5.0, 5.0, 0.2};
  int corrections = 0;
  for (int k = 1; k <= 600; ++k) {
    const double path_m = 0.05 * k, time_s = 0.2 * k;
    const PoseDrift::Scan s = drift.atScan(truth, path_m, time_s);
    const PoseDrift::Scan drifted = twin.atScan(truth, path_m, 0.0);
    if (!s.corrected) {
      EXPECT_EQ(s.pose, drifted.pose);
      continue;
    }
    ++corrections;
    EXPECT_EQ(s.pose, truth);
    EXPECT_GT(distance(drifted.pose.position(), truth.position()), 0.0);
    twin = drift;  // both drift afresh from here
  }
  // 120 s at a mean interval of 20 s.
  EXPECT_GE(corrections, 2);
  EXPECT_LE(corrections, 15);
  EXPECT_EQ(drift.corrections(), corrections);
  // Half-way to the next closure the error is the rate times the distance since the last one.
  PoseDrift a(drifting(), 3), b(drifting(), 3);
  const Pose2 e1 = a.atScan(truth, 1.0, 0.0).pose, e2 = b.atScan(truth, 2.0, 0.0).pose;
  EXPECT_NEAR(e2.x - truth.x, 2.0 * (e1.x - truth.x), 1e-12);
  EXPECT_NEAR(wrapAngle(e2.yaw - truth.yaw), 2.0 * wrapAngle(e1.yaw - truth.yaw), 1e-12);
}

// The believed pose, which navigation and the explorer use, is the scan's drifted pose without
// the jitter, and the true pose when the drift is off.
TEST(PoseDrift, TheBelievedPoseIsTheDriftedPoseOfAScan) {
  const Pose2 truth{5.0, 5.0, 0.2};
  EXPECT_EQ(PoseDrift(LocalizationOptions{}, 1).believed(truth, 12.0), truth);
  PoseDrift drift(drifting(), 7);
  for (int k = 1; k <= 20; ++k) {
    const double path_m = 0.5 * k;
    const Pose2 believed = drift.believed(truth, path_m);
    EXPECT_EQ(believed, drift.atScan(truth, path_m, 0.0).pose);  // time 0: no closure due
    EXPECT_GT(distance(believed.position(), truth.position()), 0.0);
  }
}

// A robot whose SLAM pose drifts far more than its clearance (a 1 m door, a 0.18 m disc): it
// plans and follows its path on the map with the believed pose, the map's own frame, and drives
// the commands from its true pose. It reaches the goal on its map with no refused step.
TEST(SimulatedRobot, UnderLargeDriftNavigatesOnTheBelievedPoseWithoutCollisions) {
  RunConfig config;
  config.localization.drift_m_per_m = 0.08;
  config.localization.drift_deg_per_m = 2.0;
  config.localization.correction_interval_s = 1e9;  // no loop closure: the drift only grows
  SimulatedRobot robot(testing::twoRooms(), config, {2.0, 5.0, 0.0}, 5);
  const Point2 goal{8.0, 7.0};
  robot.navigation().setGoal(goal, std::nullopt, robot.map(), robot.believedPose(), 0.0);
  double most_drift_m = 0.0;
  for (int i = 0; i < 3000 && robot.navigation().state() == NavState::kActive; ++i) {
    robot.step();
    most_drift_m =
        std::max(most_drift_m, distance(robot.believedPose().position(), robot.pose().position()));
  }
  EXPECT_EQ(robot.navigation().state(), NavState::kReached);
  EXPECT_EQ(robot.collisions(), 0);
  EXPECT_GT(most_drift_m, 0.3);  // more than the door leaves on either side of the robot
  EXPECT_LE(distance(robot.believedPose().position(), goal), NavOptions{}.goal_tolerance_m);
}

// A loop closure moves the robot's pose in a map frame that stays put: the goal keeps its place,
// and the next step plans again from the corrected pose.
TEST(Navigator, APoseCorrectionKeepsTheGoalAndPlansAgainFromTheCorrectedPose) {
  const OccupancyGrid map = testing::twoRooms();
  Navigator nav(NavOptions{}, RobotOptions{});
  nav.setGoal({8.0, 5.0}, 0.5, map, {2.0, 5.0, 0.0}, 0.0);
  ASSERT_EQ(nav.state(), NavState::kActive);
  nav.onPoseCorrection();
  EXPECT_EQ(nav.goal()->x, 8.0);
  EXPECT_EQ(nav.goal()->y, 5.0);
  const int plans = nav.plans();
  const Pose2 corrected{2.2, 4.9, 0.03};
  nav.step(map, corrected, 0.1, 0.05);
  EXPECT_EQ(nav.plans(), plans + 1);
  EXPECT_EQ(nav.state(), NavState::kActive);
  EXPECT_LE(distance(nav.path().front(), corrected.position()), map.geometry().resolution());
}

// Occupied cells of map farther than one cell from every obstacle of truth.
std::size_t occupiedOffTheWalls(const OccupancyGrid& map, const OccupancyGrid& truth) {
  const GridGeometry& g = map.geometry();
  std::size_t off = 0;
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x) {
      if (!map.isOccupied({x, y})) continue;
      bool near_wall = false;
      for (int dy = -1; dy <= 1 && !near_wall; ++dy)
        for (int dx = -1; dx <= 1 && !near_wall; ++dx)
          near_wall = g.contains(Cell{x + dx, y + dy}) && truth.isOccupied({x + dx, y + dy});
      off += !near_wall;
    }
  return off;
}

// Under drift the walls a robot maps stand off the true ones; a loop closure publishes the map
// of every scan at its true pose, and the walls are back on the ground truth at once.
TEST(SimulatedTeam, ALoopClosurePutsTheWallsBackOnTheGroundTruth) {
  RunConfig config;
  config.localization.drift_m_per_m = 0.08;
  config.localization.drift_deg_per_m = 2.0;
  config.localization.correction_interval_s = 15.0;
  const OccupancyGrid truth = testing::twoRooms();
  SimulatedTeam team(truth, config, {{2.0, 5.0, 0.0}}, 5);
  const Point2 goals[] = {{8.0, 7.0}, {2.0, 3.0}};
  int closures = 0, legs = 0;
  std::size_t most_off_between = 0;
  for (int i = 0; i < 20000 && closures < 2; ++i) {
    if (team.navigation(0).state() != NavState::kActive)
      team.navigation(0).setGoal(goals[legs++ % 2], std::nullopt, team.map(), team.believedPose(0),
                                 team.time_s(0));
    if (!team.step(0).scanned) continue;
    const std::size_t off = occupiedOffTheWalls(team.map(), truth);
    if (team.mapCorrections(0) > closures) {
      ++closures;
      EXPECT_EQ(off, 0u) << "closure " << closures;
    } else {
      most_off_between = std::max(most_off_between, off);
    }
  }
  EXPECT_EQ(closures, 2);
  EXPECT_GT(most_off_between, 10u);  // the drift did move the walls in between
}

// At a closure the published map becomes the optimised one (every scan at its true pose), and
// the update lists every cell whose published value changed, with its value before.
TEST(Mapper, AdoptingTheOptimisedMapReportsEveryChangedCell) {
  const GridGeometry geometry(60, 40, 0.1);
  LogOddsMapper drifted(geometry, MapperOptions{}), optimised(geometry, MapperOptions{});
  const LaserScan wall = threeBeams(1.955f, 1.955f, 1.955f);
  for (int k = 0; k < 3; ++k) {
    drifted.integrate({1.25, 1.95, 0.0}, wall);  // 0.2 m off in x, 0.1 m in y
    optimised.integrate({1.05, 2.05, 0.0}, wall);
  }
  ASSERT_EQ(optimised.map().at({30, 20}), kOccupied);
  ASSERT_NE(drifted.map().at({30, 20}), kOccupied);
  const std::vector<std::int8_t> before = drifted.map().data();
  const MapUpdate& update = drifted.adopt(optimised);
  EXPECT_EQ(drifted.map().data(), optimised.map().data());
  EXPECT_EQ(drifted.entropyBits(), optimised.entropyBits());
  EXPECT_EQ(drifted.probability({30, 20}), optimised.probability({30, 20}));
  std::size_t differing = 0;
  for (std::size_t i = 0; i < before.size(); ++i) differing += before[i] != drifted.map()[i];
  ASSERT_GT(differing, 0u);
  ASSERT_EQ(update.changed.size(), differing);
  for (std::size_t k = 0; k < update.changed.size(); ++k)
    EXPECT_EQ(update.previous[k], before[update.changed[k]]);
  EXPECT_NE(std::find(update.newly_occupied.begin(), update.newly_occupied.end(),
                      geometry.index({30, 20})),
            update.newly_occupied.end());
  // The next scan updates the adopted map as it would the optimised one.
  drifted.integrate({1.05, 2.05, 0.0}, wall);
  optimised.integrate({1.05, 2.05, 0.0}, wall);
  EXPECT_EQ(drifted.map().data(), optimised.map().data());
}

TEST(SensorProfiles, EveryProfileLoadsAndAnUnknownOneIsNamed) {
  ASSERT_GE(sensorProfiles().size(), 5u);
  for (const SensorProfile& p : sensorProfiles()) {
    RunConfig config;
    EXPECT_NO_THROW(applySensorProfile(config, p.name)) << p.name;
  }
  RunConfig lds;
  applySensorProfile(lds, "turtlebot3-lds");
  EXPECT_EQ(lds.laser.range_max_m, 3.5);
  EXPECT_EQ(lds.laser.beams, 360);
  RunConfig worst;
  applySensorProfile(worst, "worst");
  EXPECT_EQ(worst.laser.noise_stddev_m, 0.1);
  EXPECT_EQ(worst.laser.dropout_rate, 0.1);
  EXPECT_EQ(worst.localization.jitter_m, 0.05);
  RunConfig config;
  try {
    applySensorProfile(config, "sick-lms");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sick-lms"), std::string::npos) << e.what();
  }
}

Footprint robotFootprint() {
  return {0.18, 0.28, false};
}

TEST(FinishCheck, AFrontierTheRobotCanReachIsLeftAndOneBehindANarrowGapIsNot) {
  // A known room with a 1 m opening in its right wall, and beyond it a strip of free space the
  // laser saw through the opening, with unknown space all round it.
  std::vector<std::string> rows(30, std::string(60, '?'));
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 46; ++x) {
      char& c = rows[std::size_t(y)][std::size_t(x)];
      if (x < 40)
        c = (y == 0 || y == 29 || x == 0 || (x == 39 && (y < 10 || y >= 20))) ? '#' : '.';
      else if (y >= 10 && y < 20)
        c = '.';
    }
  const OccupancyGrid open = testing::mapFromText(rows);
  EXPECT_EQ(frontiersLeft(open, robotFootprint(), {1.0, 1.5}, {0.3}).size(), 1u);
  // The opening narrowed to 0.2 m: the robot saw the strip but cannot get there.
  for (int y = 10; y < 20; ++y)
    if (y < 14 || y >= 16) rows[std::size_t(y)][39] = '#';
  EXPECT_TRUE(
      frontiersLeft(testing::mapFromText(rows), robotFootprint(), {1.0, 1.5}, {0.3}).empty());
  // Nothing beyond the wall at all: nothing left.
  for (int y = 0; y < 30; ++y)
    for (int x = 39; x < 46; ++x) rows[std::size_t(y)][std::size_t(x)] = x == 39 ? '#' : '?';
  EXPECT_TRUE(
      frontiersLeft(testing::mapFromText(rows), robotFootprint(), {1.0, 1.5}, {0.3}).empty());
}

TEST(FinishCheck, AFrontierTheMethodsRuleLeavesOutIsNotLeft) {
  // A box whose unknown inside (0.09 m^2) shows through a gap in its top side: a frontier,
  // unless the method's rule leaves out frontiers onto closed regions that small.
  const OccupancyGrid map = testing::mapFromText({
      "#####################",
      "#...................#",
      "#...................#",
      "#...................#",
      "#........#...#......#",
      "#........#???#......#",
      "#........#???#......#",
      "#........#???#......#",
      "#........#####......#",
      "#...................#",
      "#####################",
  });
  const Footprint small{0.1, 0.15, false};
  EXPECT_EQ(frontiersLeft(map, small, {0.5, 0.5}, {0.3}).size(), 1u);
  EXPECT_TRUE(frontiersLeft(map, small, {0.5, 0.5}, {0.3, 0.5}).empty());
}

}  // namespace
}  // namespace gvdx
