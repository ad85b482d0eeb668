#include "gvdx/frontier/view_pose.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "gvdx/grid/cell_loops.h"
#include "gvdx/grid/ray.h"

namespace gvdx {

void ViewPoseOptions::visit(OptionVisitor& v) {
  v.field("range_m", range_m, "the farthest unknown cell a view pose is credited with seeing [m]",
          {1e-3, 20.0});
  v.field("depth_m", depth_m,
          "a frontier's targets are the unknown cells this far (Chebyshev, at least one cell) "
          "from its cells [m]",
          {1e-3, 2.0});
  v.field("stride_cells", stride_cells, "pitch of the lattice of candidate view poses [cells]",
          {1, 100});
  v.field("max_targets", max_targets, "a frontier's unknown neighbours are thinned to this many",
          {1, 100000});
  v.field("min_visible", min_visible,
          "a view pose must see at least this many of them (more than max_targets: never)",
          {1, 100000});
}

bool lineOfSight(const OccupancyGrid& map, Cell from, Cell to) {
  const Point2 a{from.x + 0.5, from.y + 0.5}, b{to.x + 0.5, to.y + 0.5};
  const double length = distance(a, b);
  if (length < 1e-9) return true;
  bool seen = false;
  traverseRay(a, (1.0 / length) * (b - a), length, [&](Cell c, double) {
    if (c == to) {
      seen = true;
      return false;
    }
    return c == from || (map.geometry().contains(c) && !map.isOccupied(c));
  });
  return seen;
}

namespace {

bool rowOrder(Cell a, Cell b) {
  return a.y != b.y ? a.y < b.y : a.x < b.x;
}

// The unknown cells within depth_cells (Chebyshev) of the frontier cells, each once, in row
// order, thinned evenly to max_targets.
std::vector<Cell> targetsOf(const OccupancyGrid& map, const std::vector<Cell>& frontier_cells,
                            int depth_cells, int max_targets) {
  const GridGeometry& g = map.geometry();
  std::vector<Cell> all;
  for (Cell c : frontier_cells)
    forEachCellInSquare(c, depth_cells, [&](Cell n) {
      if (g.contains(n) && map.isUnknown(n)) all.push_back(n);
    });
  std::sort(all.begin(), all.end(), rowOrder);
  all.erase(std::unique(all.begin(), all.end()), all.end());
  if (int(all.size()) <= max_targets) return all;
  std::vector<Cell> thinned;
  const double step = double(all.size()) / double(max_targets);
  for (int k = 0; k < max_targets; ++k) thinned.push_back(all[std::size_t(k * step)]);
  return thinned;
}

}  // namespace

std::vector<std::vector<Cell>> splitIntoTiles(const std::vector<Cell>& cells, int tile_cells) {
  if (cells.empty()) return {};
  Cell corner = cells.front();  // tiles start at the cells' lowest x and y
  for (Cell c : cells) corner = {std::min(corner.x, c.x), std::min(corner.y, c.y)};
  const auto tileOf = [&](Cell c) {
    return Cell{(c.x - corner.x) / tile_cells, (c.y - corner.y) / tile_cells};
  };
  std::vector<Cell> sorted = cells;
  std::stable_sort(sorted.begin(), sorted.end(),
                   [&](Cell a, Cell b) { return rowOrder(tileOf(a), tileOf(b)); });
  std::vector<std::vector<Cell>> tiles;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    if (i == 0 || tileOf(sorted[i]) != tileOf(sorted[i - 1])) tiles.emplace_back();
    tiles.back().push_back(sorted[i]);
  }
  return tiles;
}

std::optional<ViewPose> bestViewPose(const OccupancyGrid& map, const StandingMap& standing,
                                     const std::vector<Cell>& frontier_cells,
                                     const ViewPoseOptions& options,
                                     const std::function<bool(Cell)>& rejected) {
  const GridGeometry& g = map.geometry();
  const int depth_cells = int(std::floor(options.depth_m / g.resolution() + 1e-9));
  const std::vector<Cell> targets =
      targetsOf(map, frontier_cells, std::max(1, depth_cells), options.max_targets);
  if (targets.empty() || int(targets.size()) < options.min_visible) return std::nullopt;
  const double range_cells = options.range_m / g.resolution();
  CellBox box = CellBox{targets[0].x, targets[0].y, targets[0].x + 1, targets[0].y + 1};
  for (Cell t : targets) box.unite({t.x, t.y, t.x + 1, t.y + 1});
  box = box.grown(g.cellsCeil(options.range_m)).clippedTo(g);
  const int stride = options.stride_cells;
  auto onLattice = [&](int v) { return (v % stride + stride) % stride == 0; };

  std::optional<ViewPose> best;
  double best_spread = std::numeric_limits<double>::infinity();  // summed distance to its targets
  for (int y = box.y0; y < box.y1; ++y) {
    if (!onLattice(y)) continue;
    for (int x = box.x0; x < box.x1; ++x) {
      const Cell c{x, y};
      if (!onLattice(x) || !standing.standing(c) || (rejected && rejected(c))) continue;
      // A cell that can no longer reach min_visible, or the best's count, is left at once: the
      // answer is the same, and most cells of the box are such cells.
      const int needed = std::max(options.min_visible, best ? best->visible : 0);
      int visible = 0, left = int(targets.size());
      double spread = 0.0;
      Point2 sum{};
      for (Cell t : targets) {
        if (visible + left-- < needed) break;
        const double d = std::hypot(double(t.x - x), double(t.y - y));
        if (d > range_cells || !lineOfSight(map, c, t)) continue;
        ++visible;
        spread += d;
        sum = sum + g.centerOf(t);
      }
      if (visible < needed) continue;
      if (best && (visible < best->visible || (visible == best->visible && spread >= best_spread)))
        continue;
      best = ViewPose{c, (1.0 / visible) * sum, visible};
      best_spread = spread;
    }
  }
  return best;
}

}  // namespace gvdx
