// The failure modes users of the popular ROS explorers report (docs/reliability.md), one named
// test each, on constructed maps, for every method in explorerNames(): a method added to the
// registry joins every test here automatically.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "../sim/test_maps.h"
#include "gvdx/explore/registry.h"
#include "gvdx/io/sensor_profiles.h"
#include "gvdx/sim/coverage_bound.h"
#include "gvdx/sim/floor_plan.h"
#include "gvdx/sim/navigation.h"
#include "gvdx/sim/simulation.h"
#include "gvdx/sim/world.h"

namespace gvdx {
namespace {

using testing::boxWorld;

// (nearest failed DoesNotFinishEarlyInASmallMaze until main's de9ba1e: one failed goal
// blacklisted the last frontier, and nothing near it changed to lift the entry.)

std::string describeRun(const RunResult& r) {
  return r.termination + " at t=" + std::to_string(r.time_s) + " s, coverage " +
         std::to_string(r.coverage) + ", known " + std::to_string(r.known_coverage) +
         ", frontiers left " + std::to_string(r.frontiers_left.size()) + ", decisions " +
         std::to_string(r.decisions) + ", goals " + std::to_string(r.goals.size()) + ", failed " +
         std::to_string(r.goals_failed);
}

class FailureModes : public ::testing::TestWithParam<std::string> {
 protected:
  RunResult run(const OccupancyGrid& truth, Pose2 start, RunConfig config = {},
                std::uint64_t seed = 1) {
    if (config.sim.max_time_s == SimOptions{}.max_time_s) config.sim.max_time_s = 1500.0;
    Simulation sim(truth, config, {GetParam(), start, seed, true, {}});
    RunResult r = sim.run();
    // Whatever else a test checks: the run ends for a stated reason and never hits anything.
    EXPECT_TRUE(r.termination == "finished" || r.termination == "early_stop" ||
                r.termination == "timeout" || r.termination == "stuck")
        << r.termination;
    EXPECT_EQ(r.collisions, 0);
    return r;
  }
  // Finished, or for the RRT detectors, which sample frontiers and keep only points with enough
  // unknown area around, an early stop that leaves only the unseen sides of a few posts.
  void expectFinishes(const RunResult& r) const {
    if (methodOfPreset(GetParam()) == "rrt" && r.termination == "early_stop")
      EXPECT_GE(r.known_coverage, 0.99) << describeRun(r);
    else
      EXPECT_EQ(r.termination, "finished") << describeRun(r);
  }
};

// A serpentine of 1.2 m corridors: almost everything is out of sight from the start, so a
// method that gives up while unknown space is reachable stops far below full coverage.
OccupancyGrid serpentine() {
  std::vector<CellBox> walls;
  for (int k = 0; k < 5; ++k) {
    const int x = 14 + 14 * k;
    if (k % 2 == 0)
      walls.push_back({x, 0, x + 2, 60});  // open at the top
    else
      walls.push_back({x, 20, x + 2, 80});  // open at the bottom
  }
  return boxWorld(90, 80, walls);
}

TEST_P(FailureModes, DoesNotFinishWhileReachableUnknownSpaceRemains) {
  const OccupancyGrid truth = serpentine();
  const Pose2 start{0.7, 0.7, std::numbers::pi / 2};
  ASSERT_TRUE(coverageBound(truth, start.position(), NavOptions{}, RobotOptions{}, 9.0).allows());
  const RunResult r = run(truth, start);
  EXPECT_EQ(r.termination, "finished") << describeRun(r);
  EXPECT_GE(r.coverage, 0.99) << describeRun(r);
}

TEST_P(FailureModes, DoesNotFinishEarlyInASmallMaze) {
  FloorPlanOptions o;
  o.style = FloorPlanStyle::kMaze;
  o.width_m = 11.5;
  o.height_m = 10.0;
  o.maze_cell_m = 1.5;
  o.narrow_share = 0.0;
  o.clutter_per_100m2 = 0.0;
  const FloorPlan plan = generateFloorPlan(o, 5);
  ASSERT_TRUE(
      coverageBound(plan.grid, plan.start.position(), NavOptions{}, RobotOptions{}, 9.0).allows());
  const RunResult r = run(plan.grid, plan.start);
  EXPECT_EQ(r.termination, "finished") << describeRun(r);
  EXPECT_GE(r.coverage, 0.99) << describeRun(r);
}

// Room B is seen through a 0.3 m gap (narrower than the 0.36 m robot) and has no other way in.
TEST_P(FailureModes, FrontierBehindAGapNarrowerThanTheRobotIsNotRetriedForever) {
  const OccupancyGrid truth = boxWorld(100, 50, {{49, 0, 51, 22}, {49, 25, 51, 50}});
  RunConfig config;
  config.sim.max_time_s = 1200.0;
  const RunResult r = run(truth, {2.5, 2.5, 0.0}, config);
  EXPECT_EQ(r.collisions, 0) << describeRun(r);
  if (GetParam() == "gvd-paper") {
    // The paper has no blacklist: the failed goal is the cheapest again at once, until the stuck
    // rule ends the run (GvdPaperPreset.FinishesBehindAGapNarrowerThanTheRobotWithTheBlacklist).
    EXPECT_EQ(r.termination, "stuck") << describeRun(r);
    EXPECT_GT(r.goals_failed, 100) << describeRun(r);
    return;
  }
  EXPECT_EQ(r.termination, "finished") << describeRun(r);
  EXPECT_LE(r.goals_failed, 10) << describeRun(r);
  EXPECT_LE(r.decisions, 80) << describeRun(r);
  EXPECT_LT(r.time_s, 900.0) << describeRun(r);
}

// Room B's only door is 0.5 m wide: the 0.36 m robot fits, but only inside a 0.15 m planner
// margin (as a cautious costmap has). Goals keep the margin; passing through it is allowed.
TEST_P(FailureModes, DoorTheRobotFitsOnlyInsideTheMarginIsPassed) {
  OccupancyGrid truth = boxWorld(100, 50, {{49, 0, 51, 50}});
  for (int y = 22; y < 27; ++y) truth.at({49, y}) = truth.at({50, y}) = kFree;
  RunConfig config;
  config.nav.inflation_margin_m = 0.15;
  const Pose2 start{2.5, 2.5, 0.0};
  ASSERT_TRUE(coverageBound(truth, start.position(), config.nav, config.robot, 9.0).allows());
  NavOptions strict = config.nav;
  strict.margin_lethal = true;
  ASSERT_FALSE(coverageBound(truth, start.position(), strict, config.robot, 9.0).allows());
  const RunResult r = run(truth, start, config);
  EXPECT_EQ(r.termination, "finished") << describeRun(r);
  EXPECT_GE(r.coverage, 0.99) << describeRun(r);
}

// The upper half is seen through a 0.3 m window right above the start, but the only way in
// is a detour of about 20 m round the end of the wall.
TEST_P(FailureModes, FrontierReachableOnlyByALongDetourIsExplored) {
  const OccupancyGrid truth = boxWorld(120, 60, {{0, 29, 10, 31}, {13, 29, 108, 31}});
  const Pose2 start{1.15, 1.5, std::numbers::pi / 2};
  ASSERT_TRUE(coverageBound(truth, start.position(), NavOptions{}, RobotOptions{}, 9.0).allows());
  const RunResult r = run(truth, start);
  EXPECT_EQ(r.termination, "finished") << describeRun(r);
  EXPECT_GE(r.coverage, 0.99) << describeRun(r);
  EXPECT_LE(r.goals_failed, 10) << describeRun(r);
}

// Narrow corridors (0.7 m) and alcoves: most frontier cells touch a wall. Every goal must
// leave the robot the navigation's clearance from every obstacle the explorer knew of when it
// chose the goal (a wall still unknown then cannot count against it), and lie in known free
// space.
TEST_P(FailureModes, GoalsKeepTheInflationClearanceFromWalls) {
  std::vector<CellBox> walls;
  for (int k = 0; k < 6; ++k) walls.push_back({10 + 9 * k, 20, 12 + 9 * k, 59});  // 0.7 m slots
  walls.push_back({64, 0, 66, 40});
  const OccupancyGrid truth = boxWorld(80, 60, walls);
  RunConfig config;
  config.sim.max_time_s = 1500.0;
  Simulation sim(truth, config, {GetParam(), {3.0, 1.5, 0.0}, 1, true, {}});
  int goals = 0;
  std::vector<std::string> not_free, bad;
  sim.setDecisionObserver([&](const DecisionContext& ctx, const Decision& d) {
    if (d.kind != Decision::Kind::kGoal) return;
    ++goals;
    GridPlanner planner(config.nav, config.robot);
    planner.setMap(ctx.map, CellBox::of(ctx.map.geometry()));
    const Cell c = ctx.map.geometry().cellOf(d.goal);
    const std::string where = "t=" + std::to_string(ctx.time_s) + " goal (" +
                              std::to_string(d.goal.x) + ", " + std::to_string(d.goal.y) + ")";
    if (!ctx.map.geometry().contains(c) || ctx.map.at(c) != kFree)
      not_free.push_back(where);
    else if (!planner.standable(c))
      bad.push_back(where);
  });
  const RunResult r = sim.run();
  EXPECT_EQ(r.collisions, 0);
  EXPECT_EQ(r.termination, "finished") << describeRun(r);
  EXPECT_GT(goals, 3);
  EXPECT_TRUE(not_free.empty()) << not_free.size() << " goals not known free, first "
                                << not_free.front();
  if (GetParam() == "gvd-paper") {
    // The paper's goals are GVD nodes of any radius (its standability policy is off): some lie
    // nearer a wall than the inflation radius, and the navigator copes or fails them.
    EXPECT_FALSE(bad.empty());
    return;
  }
  EXPECT_TRUE(bad.empty()) << bad.size() << " of " << goals
                           << " goals closer than the inflation radius ("
                           << config.nav.inflationRadius(config.robot)
                           << " m) to a known obstacle or not known free, first: " << bad.front();
}

// The robot starts in the middle of a 30 m corridor: two equal frontiers, one at each end.
// Going one way, then the other is two switches; ping-pong is many.
TEST_P(FailureModes, EqualFrontiersOnOppositeSidesDoNotCausePingPong) {
  const OccupancyGrid truth = boxWorld(300, 16);
  const Pose2 start{15.0, 0.8, std::numbers::pi / 2};
  const RunResult r = run(truth, start);
  EXPECT_EQ(r.termination, "finished") << describeRun(r);
  EXPECT_GE(r.coverage, 0.99) << describeRun(r);
  int switches = 0, side = 0;
  for (Point2 g : r.goals) {
    const int s = g.x < start.x - 1.0 ? -1 : (g.x > start.x + 1.0 ? 1 : 0);
    if (s != 0 && side != 0 && s != side) ++switches;
    if (s != 0) side = s;
  }
  EXPECT_LE(switches, 2) << describeRun(r);
}

// Like a SLAM map (gmapping, cartographer): the grid the explorer gets covers only what has
// been seen plus a margin, so it grows, and its origin moves whenever it grows left or down.
// The robot is teleported to each goal; what it sees is the ground truth in a 4 m disc.
class GrowingMap {
 public:
  explicit GrowingMap(const OccupancyGrid& truth)
      : truth_(truth), world_(truth), seen_(truth.geometry().cellCount(), 0) {}

