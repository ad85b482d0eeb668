// The bridge to the core (no master needed): configuration keys, the stepped simulator and the
// explorer fed with maps from outside.
#include "gvdx_ros/bridge.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace gvdx_ros {
namespace {

SimCore::Options env1() {
  SimCore::Options o;
  o.env = "env-1";
  return o;
}

TEST(Bridge, ConfigKeysCoverEverySection) {
  const auto keys = configKeys();
  for (const char* key : {"robot.radius_m", "laser.range_max_m", "nav.goal_tolerance_m", "sim.dt_s",
                          "explorer.nearest.blacklist_strikes"}) {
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
  const auto d =
      explorer->decide(sim->pose(), sim->time(), ExplorerCore::Reason::kStart, false, {});
  EXPECT_EQ(d.kind, ExplorerCore::Decision::Kind::kGoal);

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
  const auto d2 =
      explorer->decide(sim->pose(), sim->time(), ExplorerCore::Reason::kRequested, false, {});
  EXPECT_EQ(d2.kind, ExplorerCore::Decision::Kind::kGoal);
  Grid bad = map;
  bad.data.pop_back();
  EXPECT_THROW(explorer->setMap(bad, sim->pose(), sim->time()), BridgeInputError);
}

}  // namespace
}  // namespace gvdx_ros

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
