// The generator and the soak behind `gvdx soak`, and CI's short soak.

#include "gvdx/bench/soak.h"

#include <gtest/gtest.h>

#include <set>

#include "../sim/test_maps.h"
#include "gvdx/common/error.h"
#include "gvdx/explore/registry.h"
#include "gvdx/io/sensor_profiles.h"
#include "gvdx/sim/coverage_bound.h"
#include "gvdx/sim/floor_plan.h"
#include "gvdx/sim/simulation.h"
#include "gvdx/sim/world.h"

namespace gvdx {
namespace {

TEST(FloorPlan, SameSeedGivesTheSamePlan) {
  std::mt19937_64 a(11), b(11);
  const FloorPlanOptions oa = randomFloorPlanOptions(a, 10, 60),
                         ob = randomFloorPlanOptions(b, 10, 60);
  EXPECT_EQ(generateFloorPlan(oa, 11).grid, generateFloorPlan(ob, 11).grid);
  EXPECT_NE(generateFloorPlan(oa, 11).grid, generateFloorPlan(oa, 12).grid);
}

TEST(FloorPlan, EveryStyleGivesAClosedPlanWithAFreeStart) {
  for (FloorPlanStyle style : {FloorPlanStyle::kRooms, FloorPlanStyle::kOffice,
                               FloorPlanStyle::kMaze, FloorPlanStyle::kHall})
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      FloorPlanOptions o;
      o.style = style;
      o.width_m = 10.0 + 5.0 * double(seed);
      o.height_m = 12.0;
      const FloorPlan plan = generateFloorPlan(o, seed);
      const GridGeometry& g = plan.grid.geometry();
      EXPECT_EQ(g.width(), int(std::lround(o.width_m / o.resolution_m)));
      for (int x = 0; x < g.width(); ++x) {
        EXPECT_EQ(plan.grid.at({x, 0}), kOccupied);
        EXPECT_EQ(plan.grid.at({x, g.height() - 1}), kOccupied);
      }
      for (int y = 0; y < g.height(); ++y) {
        EXPECT_EQ(plan.grid.at({0, y}), kOccupied);
        EXPECT_EQ(plan.grid.at({g.width() - 1, y}), kOccupied);
      }
      const World world(plan.grid);
      EXPECT_FALSE(world.discCollides(plan.start.position(), 0.45))
          << floorPlanStyleName(style) << " seed " << seed;
    }
}

TEST(FloorPlan, DoorsConnectTheRoomsOfABuilding) {
  // Without narrow doors and clutter, every room is reachable: the bound is (almost) 1.
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    FloorPlanOptions o;
    o.style = seed % 2 ? FloorPlanStyle::kRooms : FloorPlanStyle::kOffice;
    o.width_m = 30;
    o.height_m = 20;
    o.narrow_share = 0.0;
    o.clutter_per_100m2 = 0.0;
    const FloorPlan plan = generateFloorPlan(o, seed);
    const CoverageBound b =
        coverageBound(plan.grid, plan.start.position(), NavOptions{}, RobotOptions{}, 9.0);
    EXPECT_GE(b.bound, 0.995) << "seed " << seed;
  }
}

TEST(FloorPlan, HospitalPlanHasRoomsOffCorridors) {
  const FloorPlan plan = generateFloorPlan(hospitalFloorPlanOptions(140, 60), 1);
  EXPECT_EQ(plan.grid.width(), 1400);
  EXPECT_EQ(plan.grid.height(), 600);
  EXPECT_GT(plan.doors, 40);
}

TEST(FloorPlan, RejectsDegenerateOptions) {
  FloorPlanOptions o;
  o.width_m = 2.0;
  EXPECT_THROW(generateFloorPlan(o, 1), InputError);
  o = {};
  o.resolution_m = 0.0;
  EXPECT_THROW(generateFloorPlan(o, 1), InputError);
  o = {};
  o.door_min_m = 2.0;
  o.door_max_m = 1.0;
  EXPECT_THROW(generateFloorPlan(o, 1), InputError);
}

TEST(CoverageBound, GapNarrowerThanThePlannerAllowsLimitsTheBound) {
  // Room B behind a 0.3 m gap: the robot can see into B only through the gap.
  const OccupancyGrid truth = testing::boxWorld(100, 50, {{49, 0, 51, 22}, {49, 25, 51, 50}});
  const CoverageBound b = coverageBound(truth, {2.5, 2.5}, NavOptions{}, RobotOptions{}, 9.0);
  EXPECT_FALSE(b.allows());
  EXPECT_LT(b.bound, 0.99);
  EXPECT_GT(b.bound, 0.5);
  // With a 1 m door everything is observable.
  const CoverageBound open =
      coverageBound(testing::twoRooms(), {2.0, 5.0}, NavOptions{}, RobotOptions{}, 9.0);
  EXPECT_TRUE(open.allows());
  EXPECT_DOUBLE_EQ(open.bound, 1.0);
}

// The bound is the ground truth's under every sensor: a door only just wide enough for the robot
// is open to a noisy run too, so a run that stops in front of it is flagged.
TEST(CoverageBound, ADoorOnlyJustWideEnoughIsOpenUnderEverySensor) {
  const OccupancyGrid truth = testing::boxWorld(100, 50, {{49, 0, 51, 22}, {49, 27, 51, 50}});
  const CoverageBound ideal = coverageBoundFor(truth, {2.5, 2.5}, RunConfig{});
  for (const SensorProfile& profile : sensorProfiles()) {
    RunConfig config;
    applySensorProfile(config, profile.name);
    config.laser.range_max_m = RunConfig{}.laser.range_max_m;
    const CoverageBound b = coverageBoundFor(truth, {2.5, 2.5}, config);
    EXPECT_TRUE(b.allows()) << profile.name << ": " << b.bound;
    EXPECT_EQ(b.standable_cells, ideal.standable_cells) << profile.name;  // both rooms
  }
}

