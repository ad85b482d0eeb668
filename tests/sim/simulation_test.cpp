#include "gvdx/sim/simulation.h"

#include <gtest/gtest.h>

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
  EXPECT_THROW(Simulation(truth, config, {"no-such-method", {2.0, 5.0, 0.0}, 1, true, {}}), InputError);
}

TEST(Simulation, TimeCapEndsTheRun) {
  RunConfig config;
  config.sim.max_time_s = 5.0;
  RunResult r = runNearest(testing::twoRooms(), {2.0, 5.0, 0.0}, config);
  EXPECT_EQ(r.termination, "timeout");
  EXPECT_GE(r.time_s, 5.0);
  EXPECT_LT(r.time_s, 5.1);
}

}  // namespace
}  // namespace gvdx
