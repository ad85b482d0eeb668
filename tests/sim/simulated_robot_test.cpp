#include "gvdx/sim/simulated_robot.h"

#include <gtest/gtest.h>

#include "gvdx/common/error.h"
#include "test_maps.h"

namespace gvdx {
namespace {

TEST(SimulatedRobot, ScansOnceOnStartThenAtTheLaserRate) {
  RunConfig config;  // 15 Hz at dt 1/30 s: every second step
  SimulatedRobot robot(testing::twoRooms(), config, {2.0, 5.0, 0.0}, 1);
  EXPECT_GT(robot.knownCells(), 0u);  // the scan taken where it stands
  EXPECT_DOUBLE_EQ(robot.scanPeriod_s(), 2 * config.sim.dt_s);
  int scans = 0;
  for (int i = 0; i < 30; ++i) scans += robot.step().scanned;
  EXPECT_EQ(scans, 15);
  EXPECT_NEAR(robot.time_s(), 1.0, 1e-9);
}

TEST(SimulatedRobot, StandingStillNeitherMovesNorScans) {
  SimulatedRobot robot(testing::twoRooms(), RunConfig{}, {2.0, 5.0, 0.0}, 1);
  const std::size_t known = robot.knownCells();
  robot.standStill(2.5);
  EXPECT_DOUBLE_EQ(robot.time_s(), 2.5);
  EXPECT_DOUBLE_EQ(robot.motionTime_s(), 0.0);
  EXPECT_EQ(robot.knownCells(), known);
  EXPECT_EQ(robot.pose().x, 2.0);
}

TEST(SimulatedRobot, DrivesToAGoalWithoutCollisionsAndMapsOnTheWay) {
  SimulatedRobot robot(testing::twoRooms(), RunConfig{}, {2.0, 5.0, 0.0}, 1);
  const double coverage_at_start = robot.coverage();
  robot.navigation().setGoal({3.5, 6.0}, std::nullopt, robot.map(), robot.pose(), 0.0);
  for (int i = 0; i < 600 && robot.navigation().state() == NavState::kActive; ++i) robot.step();
  EXPECT_EQ(robot.navigation().state(), NavState::kReached);
  EXPECT_EQ(robot.collisions(), 0);
  EXPECT_NEAR(robot.pose().x, 3.5, 0.3);
  EXPECT_GT(robot.path_m(), 1.0);
  EXPECT_GE(robot.coverage(), coverage_at_start);
}

// The incremental counts equal a recount of the map, also under range noise, where cells flip
// between free and occupied (known coverage counts both, coverage only free).
TEST(SimulatedRobot, CoverageCountsEqualARecountOfTheMap) {
  RunConfig config;
  config.laser.noise_stddev_m = 0.03;
  SimulatedRobot robot(testing::twoRooms(), config, {2.0, 5.0, 0.0}, 3);
  robot.navigation().setGoal({7.5, 5.0}, std::nullopt, robot.map(), robot.pose(), 0.0);
  for (int i = 0; i < 900 && robot.navigation().state() == NavState::kActive; ++i) robot.step();
  std::size_t counted = 0, known = 0, free = 0;
  for (std::size_t i = 0; i < robot.map().data().size(); ++i)
    if (robot.world().countsForCoverage(i)) {
      ++counted;
      known += robot.map()[i] != kUnknown;
      free += robot.map()[i] == kFree;
    }
  ASSERT_GT(counted, 0u);
  EXPECT_GT(known, free);  // noise left some counted cells occupied
  EXPECT_DOUBLE_EQ(robot.knownCoverage(), double(known) / double(counted));
  EXPECT_DOUBLE_EQ(robot.coverage(), double(free) / double(counted));
}

TEST(SimulatedRobot, RejectsStartsOutsideInOrAgainstObstaclesAndNonFinite) {
  const auto truth = testing::twoRooms();
  const RunConfig config;
  EXPECT_THROW(SimulatedRobot(truth, config, {-1.0, 5.0, 0.0}, 1), InputError);
  EXPECT_THROW(SimulatedRobot(truth, config, {5.0, 2.0, 0.0}, 1), InputError);
  EXPECT_THROW(SimulatedRobot(truth, config, {0.15, 5.0, 0.0}, 1), InputError);
  EXPECT_THROW(SimulatedRobot(truth, config, {2.0, std::nan(""), 0.0}, 1), InputError);
}

}  // namespace
}  // namespace gvdx
