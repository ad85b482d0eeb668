// StandingMap bounds its work to the box around the known cells; it must give exactly what the
// plain computation over the whole map gives (the reference below, the original algorithm).

#include "gvdx/frontier/standing.h"

#include <gtest/gtest.h>

#include <deque>
#include <random>

#include "../sim/test_maps.h"
#include "gvdx/grid/distance_transform.h"
#include "gvdx/grid/traversability.h"
#include "gvdx/gvd/gvd.h"
#include "gvdx/sim/laser.h"
#include "gvdx/sim/mapper.h"
#include "gvdx/sim/world.h"

namespace gvdx {
namespace {

// Distance transforms over the whole map, then a breadth-first flood from the robot, moving as
// the planner does (8-connected, no corner cut): per cell, kRefStanding and kRefReachable.
constexpr std::uint8_t kRefStanding = 1, kRefReachable = 2;
std::vector<std::uint8_t> referenceStanding(const OccupancyGrid& map, const Footprint& fp,
                                            Point2 robot_m) {
  const GridGeometry& g = map.geometry();
  std::vector<std::uint8_t> standing(g.cellCount(), 0);
  const Cell robot = g.cellOf(robot_m);
  if (!g.contains(robot)) return standing;
  std::vector<std::uint8_t> occupied(g.cellCount()), not_free(g.cellCount());
  for (std::size_t i = 0; i < occupied.size(); ++i) {
    occupied[i] = map.isOccupied(g.cellAt(i));
    not_free[i] = !map.isFree(g.cellAt(i));
  }
  const auto d2 = squaredDistanceTransform(g, occupied);
  const auto d2_not_free = squaredDistanceTransform(g, not_free);
  const Traversability rule(g, fp.radius_m, fp.inflation_m, robot);
  auto passable = [&](Cell c) {
    return g.contains(c) && (c == robot || map.isFree(c)) && rule.passable(c, d2[g.index(c)]);
  };
  const Cell moves[8] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};
  std::vector<std::uint8_t> seen(g.cellCount(), 0);
  std::deque<Cell> queue{robot};
  seen[g.index(robot)] = 1;
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop_front();
    standing[g.index(c)] =
        kRefReachable |
        (map.isFree(c) && !rule.inflated(d2_not_free[g.index(c)]) ? kRefStanding : 0);
    for (int k = 0; k < 8; ++k) {
      const Cell n = c + moves[k];
      if (!passable(n) || seen[g.index(n)]) continue;
      if (k >= 4 && (!passable({n.x, c.y}) || !passable({c.x, n.y}))) continue;
      seen[g.index(n)] = 1;
      queue.push_back(n);
    }
  }
  return standing;
}

// Compares cell by cell; returns how many cells stand, so callers can check the case was live.
std::size_t expectSameAsReference(const OccupancyGrid& map, const Footprint& fp, Point2 robot_m,
                                  const std::string& what) {
  StandingMap bounded;
  bounded.compute(map, fp, robot_m);
  const auto expect = referenceStanding(map, fp, robot_m);
  const GridGeometry& g = map.geometry();
  std::size_t differ = 0, unreached = 0, standing = 0;
  for (std::size_t i = 0; i < expect.size(); ++i) {
    differ += bounded.standing(i) != bool(expect[i] & kRefStanding);
    unreached += bounded.reachable(g.cellAt(i)) != bool(expect[i] & kRefReachable);
    standing += expect[i] & kRefStanding;
  }
  EXPECT_EQ(differ, 0u) << what;
  EXPECT_EQ(unreached, 0u) << what << ": cells reached differ";
  return standing;
}

