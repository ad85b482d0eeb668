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

// Where the robot centre may stand: the robot's own radius, not the navigation's inflated one,
// so narrow doors stay open; the start is valid by the simulator's own test.
std::vector<std::uint8_t> standableCells(const World& world, const GridGeometry& g, double radius_m,
                                         std::size_t start_index) {
  const double min_clearance = radius_m / g.resolution() + 0.5;
  std::vector<std::uint8_t> standable(g.cellCount(), 0);
  for (std::size_t i = 0; i < g.cellCount(); ++i) {
    const Cell c = g.cellAt(i);
    standable[i] = !world.blocked(c) && world.clearanceCells(c) >= min_clearance;
  }
  standable[start_index] = 1;
  return standable;
}

// Candidate viewpoints on a lattice of reachable cells, the start first, the lattice widened
// until there are at most max_candidates.
std::vector<std::size_t> candidateViewpoints(const GridGeometry& g,
                                             const std::vector<double>& from_start,
                                             std::size_t start_index,
                                             const ReferenceTourOptions& options) {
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
  return candidates;
}

// Views: rays over 360 degrees to the laser range, the coverage cells they reach.
class ViewTracer {
 public:
  ViewTracer(const World& world, const GridGeometry& g, const RunConfig& config,
             const ReferenceTourOptions& options)
      : world_(world),
        g_(g),
        range_cells_(config.laser.range_max_m / g.resolution()),
        rays_(options.rays > 0
                  ? options.rays
                  : std::clamp(int(std::ceil(2.0 * std::numbers::pi * range_cells_)), 64, 4096)),
        stamp_(g.cellCount(), 0) {}

  CellSet from(std::size_t cell) {
    view_.clear();
    ++mark_;
    const Cell c = g_.cellAt(cell);
    const double ox = c.x + 0.5, oy = c.y + 0.5;
    const int steps = int(range_cells_ * 2.0);
    for (int r = 0; r < rays_; ++r) {
      const double a = 2.0 * std::numbers::pi * r / rays_;
      const double dx = std::cos(a) * 0.5, dy = std::sin(a) * 0.5;
      for (int st = 0; st <= steps; ++st) {
        const Cell p{int(std::floor(ox + dx * st)), int(std::floor(oy + dy * st))};
        if (!g_.contains(p) || world_.blocked(p)) break;
        const std::size_t i = g_.index(p);
        if (stamp_[i] == mark_) continue;
        stamp_[i] = mark_;
        if (world_.countsForCoverage(i)) view_.push_back(std::uint32_t(i));
      }
    }
    return CellSet(g_, view_);
  }

 private:
  const World& world_;
  const GridGeometry& g_;
  double range_cells_;
  int rays_;
  std::vector<std::uint32_t> stamp_;
  std::uint32_t mark_ = 0;
  std::vector<std::uint32_t> view_;  ///< the cells of the view being traced
};

// Marks what a view adds to seen; returns how many cells were new.
std::size_t see(const CellSet& v, std::vector<std::uint8_t>& seen) {
  std::size_t added = 0;
  v.forEach([&](std::uint32_t i) {
    if (!seen[i]) seen[i] = 1, ++added;
  });
  return added;
}

// Greedy set cover from the start's view (index 0) until goal cells are covered (lazy: gains
// only shrink). Returns the chosen indices into views, 0 first.
std::vector<std::size_t> greedyCover(const std::vector<CellSet>& views, double goal,
                                     std::size_t cell_count) {
  std::vector<std::uint8_t> seen(cell_count, 0);
  std::size_t covered = see(views[0], seen);
  std::vector<std::size_t> chosen{0};
  using Gain = std::pair<std::size_t, std::size_t>;  // (gain, reversed index for ties)
  std::priority_queue<Gain> heap;
  for (std::size_t k = 1; k < views.size(); ++k) heap.push({views[k].size(), views.size() - k});
  while (double(covered) < goal && !heap.empty()) {
    const Gain top = heap.top();
    heap.pop();
    const std::size_t k = views.size() - top.second;
    std::size_t gain = 0;
    views[k].forEach([&](std::uint32_t i) { gain += !seen[i]; });
    if (gain == 0) continue;
    if (!heap.empty() && gain < heap.top().first) {
      heap.push({gain, top.second});
      continue;
    }
    chosen.push_back(k);
    covered += see(views[k], seen);
  }
  return chosen;
}

// A tour of a subset of the chosen viewpoints: ordered, its path, what it sees on the way.
struct Plan {
  std::vector<int> order;  ///< indices into the chosen viewpoints, 0 first
  double length = 0.0;
  std::vector<Point2> path;
  std::size_t covered = 0;
};

// Tours over the chosen viewpoints: path costs between them, each one's descent steps for the
// paths, and the views from path cells every sample_cells (cached across plans).
class TourPlanner {
 public:
  TourPlanner(const GridGeometry& g, const std::vector<std::uint8_t>& standable,
              const std::vector<double>& from_start, std::vector<std::size_t> viewpoints,
              std::vector<CellSet> views, ViewTracer& tracer)
      : g_(g),
        viewpoints_(std::move(viewpoints)),
        views_(std::move(views)),
        tracer_(tracer),
        reach_(g.cellCount(), DescentSteps::kUnreachable),
        full_(int(viewpoints_.size())),
        seen_(g.cellCount(), 0),
        sample_cells_(std::max(1, int(std::lround(1.0 / g.resolution())))) {
    const int n = int(viewpoints_.size());
    std::uint32_t reached = 0;
    for (std::size_t i = 0; i < g.cellCount(); ++i)
      if (std::isfinite(from_start[i])) reach_[i] = reached++;
    fields_.reserve(std::size_t(n));
    for (int a = 0; a < n; ++a) {
      const std::vector<double> dist =
          a == 0 ? from_start : shortestPaths(g, standable, viewpoints_[std::size_t(a)]);
      for (int b = 0; b < n; ++b)
        if (a != b) full_.set(a, b, dist[viewpoints_[std::size_t(b)]]);
      fields_.emplace_back(g, standable, reach_, reached, dist);
    }
  }

