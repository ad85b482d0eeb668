#include "gvdx/frontier/wavefront.h"

#include <cmath>
#include <deque>

#include "gvdx/grid/distance_transform.h"
#include "gvdx/grid/traversability.h"

namespace gvdx {
namespace {

constexpr Cell kNeighbours8[8] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1},
                                  {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};

// Breadth-first flood (8-connected) over cells accepted by pass, from seeds. Each cell is
// visited once per mark value; visit returns false to stop the flood.
template <class Pass, class Visit>
void flood(const GridGeometry& g, const std::vector<Cell>& seeds, std::vector<std::int32_t>& mark,
           std::int32_t value, Pass&& pass, Visit&& visit) {
  std::deque<Cell> queue;
  for (Cell s : seeds) {
    if (!g.contains(s) || mark[g.index(s)] == value || !pass(s)) continue;
    mark[g.index(s)] = value;
    queue.push_back(s);
  }
  while (!queue.empty()) {
    Cell c = queue.front();
    queue.pop_front();
    if (!visit(c)) return;
    for (Cell d : kNeighbours8) {
      Cell n = c + d;
      if (!g.contains(n)) continue;
      auto& m = mark[g.index(n)];
      if (m == value || !pass(n)) continue;
      m = value;
      queue.push_back(n);
    }
  }
}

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

// standing_ = free cells at least the inflation radius from anything not free, that the robot
// can reach from its cell moving as the planner does (gvdx/grid/traversability.h).
void WavefrontFrontierDetector::computeStanding(const OccupancyGrid& map, Cell robot) {
  const auto& g = map.geometry();
  std::vector<std::uint8_t> occupied(g.cellCount());
  for (std::size_t i = 0; i < occupied.size(); ++i) occupied[i] = map.isOccupied(g.cellAt(i));
  const auto d2 = squaredDistanceTransform(g, occupied);
  // A goal also keeps the inflation radius from unknown cells, which may hide a wall: it lies
  // in known free space, a little back from the frontier it observes.
  std::vector<std::uint8_t> not_free(g.cellCount());
  for (std::size_t i = 0; i < not_free.size(); ++i) not_free[i] = !map.isFree(g.cellAt(i));
  const auto d2_unknown = squaredDistanceTransform(g, not_free);
  const Traversability rule(g, footprint_.radius_m, footprint_.inflation_m, robot);
  auto passable = [&](Cell c) {
    return g.contains(c) && (c == robot || map.isFree(c)) && rule.passable(c, d2[g.index(c)]);
  };
  standing_.assign(g.cellCount(), 0);
  std::vector<std::uint8_t> reached(g.cellCount(), 0);
  std::deque<Cell> queue{robot};
  reached[g.index(robot)] = 1;
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop_front();
    const std::size_t i = g.index(c);
    standing_[i] = map.isFree(c) && !rule.inflated(d2_unknown[i]);
    for (int k = 0; k < 8; ++k) {
      const Cell n = c + kNeighbours8[k];
      if (!passable(n) || reached[g.index(n)]) continue;
      if (k >= 4 && (!passable({n.x, c.y}) || !passable({c.x, n.y}))) continue;  // no corner cut
      reached[g.index(n)] = 1;
      queue.push_back(n);
    }
  }
}

// Breadth-first from the frontier's cells through free space, at most goal_search_radius_m
// (in 8-connected steps) away: the first reachable standing cell is the goal.
bool WavefrontFrontierDetector::findGoal(const OccupancyGrid& map, Frontier& f,
                                         std::int32_t stamp) {
  const auto& g = map.geometry();
  const int max_steps = int(options_.goal_search_radius_m / g.resolution());
  std::deque<std::pair<Cell, int>> queue;
  for (Cell c : f.cells) {
    goal_marks_[g.index(c)] = stamp;
    queue.emplace_back(c, 0);
  }
  while (!queue.empty()) {
    auto [c, steps] = queue.front();
    queue.pop_front();
    if (standing_[g.index(c)]) {
      f.goal = c;
      f.goal_m = g.centerOf(c);
      return true;
    }
    if (steps >= max_steps) continue;
    for (Cell d : kNeighbours8) {
      Cell n = c + d;
      if (!g.contains(n) || goal_marks_[g.index(n)] == stamp || !map.isFree(n)) continue;
      goal_marks_[g.index(n)] = stamp;
      queue.emplace_back(n, steps + 1);
    }
  }
  return false;
}

std::vector<Frontier> WavefrontFrontierDetector::detect(const OccupancyGrid& map, Point2 robot_m) {
  const auto& g = map.geometry();
  std::vector<Frontier> out;
  const Cell robot = g.cellOf(robot_m);
  if (!g.contains(robot)) return out;
  computeStanding(map, robot);
  marks_.assign(g.cellCount(), 0);
  goal_marks_.assign(g.cellCount(), 0);

  // Frontier cells connected to the robot through known free space.
  std::vector<Cell> frontier_cells;
  flood(
      g, {robot}, marks_, kKnownFree, [&](Cell c) { return c == robot || map.isFree(c); },
      [&](Cell c) {
        if (isFrontierCell(map, c)) frontier_cells.push_back(c);
        return true;
      });

  // Group them 8-connected, drop short ones, and give each a reachable goal.
  const std::size_t min_cells =
      std::max<std::size_t>(1, std::size_t(std::ceil(options_.min_size_m / g.resolution() - 1e-9)));
  std::int32_t stamp = 1;
  for (Cell seed : frontier_cells) {
    if (marks_[g.index(seed)] == kFrontierGroup) continue;
    Frontier f;
    flood(
        g, {seed}, marks_, kFrontierGroup, [&](Cell c) { return isFrontierCell(map, c); },
        [&](Cell c) {
          f.cells.push_back(c);
          return true;
        });
    if (f.cells.size() < min_cells) continue;
    if (!findGoal(map, f, stamp++)) continue;  // nowhere to stand: seen through a narrow gap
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