// The bound rule that `gvdx explore`, the bench and the soak share: only a "finished" more than
// 0.02 below the bound is an early stop.
TEST(CoverageBound, OnlyAFinishWellBelowTheBoundIsAnEarlyStop) {
  CoverageBound b;
  b.bound = 0.9;
  const auto judged = [&](const std::string& termination, double known) {
    RunResult r;
    r.termination = termination;
    r.known_coverage = known;
    judgeAgainstBound(r, b);
    return r;
  };
  EXPECT_EQ(judged("finished", 0.85).termination, "early_stop");
  EXPECT_TRUE(judged("finished", 0.85).stopped_below_bound);
  EXPECT_EQ(judged("finished", 0.89).termination, "finished");
  EXPECT_FALSE(judged("finished", 0.89).stopped_below_bound);
  EXPECT_EQ(judged("stuck", 0.1).termination, "stuck");
  EXPECT_EQ(judged("timeout", 0.1).termination, "timeout");
}

// The stuck rule's transit: the longest shortest path the robot can drive, around walls.
TEST(CoverageBound, LongestTransitFollowsThePathAroundAWall) {
  // An open 10 x 5 m box: corner to corner along 8-connected moves through the free space the
  // robot's centre reaches (0.18 m from each wall, 9.4 x 4.4 m): 9.4 + (sqrt(2) - 1) x 4.4.
  const CoverageBound open =
      coverageBound(testing::boxWorld(100, 50), {2.5, 2.5}, NavOptions{}, RobotOptions{}, 9.0);
  EXPECT_NEAR(open.longest_transit_m, 11.2, 0.3);
  // A 10 x 10 m box with a wall from the floor to 1 m below the ceiling in the middle: the
  // bottom corners are joined over its top only, twice 8.9 + (sqrt(2) - 1) x 4.4 m, and 0.6 m
  // around the wall's end.
  const CoverageBound u = coverageBound(testing::boxWorld(100, 100, {{49, 0, 51, 90}}), {2.5, 2.5},
                                        NavOptions{}, RobotOptions{}, 9.0);
  EXPECT_NEAR(u.longest_transit_m, 22.0, 0.6);
}

TEST(Soak, TheGvdRuleGivesAPlanWithLongCorridorsMoreTimeAndNeverLess) {
  SoakOptions o;                                                       // 600 s + 1.5 s per m^2
  EXPECT_DOUBLE_EQ(soakTimeCap(o, 400.0, 500.0, 0.3), 600.0 + 600.0);  // rule off
  o.time_cap_gvd_drives = 2.0;
  // A 20 x 20 m maze with 500 m of corridors: driving them twice at 0.3 m/s takes 3333 s.
  EXPECT_DOUBLE_EQ(soakTimeCap(o, 400.0, 500.0, 0.3), 600.0 + 2.0 * 500.0 / 0.3);
  // An open hall of the same size with 40 m of diagram keeps the area rule.
  EXPECT_DOUBLE_EQ(soakTimeCap(o, 400.0, 40.0, 0.3), 600.0 + 600.0);
}

TEST(Soak, TheStuckRuleAllowsTwoDrivesOfThePlansLongestTransit) {
  const SoakOptions o;  // two transits
  // A 29 x 30 m maze whose longest transit is 180 m: 2 x 180 m at 0.3 m/s.
  EXPECT_DOUBLE_EQ(soakStuckTime(o, 300.0, 29.0, 30.0, 180.0, 0.3), 2.0 * 180.0 / 0.3);
  // An open 30 x 30 m hall (42 m corner to corner) keeps its half perimeter.
  EXPECT_DOUBLE_EQ(soakStuckTime(o, 300.0, 30.0, 30.0, 42.0, 0.3), 2.0 * 60.0 / 0.3);
  // A small plan keeps the configuration's stuck time.
  EXPECT_DOUBLE_EQ(soakStuckTime(o, 300.0, 10.0, 10.0, 14.0, 0.3), 300.0);
}

// CI's short soak: every method, small plans, the ideal and the worst sensor. No crash, no
// collision, every run ends with a stated termination.
TEST(Soak, ShortSoakOfEveryMethodEndsCleanly) {
  SoakOptions o;
  o.maps = 4;
  o.seeds = 1;
  o.sensors = {"ideal", "worst"};
  o.min_side_m = 10.0;
  o.max_side_m = 16.0;
  o.jobs = 2;
  o.seed = 100;
  const SoakReport report = runSoak(o, RunConfig{});
  ASSERT_EQ(int(report.runs.size()), 4 * 2 * int(explorerNames().size()));
  std::set<std::string> methods;
  for (const SoakRun& r : report.runs) {
    methods.insert(r.method);
    EXPECT_TRUE(r.termination == "finished" || r.termination == "early_stop" ||
                r.termination == "timeout" || r.termination == "stuck")
        << r.method << " plan " << r.plan << ": " << r.termination << " " << r.error;
    EXPECT_EQ(r.collisions, 0) << r.method << " plan " << r.plan;
    EXPECT_GE(r.bound, 0.0);
    EXPECT_LE(r.coverage, 1.0);
    EXPECT_LE(r.coverage, r.known_coverage);  // a cell mapped free is known
    EXPECT_LE(r.known_coverage, 1.0);
  }
  EXPECT_EQ(methods.size(), explorerNames().size());
  EXPECT_FALSE(soakSummaryMarkdown(report).empty());
  EXPECT_EQ(soakJson(report)["runs"].size(), report.runs.size());
}

}  // namespace
}  // namespace gvdx
