#include "gvdx/explore/heuristic_frontiers.h"

#include <algorithm>
#include <cmath>

#include "gvdx/explore/disc_count_cache.h"

namespace gvdx {

bool isBoundaryUnknown(const Gvd& gvd, Cell c) {
  const GridGeometry& g = gvd.geometry();
  if (!g.contains(c) || !gvd.isUnknown(c)) return false;
  constexpr Cell k4[4] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  for (Cell d : k4) {
    const Cell n = c + d;
    if (g.contains(n) && gvd.isFree(n)) return true;
  }
  return false;
}

namespace {

// visit(x, y) for each cell countBoundaryUnknown counts.
template <class Visit>
void forEachBoundaryUnknown(const Gvd& gvd, Cell cell, double radius_cells, double margin_cells,
                            bool clear_inside, Visit&& visit) {
  const GridGeometry& g = gvd.geometry();
  const double R = std::max(0.0, radius_cells) + std::max(0.0, margin_cells);
  const double rin = clear_inside ? std::max(0.0, radius_cells - 0.5) : 0.0;
  const int ri = int(std::ceil(R));
  auto scan = [&](int y, int xa, int xb) {
    for (int x = std::max(xa, 0); x <= std::min(xb, g.width() - 1); ++x)
      if (isBoundaryUnknown(gvd, {x, y})) visit(x, y);
  };
  for (int dy = -ri; dy <= ri; ++dy) {
    const int y = cell.y + dy;
    if (y < 0 || y >= g.height()) continue;
    const double o2 = R * R - double(dy) * dy;
    if (o2 < 0) continue;
    const int dxo = int(std::floor(std::sqrt(o2) + 1e-9));
    const double i2 = rin * rin - double(dy) * dy;
    const int dxi = i2 > 0 ? int(std::ceil(std::sqrt(i2) - 1e-9)) - 1 : -1;  // inside: skipped
    scan(y, cell.x - dxo, cell.x - dxi - 1);
    scan(y, std::max(cell.x + dxi + 1, cell.x - dxi), cell.x + dxo);
  }
}

}  // namespace

int countBoundaryUnknown(const Gvd& gvd, Cell cell, double radius_cells, double margin_cells,
                         Point2* mean_m, bool clear_inside) {
  int count = 0;
  double sx = 0.0, sy = 0.0;
  forEachBoundaryUnknown(gvd, cell, radius_cells, margin_cells, clear_inside, [&](int x, int y) {
    ++count;
    sx += x;
    sy += y;
  });
  const GridGeometry& g = gvd.geometry();
  if (mean_m && count > 0)
    *mean_m = g.centerOf({0, 0}) + g.resolution() * Point2{sx / count, sy / count};
  return count;
}

std::vector<Cell> boundaryUnknownCells(const Gvd& gvd, Cell cell, double radius_cells,
                                       double margin_cells) {
  std::vector<Cell> out;
  forEachBoundaryUnknown(gvd, cell, radius_cells, margin_cells, true, [&](int x, int y) {
    out.push_back({x, y});
  });
  return out;
}

namespace {

// Points by square buckets of kCells x kCells map cells (in counting-sort layout), so that the
// fusion looks for the nodes within a node's radius in the buckets that radius reaches only:
// comparing every pair of the sorted nodes took 5 % of the 200 m office's gvd run. The buckets
// cover the points' bounding box only: a window's extraction, several times a second, builds no
// table of the whole map.
class PointBuckets {
 public:
  PointBuckets(const GridGeometry& g, const std::vector<Point2>& points) : g_(g) {
    if (points.empty()) return;
    Cell lo = clampedToMap(g.cellOf(points.front())), hi = lo;
    for (Point2 p : points) {
      const Cell c = clampedToMap(g.cellOf(p));
      lo = {std::min(lo.x, c.x), std::min(lo.y, c.y)};
      hi = {std::max(hi.x, c.x), std::max(hi.y, c.y)};
    }
    lo_ = {lo.x / kCells, lo.y / kCells};
    hi_ = {hi.x / kCells, hi.y / kCells};
    nx_ = hi_.x - lo_.x + 1;
    begin_.assign(std::size_t(nx_) * std::size_t(hi_.y - lo_.y + 1) + 1, 0);
    for (Point2 p : points) ++begin_[bucket(block(p)) + 1];
    for (std::size_t b = 1; b < begin_.size(); ++b) begin_[b] += begin_[b - 1];
    items_.resize(points.size());
    std::vector<std::size_t> fill(begin_.begin(), begin_.end() - 1);
    for (std::size_t i = 0; i < points.size(); ++i) items_[fill[bucket(block(points[i]))]++] = i;
  }
  /// visit(i) for every point i whose coordinates both lie within r of p's (and some others).
  template <class Visit>
  void forEachNear(Point2 p, double r, Visit&& visit) const {
    if (items_.empty()) return;
    const Cell lo = block({p.x - r, p.y - r}), hi = block({p.x + r, p.y + r});
    for (int by = lo.y; by <= hi.y; ++by)
      for (int bx = lo.x; bx <= hi.x; ++bx) {
        const std::size_t b = bucket({bx, by});
        for (std::size_t k = begin_[b]; k < begin_[b + 1]; ++k) visit(items_[k]);
      }
  }

