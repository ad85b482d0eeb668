// The bridge to the core (no master needed): configuration keys, the stepped simulator and the
// explorer fed with maps from outside. C++20 (no ROS headers): it reaches into the core too.
#include "gvdx_ros/bridge.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "bridge_internal.h"
#include "explore/scripted_explorer.h"
#include "gvdx/io/environments.h"
#include "gvdx/sim/simulation.h"

namespace gvdx_ros {
namespace {

SimCore::Options env1() {
  SimCore::Options o;
  o.env = "env-1";
  return o;
}

Grid gridOf(const gvdx::OccupancyGrid& map) {
  const gvdx::GridGeometry& g = map.geometry();
  return {g.width(), g.height(), g.resolution(), g.origin().x, g.origin().y, map.data()};
}

TEST(Bridge, ConfigKeysCoverEverySection) {
  const auto keys = configKeys();
  for (const char* key : {"robot.radius_m", "laser.range_max_m", "nav.goal_tolerance_m", "sim.dt_s",
                          "loop.warmup_s", "explorer.nearest.blacklist_strikes"}) {
    EXPECT_NE(std::find(keys.begin(), keys.end(), key), keys.end()) << key;
  }
}

TEST(Bridge, BadInputsAreBridgeInputErrors) {
  auto o = env1();
  o.config.settings = {"robot.radius_mm=0.2"};
  EXPECT_THROW(SimCore::create(o), BridgeInputError);
  o = env1();
  o.config.sensor = "no-such-sensor";
  EXPECT_THROW(SimCore::create(o), BridgeInputError);
  o = env1();
  o.env = "no-such-env";
  EXPECT_THROW(SimCore::create(o), BridgeInputError);
  o = env1();
  o.has_start = true;
  o.start = {-5.0, -5.0, 0.0};  // outside the map
  EXPECT_THROW(SimCore::create(o), BridgeInputError);
  ExplorerCore::Options e;
  e.method = "no-such-method";
  EXPECT_THROW(ExplorerCore::create(e), BridgeInputError);
}

TEST(Bridge, SimStepsScansMapsAndReachesAGoal) {
  auto sim = SimCore::create(env1());
  const Pose start = sim->pose();
  EXPECT_NEAR(start.x, 2.0, 1e-9);  // env-1's default start
  bool scanned = false;
  for (int i = 0; i < 30; ++i) scanned |= sim->step().scanned;
  EXPECT_TRUE(scanned);
  EXPECT_NEAR(sim->time(), 30 * sim->dt(), 1e-9);
  EXPECT_FALSE(sim->lastScan().ranges.empty());
  EXPECT_FALSE(sim->takeChanged().empty());
  EXPECT_GT(sim->metrics().coverage, 0.0);

  sim->setGoal({3.5, 3.0, 0.0}, false);
  SimCore::GoalState state = SimCore::GoalState::kActive;
  for (int i = 0; i < 3000 && state == SimCore::GoalState::kActive; ++i) state = sim->step().goal;
  EXPECT_EQ(state, SimCore::GoalState::kSucceeded);
  EXPECT_LT(std::hypot(sim->pose().x - 3.5, sim->pose().y - 3.0), 0.5);
  EXPECT_EQ(sim->metrics().collisions, 0u);
  EXPECT_GT(sim->metrics().path_length, 1.0);
}

TEST(Bridge, ExplorerTakesWholeMapsUpdatesAndResizes) {
  auto sim = SimCore::create(env1());
  for (int i = 0; i < 60; ++i) sim->step();
  Grid map;
  sim->copyMap(map);

  ExplorerCore::Options o;
  o.method = "nearest";
  auto explorer = ExplorerCore::create(o);
  EXPECT_FALSE(explorer->hasMap());
  explorer->setMap(map, sim->pose(), sim->time());
  ASSERT_TRUE(explorer->hasMap());
  EXPECT_GT(explorer->knownFraction(), 0.0);
  explorer->start(0.0);
  EXPECT_FALSE(explorer->poll(sim->pose(), 0.0));  // warming up
  const auto d = explorer->poll(sim->pose(), sim->time());
  ASSERT_TRUE(d);
  EXPECT_EQ(d->kind, ExplorerCore::Decision::Kind::kGoal);

  // An update outside the map is clipped, not an error; a wrong data size is.
  explorer->updateMap({map.width - 1, 0, map.width + 1, 1}, {0, 0}, sim->pose(), sim->time());
  EXPECT_THROW(explorer->updateMap({0, 0, 2, 2}, {0}, sim->pose(), sim->time()), BridgeInputError);

  // The same map grown by 10 cells on every side, origin moved: still a valid map to explore.
  Grid grown = map;
  grown.width += 20;
  grown.height += 20;
  grown.origin_x -= 10 * map.resolution;
  grown.origin_y -= 10 * map.resolution;
  grown.data.assign(std::size_t(grown.width) * std::size_t(grown.height), -1);
  for (int y = 0; y < map.height; ++y) {
    std::copy_n(map.data.begin() + std::ptrdiff_t(y) * map.width, map.width,
                grown.data.begin() + std::ptrdiff_t(y + 10) * grown.width + 10);
  }
  explorer->setMap(grown, sim->pose(), sim->time());
  EXPECT_LT(explorer->knownFraction(), 1.0);
  explorer->request();
  const auto d2 = explorer->poll(sim->pose(), sim->time());
  ASSERT_TRUE(d2);
  EXPECT_EQ(d2->kind, ExplorerCore::Decision::Kind::kGoal);
  Grid bad = map;
  bad.data.pop_back();
  EXPECT_THROW(explorer->setMap(bad, sim->pose(), sim->time()), BridgeInputError);
}

SimCore::Options env1Team() {
  SimCore::Options o = env1();
  o.config.settings = {"sim.robots=2"};
  return o;
}

TEST(Bridge, ASimulatedTeamScansIntoOneMapAndEachRobotReachesItsGoal) {
  auto sim = SimCore::create(env1Team());
  ASSERT_EQ(sim->robots(), 2);
  EXPECT_NEAR(sim->pose(0).x, 2.0, 1e-9);  // the first robot at env-1's start
  EXPECT_GT(std::hypot(sim->pose(1).x - sim->pose(0).x, sim->pose(1).y - sim->pose(0).y), 0.3);
  EXPECT_FALSE(sim->takeChanged().empty());  // both first scans
  const Pose goals[] = {{3.5, 3.0, 0.0}, {1.5, 3.5, 0.0}};
  for (int i = 0; i < 2; ++i) sim->setGoal(goals[i], false, i);
  SimCore::GoalState state[] = {SimCore::GoalState::kActive, SimCore::GoalState::kActive};
  bool scanned[] = {false, false};
  for (int t = 0; t < 3000 && (state[0] == SimCore::GoalState::kActive ||
                               state[1] == SimCore::GoalState::kActive);
       ++t) {
    for (int i = 0; i < 2; ++i) {
      const SimCore::Step s = sim->step(i);
      scanned[i] |= s.scanned;
      if (state[i] == SimCore::GoalState::kActive) state[i] = s.goal;
    }
  }
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(scanned[i]) << i;
    EXPECT_FALSE(sim->lastScan(i).ranges.empty()) << i;
    EXPECT_EQ(state[i], SimCore::GoalState::kSucceeded) << i;
    EXPECT_LT(std::hypot(sim->pose(i).x - goals[i].x, sim->pose(i).y - goals[i].y), 0.5) << i;
  }
  EXPECT_EQ(sim->metrics().collisions, 0u);
  EXPECT_EQ(sim->metrics().robot_collisions, 0u);
}

TEST(Bridge, ATeamThatDoesNotFitIsABridgeInputError) {
  auto o = env1();
  o.config.settings = {"sim.robots=9"};
  EXPECT_THROW(SimCore::create(o), BridgeInputError);
  ExplorerCore::Options e;
  e.config.settings = {"sim.robots=0"};
  EXPECT_THROW(ExplorerCore::create(e), BridgeInputError);
}

// Records the teammates each decision was given, and drives to a fixed goal.
class TeamRecorder final : public gvdx::Explorer {
 public:
  explicit TeamRecorder(gvdx::Point2 goal) : goal_(goal) {}
  std::string_view name() const override { return "team-recorder"; }
  bool observe(const gvdx::OccupancyGrid&, const gvdx::MapChange&, gvdx::Pose2, double,
               gvdx::Profiler*) override {
    return false;
  }
  gvdx::Decision decide(const gvdx::DecisionContext& c, gvdx::Profiler*) override {
    teams.emplace_back(c.team.begin(), c.team.end());
    return gvdx::Decision::goTo(goal_, {});
  }
  gvdx::FrontierRule frontierRule() const override { return {1e9}; }
  std::vector<std::vector<gvdx::Teammate>> teams;

