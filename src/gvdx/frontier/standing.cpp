#include "gvdx/frontier/standing.h"

#include <deque>

#include "gvdx/grid/distance_transform.h"

namespace gvdx {
namespace {

constexpr Cell kNeighbours8[8] = {{1, 0}, {-1, 0}, {0, 1},  {0, -1},
                                  {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};

}  // namespace

void StandingMap::compute(const OccupancyGrid& map, const Footprint& footprint, Point2 robot_m) {
  const GridGeometry& g = map.geometry();
  geometry_ = g;
  std::vector<std::uint8_t> occupied(g.cellCount());
  for (std::size_t i = 0; i < occupied.size(); ++i) occupied[i] = map.isOccupied(g.cellAt(i));
  const auto d2 = squaredDistanceTransform(g, occupied);
  const double need = footprint.inflation_m / g.resolution();
  const float need2 = float(need * need);
  std::vector<std::uint8_t> safe(g.cellCount());
  for (std::size_t i = 0; i < d2.size(); ++i) safe[i] = d2[i] >= need2 && map.isFree(g.cellAt(i));

  // Keep the safe cells the robot can reach from its cell.
  standing_.assign(g.cellCount(), 0);
  const Cell robot = g.cellOf(robot_m);
  if (!g.contains(robot)) return;
  const double escape = 2.0 * need;
  auto pass = [&](Cell c) {
    return safe[g.index(c)] || c == robot ||
           (map.isFree(c) && double(squaredNorm(c - robot)) <= escape * escape);
  };
  std::vector<std::uint8_t> seen(g.cellCount(), 0);
  std::deque<Cell> queue{robot};
  seen[g.index(robot)] = 1;
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop_front();
    standing_[g.index(c)] = safe[g.index(c)];
    for (Cell d : kNeighbours8) {
      const Cell n = c + d;
      if (!g.contains(n) || seen[g.index(n)] || !pass(n)) continue;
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