  double cost(int a, int b) const { return full_.at(a, b); }
  std::size_t viewpoint(int k) const { return viewpoints_[std::size_t(k)]; }

  Plan plan(const std::vector<int>& subset) {
    const int m = int(subset.size());
    CostMatrix costs(m);
    for (int a = 0; a < m; ++a)
      for (int b = 0; b < m; ++b)
        if (a != b) costs.set(a, b, full_.at(subset[std::size_t(a)], subset[std::size_t(b)]));
    const Tour tour = m <= 12 ? HeldKarpSolver().solve(costs) : AntColonySolver().solve(costs);
    Plan p;
    p.length = tour.cost;
    for (int k : tour.order) p.order.push_back(subset[std::size_t(k)]);
    std::fill(seen_.begin(), seen_.end(), 0);
    for (int k : p.order) p.covered += see(views_[std::size_t(k)], seen_);
    for (std::size_t k = 1; k < p.order.size(); ++k) {
      const std::size_t before = p.path.size();
      fields_[std::size_t(p.order[k - 1])].appendPath(viewpoint(p.order[k]), p.path);
      for (std::size_t s = before; s < p.path.size(); s += std::size_t(sample_cells_)) {
        const std::size_t cell = g_.index(g_.cellOf(p.path[s]));
        auto it = path_views_.find(cell);
        if (it == path_views_.end()) it = path_views_.emplace(cell, tracer_.from(cell)).first;
        p.covered += see(it->second, seen_);
      }
    }
    return p;
  }

 private:
  const GridGeometry& g_;
  std::vector<std::size_t> viewpoints_;  ///< cell indices, the start first
  std::vector<CellSet> views_;           ///< of each viewpoint
  ViewTracer& tracer_;
  /// Each reachable cell's index among them, which fields_ hold by reference.
  std::vector<std::uint32_t> reach_;
  CostMatrix full_;
  std::vector<DescentSteps> fields_;
  std::vector<std::uint8_t> seen_;
  int sample_cells_;
  std::map<std::size_t, CellSet> path_views_;
};

// Drops viewpoints the rest of the tour sees on its way, the largest detour first, while the
// tour still covers goal cells and gets no longer.
Plan dropSeenOnTheWay(TourPlanner& planner, int n, double goal) {
  std::vector<int> subset(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) subset[std::size_t(k)] = k;
  Plan best = planner.plan(subset);
  for (bool improved = true; improved && n > 1;) {
    improved = false;
    std::vector<std::pair<double, int>> detours;  // (saving, viewpoint) along best's order
    for (std::size_t k = 1; k < best.order.size(); ++k) {
      const int prev = best.order[k - 1], v = best.order[k];
      const bool last = k + 1 == best.order.size();
      const double saving = last ? planner.cost(prev, v)
                                 : planner.cost(prev, v) + planner.cost(v, best.order[k + 1]) -
                                       planner.cost(prev, best.order[k + 1]);
      detours.push_back({saving, v});
    }
    std::sort(detours.begin(), detours.end(), std::greater<>());
    for (const auto& [saving, v] : detours) {
      std::vector<int> fewer;
      for (int k : best.order)
        if (k != v) fewer.push_back(k);
      Plan p = planner.plan(fewer);
      if (double(p.covered) >= goal && p.length <= best.length) {
        best = std::move(p);
        improved = true;
        break;
      }
    }
  }
  return best;
}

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
  const std::size_t start_index = g.index(start_cell);
  const std::vector<std::uint8_t> standable =
      standableCells(world, g, config.robot.radius_m, start_index);
  const std::vector<double> from_start = shortestPaths(g, standable, start_index);
  const std::vector<std::size_t> candidates =
      candidateViewpoints(g, from_start, start_index, options);

  ViewTracer tracer(world, g, config, options);
  std::vector<CellSet> views;
  views.reserve(candidates.size());
  for (std::size_t candidate : candidates) views.push_back(tracer.from(candidate));
  // What any viewpoint can see: the most an explorer can map from where it fits.
  std::vector<std::uint8_t> seen(g.cellCount(), 0);
  std::size_t seeable = 0;
  for (const CellSet& v : views) seeable += see(v, seen);
  const double goal = options.coverage_target * double(seeable);

  const std::vector<std::size_t> chosen = greedyCover(views, goal, g.cellCount());
  std::vector<std::size_t> viewpoints;
  std::vector<CellSet> chosen_views;
  for (std::size_t k : chosen)
    viewpoints.push_back(candidates[k]), chosen_views.push_back(std::move(views[k]));
  TourPlanner planner(g, standable, from_start, std::move(viewpoints), std::move(chosen_views),
                      tracer);
  Plan best = dropSeenOnTheWay(planner, int(chosen.size()), goal);

  ReferenceTour out;
  out.length_m = best.length;
  for (int k : best.order) out.viewpoints.push_back(g.centerOf(g.cellAt(planner.viewpoint(k))));
  if (!out.viewpoints.empty()) out.viewpoints.front() = start.position();
  out.path = std::move(best.path);
  out.covered = targets ? double(best.covered) / double(targets) : 1.0;
  out.seeable = targets ? double(seeable) / double(targets) : 1.0;
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return out;
}

}  // namespace gvdx