  void sense(Point2 p) {
    const GridGeometry& g = truth_.geometry();
    for (int k = 0; k < 720; ++k) {
      const double a = 2.0 * std::numbers::pi * k / 720.0;
      Point2 q = g.toGrid(p);
      for (int n = 0; n < 80; ++n) {
        q = {q.x + 0.5 * std::cos(a), q.y + 0.5 * std::sin(a)};
        const Cell c{int(std::floor(q.x)), int(std::floor(q.y))};
        if (!g.contains(c)) break;
        seen_[g.index(c)] = 1;
        if (world_.blocked(c)) break;
      }
    }
  }

  // The published map: the bounding box of what was seen, plus 1 m, in 1 m steps.
  OccupancyGrid publish() const {
    const GridGeometry& g = truth_.geometry();
    CellBox box{g.width(), g.height(), 0, 0};
    for (std::size_t i = 0; i < seen_.size(); ++i)
      if (seen_[i]) box.extend(g.cellAt(i));
    const int step = 10;
    const int x0 = (box.x0 / step - 1) * step, y0 = (box.y0 / step - 1) * step;
    const int x1 = (box.x1 / step + 2) * step, y1 = (box.y1 / step + 2) * step;
    const Point2 origin = g.toWorld({double(x0), double(y0)});
    OccupancyGrid out(GridGeometry(x1 - x0, y1 - y0, g.resolution(), origin), kUnknown);
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        const Cell c{x, y};
        if (g.contains(c) && seen_[g.index(c)])
          out.at({x - x0, y - y0}) = world_.blocked(c) ? kOccupied : kFree;
      }
    return out;
  }

