#include "gvdx/frontier/wavefront.h"

#include <cmath>

#include "gvdx/grid/cell_loops.h"

namespace gvdx {
namespace {

constexpr std::int32_t kFrontierGroup = 2;
// reachableFrontierCells' cell bits: free, unknown, and queued already.
constexpr std::uint8_t kFreeBit = 1, kUnknownBit = 2, kQueuedBit = 4;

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

// The flood reads the map's classes copied into an array padded with a border of cells that
// are neither free nor unknown (as cells beyond the map count for isFrontierCell), by index:
// no bounds test or classification per neighbour on the whole-map searches.
std::vector<Cell> WavefrontFrontierDetector::reachableFrontierCells(const OccupancyGrid& map,
                                                                    Cell robot) {
  const GridGeometry& g = map.geometry();
  const long w = g.width(), pw = w + 2;
  padded_.assign(std::size_t(pw * (g.height() + 2)), 0);
  const OccupancyThresholds classes;
  for (int y = 0; y < g.height(); ++y) {
    const std::int8_t* row = map.data().data() + std::size_t(y) * std::size_t(w);
    std::uint8_t* out = padded_.data() + (y + 1) * pw + 1;
    for (long x = 0; x < w; ++x) {
      const CellState state = classes.classify(row[x]);
      out[x] =
          state == CellState::kFree ? kFreeBit : (state == CellState::kUnknown ? kUnknownBit : 0);
    }
  }
  long offsets[8];
  for (int k = 0; k < 8; ++k) offsets[k] = kNeighbours8[k].y * pw + kNeighbours8[k].x;
  std::vector<Cell> frontier_cells;
  // The robot's cell joins, free or not (int32 indices, as the planners' cell indices).
  queue_.assign(1, std::int32_t((robot.y + 1) * pw + robot.x + 1));
  padded_[std::size_t(queue_[0])] |= kQueuedBit;
  for (std::size_t head = 0; head < queue_.size(); ++head) {
    const long c = queue_[head];
    const std::uint8_t* p = padded_.data() + c;
    // isFrontierCell: free, with an unknown 4-neighbour (kNeighbours8's first four).
    if ((*p & kFreeBit) &&
        ((p[offsets[0]] | p[offsets[1]] | p[offsets[2]] | p[offsets[3]]) & kUnknownBit))
      frontier_cells.push_back({int(c % pw) - 1, int(c / pw) - 1});
    for (long o : offsets) {
      std::uint8_t& n = padded_[std::size_t(c + o)];
      if ((n & (kFreeBit | kQueuedBit)) != kFreeBit) continue;
      n |= kQueuedBit;
      queue_.push_back(std::int32_t(c + o));
    }
  }
  return frontier_cells;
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

  const std::vector<Cell> frontier_cells = reachableFrontierCells(map, robot);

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