 private:
  static constexpr int kCells = 16;
  // Clamping keeps the order of cells, so a point off the map is still found.
  Cell clampedToMap(Cell c) const {
    return {std::clamp(c.x, 0, g_.width() - 1), std::clamp(c.y, 0, g_.height() - 1)};
  }
  /// The bucket column and row of p, clamped to the points' box (which keeps the order too).
  Cell block(Point2 p) const {
    const Cell c = clampedToMap(g_.cellOf(p));
    return {std::clamp(c.x / kCells, lo_.x, hi_.x), std::clamp(c.y / kCells, lo_.y, hi_.y)};
  }
  std::size_t bucket(Cell b) const {
    return std::size_t(b.y - lo_.y) * std::size_t(nx_) + std::size_t(b.x - lo_.x);
  }
  const GridGeometry& g_;
  Cell lo_{}, hi_{};  // the bucket columns and rows the points lie in
  int nx_ = 0;
  std::vector<std::size_t> begin_, items_;
};

// Algorithm 1's fusion of the sorted nodes: each node not yet removed gives a frontier and
// removes the later nodes within its radius (squared distance <= radius^2 + 1e-12, a later
// node found through the buckets exactly as through a scan of every later node).
template <class Entry>
std::vector<HeuristicFrontier> fuseSorted(const Gvd& gvd, const std::vector<Entry>& order) {
  const auto& all = gvd.graph().nodes();
  std::vector<Point2> positions;
  for (const Entry& e : order) positions.push_back(all[std::size_t(e.node)].position);
  const PointBuckets buckets(gvd.geometry(), positions);
  std::vector<HeuristicFrontier> out;
  std::vector<std::uint8_t> removed(order.size(), 0);
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (removed[k]) continue;
    removed[k] = 1;
    const GvdNode& n = all[std::size_t(order[k].node)];
    HeuristicFrontier f;
    f.unknown = order[k].unknown;
    f.look_at = order[k].look_at;
    f.node = order[k].node;
    f.cell = n.cell;
    f.position = n.position;
    f.radius_m = n.radius_m;
    const double r2 = n.radius_m * n.radius_m + 1e-12;
    buckets.forEachNear(n.position, std::sqrt(r2) + 1e-9, [&](std::size_t j) {
      if (j <= k || removed[j]) return;
      const Point2 d = positions[j] - n.position;
      if (d.x * d.x + d.y * d.y <= r2) removed[j] = 1;
    });
    out.push_back(f);
  }
  return out;
}

// A node of Algorithm 1's sort: its count of unknown cells and where they lie.
using Counted = DiscCountCache::Counted;

// Algorithm 1's sort (FusionRank) and fusion of the nodes with more than delta unknown cells.
// Unknown counts second: equal radii are common on a GVD (a corridor of constant width), and
// among equal radii the node seeing the most unknown cells goes first; then the cell index, so
// that the order is the same whatever order the nodes come in.
std::vector<HeuristicFrontier> sortAndFuse(const Gvd& gvd, std::vector<Counted> order) {
  const auto& all = gvd.graph().nodes();
  const GridGeometry& g = gvd.geometry();
  const auto rank = [&](const Counted& r) {
    const GvdNode& n = all[std::size_t(r.node)];
    return FusionRank{n.radius_m, r.unknown, g.index(n.cell)};
  };
  std::sort(order.begin(), order.end(),
            [&](const Counted& a, const Counted& b) { return fusedBefore(rank(a), rank(b)); });
  return fuseSorted(gvd, order);
}

// Algorithm 1 on the given nodes, the disc counts read directly or through a cache (the same
// counts).
std::vector<HeuristicFrontier> fuse(const Gvd& gvd, const std::vector<int>& nodes,
                                    const HeuristicFrontierOptions& options,
                                    DiscCountCache* cache) {
  if (gvd.empty() || nodes.empty()) return {};
  const auto& all = gvd.graph().nodes();
  const double res = gvd.geometry().resolution();
  std::vector<Counted> order;
  for (const int i : nodes) {
    const GvdNode& n = all[std::size_t(i)];
    if (!std::isfinite(n.radius_m)) continue;
    Counted e{i, 0, n.position};
    const double radius_cells = n.radius_m / res;
    e.unknown =
        cache ? cache->count(gvd, i, n.cell, radius_cells, options.disc_margin_cells, &e.look_at)
              : countBoundaryUnknown(gvd, n.cell, radius_cells, options.disc_margin_cells,
                                     &e.look_at);
    // A node with delta or fewer unknown cells is only removed, never removes another: leaving
    // it out before the sort changes nothing but the sort's length (most nodes of a map).
    if (e.unknown > options.delta) order.push_back(e);
  }
  return sortAndFuse(gvd, std::move(order));
}

std::vector<int> windowNodes(const Gvd& gvd, Point2 centre, double window_m) {
  const GridGeometry& g = gvd.geometry();
  const Cell c = g.cellOf(centre);
  const int half = std::max(1, int(std::lround(0.5 * window_m / g.resolution())));
  const CellBox box = CellBox{c.x - half, c.y - half, c.x + half + 1, c.y + half + 1}.clippedTo(g);
  return gvd.graph().nodesIn(box);
}

std::vector<int> allNodes(const Gvd& gvd) {
  std::vector<int> all(gvd.graph().nodeCount());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = int(i);
  return all;
}

}  // namespace