 private:
  const OccupancyGrid& truth_;
  World world_;
  std::vector<std::uint8_t> seen_;
};

TEST_P(FailureModes, MapThatGrowsAndShiftsItsOriginKeepsBeingExplored) {
  const OccupancyGrid truth =
      boxWorld(160, 120, {{40, 0, 42, 50}, {40, 70, 42, 120}, {100, 30, 160, 32}});
  RunConfig config;
  auto explorer = makeExplorer(GetParam(), config.explorer, config.footprint(), 1);
  GrowingMap growing(truth);
  Pose2 robot{7.0, 6.0, 0.0};
  growing.sense(robot.position());
  OccupancyGrid map = growing.publish();
  const Point2 first_origin = map.geometry().origin();
  explorer->observe(map, {CellBox::of(map.geometry()), nullptr, true}, robot, 0.0, nullptr);
  int geometry_changes = 0, decisions = 0;
  bool finished = false;
  DecisionReason reason = DecisionReason::kStart;
  std::optional<Point2> previous;
  for (double t = 0.0; decisions < 300; t += 1.0) {
    const Decision d = explorer->decide({map, robot, t, reason, previous}, nullptr);
    ++decisions;
    if (d.kind == Decision::Kind::kFinished) {
      finished = true;
      break;
    }
    if (d.kind == Decision::Kind::kGoal) {
      const Cell c = map.geometry().cellOf(d.goal);
      ASSERT_TRUE(map.geometry().contains(c)) << "goal outside the current map";
      ASSERT_EQ(map.at(c), kFree) << "goal not in known free space";
      robot = {d.goal.x, d.goal.y, d.goal_yaw.value_or(robot.yaw)};
      previous = d.goal;
    }
    reason = DecisionReason::kGoalReached;
    growing.sense(robot.position());
    OccupancyGrid next = growing.publish();
    MapChange change;
    if (next.geometry() == map.geometry()) {
      std::vector<std::size_t> cells;
      for (std::size_t i = 0; i < next.geometry().cellCount(); ++i)
        if (next[i] != map[i]) {
          cells.push_back(i);
          change.box.extend(next.geometry().cellAt(i));
        }
      map = std::move(next);
      change.cells = &cells;
      if (explorer->observe(map, change, robot, t, nullptr)) reason = DecisionReason::kRequested;
    } else {
      ++geometry_changes;
      map = std::move(next);
      change.box = CellBox::of(map.geometry());
      change.geometry_changed = true;
      if (explorer->observe(map, change, robot, t, nullptr)) reason = DecisionReason::kRequested;
    }
  }
  EXPECT_TRUE(finished) << decisions << " decisions";
  EXPECT_GE(geometry_changes, 2);
  EXPECT_LT(map.geometry().origin().x, first_origin.x);  // it grew to the left: origin moved
  // Everything reachable got seen: count the truth's free cells the last map knows as free.
  World world(truth);
  const std::size_t reachable = world.setCoverageStart({7.0, 6.0});
  std::size_t known = 0;
  for (std::size_t i = 0; i < truth.geometry().cellCount(); ++i) {
    if (!world.countsForCoverage(i)) continue;
    const Point2 p = truth.geometry().centerOf(truth.geometry().cellAt(i));
    const Cell c = map.geometry().cellOf(p);
    known += map.geometry().contains(c) && map.at(c) == kFree;
  }
  EXPECT_GE(double(known) / double(reachable), 0.99);
}

// With range noise the mapper marks many free cells right in front of walls occupied (a hit
// 2 cm short lands in the free cell), which coverage does not count; what the explorer must
// not do is stop while cells are still unknown, nor chase frontiers that flicker beside walls
// (before the mapper's hysteresis, nearest decided three times as often as without noise).
TEST_P(FailureModes, LaserNoiseNeitherCrashesNorStopsExploration) {
  const OccupancyGrid truth = testing::twoRooms();
  RunConfig config;
  config.sim.max_time_s = 1500.0;
  const RunResult clean = run(truth, {2.0, 5.0, 0.0}, config, 7);
  config.laser.noise_stddev_m = 0.02;  // a TiM561's statistical error is about 0.02 m
  Simulation sim(truth, config, {GetParam(), {2.0, 5.0, 0.0}, 7, true, {}});
  const RunResult r = sim.run();
  EXPECT_EQ(r.collisions, 0);
  EXPECT_EQ(r.termination, "finished") << describeRun(r);
  EXPECT_LE(r.decisions, clean.decisions * 3 / 2 + 5) << "without noise " << clean.decisions;
  EXPECT_GE(sim.knownCoverage(), 0.99) << "reachable free cells still unknown; " << describeRun(r);
  EXPECT_GE(r.coverage, 0.90) << describeRun(r);
}

// Single-cell posts (0.1 m, like chair legs) scattered through both rooms: the laser sees them
// as isolated obstacle cells; they must neither be hit nor stop the exploration.
TEST_P(FailureModes, IsolatedObstacleCellsAreAvoidedAndExploredAround) {
  OccupancyGrid truth = testing::twoRooms();
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> xy(5, 94);
  for (int k = 0; k < 25; ++k) {
    const Cell c{xy(rng), xy(rng)};
    if (std::abs(c.x - 20) + std::abs(c.y - 50) > 8 && (c.x < 45 || c.x > 55))
      truth.at(c) = kOccupied;
  }
  const RunResult r = run(truth, {2.0, 5.0, 0.0});
  expectFinishes(r);
  EXPECT_GE(r.coverage, 0.98) << describeRun(r);
}

// A cheap lidar and SLAM at their worst (config/sensors/worst.yaml: 0.1 m + 1 % of range of
// noise, a tenth of the returns lost, 0.05 m of pose jitter): every method still maps both rooms
// and says finished only when nothing reachable is left.
TEST_P(FailureModes, WithTheWorstSensorExploresBothRoomsAndFinishes) {
  RunConfig config;
  applySensorProfile(config, "worst");
  const RunResult r = run(testing::twoRooms(), {2.0, 5.0, 0.0}, config);
  expectFinishes(r);
  EXPECT_GE(r.known_coverage, 0.99) << describeRun(r);
}

// SLAM drift and frequent loop closures on top of the worst sensor: the mapper's pose drifts
// by 3 cm per metre driven (and 0.5 degrees) and a loop closure every 8 s on average snaps it
// back and publishes the map of every scan at its true pose, moving what was mapped since the
// last closure by several cm and about a degree (docs/simulator.md, "Map corrections"; the runs
// last 10 to 60 s, so closures must come often). Every method absorbs the changing map and
// still finishes both rooms.
TEST_P(FailureModes, WithMapCorrectionsExploresBothRoomsAndFinishes) {
  RunConfig config;
  applySensorProfile(config, "worst");
  config.localization.drift_m_per_m = 0.03;
  config.localization.drift_deg_per_m = 0.5;
  config.localization.correction_interval_s = 8.0;
  const RunResult r = run(testing::twoRooms(), {2.0, 5.0, 0.0}, config);
  EXPECT_GE(r.map_corrections, 1) << describeRun(r);
  expectFinishes(r);
  EXPECT_GE(r.known_coverage, 0.99) << describeRun(r);
}

// SLAM drift far beyond the clearance, no loop closure to take it back: 5 cm per metre driven
// and 1 degree, so that after the first few metres the walls near the robot stand off by more
// than the 0.32 m the 1 m door leaves on either side of it. Navigation and the explorer work on
// the believed pose, which agrees with the map around the robot, and the robot drives the
// commands from its true pose: no step is refused, and with a 3 m laser the explorer must cross
// the door to see the second room. (With navigation and explorer on the true pose every method
// had refused steps, and seven of ten never crossed it.)
TEST_P(FailureModes, UnderDriftBeyondTheClearanceNeverHitsAWall) {
  RunConfig config;
  config.localization.drift_m_per_m = 0.05;
  config.localization.drift_deg_per_m = 1.0;
  config.localization.correction_interval_s = 1e9;
  config.laser.range_max_m = 3.0;  // the second room is seen only from inside it
  config.sim.max_time_s = 600.0;
  const OccupancyGrid truth = testing::twoRooms();
  std::size_t right_room_steps = 0;
  Simulation sim(truth, config, {GetParam(), {2.0, 5.0, 0.0}, 1, true, {}});
  sim.setStepObserver(
      [&](const SimulatedTeam& team, int, bool) { right_room_steps += team.pose(0).x > 5.5; });
  const RunResult r = sim.run();
  EXPECT_EQ(r.collisions, 0) << describeRun(r);
  EXPECT_EQ(r.map_corrections, 0);
  EXPECT_GT(right_room_steps, 0u) << describeRun(r);
}

INSTANTIATE_TEST_SUITE_P(EveryMethod, FailureModes, ::testing::ValuesIn(explorerNames()),
                         testing::MethodTestName{});

}  // namespace
}  // namespace gvdx
