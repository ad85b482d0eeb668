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
