#include "gvdx/sim/simulation.h"

#include <gtest/gtest.h>

#include <memory>

#include "gvdx/common/error.h"
#include "test_maps.h"

namespace gvdx {
namespace {

RunResult runNearest(const OccupancyGrid& truth, Pose2 start, RunConfig config = {}) {
  Simulation sim(truth, config, {"nearest", start, 1, true, {}});
  return sim.run();
}

TEST(Simulation, NearestExploresTwoRoomsCompletelyWithoutCollisions) {
  RunResult r = runNearest(testing::twoRooms(), {2.0, 5.0, 0.0});
  EXPECT_EQ(r.termination, "finished");
  EXPECT_GE(r.coverage, 0.99);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_GT(r.path_m, 3.0);  // it had to cross into the second room
  ASSERT_TRUE(r.t90_s.has_value());
  EXPECT_LE(*r.t90_s, r.time_s);
}

TEST(Simulation, DeterministicRunsAreIdentical) {
  RunResult a = runNearest(testing::twoRooms(), {2.0, 5.0, 0.5});
  RunResult b = runNearest(testing::twoRooms(), {2.0, 5.0, 0.5});
  EXPECT_EQ(a.time_s, b.time_s);
  EXPECT_EQ(a.path_m, b.path_m);
  EXPECT_EQ(a.decisions, b.decisions);
  EXPECT_EQ(a.trajectory.size(), b.trajectory.size());
}

TEST(Simulation, RejectsStartOutsideOrInObstacle) {
  const auto truth = testing::twoRooms();
  RunConfig config;
  EXPECT_THROW(Simulation(truth, config, {"nearest", {-1.0, 5.0, 0.0}, 1, true, {}}), InputError);
  EXPECT_THROW(Simulation(truth, config, {"nearest", {5.0, 2.0, 0.0}, 1, true, {}}), InputError);
  EXPECT_THROW(Simulation(truth, config, {"nearest", {0.15, 5.0, 0.0}, 1, true, {}}), InputError);
  EXPECT_THROW(Simulation(truth, config, {"nearest", {std::nan(""), 5.0, 0.0}, 1, true, {}}),
               InputError);
  EXPECT_THROW(Simulation(truth, config, {"no-such-method", {2.0, 5.0, 0.0}, 1, true, {}}),
               InputError);
}

TEST(Simulation, TimeCapEndsTheRun) {
  RunConfig config;
  config.sim.max_time_s = 5.0;
  RunResult r = runNearest(testing::twoRooms(), {2.0, 5.0, 0.0}, config);
  EXPECT_EQ(r.termination, "timeout");
  EXPECT_GE(r.time_s, 5.0);
  EXPECT_LT(r.time_s, 5.1);
}

// Sends the robot to where it stands, forever: after the first scans nothing new is mapped.
class StandingExplorer final : public Explorer {
 public:
  std::string_view name() const override { return "standing"; }
  bool observe(const OccupancyGrid&, const MapChange&, Pose2, double, Profiler*) override {
    return false;
  }
  Decision decide(const DecisionContext& c, Profiler*) override {
    return Decision::goTo(c.robot.position(), std::nullopt);
  }
  FrontierRule frontierRule() const override { return {1e9}; }
};

double stuckAfter_s(const OccupancyGrid& truth, const RunConfig& config) {
  Simulation sim(truth, config, {"standing", {2.0, 2.0, 0.0}, 1, true, {}},
                 std::make_unique<StandingExplorer>());
  const RunResult r = sim.run();
  EXPECT_EQ(r.termination, "stuck");
  return r.time_s;
}

// A robot crossing known space to a far frontier maps nothing for a long time: on a map larger
// than the fixed wait allows for, the stuck rule waits for sim.stuck_transits drives of the
// map's width + height at full speed.
TEST(Simulation, StuckRuleWaitsLongerOnLargeMaps) {
  RunConfig config;       // 0.3 m/s, 300 s, 2 transits
  config.sim.dt_s = 0.1;  // the robot stands still: a coarse step changes nothing but the cost
  const double max_speed_mps = config.robot.max_linear_mps;
  // 10 x 10 m: 2 x 20 m at 0.3 m/s is 133 s, shorter than the 300 s wait.
  EXPECT_NEAR(stuckAfter_s(testing::boxWorld(100, 100), config), 300.0, 0.5);
  // 40 x 30 m: 2 x 70 m at 0.3 m/s, 467 s.
  const OccupancyGrid large = testing::boxWorld(400, 300);
  EXPECT_NEAR(stuckAfter_s(large, config), 2.0 * 70.0 / max_speed_mps, 0.5);
  config.sim.stuck_transits = 0.0;  // the fixed wait alone
  EXPECT_NEAR(stuckAfter_s(large, config), 300.0, 0.5);
}

}  // namespace
}  // namespace gvdx
