#include "gvdx/frontier/standing.h"

#include <deque>
#include <limits>

#include "gvdx/grid/cell_loops.h"
#include "gvdx/grid/distance_transform.h"
#include "gvdx/grid/traversability.h"

namespace gvdx {

namespace {

constexpr std::uint8_t kPassable = 1, kSeen = 2;  // compute()'s flood: the bits of passable_

// The box of the known cells and the robot's.
CellBox knownBox(const OccupancyGrid& map, Cell robot) {
  const GridGeometry& g = map.geometry();
  const OccupancyThresholds classes;
  CellBox known{robot.x, robot.y, robot.x + 1, robot.y + 1};
  for (int y = 0; y < g.height(); ++y) {
    const std::int8_t* row = map.data().data() + std::size_t(y) * std::size_t(g.width());
    int x0 = 0, x1 = g.width();
    while (x0 < x1 && classes.classify(row[x0]) == CellState::kUnknown) ++x0;
    while (x1 > x0 && classes.classify(row[x1 - 1]) == CellState::kUnknown) --x1;
    if (x0 < x1) known.unite({x0, y, x1, y + 1});
  }
  return known;
}

// Marks kSeen on the cells of passable (rows of `width`, with a border of zeros) the robot at
// `start` reaches moving as the planner does: 8-connected, a diagonal step only where both cells
// beside it are passable. Such a step's two side cells are then a 4-connected way to the same
// cell, so the cells reached are the 4-connected ones, and a scanline fill finds them: a run of
// a row at a time, one byte read per cell in order, where a breadth-first flood read eight
// scattered neighbours per cell (it was most of compute()'s time on a 200 m map).
void markReachable(std::vector<std::uint8_t>& passable, long width, long start,
                   std::vector<long>& stack) {
  const auto open = [&](long i) {
    return (passable[std::size_t(i)] & (kPassable | kSeen)) == kPassable;
  };
  // The robot's own cell may lie inside the inflation (traversability.h): the fill starts from
  // its passable 4-neighbours.
  passable[std::size_t(start)] |= kSeen;
  stack.clear();
  for (const long step : {1L, -1L, width, -width})
    if (open(start + step)) stack.push_back(start + step);
  while (!stack.empty()) {
    const long seed = stack.back();
    stack.pop_back();
    if (!open(seed)) continue;
    long left = seed, right = seed;
    while (open(left - 1)) --left;
    while (open(right + 1)) ++right;
    for (long i = left; i <= right; ++i) passable[std::size_t(i)] |= kSeen;
    // One seed per run of open cells above and below the span.
    for (const long row : {-width, width}) {
      bool in_run = false;
      for (long i = left + row; i <= right + row; ++i) {
        const bool o = open(i);
        if (o && !in_run) stack.push_back(i);
        in_run = o;
      }
    }
  }
}

}  // namespace

// Standing cells are free cells at least the inflation radius from anything not free (unknown
// cells may hide a wall), reachable from the robot's cell moving as the planner does
// (gvdx/grid/traversability.h): a goal the explorer finds here is one the planner can reach.
//
// Only the box around the known cells (and the robot) can hold standing or passable cells, so
// the work is bounded to it: the distance transforms run on it grown by one cell, whose ring is
// all unknown. That gives every cell of the box its exact distances: every occupied cell lies in
// the box, and any not-free cell beyond the ring is farther from a box cell than the ring cell
// on the way to it (no farther along either axis, nearer along one).
void StandingMap::compute(const OccupancyGrid& map, const Footprint& footprint, Point2 robot_m,
                          const std::vector<std::int32_t>* sq_distances_to_not_free) {
  const GridGeometry& g = map.geometry();
  if (sq_distances_to_not_free && sq_distances_to_not_free->size() != g.cellCount())
    sq_distances_to_not_free = nullptr;  // not of this map: computed here
  geometry_ = g;
  standing_.assign(g.cellCount(), 0);
  const Cell robot = g.cellOf(robot_m);
  if (!g.contains(robot)) return;
  const OccupancyThresholds classes;
  const CellBox box = knownBox(map, robot).grown(1).clippedTo(g);
  // Distances over box; the flood also reads passable, laid out over box with a zero border so
  // that it needs no bounds checks.
  const int bw = box.width(), bh = box.height(), pw = bw + 2;
  const GridGeometry sub(bw, bh, g.resolution());
  std::vector<std::uint8_t>& occupied = occupied_;
  std::vector<std::uint8_t>& not_free = not_free_;
  occupied.resize(sub.cellCount());
  not_free.resize(sub.cellCount());
  for (int y = 0; y < bh; ++y)
    for (int x = 0; x < bw; ++x) {
      const CellState state = classes.classify(map.at({box.x0 + x, box.y0 + y}));
      occupied[sub.index({x, y})] = state == CellState::kOccupied;
      not_free[sub.index({x, y})] = state != CellState::kFree;
    }
  squaredDistanceTransform(sub, occupied, d2_);
  if (!sq_distances_to_not_free) squaredDistanceTransform(sub, not_free, d2_not_free_);
  const std::vector<float>& d2 = d2_;
  // The squared distance to the nearest not-free cell of box cell (x, y), sub index i.
  const auto d2NotFree = [&](int x, int y, std::size_t i) {
    return sq_distances_to_not_free
               ? float((*sq_distances_to_not_free)[g.index({box.x0 + x, box.y0 + y})])
               : d2_not_free_[i];
  };
  const Traversability rule(g, footprint.radius_m, footprint.inflation_m, robot,
                            footprint.margin_lethal);
  std::vector<std::uint8_t>& passable = passable_;
  passable.assign(std::size_t(pw) * std::size_t(bh + 2), 0);
  for (int y = 0; y < bh; ++y)
    for (int x = 0; x < bw; ++x) {
      const Cell c{box.x0 + x, box.y0 + y};
      const std::size_t i = sub.index({x, y});
      passable[std::size_t(y + 1) * std::size_t(pw) + std::size_t(x + 1)] =
          (c == robot || !not_free[i]) && rule.passable(c, d2[i]) ? kPassable : 0;
    }
  auto padded = [&](Cell c) { return long(c.y - box.y0 + 1) * pw + long(c.x - box.x0 + 1); };
  markReachable(passable, pw, padded(robot), queue_);
  // The reached cells' kinds, row by row (the flood's padded indices would need a division each
  // to give the cell).
  for (int y = 0; y < bh; ++y)
    for (int x = 0; x < bw; ++x) {
      if (!(passable[std::size_t(y + 1) * std::size_t(pw) + std::size_t(x + 1)] & kSeen)) continue;
      const std::size_t i = sub.index({x, y});
      standing_[g.index({box.x0 + x, box.y0 + y})] =
          kReachable |
          (not_free[i] ? 0
                       : std::uint8_t((rule.inflated(d2NotFree(x, y, i)) ? 0 : kStanding) |
                                      (rule.inflated(d2[i]) ? 0 : kBesideUnknown)));
    }
}

namespace {

// Breadth-first from seeds through the cells open() accepts, within max_steps; rank(cell) < 0
// passes a cell by, else the first cell of the lowest rank met is the answer, and a rank-0 one
// ends the search at once.
template <class Open, class Rank>
std::optional<Cell> firstBestRanked(const GridGeometry& g, std::vector<std::int32_t>& marks,
                                    std::int32_t stamp, const std::vector<Cell>& seeds,
                                    int max_steps, Open&& open, Rank&& rank) {
  std::deque<std::pair<Cell, int>> queue;
  for (Cell s : seeds) {
    if (!g.contains(s) || marks[g.index(s)] == stamp) continue;
    marks[g.index(s)] = stamp;
    queue.emplace_back(s, 0);
  }
  std::optional<Cell> best;
  int best_rank = std::numeric_limits<int>::max();
  while (!queue.empty()) {
    auto [c, steps] = queue.front();
    queue.pop_front();
    const int r = rank(c);
    if (r >= 0 && r < best_rank) {
      best = c;
      best_rank = r;
      if (r == 0) break;
    }
    if (steps >= max_steps) continue;
    for (Cell d : kNeighbours8) {
      const Cell n = c + d;
      if (!g.contains(n) || marks[g.index(n)] == stamp || !open(n)) continue;
      marks[g.index(n)] = stamp;
      queue.emplace_back(n, steps + 1);
    }
  }
  return best;
}

}  // namespace

bool StandingMap::startSearch(const OccupancyGrid& map) {
  if (!(map.geometry() == geometry_) || standing_.empty()) return false;
  if (marks_.size() != geometry_.cellCount()) {
    marks_.assign(geometry_.cellCount(), 0);
    stamp_ = 0;
  }
  ++stamp_;
  return true;
}

std::optional<Cell> StandingMap::nearest(const OccupancyGrid& map, const std::vector<Cell>& seeds,
                                         int max_steps, bool through_unknown) {
  if (!startSearch(map)) return std::nullopt;
  return firstBestRanked(
      geometry_, marks_, stamp_, seeds, max_steps,
      [&](Cell c) { return map.isFree(c) || (through_unknown && map.isUnknown(c)); },
      [&](Cell c) { return standing_[geometry_.index(c)] & kStanding ? 0 : -1; });
}

std::optional<Cell> StandingMap::goal(const OccupancyGrid& map, const std::vector<Cell>& seeds,
                                      int max_steps, const std::function<bool(Cell)>& rejected) {
  if (!startSearch(map)) return std::nullopt;
  return firstBestRanked(
      geometry_, marks_, stamp_, seeds, max_steps, [&](Cell c) { return map.isFree(c); },
      [&](Cell c) {
        const std::uint8_t kind = standing_[geometry_.index(c)];
        if (!kind) return -1;
        const int refused = rejected && rejected(c) ? 2 : 0;
        return refused + ((kind & kStanding) ? 0 : 1);
      });
}

}  // namespace gvdx
