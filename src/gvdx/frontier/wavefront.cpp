#include "gvdx/frontier/wavefront.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "gvdx/common/parallel.h"
#include "gvdx/frontier/enclosed_unknown.h"
#include "gvdx/grid/cell_loops.h"

namespace gvdx {
namespace {

constexpr std::int32_t kFrontierGroup = 2;
// floodFromRobot's cell bits: free, unknown, and queued already.
constexpr std::uint8_t kFreeBit = 1, kUnknownBit = 2, kQueuedBit = 4;

// The frontier of cells with its goal, centroid, size and distance from the robot.
Frontier withGoal(const OccupancyGrid& map, Point2 robot_m, std::vector<Cell> cells, Cell goal) {
  const GridGeometry& g = map.geometry();
  Frontier f;
  f.cells = std::move(cells);
  f.goal = goal;
  f.goal_m = g.centerOf(goal);
  Point2 sum{};
  f.min_distance_m = std::numeric_limits<double>::infinity();
  for (Cell c : f.cells) {
    Point2 p = g.centerOf(c);
    sum = sum + p;
    f.min_distance_m = std::min(f.min_distance_m, distance(p, robot_m));
  }
  f.centroid_m = (1.0 / double(f.cells.size())) * sum;
  f.size_m = double(f.cells.size()) * g.resolution();
  return f;
}

}  // namespace

void FrontierOptions::visit(OptionVisitor& v) {
  v.field("min_size_m", min_size_m, "frontiers shorter than this are ignored [m]", kNonNegative);
  v.field("goal_search_radius_m", goal_search_radius_m,
          "how far from a frontier the robot may stand to observe it [m]", kPositive);
  v.field("max_enclosed_unknown_m2", max_enclosed_unknown_m2,
          "frontiers onto closed unknown regions this small are ignored (0: none) [m^2]",
          {0.0, 4.0});
  v.field("search_threads", search_threads,
          "threads of a search on 2^16 cells or more: its standing map and its flood side by "
          "side (the same frontiers on 1 or 2)",
          {1, 2});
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
// no bounds test or classification per neighbour on the whole-map searches. First in, first
// out, so the queue holds the cells by their step counts from the robot: level_ends_ marks
// where each count's run ends, for steps(), at one comparison per cell.
void WavefrontFrontierDetector::floodFromRobot(const OccupancyGrid& map, Cell robot) {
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
  frontier_cells_.clear();
  // The robot's cell joins, free or not (int32 indices, as the planners' cell indices).
  queue_.assign(1, std::int32_t((robot.y + 1) * pw + robot.x + 1));
  padded_[std::size_t(queue_[0])] |= kQueuedBit;
  level_ends_.clear();
  std::size_t level_end = 1;
  for (std::size_t head = 0; head < queue_.size(); ++head) {
    if (head == level_end) {
      level_ends_.push_back(level_end);
      level_end = queue_.size();
    }
    const long c = queue_[head];
    const std::uint8_t* p = padded_.data() + c;
    // isFrontierCell: free, with an unknown 4-neighbour (kNeighbours8's first four).
    if ((*p & kFreeBit) &&
        ((p[offsets[0]] | p[offsets[1]] | p[offsets[2]] | p[offsets[3]]) & kUnknownBit))
      frontier_cells_.push_back({int(c % pw) - 1, int(c / pw) - 1});
    for (long o : offsets) {
      std::uint8_t& n = padded_[std::size_t(c + o)];
      if ((n & (kFreeBit | kQueuedBit)) != kFreeBit) continue;
      n |= kQueuedBit;
      queue_.push_back(std::int32_t(c + o));
    }
  }
  level_ends_.push_back(queue_.size());
}

float WavefrontFrontierDetector::steps(Cell cell) const {
  const GridGeometry& g = scanned_map_.geometry();
  if (level_ends_.empty() || !g.contains(cell))  // no flood (the robot was off the map)
    return std::numeric_limits<float>::infinity();
  const std::size_t pw = std::size_t(g.width()) + 2;
  if (!steps_valid_) {
    padded_steps_.assign(pw * std::size_t(g.height() + 2), std::numeric_limits<float>::infinity());
    std::size_t begin = 0;
    for (std::size_t level = 0; level < level_ends_.size(); ++level) {
      for (std::size_t k = begin; k < level_ends_[level]; ++k)
        padded_steps_[std::size_t(queue_[k])] = float(level);
      begin = level_ends_[level];
    }
    steps_valid_ = true;
  }
  return padded_steps_[std::size_t(cell.y + 1) * pw + std::size_t(cell.x + 1)];
}

std::vector<Frontier> WavefrontFrontierDetector::detect(const OccupancyGrid& map, Point2 robot_m,
                                                        const GoalFilter& rejected) {
  return detect(map, robot_m, rejected, options_.min_size_m);
}

std::vector<Frontier> WavefrontFrontierDetector::detect(const OccupancyGrid& map, Point2 robot_m,
                                                        const GoalFilter& rejected,
                                                        double min_size_m,
                                                        const std::vector<std::int32_t>* sq) {
  const auto& g = map.geometry();
  std::vector<Frontier> out;
  unstandable_.clear();
  const Cell robot = g.cellOf(robot_m);
  if (!(robot == scanned_robot_) || !(map == scanned_map_)) {
    scanned_map_ = map;
    scanned_robot_ = robot;
    steps_valid_ = false;
    level_ends_.clear();
    frontier_cells_.clear();
    if (!g.contains(robot)) return out;  // the standing map stays the last one
    // The two read the map and write apart: side by side, the wait of the longer. On a small
    // map (the pocket searches' 8 m windows) a thread's start costs more than it saves.
    constexpr std::size_t kSplitCells = std::size_t(1) << 16;
    const int threads = g.cellCount() >= kSplitCells ? options_.search_threads : 1;
    forEachOnThreads(2, threads, [&](std::size_t part) {
      if (part == 0)
        standing_.compute(map, footprint_, robot_m, sq);
      else
        floodFromRobot(map, robot);
    });
  }
  if (!g.contains(robot)) return out;
  marks_.assign(g.cellCount(), 0);

  // Group them 8-connected, drop short ones, and give each a reachable goal.
  const std::size_t min_cells =
      std::max<std::size_t>(1, std::size_t(std::ceil(min_size_m / g.resolution() - 1e-9)));
  const int max_goal_steps = int(options_.goal_search_radius_m / g.resolution());
  const int enclosed_cells = enclosedCells(options_.max_enclosed_unknown_m2, g.resolution());
  for (Cell seed : frontier_cells_) {
    if (marks_[g.index(seed)] == kFrontierGroup) continue;
    std::vector<Cell> cells;
    floodCells(
        g, {seed}, marks_, kFrontierGroup, [&](Cell, Cell c) { return isFrontierCell(map, c); },
        [&](Cell c) {
          cells.push_back(c);
          return true;
        });
    if (cells.size() < min_cells) continue;
    if (enclosed_cells > 0 && enclosedUnknown(map, unknownSide(map, cells), enclosed_cells))
      continue;
    // The goal (standing.h): a second try after a blacklisted one stands somewhere else; a
    // frontier with nowhere to stand was seen through a gap the robot does not fit.
    const auto goal = standing_.goal(
        map, cells, max_goal_steps,
        rejected ? [&](Cell c) { return rejected(g.centerOf(c)); } : std::function<bool(Cell)>{});
    if (!goal) {
      unstandable_.push_back(std::move(cells));
      continue;
    }
    out.push_back(withGoal(map, robot_m, std::move(cells), *goal));
  }
  return out;
}

}  // namespace gvdx
