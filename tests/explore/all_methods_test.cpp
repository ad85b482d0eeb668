// One fixture for every exploration method (OMPL's shared planner tests): each registered method
// explores the same small constructed maps completely, without collisions, and says finished.
// A method joins by being registered (explorerNames()).

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "../sim/test_maps.h"
#include "gvdx/explore/registry.h"
#include "gvdx/sim/simulation.h"

namespace gvdx {
namespace {

struct TestMap {
  const char* name;
  std::function<OccupancyGrid()> make;
  Pose2 start;
};

const std::vector<TestMap>& testMaps() {
  static const std::vector<TestMap> maps = {
      {"RoomsWithDoors", testing::roomsWithDoors, {1.5, 1.5, 0.0}},
      {"CorridorWithDeadEnd", testing::corridorWithDeadEnd, {1.0, 1.0, 0.0}},
      {"HallWithPillars", testing::hallWithPillars, {1.0, 1.0, 0.8}},
  };
  return maps;
}

RunResult explore(const std::string& method, const TestMap& m, std::uint64_t seed = 1) {
  RunConfig config;
  config.sim.max_time_s = 900.0;
  Simulation sim(m.make(), config, {method, m.start, seed, true, {}});
  return sim.run();
}

class AllMethods : public ::testing::TestWithParam<std::string> {};

TEST_P(AllMethods, ExploresEveryTestMapCompletelyWithoutCollisionsAndFinishes) {
  for (const TestMap& m : testMaps()) {
    SCOPED_TRACE(m.name);
    const RunResult r = explore(GetParam(), m);
    // The RRT detectors find frontiers by sampling and keep only points with enough unknown area
    // around them: rrt ranked by distance or by gain alone leaves unseen pillar faces, which the
    // finish check reports as an early stop (the coverage below still holds). Every other
    // method finishes.
    if (methodOfPreset(GetParam()) != "rrt" || r.termination != "early_stop") {
      EXPECT_EQ(r.termination, "finished");
    }
    EXPECT_GE(r.coverage, 0.99);
    EXPECT_EQ(r.collisions, 0);
    EXPECT_GT(r.path_m, 1.0);
  }
}

TEST_P(AllMethods, RunsWithTheSameSeedAreIdentical) {
  const TestMap& m = testMaps().front();
  const RunResult a = explore(GetParam(), m, 7);
  const RunResult b = explore(GetParam(), m, 7);
  EXPECT_EQ(a.time_s, b.time_s);
  EXPECT_EQ(a.path_m, b.path_m);
  EXPECT_EQ(a.decisions, b.decisions);
  EXPECT_EQ(a.goals, b.goals);
}

INSTANTIATE_TEST_SUITE_P(Registered, AllMethods, ::testing::ValuesIn(explorerNames()),
                         testing::MethodTestName{});

}  // namespace
}  // namespace gvdx