 private:
  gvdx::Point2 goal_;
};

TEST(Bridge, EachRobotOfATeamDecidesWithTheOthersAsTeammates) {
  auto sim = SimCore::create(env1());
  Grid map;
  sim->copyMap(map);
  std::vector<std::unique_ptr<gvdx::Explorer>> explorers;
  explorers.push_back(std::make_unique<TeamRecorder>(gvdx::Point2{3.5, 3.0}));
  explorers.push_back(std::make_unique<TeamRecorder>(gvdx::Point2{1.5, 3.5}));
  const auto* first = static_cast<const TeamRecorder*>(explorers[0].get());
  const auto* second = static_cast<const TeamRecorder*>(explorers[1].get());
  auto core = detail::makeExplorerCore(gvdx::RunConfig{}, std::move(explorers));
  ASSERT_EQ(core->robots(), 2);
  const std::vector<Pose> poses = {{2.0, 2.0, 0.0}, {2.5, 2.0, 0.0}};
  EXPECT_THROW(core->setMap(map, Pose{2.0, 2.0, 0.0}, 0.0), std::invalid_argument);
  core->setMap(map, poses, 0.0);
  for (int i = 0; i < 2; ++i) core->start(0.0, i);
  ASSERT_TRUE(core->poll(poses, 1.0, 1));  // the second decides first: the first has no goal
  const auto d = core->poll(poses, 1.0, 0);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->kind, ExplorerCore::Decision::Kind::kGoal);
  ASSERT_EQ(second->teams.size(), 1u);
  ASSERT_EQ(second->teams[0].size(), 1u);
  EXPECT_EQ(second->teams[0][0].position, (gvdx::Point2{2.0, 2.0}));
  EXPECT_FALSE(second->teams[0][0].goal);
  ASSERT_EQ(first->teams.size(), 1u);
  ASSERT_EQ(first->teams[0].size(), 1u);
  EXPECT_EQ(first->teams[0][0].position, (gvdx::Point2{2.5, 2.0}));
  EXPECT_EQ(first->teams[0][0].goal, (gvdx::Point2{1.5, 3.5}));  // the second's goal
  // Each robot's goal ends on its own: the first's reached, the second keeps driving.
  core->goalEnded(ExplorerCore::Outcome::kReached, 0);
  EXPECT_TRUE(core->poll(poses, 2.0, 0));
  EXPECT_FALSE(core->poll(poses, 2.0, 1));
}