// Random edits: rectangles of random cell values (unknown, free, occupied, and the uncertain
// values in between), anywhere including the map edges.
TEST(StandingMap, BoundedComputationEqualsTheWholeMapAfterRandomEdits) {
  std::mt19937_64 rng(11);
  const Footprint fp{0.18, 0.25};
  const std::int8_t values[] = {kUnknown, kUnknown, kFree, kFree, kFree, kOccupied, 10, 30, 70};
  std::size_t live = 0;
  for (int run = 0; run < 6; ++run) {
    const int w = 40 + int(rng() % 60), h = 30 + int(rng() % 60);
    OccupancyGrid map(GridGeometry(w, h, 0.05), kUnknown);
    for (int edit = 0; edit < 60; ++edit) {
      const int x0 = int(rng() % unsigned(w)), y0 = int(rng() % unsigned(h));
      const int x1 = std::min(w, x0 + 1 + int(rng() % 25)),
                y1 = std::min(h, y0 + 1 + int(rng() % 25));
      const std::int8_t v = values[rng() % std::size(values)];
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) map.at({x, y}) = v;
      // Mostly on a free cell (a few tries), else wherever the last try fell.
      Cell robot;
      for (int tries = 0; tries < 20; ++tries) {
        robot = {int(rng() % unsigned(w)), int(rng() % unsigned(h))};
        if (map.isFree(robot)) break;
      }
      const Point2 robot_m = map.geometry().centerOf(robot);
      live +=
          expectSameAsReference(map, fp, robot_m,
                                "run " + std::to_string(run) + " edit " + std::to_string(edit)) > 0;
    }
  }
  EXPECT_GT(live, 100u);  // most cases had standing cells to compare
}

// Maps as exploration builds them: the simulator's laser and mapper on rooms with doors, one
// scan at a time from seeded random free cells; after each, visit(map, the robot's position,
// the box the scan changed, the scan's number).
template <class Visit>
void buildMapScanByScan(std::uint64_t seed, int scans, Visit&& visit) {
  const OccupancyGrid truth = testing::roomsWithDoors();
  const World world(truth);
  const Laser laser(LaserOptions{});
  LogOddsMapper mapper(truth.geometry(), MapperOptions{});
  std::mt19937_64 rng(seed);
  const GridGeometry& g = truth.geometry();
  LaserScan scan;
  for (int k = 0; k < scans; ++k) {
    Cell c;
    do c = {int(rng() % unsigned(g.width())), int(rng() % unsigned(g.height()))};
    while (world.blocked(c));
    const Point2 p = g.centerOf(c);
    const Pose2 pose{p.x, p.y, double(rng() % 628) / 100.0};
    laser.scan(world, pose, rng, scan);
    const CellBox changed = mapper.integrate(pose, scan).box;
    visit(mapper.map(), p, changed, k);
  }
}

TEST(StandingMap, BoundedComputationEqualsTheWholeMapAsAMapIsBuilt) {
  std::size_t live = 0;
  buildMapScanByScan(5, 80, [&](const OccupancyGrid& map, Point2 robot, const CellBox&, int k) {
    live += expectSameAsReference(map, Footprint{}, robot, "scan " + std::to_string(k)) > 0;
  });
  EXPECT_GT(live, 40u);
}

// The gvd explorer's Gvd keeps, scan by scan, the squared distances of every cell to the
// nearest cell that is not free: given them, the standing map is the one it computes itself.
TEST(StandingMap, TheGvdsDistancesGiveTheSameStandingMap) {
  Gvd gvd;
  std::size_t live = 0;
  buildMapScanByScan(9, 60,
                     [&](const OccupancyGrid& map, Point2 robot, const CellBox& changed, int k) {
                       if (k == 0)
                         gvd.build(map);
                       else
                         gvd.update(map, changed);
                       StandingMap own, read;
                       own.compute(map, Footprint{}, robot);
                       read.compute(map, Footprint{}, robot, &gvd.sqDistances());
                       const GridGeometry& g = map.geometry();
                       std::size_t differ = 0, standing = 0;
                       for (std::size_t i = 0; i < g.cellCount(); ++i) {
                         differ += own.standing(i) != read.standing(i) ||
                                   own.reachable(g.cellAt(i)) != read.reachable(g.cellAt(i));
                         standing += own.standing(i);
                       }
                       EXPECT_EQ(differ, 0u) << "scan " << k;
                       live += standing > 0;
                     });
  EXPECT_GT(live, 30u);
}

}  // namespace
}  // namespace gvdx
