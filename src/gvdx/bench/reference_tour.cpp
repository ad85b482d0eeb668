#include "gvdx/bench/reference_tour.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <queue>

#include "gvdx/common/error.h"
#include "gvdx/grid/shortest_paths.h"
#include "gvdx/sim/world.h"
#include "gvdx/tour/ant_colony.h"
#include "gvdx/tour/held_karp.h"

namespace gvdx {
namespace {

// A set of cells (a view) as a bitset over its bounding box: a 360-degree view with a 10 m laser
// spans at most 201 x 201 cells, 5 KB, where the list of its cells took up to 4 bytes a cell.
class CellSet {
 public:
  CellSet(const GridGeometry& g, const std::vector<std::uint32_t>& cells)
      : grid_width_(std::size_t(g.width())), size_(cells.size()) {
    if (cells.empty()) return;
    int x0 = g.width(), y0 = g.height(), x1 = 0, y1 = 0;
    for (std::uint32_t i : cells) {
      const Cell c = g.cellAt(i);
      x0 = std::min(x0, c.x), y0 = std::min(y0, c.y);
      x1 = std::max(x1, c.x), y1 = std::max(y1, c.y);
    }
    x0_ = x0, y0_ = y0, width_ = x1 - x0 + 1;
    bits_.assign((std::size_t(width_) * std::size_t(y1 - y0 + 1) + 63) / 64, 0);
    for (std::uint32_t i : cells) {
      const Cell c = g.cellAt(i);
      const std::size_t k = std::size_t(c.y - y0) * std::size_t(width_) + std::size_t(c.x - x0);
      bits_[k / 64] |= std::uint64_t(1) << (k % 64);
    }
  }
  std::size_t size() const { return size_; }
  /// Calls visit(cell index) for every cell of the set.
  template <class Visit>
  void forEach(Visit&& visit) const {
    for (std::size_t w = 0; w < bits_.size(); ++w)
      for (std::uint64_t word = bits_[w]; word; word &= word - 1) {
        const std::size_t k = w * 64 + std::size_t(std::countr_zero(word));
        const std::size_t row = k / std::size_t(width_), col = k % std::size_t(width_);
        visit(std::uint32_t((std::size_t(y0_) + row) * grid_width_ + std::size_t(x0_) + col));
      }
  }

 private:
  std::size_t grid_width_;
  std::size_t size_;
  int x0_ = 0, y0_ = 0, width_ = 1;
  std::vector<std::uint64_t> bits_;
};

// The paths out of one viewpoint: for every cell the robot can reach, the step that descends
// its distance field fastest (the first strictly smaller neighbour in scan order), 4 bits per
// reachable cell. The field itself (8 bytes per map cell) is dropped once its costs are read:
// the tour keeps one per viewpoint, and on a 140 x 60 m map those alone took over 700 MB.
class DescentSteps {
 public:
  static constexpr std::uint32_t kUnreachable = ~std::uint32_t(0);

  /// reach: each cell's index among the cells reachable from the start (kUnreachable if none).
  DescentSteps(const GridGeometry& g, const std::vector<std::uint8_t>& passable,
               const std::vector<std::uint32_t>& reach, std::size_t reachable,
               const std::vector<double>& dist)
      : g_(g), reach_(reach), nibbles_((reachable + 1) / 2, 0) {
    for (std::size_t i = 0; i < g.cellCount(); ++i)
      if (reach[i] != kUnreachable)
        set(reach[i], dist[i] > 0.0 ? stepOf(passable, dist, i) : kSource);
  }

  /// Appends the cells of the shortest path from the field's source to target, in order.
  void appendPath(std::size_t target, std::vector<Point2>& out) const {
    if (reach_[target] == kUnreachable) return;
    std::vector<Point2> back;
    std::size_t i = target;
    for (int step = get(reach_[i]); step != kSource; step = get(reach_[i])) {
      back.push_back(g_.centerOf(g_.cellAt(i)));
      if (step == kStay) break;
      const Cell c = g_.cellAt(i);
      i = g_.index({c.x + step % 3 - 1, c.y + step / 3 - 1});
    }
    back.push_back(g_.centerOf(g_.cellAt(i)));
    out.insert(out.end(), back.rbegin(), back.rend());
  }

 private:
  static constexpr int kStay = 4;     // (dx, dy) = (0, 0): no neighbour lies lower
  static constexpr int kSource = 15;  // the field's source: the path starts here

  // The neighbour (dx + 1 + 3 (dy + 1)) a path through cell i comes from: legal steps only
  // (passable, no corner cutting), strictly lower, the first of equals in scan order.
  int stepOf(const std::vector<std::uint8_t>& passable, const std::vector<double>& dist,
             std::size_t i) const {
    const Cell c = g_.cellAt(i);
    std::size_t best = i;
    int step = kStay;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const Cell n{c.x + dx, c.y + dy};
        if ((!dx && !dy) || !g_.contains(n)) continue;
        const std::size_t j = g_.index(n);
        if (!passable[j] ||
            (dx && dy &&
             (!passable[g_.index({c.x + dx, c.y})] || !passable[g_.index({c.x, c.y + dy})])))
          continue;
        if (dist[j] < dist[best]) {
          best = j;
          step = dx + 1 + 3 * (dy + 1);
        }
      }
    return step;
  }
  void set(std::uint32_t k, int step) {
    nibbles_[k / 2] = std::uint8_t(nibbles_[k / 2] | (step << (4 * (k % 2))));
  }
  int get(std::uint32_t k) const { return (nibbles_[k / 2] >> (4 * (k % 2))) & 15; }