// The simulator's run of a scripted explorer, replayed to the bridge (the same maps at the same
// times, the same goal outcomes, polled whenever the simulator could have decided), gives the
// explorer behind the bridge the same inputs: both front ends decide through one loop.
TEST(Bridge, TheExplorerBehindTheBridgeSeesWhatTheSimulatorsExplorerSees) {
  using gvdx::Decision;
  using gvdx::DecisionReason;
  const std::vector<Decision> script = {Decision::keepGoal(), Decision::goTo({0.0, 0.0}, {}),
                                        Decision::goTo({3.5, 3.0}, {}), Decision::keepGoal(),
                                        Decision::goTo({2.5, 2.0}, {})};
  const std::set<int> ask_on_observe = {40};
  const gvdx::RunConfig config;
  auto simulated = std::make_unique<gvdx::testing::ScriptedExplorer>(script, ask_on_observe);
  simulated->keepMaps();
  const auto sim_seen = simulated->recording();
  const gvdx::MapChoice env = gvdx::chooseMap("env-1", "");
  gvdx::Simulation sim(env.grid, config, {"scripted", env.default_start, 1, true, {}},
                       std::move(simulated));
  sim.run();
  ASSERT_EQ(sim_seen->decides.size(), script.size() + 1);

  auto replayed = std::make_unique<gvdx::testing::ScriptedExplorer>(script, ask_on_observe);
  const auto bridge_seen = replayed->recording();
  auto core = detail::makeExplorerCore(config, std::move(replayed));
  core->start(0.0);
  std::size_t next_observe = 0;
  for (const auto& decided : sim_seen->decides) {
    const Pose robot = detail::fromCore(decided.robot);
    for (; next_observe < sim_seen->observes.size() &&
           sim_seen->observes[next_observe].time_s <= decided.time_s;
         ++next_observe) {
      const double t = sim_seen->observes[next_observe].time_s;
      core->setMap(gridOf(sim_seen->maps[next_observe]), robot, t);
      if (t < decided.time_s) {
        EXPECT_FALSE(core->poll(robot, t)) << t;
      }
    }
    if (decided.reason == DecisionReason::kGoalReached)
      core->goalEnded(ExplorerCore::Outcome::kReached);
    if (decided.reason == DecisionReason::kGoalFailed)
      core->goalEnded(ExplorerCore::Outcome::kFailed);
    EXPECT_TRUE(core->poll(robot, decided.time_s)) << decided.time_s;
  }
  ASSERT_EQ(bridge_seen->decides.size(), sim_seen->decides.size());
  for (std::size_t k = 0; k < sim_seen->decides.size(); ++k) {
    const auto &a = sim_seen->decides[k], &b = bridge_seen->decides[k];
    EXPECT_EQ(b.time_s, a.time_s) << k;
    EXPECT_EQ(b.reason, a.reason) << k;
    EXPECT_EQ(b.previous_goal, a.previous_goal) << k;
    EXPECT_EQ(b.map_hash, a.map_hash) << k;
  }
  // Every kind of input occurred: an idle retry, a failed, a reached and a requested goal.
  std::set<DecisionReason> reasons;
  for (const auto& d : sim_seen->decides) reasons.insert(d.reason);
  EXPECT_EQ(reasons.size(), 4u);
}

}  // namespace
}  // namespace gvdx_ros

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
