#include "gvdx/frontier/standing.h"

#include <deque>

#include "gvdx/grid/distance_transform.h"
#include "gvdx/grid/traversability.h"

namespace gvdx {
namespace {

constexpr Cell kNeighbours8[8] = {{1, 0}, {-1, 0}, {0, 1},  {0, -1},
                                  {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};

}  // namespace

// Standing cells are free cells at least the inflation radius from anything not free (unknown
// cells may hide a wall), reachable from the robot's cell moving as the planner does
// (gvdx/grid/traversability.h): a goal the explorer finds here is one the planner can reach.
void StandingMap::compute(const OccupancyGrid& map, const Footprint& footprint, Point2 robot_m) {
  const GridGeometry& g = map.geometry();
  geometry_ = g;
  standing_.assign(g.cellCount(), 0);
  const Cell robot = g.cellOf(robot_m);
  if (!g.contains(robot)) return;
  std::vector<std::uint8_t> occupied(g.cellCount()), not_free(g.cellCount());
  for (std::size_t i = 0; i < occupied.size(); ++i) {
    occupied[i] = map.isOccupied(g.cellAt(i));
    not_free[i] = !map.isFree(g.cellAt(i));
  }
  const auto d2 = squaredDistanceTransform(g, occupied);
  const auto d2_not_free = squaredDistanceTransform(g, not_free);
  const Traversability rule(g, footprint.radius_m, footprint.inflation_m, robot);
  auto passable = [&](Cell c) {
    return g.contains(c) && (c == robot || map.isFree(c)) && rule.passable(c, d2[g.index(c)]);
  };
  std::vector<std::uint8_t> seen(g.cellCount(), 0);
  std::deque<Cell> queue{robot};
  seen[g.index(robot)] = 1;
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop_front();
    const std::size_t i = g.index(c);
    standing_[i] = map.isFree(c) && !rule.inflated(d2_not_free[i]);
    for (int k = 0; k < 8; ++k) {
      const Cell n = c + kNeighbours8[k];
      if (!passable(n) || seen[g.index(n)]) continue;
      if (k >= 4 && (!passable({n.x, c.y}) || !passable({c.x, n.y}))) continue;  // no corner cut
      seen[g.index(n)] = 1;
      queue.push_back(n);
    }
  }
}

std::optional<Cell> StandingMap::nearest(const OccupancyGrid& map, const std::vector<Cell>& seeds,
                                         int max_steps, bool through_unknown) {
  const GridGeometry& g = geometry_;
  if (!(map.geometry() == g) || standing_.empty()) return std::nullopt;
  if (marks_.size() != g.cellCount()) {
    marks_.assign(g.cellCount(), 0);
    stamp_ = 0;
  }
  ++stamp_;
  auto open = [&](Cell c) { return map.isFree(c) || (through_unknown && map.isUnknown(c)); };
  std::deque<std::pair<Cell, int>> queue;
  for (Cell s : seeds) {
    if (!g.contains(s) || marks_[g.index(s)] == stamp_) continue;
    marks_[g.index(s)] = stamp_;
    queue.emplace_back(s, 0);
  }
  while (!queue.empty()) {
    auto [c, steps] = queue.front();
    queue.pop_front();
    if (standing_[g.index(c)]) return c;
    if (steps >= max_steps) continue;
    for (Cell d : kNeighbours8) {
      const Cell n = c + d;
      if (!g.contains(n) || marks_[g.index(n)] == stamp_ || !open(n)) continue;
      marks_[g.index(n)] = stamp_;
      queue.emplace_back(n, steps + 1);
    }
  }
  return std::nullopt;
}

}  // namespace gvdx
