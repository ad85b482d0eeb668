#include "gvdx/frontier/wavefront.h"

#include <cmath>

#include "gvdx/grid/cell_loops.h"

namespace gvdx {
namespace {

constexpr std::int32_t kKnownFree = 1, kFrontierGroup = 2;

}  // namespace

void FrontierOptions::visit(OptionVisitor& v) {
  v.field("min_size_m", min_size_m, "frontiers shorter than this are ignored [m]", kNonNegative);
  v.field("goal_search_radius_m", goal_search_radius_m,
          "how far from a frontier the robot may stand to observe it [m]", kPositive);
}

bool WavefrontFrontierDetector::isFrontierCell(const OccupancyGrid& map, Cell cell) {
  if (!map.isFree(cell)) return false;
  const auto& g = map.geometry();
  for (int k = 0; k < 4; ++k) {
    Cell n = cell + kNeighbours8[k];
    if (g.contains(n) && map.isUnknown(n)) return true;
  }
  return false;
}

std::vector<Frontier> WavefrontFrontierDetector::detect(const OccupancyGrid& map, Point2 robot_m,
                                                        const GoalFilter& rejected) {
  const auto& g = map.geometry();
  std::vector<Frontier> out;
  unstandable_.clear();
  const Cell robot = g.cellOf(robot_m);
  if (!g.contains(robot)) return out;
  standing_.compute(map, footprint_, robot_m);
  marks_.assign(g.cellCount(), 0);

  // Frontier cells connected to the robot through known free space.
  std::vector<Cell> frontier_cells;
  floodCells(
      g, {robot}, marks_, kKnownFree, [&](Cell, Cell c) { return c == robot || map.isFree(c); },
      [&](Cell c) {
        if (isFrontierCell(map, c)) frontier_cells.push_back(c);
        return true;
      });

  // Group them 8-connected, drop short ones, and give each a reachable goal.
  const std::size_t min_cells =
      std::max<std::size_t>(1, std::size_t(std::ceil(options_.min_size_m / g.resolution() - 1e-9)));
  const int max_goal_steps = int(options_.goal_search_radius_m / g.resolution());
  for (Cell seed : frontier_cells) {
    if (marks_[g.index(seed)] == kFrontierGroup) continue;
    Frontier f;
    floodCells(
        g, {seed}, marks_, kFrontierGroup, [&](Cell, Cell c) { return isFrontierCell(map, c); },
        [&](Cell c) {
          f.cells.push_back(c);
          return true;
        });
    if (f.cells.size() < min_cells) continue;
    // The goal (standing.h): a second try after a blacklisted one stands somewhere else; a
    // frontier with nowhere to stand was seen through a gap the robot does not fit.
    const auto goal = standing_.goal(
        map, f.cells, max_goal_steps,
        rejected ? [&](Cell c) { return rejected(g.centerOf(c)); } : std::function<bool(Cell)>{});
    if (!goal) {
      unstandable_.push_back(std::move(f.cells));
      continue;
    }
    f.goal = *goal;
    f.goal_m = g.centerOf(*goal);
    Point2 sum{};
    f.min_distance_m = std::numeric_limits<double>::infinity();
    for (Cell c : f.cells) {
      Point2 p = g.centerOf(c);
      sum = sum + p;
      f.min_distance_m = std::min(f.min_distance_m, distance(p, robot_m));
    }
    f.centroid_m = (1.0 / double(f.cells.size())) * sum;
    f.size_m = double(f.cells.size()) * g.resolution();
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace gvdx
