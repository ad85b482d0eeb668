#include "gvdx/sim/coverage_bound.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "gvdx/grid/cell_loops.h"
#include "gvdx/grid/shortest_paths.h"
#include "gvdx/sim/simulation.h"
#include "gvdx/sim/world.h"

namespace gvdx {

namespace {

// The double sweep of CoverageBound::longest_transit_m.
double longestTransit_m(const GridGeometry& g, const std::vector<std::uint8_t>& reached) {
  const auto farthest = [&](std::size_t source) {
    const std::vector<double> dist = shortestPaths(g, reached, source);
    std::size_t far = source;
    for (std::size_t i = 0; i < dist.size(); ++i)
      if (std::isfinite(dist[i]) && dist[i] > dist[far]) far = i;
    return std::pair{far, dist[far]};
  };
  const auto first = std::find(reached.begin(), reached.end(), std::uint8_t(1));
  if (first == reached.end()) return 0.0;
  return farthest(farthest(std::size_t(first - reached.begin())).first).second;
}

}  // namespace

RobotReach robotReach(const World& world, Point2 start, const NavOptions& nav,
                      const RobotOptions& robot) {
  const GridGeometry& g = world.geometry();
  // The planner's own passability test on the ground truth (everything not free is an obstacle).
  OccupancyGrid binary(g, kFree);
  for (std::size_t i = 0; i < g.cellCount(); ++i)
    if (world.blocked(g.cellAt(i))) binary[i] = kOccupied;
  GridPlanner planner(nav, robot);
  planner.setMap(binary, CellBox::of(g));

  RobotReach out;
  out.reached.assign(g.cellCount(), 0);
  out.standable.assign(g.cellCount(), 0);
  std::vector<Cell> seeds;
  const int r = int(std::ceil(nav.inflationRadius(robot) / g.resolution())) + 2;
  forEachCellInSquare(g.cellOf(start), r, [&](Cell c) {
    if (g.contains(c) && world.countsForCoverage(g.index(c)) && planner.passable(c))
      seeds.push_back(c);
  });
  auto step = [&](Cell from, Cell n) {
    if (from == n) return true;  // a seed, chosen above
    if (!planner.passable(n) || world.blocked(n)) return false;
    // Diagonal steps need both side cells passable, as the planner's (traversability.h).
    return from.x == n.x || from.y == n.y ||
           (planner.passable({n.x, from.y}) && planner.passable({from.x, n.y}));
  };
  floodCells(g, seeds, out.reached, std::uint8_t(1), step, [&](Cell c) {
    if (planner.standable(c)) {
      out.standable[g.index(c)] = 1;
      ++out.standable_cells;
    }
    return true;
  });
  return out;
}

CoverageBound coverageBound(const OccupancyGrid& truth, Point2 start, const NavOptions& nav,
                            const RobotOptions& robot, double sight_m) {
  const GridGeometry& g = truth.geometry();
  World world(truth);
  CoverageBound out;
  out.counted_cells = world.setCoverageStart(start);
  if (out.counted_cells == 0) return out;
  // Where the robot looks from: the reachable cells it may also stand on.
  const RobotReach reach = robotReach(world, start, nav, robot);
  const std::vector<std::uint8_t>& standable = reach.standable;
  out.standable_cells = reach.standable_cells;
  out.longest_transit_m = longestTransit_m(g, reach.reached);

  // Observable: standable, or joined to a standable cell by a free straight ray.
  constexpr int kRays = 360;
  std::vector<Point2> dirs(kRays);
  for (int k = 0; k < kRays; ++k) {
    const double a = 2.0 * std::numbers::pi * k / kRays;
    dirs[std::size_t(k)] = {0.5 * std::cos(a), 0.5 * std::sin(a)};  // half-cell steps
  }
  const int steps = int(std::ceil(2.0 * sight_m / g.resolution()));
  for (std::size_t i = 0; i < g.cellCount(); ++i) {
    if (!world.countsForCoverage(i)) continue;
    if (standable[i]) {
      ++out.observable_cells;
      continue;
    }
    const Cell c = g.cellAt(i);
    bool seen = false;
    for (int k = 0; k < kRays && !seen; ++k) {
      double x = c.x + 0.5, y = c.y + 0.5;
      for (int n = 0; n < steps; ++n) {
        x += dirs[std::size_t(k)].x;
        y += dirs[std::size_t(k)].y;
        const Cell m{int(std::floor(x)), int(std::floor(y))};
        if (world.blocked(m)) break;
        if (standable[g.index(m)]) {
          seen = true;
          break;
        }
      }
    }
    out.observable_cells += std::size_t(seen);
  }
  out.bound = double(out.observable_cells) / double(out.counted_cells);
  return out;
}

bool noisySensor(const RunConfig& config) {
  return config.laser.noisy() || config.laser.dropsReturns() || config.localization.jitters();
}

void judgeAgainstBound(RunResult& result, const CoverageBound& bound) {
  if (result.termination != "finished" || !bound.stoppedShort(result.known_coverage)) return;
  result.termination = "early_stop";
  result.stopped_below_bound = true;
}

CoverageBound coverageBoundFor(const OccupancyGrid& truth, Point2 start, const RunConfig& config) {
  return coverageBound(truth, start, config.nav, config.robot, 0.9 * config.laser.range_max_m);
}

}  // namespace gvdx