std::vector<HeuristicFrontier> fuseHeuristicFrontiers(const Gvd& gvd, const std::vector<int>& nodes,
                                                      const HeuristicFrontierOptions& options) {
  return fuse(gvd, nodes, options, nullptr);
}

std::vector<HeuristicFrontier> fuseHeuristicFrontiers(const Gvd& gvd, const std::vector<int>& nodes,
                                                      const HeuristicFrontierOptions& options,
                                                      DiscCountCache& cache) {
  return fuse(gvd, nodes, options, &cache);
}

std::vector<HeuristicFrontier> localHeuristicFrontiers(const Gvd& gvd, Point2 centre,
                                                       double window_m,
                                                       const HeuristicFrontierOptions& options) {
  if (gvd.empty()) return {};
  return fuse(gvd, windowNodes(gvd, centre, window_m), options, nullptr);
}

std::vector<HeuristicFrontier> localHeuristicFrontiers(const Gvd& gvd, Point2 centre,
                                                       double window_m,
                                                       const HeuristicFrontierOptions& options,
                                                       DiscCountCache& cache) {
  if (gvd.empty()) return {};
  return fuse(gvd, windowNodes(gvd, centre, window_m), options, &cache);
}

std::vector<HeuristicFrontier> globalHeuristicFrontiers(const Gvd& gvd,
                                                        const HeuristicFrontierOptions& options) {
  if (gvd.empty()) return {};
  return fuse(gvd, allNodes(gvd), options, nullptr);
}

std::vector<HeuristicFrontier> globalHeuristicFrontiers(const Gvd& gvd,
                                                        const HeuristicFrontierOptions& options,
                                                        DiscCountCache& cache) {
  if (gvd.empty()) return {};
  // The cache keeps the nodes with unknown cells only: a negative delta takes the others too.
  if (options.delta < 0) return fuse(gvd, allNodes(gvd), options, &cache);
  std::vector<Counted> counted;
  cache.countedNodes(gvd, options.disc_margin_cells, options.delta, counted);
  return fuseSorted(gvd, counted);  // in Algorithm 1's order already
}

}  // namespace gvdx