  const GridGeometry& g_;
  const std::vector<std::uint32_t>& reach_;
  std::vector<std::uint8_t> nibbles_;
};

}  // namespace

ReferenceTour referenceTour(const OccupancyGrid& truth, Pose2 start, const RunConfig& config,
                            const ReferenceTourOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const GridGeometry& g = truth.geometry();
  World world(truth);
  const Cell start_cell = g.cellOf(start.position());
  if (!g.contains(start_cell) || world.blocked(start_cell))
    throw InputError("reference tour: the start is outside the map or not free");
  const std::size_t targets = world.setCoverageStart(start.position());

  // Where the robot centre may stand, connected to the start.
  // The robot's own radius, not the navigation's inflated one: narrow doors stay open.
  const double min_clearance = config.robot.radius_m / g.resolution() + 0.5;
  std::vector<std::uint8_t> standable(g.cellCount(), 0);
  for (std::size_t i = 0; i < g.cellCount(); ++i) {
    const Cell c = g.cellAt(i);
    standable[i] = !world.blocked(c) && world.clearanceCells(c) >= min_clearance;
  }
  const std::size_t start_index = g.index(start_cell);
  standable[start_index] = 1;  // the start is valid by the simulator's own test
  const std::vector<double> from_start = shortestPaths(g, standable, start_index);

  // Candidate viewpoints on a lattice, widened to at most max_candidates.
  std::size_t reachable_cells = 0;
  for (double d : from_start) reachable_cells += std::isfinite(d);
  int stride = std::max(1, int(std::lround(options.spacing_m / g.resolution())));
  if (options.max_candidates > 0)
    while (reachable_cells / std::size_t(stride * stride) > std::size_t(options.max_candidates))
      ++stride;
  std::vector<std::size_t> candidates{start_index};
  for (int y = stride / 2; y < g.height(); y += stride)
    for (int x = stride / 2; x < g.width(); x += stride) {
      const std::size_t i = g.index({x, y});
      if (i != start_index && std::isfinite(from_start[i])) candidates.push_back(i);
    }

  // Views: rays over 360 degrees to the laser range.
  const double range_cells = config.laser.range_max_m / g.resolution();
  const int rays = options.rays > 0
                       ? options.rays
                       : std::clamp(int(std::ceil(2.0 * std::numbers::pi * range_cells)), 64, 4096);
  std::vector<std::uint32_t> stamp(g.cellCount(), 0);
  std::uint32_t mark = 0;
  std::vector<std::uint32_t> view;  // the cells of the view being traced
  auto viewFrom = [&](std::size_t cell) {
    view.clear();
    ++mark;
    const Cell c = g.cellAt(cell);
    const double ox = c.x + 0.5, oy = c.y + 0.5;
    const int steps = int(range_cells * 2.0);
    for (int r = 0; r < rays; ++r) {
      const double a = 2.0 * std::numbers::pi * r / rays;
      const double dx = std::cos(a) * 0.5, dy = std::sin(a) * 0.5;
      for (int st = 0; st <= steps; ++st) {
        const Cell p{int(std::floor(ox + dx * st)), int(std::floor(oy + dy * st))};
        if (!g.contains(p) || world.blocked(p)) break;
        const std::size_t i = g.index(p);
        if (stamp[i] == mark) continue;
        stamp[i] = mark;
        if (world.countsForCoverage(i)) view.push_back(std::uint32_t(i));
      }
    }
    return CellSet(g, view);
  };
  std::vector<CellSet> views;
  views.reserve(candidates.size());
  for (std::size_t candidate : candidates) views.push_back(viewFrom(candidate));

  // What any viewpoint can see: the most an explorer can map from where it fits.
  std::vector<std::uint8_t> seen(g.cellCount(), 0);
  std::size_t seeable = 0;
  for (const CellSet& v : views)
    v.forEach([&](std::uint32_t i) {
      if (!seen[i]) seen[i] = 1, ++seeable;
    });
  std::fill(seen.begin(), seen.end(), 0);
  const double goal = options.coverage_target * double(seeable);

  // Greedy set cover from the start's view (lazy: gains only shrink).
  std::size_t covered = 0;
  auto take = [&](std::size_t k) {
    views[k].forEach([&](std::uint32_t i) {
      if (!seen[i]) {
        seen[i] = 1;
        ++covered;
      }
    });
  };
  std::vector<std::size_t> chosen{0};
  take(0);
  using Gain = std::pair<std::size_t, std::size_t>;  // (gain, reversed index for ties)
  std::priority_queue<Gain> heap;
  for (std::size_t k = 1; k < candidates.size(); ++k)
    heap.push({views[k].size(), candidates.size() - k});
  while (double(covered) < goal && !heap.empty()) {
    const Gain top = heap.top();
    heap.pop();
    const std::size_t k = candidates.size() - top.second;
    std::size_t gain = 0;
    views[k].forEach([&](std::uint32_t i) { gain += !seen[i]; });
    if (gain == 0) continue;
    if (!heap.empty() && gain < heap.top().first) {
      heap.push({gain, top.second});
      continue;
    }
    chosen.push_back(k);
    take(k);
  }

  // Path costs between the chosen viewpoints, and each one's descent steps for the paths.
  const int n = int(chosen.size());
  std::vector<std::uint32_t> reach(g.cellCount(), DescentSteps::kUnreachable);
  std::uint32_t reached = 0;
  for (std::size_t i = 0; i < g.cellCount(); ++i)
    if (std::isfinite(from_start[i])) reach[i] = reached++;
  CostMatrix full(n);
  std::vector<DescentSteps> fields;
  fields.reserve(std::size_t(n));
  for (int a = 0; a < n; ++a) {
    const std::vector<double> dist =
        a == 0 ? from_start : shortestPaths(g, standable, candidates[chosen[std::size_t(a)]]);
    for (int b = 0; b < n; ++b)
      if (a != b) full.set(a, b, dist[candidates[chosen[std::size_t(b)]]]);
    fields.emplace_back(g, standable, reach, reached, dist);
  }

  // A tour of a subset (indices into chosen, 0 first): ordered, its path, what it sees on the
  // way (views from path cells every sample_cells, cached) and at its viewpoints.
  struct Plan {
    std::vector<int> order;  ///< indices into chosen
    double length = 0.0;
    std::vector<Point2> path;
    std::size_t covered = 0;
  };
  const int sample_cells = std::max(1, int(std::lround(1.0 / g.resolution())));
  std::map<std::size_t, CellSet> path_views;
  auto plan = [&](const std::vector<int>& subset) {
    const int m = int(subset.size());
    CostMatrix costs(m);
    for (int a = 0; a < m; ++a)
      for (int b = 0; b < m; ++b)
        if (a != b) costs.set(a, b, full.at(subset[std::size_t(a)], subset[std::size_t(b)]));
    const Tour tour = m <= 12 ? HeldKarpSolver().solve(costs) : AntColonySolver().solve(costs);
    Plan p;
    p.length = tour.cost;
    for (int k : tour.order) p.order.push_back(subset[std::size_t(k)]);
    std::fill(seen.begin(), seen.end(), 0);
    auto see = [&](const CellSet& v) {
      v.forEach([&](std::uint32_t i) {
        if (!seen[i]) seen[i] = 1, ++p.covered;
      });
    };
    for (int k : p.order) see(views[chosen[std::size_t(k)]]);
    for (std::size_t k = 1; k < p.order.size(); ++k) {
      const std::size_t before = p.path.size();
      fields[std::size_t(p.order[k - 1])].appendPath(candidates[chosen[std::size_t(p.order[k])]],
                                                     p.path);
      for (std::size_t s = before; s < p.path.size(); s += std::size_t(sample_cells)) {
        const std::size_t cell = g.index(g.cellOf(p.path[s]));
        auto it = path_views.find(cell);
        if (it == path_views.end()) it = path_views.emplace(cell, viewFrom(cell)).first;
        see(it->second);
      }
    }
    return p;
  };

  // Drop viewpoints the rest of the tour sees on its way: the largest detour first.
  std::vector<int> subset(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) subset[std::size_t(k)] = k;
  Plan best = plan(subset);
  for (bool improved = true; improved && n > 1;) {
    improved = false;
    std::vector<std::pair<double, int>> detours;  // (saving, viewpoint) along best's order
    for (std::size_t k = 1; k < best.order.size(); ++k) {
      const int prev = best.order[k - 1], v = best.order[k];
      const bool last = k + 1 == best.order.size();
      const double saving = last ? full.at(prev, v)
                                 : full.at(prev, v) + full.at(v, best.order[k + 1]) -
                                       full.at(prev, best.order[k + 1]);
      detours.push_back({saving, v});
    }
    std::sort(detours.begin(), detours.end(), std::greater<>());
    for (const auto& [saving, v] : detours) {
      std::vector<int> fewer;
      for (int k : best.order)
        if (k != v) fewer.push_back(k);
      Plan p = plan(fewer);
      if (double(p.covered) >= goal && p.length <= best.length) {
        best = std::move(p);
        improved = true;
        break;
      }
    }
  }

  ReferenceTour out;
  out.length_m = best.length;
  for (int k : best.order)
    out.viewpoints.push_back(g.centerOf(g.cellAt(candidates[chosen[std::size_t(k)]])));
  if (!out.viewpoints.empty()) out.viewpoints.front() = start.position();
  out.path = std::move(best.path);
  out.covered = targets ? double(best.covered) / double(targets) : 1.0;
  out.seeable = targets ? double(seeable) / double(targets) : 1.0;
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return out;
}

}  // namespace gvdx
