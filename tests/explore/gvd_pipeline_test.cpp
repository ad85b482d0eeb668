// The gvd explorer's pipeline pieces and presets, tested by what a user sees: which strategies a
// preset's runs use, what the cost function ranks first, which tour the global strategy takes.

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <set>
#include <string>

#include "../sim/test_maps.h"
#include "gvdx/explore/gvd/presets.h"
#include "gvdx/explore/gvd/strategies.h"
#include "gvdx/explore/registry.h"
#include "gvdx/sim/simulation.h"

namespace gvdx {
namespace {

RunResult explore(const std::string& method, const OccupancyGrid& truth, Pose2 start) {
  RunConfig config;
  config.sim.max_time_s = 900.0;
  Simulation sim(truth, config, {method, start, 1, true, {}});
  return sim.run();
}

TEST(GvdPaperPreset, UsesOnlyThePapersThreeStrategiesAndFinishes) {
  const std::set<std::string> papers = {"realtime_local", "local", "global"};
  for (const auto& [truth, start] : {std::pair{testing::twoRooms(), Pose2{2.0, 5.0, 0.0}},
                                     std::pair{testing::roomsWithDoors(), Pose2{1.5, 1.5, 0.0}}}) {
    const RunResult r = explore("gvd-paper", truth, start);
    EXPECT_EQ(r.termination, "finished");
    EXPECT_EQ(r.collisions, 0);
    EXPECT_GT(r.coverage, 0.9);
    EXPECT_GT(r.decisions, 0);
    for (const auto& [strategy, count] : r.strategies)
      EXPECT_TRUE(papers.contains(strategy)) << strategy << " x" << count;
  }
}

TEST(GvdPaperPreset, ExploresWithThePapersPoolingGvdToo) {
  RunConfig config;
  config.sim.max_time_s = 900.0;
  config.explorer.gvd_paper.gvd.engine = "pooling";
  Simulation sim(testing::twoRooms(), config, {"gvd-paper", {2.0, 5.0, 0.0}, 1, true, {}});
  const RunResult r = sim.run();
  // The pooling diagram is fragmented (pooling.h): its pieces that the GVD path does not connect
  // leave frontiers out of reach, and the paper's run ends when the sets are empty, with
  // frontiers left in plain sight: an early stop. Measured here: 0.61 (exact engine: finished
  // at 1.00).
  EXPECT_EQ(r.termination, "early_stop");
  EXPECT_FALSE(r.frontiers_left.empty());
  EXPECT_EQ(r.collisions, 0);
  EXPECT_GT(r.coverage, 0.3);
  EXPECT_GT(r.profile.stages().count("gvd_update"), 0u);
}

// Without a blacklist gvd-paper retries a goal behind a gap narrower than the robot until the
// stuck rule (FailureModes.FrontierBehindAGapNarrowerThanTheRobotIsNotRetriedForever); with the
// blacklist policy on, the same preset finishes.
TEST(GvdPaperPreset, FinishesBehindAGapNarrowerThanTheRobotWithTheBlacklist) {
  const OccupancyGrid truth = testing::boxWorld(100, 50, {{49, 0, 51, 22}, {49, 25, 51, 50}});
  RunConfig config;
  config.sim.max_time_s = 1200.0;
  config.explorer.gvd_paper.blacklist.enabled = true;
  Simulation sim(truth, config, {"gvd-paper", {2.5, 2.5, 0.0}, 1, true, {}});
  const RunResult r = sim.run();
  EXPECT_EQ(r.termination, "finished");
  EXPECT_EQ(r.collisions, 0);
}

TEST(GvdPaperPreset, ReportsItsOwnMethodName) {
  ExplorerConfig config;
  EXPECT_EQ(makeExplorer("gvd-paper", config, {0.18, 0.28}, 1)->name(), "gvd-paper");
  EXPECT_EQ(makeExplorer("gvd", config, {0.18, 0.28}, 1)->name(), "gvd");
}

TEST(AssignmentCost, InCellsGammaWeighsUnknownCellsAgainstCellsOfPath) {
  // 2 m of path against 1 m^2 of unknown (100 cells at 0.1 m): in cells C = 20 - 2 x 100 = -180
  // cells = -18 m; in metres with gamma 0.5 per m^2, C = 2 - 0.5 = 1.5 m.
  GvdCostOptions cells;
  cells.units = "cells";
  cells.gamma = 2.0;
  EXPECT_NEAR(AssignmentCost(cells, 0.1)(2.0, 1.0, 0.0), -18.0, 1e-9);
  GvdCostOptions metres;
  EXPECT_NEAR(AssignmentCost(metres, 0.1)(2.0, 1.0, 0.0), 1.5, 1e-9);
  // Below lambda the gain does not count (the real-time local strategy).
  EXPECT_NEAR(AssignmentCost(cells, 0.1)(2.0, 1.0, 1e9), 2.0, 1e-9);
}

TEST(LowestCost, TheLocalStrategyTakesAFarFrontierWithMuchMoreGain) {
  std::vector<GvdCandidate> set(2);
  set[0].cost_m = 1.0;  // near, little gain
  set[0].gain_m2 = 0.1;
  set[1].cost_m = 6.0;  // far, a whole unknown room beyond it
  set[1].gain_m2 = 3.0;
  const auto none = [](const GvdCandidate&) { return 0.0; };
  GvdCostOptions paper = gvdPaperPreset().cost;
  EXPECT_EQ(lowestCost(set, AssignmentCost(paper, 0.1), 0.0, none), 1u);
  EXPECT_EQ(lowestCost(set, AssignmentCost(paper, 0.1), 1e9, none), 0u);  // real-time: nearest
}

// Every cluster is entered exactly once on an open tour, so rewarding each frontier's gain
// cannot change which order is shortest: with and without the reward the colony returns the
// same tour on instances it solves exactly.
TEST(GlobalTour, TheFrontierRewardKeepsTheShortestOrder) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(0.0, 20.0), gain(0.0, 3.0);
  GvdCostOptions cost;
  cost.gamma = 5.0;
  const AssignmentCost c(cost, 0.1);
  for (int instance = 0; instance < 20; ++instance) {
    std::vector<GvdCandidate> candidates(7);
    const Point2 robot{coord(rng), coord(rng)};
    for (GvdCandidate& k : candidates) {
      k.f.position = {coord(rng), coord(rng)};
      k.cost_m = distance(robot, k.f.position);
      k.gain_m2 = gain(rng);
    }
    GvdGlobalOptions plain, rewarded;
    plain.cluster_radius_m = rewarded.cluster_radius_m = 0.0;
    rewarded.frontier_reward = true;
    std::vector<Point2> tour_plain, tour_rewarded;
    const std::size_t a =
        GlobalTour(plain, 1e9, 1).solve(candidates, robot, c, nullptr, {0.18, 0.28}, tour_plain);
    const std::size_t b = GlobalTour(rewarded, 1e9, 1)
                              .solve(candidates, robot, c, nullptr, {0.18, 0.28}, tour_rewarded);
    EXPECT_EQ(a, b) << instance;
    EXPECT_EQ(tour_plain, tour_rewarded) << instance;
  }
}

}  // namespace
}  // namespace gvdx
