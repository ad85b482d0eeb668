// Teams of robots sharing one map (docs/multi-robot.md): what a user of `gvdx explore --robots K`
// sees: the shared map explored with no collision of any kind, per-robot metrics, robots that
// meet in a corridor resolving it, and start poses that are valid.

#include <gtest/gtest.h>

#include "gvdx/common/error.h"
#include "gvdx/explore/registry.h"
#include "gvdx/sim/simulation.h"
#include "gvdx/sim/team_starts.h"
#include "test_maps.h"

namespace gvdx {
namespace {

RunConfig teamConfig(int robots) {
  RunConfig config;
  config.sim.robots = robots;
  config.sim.max_time_s = 900.0;
  return config;
}

RunResult exploreAsTeam(const OccupancyGrid& truth, const std::string& method, int robots,
                        const std::string& starts = "close") {
  RunConfig config = teamConfig(robots);
  config.sim.team_starts = starts;
  const Pose2 first{2.0, 5.0, 0.0};
  RunSpec spec{method, first, 1, true, {}};
  spec.teammate_starts =
      teammateStarts(World(truth), first, robots, starts, config.robot, spec.seed);
  return Simulation(truth, config, spec).run();
}

class TeamOfTwo : public ::testing::TestWithParam<std::string> {};

TEST_P(TeamOfTwo, ExploresTwoRoomsWithoutCollisionsAndReportsEachRobot) {
  const RunResult r = exploreAsTeam(testing::twoRooms(), GetParam(), 2);
  EXPECT_TRUE(r.termination == "finished" || r.termination == "early_stop") << r.termination;
  EXPECT_GE(r.known_coverage, 0.99);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_EQ(r.robot_collisions, 0);
  ASSERT_EQ(r.robots.size(), 2u);
  double path_m = 0.0;
  for (const RobotResult& robot : r.robots) {
    EXPECT_GT(robot.path_m, 0.5) << "each robot drives";
    EXPECT_GT(robot.swept_coverage, 0.0);
    EXPECT_LE(robot.swept_coverage, 1.0);
    EXPECT_GE(robot.trajectory.size(), 2u);
    path_m += robot.path_m;
  }
  EXPECT_NEAR(r.path_m, path_m, 1e-9) << "the team's path is the robots' sum";
  EXPECT_TRUE(r.trajectory.empty()) << "a team's trajectories are per robot";
  EXPECT_GE(r.robots[0].swept_coverage + r.robots[1].swept_coverage, r.coverage - 1e-9)
      << "between them the robots swept what the map shows";
}

INSTANTIATE_TEST_SUITE_P(Methods, TeamOfTwo,
                         ::testing::Values("gvd", "gvd-paper", "nearest", "nearest-team", "greedy",
                                           "mexplore", "rrt"),
                         testing::MethodTestName());

TEST(Team, FourRobotsSpreadFarApartFinishSoonerThanOne) {
  const RunResult alone = exploreAsTeam(testing::twoRooms(), "gvd", 1);
  const RunResult team = exploreAsTeam(testing::twoRooms(), "gvd", 4, "far");
  ASSERT_EQ(alone.termination, "finished");
  ASSERT_EQ(team.termination, "finished");
  EXPECT_LT(team.time_s, alone.time_s);
  EXPECT_EQ(team.robot_collisions, 0);
}

// A corridor 0.8 m wide: two robots of 0.36 m (plus the gap they keep) cannot pass each other.
OccupancyGrid narrowCorridor() {
  return testing::boxWorld(100, 10);
}

TEST(Team, RobotsMeetingHeadOnInACorridorGiveWayInsteadOfColliding) {
  const OccupancyGrid truth = narrowCorridor();
  RunConfig config = teamConfig(2);
  SimulatedTeam team(truth, config, {{1.0, 0.5, 0.0}, {9.0, 0.5, 3.14159}}, 1);
  team.navigation(0).setGoal({9.0, 0.5}, std::nullopt, team.map(), team.pose(0), 0.0);
  team.navigation(1).setGoal({1.0, 0.5}, std::nullopt, team.map(), team.pose(1), 0.0);
  int robot_collisions = 0;
  for (int step = 0; step < 60 * 30; ++step) {
    for (int i = 0; i < 2; ++i) robot_collisions += team.step(i).robot_collided;
    if (team.navigation(0).state() != NavState::kActive &&
        team.navigation(1).state() != NavState::kActive)
      break;
  }
  EXPECT_EQ(robot_collisions, 0);
  EXPECT_GE(team.navigation(0).waits() + team.navigation(1).waits(), 1) << "they met";
  EXPECT_GE(team.navigation(0).yields(), 1) << "robot 1 (rank 0) gives way first";
  EXPECT_FALSE(team.navigation(0).state() == NavState::kActive &&
               team.navigation(1).state() == NavState::kActive)
      << "a minute later they are not both still stuck on their goals";
  EXPECT_GE(distance(team.pose(0).position(), team.pose(1).position()), 2 * config.robot.radius_m);
}

TEST(TeamStarts, CloseStartsAreApartReachableAndNearTheFirst) {
  const OccupancyGrid truth = testing::twoRooms();
  const World world(truth);
  const RobotOptions robot;
  const Pose2 first{2.0, 5.0, 0.0};
  const auto close = teammateStarts(world, first, 4, "close", robot, 1);
  const auto far = teammateStarts(world, first, 4, "far", robot, 1);
  ASSERT_EQ(close.size(), 3u);
  ASSERT_EQ(far.size(), 3u);
  double close_spread_m = 0.0, far_spread_m = 0.0;
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_FALSE(world.discCollides(close[i].position(), robot.radius_m + 0.05));
    EXPECT_FALSE(world.discCollides(far[i].position(), robot.radius_m + 0.05));
    EXPECT_GE(distance(close[i].position(), first.position()), 2 * robot.radius_m);
    close_spread_m = std::max(close_spread_m, distance(close[i].position(), first.position()));
    far_spread_m = std::max(far_spread_m, distance(far[i].position(), first.position()));
  }
  EXPECT_LT(close_spread_m, 2.0);
  EXPECT_GT(far_spread_m, 5.0);
  EXPECT_EQ(teammateStarts(world, first, 4, "far", robot, 1).front().x, far.front().x) << "seeded";
}

TEST(TeamStarts, ASpaceTooSmallForTheTeamIsAnInputError) {
  const World world(testing::boxWorld(12, 12));
  EXPECT_THROW(teammateStarts(world, {0.6, 0.6, 0.0}, 8, "close", RobotOptions{}, 1), InputError);
}

TEST(Team, StartsThatOverlapOrDoNotMatchTheTeamSizeAreInputErrors) {
  const OccupancyGrid truth = testing::twoRooms();
  EXPECT_THROW(SimulatedTeam(truth, teamConfig(2), {{2.0, 5.0, 0.0}, {2.1, 5.0, 0.0}}, 1),
               InputError);
  EXPECT_THROW(Simulation(truth, teamConfig(2), {"nearest", {2.0, 5.0, 0.0}, 1, true, {}}),
               InputError)
      << "sim.robots 2 with no teammate start";
  const RunSpec spec{"scripted", {2.0, 5.0, 0.0}, 1, true, {{3.0, 5.0, 0.0}}};
  EXPECT_THROW(Simulation(truth, teamConfig(2), spec,
                          makeExplorer("nearest", ExplorerConfig{}, RunConfig{}.footprint(), 1)),
               InputError)
      << "an explorer from outside drives one robot";
}

}  // namespace
}  // namespace gvdx
