#include "gvdx/bench/reference_tour.h"

#include <algorithm>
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

// Appends the cells of a shortest path to target, descending dist (from shortestPaths) from the
// target back to its source, in source-to-target order.
void appendPath(const GridGeometry& g, const std::vector<std::uint8_t>& passable,
                const std::vector<double>& dist, std::size_t target, std::vector<Point2>& out) {
  if (!std::isfinite(dist[target])) return;
  std::vector<Point2> back;
  std::size_t i = target;
  while (dist[i] > 0.0 && back.size() <= g.cellCount()) {
    back.push_back(g.centerOf(g.cellAt(i)));
    const Cell c = g.cellAt(i);
    std::size_t best = i;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const Cell n{c.x + dx, c.y + dy};
        if ((!dx && !dy) || !g.contains(n)) continue;
        const std::size_t j = g.index(n);
        if (!passable[j] ||
            (dx && dy &&
             (!passable[g.index({c.x + dx, c.y})] || !passable[g.index({c.x, c.y + dy})])))
          continue;
        if (dist[j] < dist[best]) best = j;
      }
    if (best == i) break;
    i = best;
  }
  back.push_back(g.centerOf(g.cellAt(i)));
  out.insert(out.end(), back.rbegin(), back.rend());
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
  auto viewFrom = [&](std::size_t cell) {
    std::vector<std::uint32_t> view;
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
    return view;
  };
  std::vector<std::vector<std::uint32_t>> views(candidates.size());
  for (std::size_t k = 0; k < candidates.size(); ++k) views[k] = viewFrom(candidates[k]);

  // What any viewpoint can see: the most an explorer can map from where it fits.
  std::vector<std::uint8_t> seen(g.cellCount(), 0);
  std::size_t seeable = 0;
  for (const auto& v : views)
    for (std::uint32_t i : v)
      if (!seen[i]) seen[i] = 1, ++seeable;
  std::fill(seen.begin(), seen.end(), 0);
  const double goal = options.coverage_target * double(seeable);

  // Greedy set cover from the start's view (lazy: gains only shrink).
  std::size_t covered = 0;
  auto take = [&](std::size_t k) {
    for (std::uint32_t i : views[k])
      if (!seen[i]) {
        seen[i] = 1;
        ++covered;
      }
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
    for (std::uint32_t i : views[k]) gain += !seen[i];
    if (gain == 0) continue;
    if (!heap.empty() && gain < heap.top().first) {
      heap.push({gain, top.second});
      continue;
    }
    chosen.push_back(k);
    take(k);
  }

  // Path costs between the chosen viewpoints (distance fields cached for the paths).
  const int n = int(chosen.size());
  std::vector<std::vector<double>> fields(static_cast<std::size_t>(n));
  fields[0] = from_start;
  for (int a = 1; a < n; ++a)
    fields[std::size_t(a)] = shortestPaths(g, standable, candidates[chosen[std::size_t(a)]]);
  CostMatrix full(n);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      if (a != b) full.set(a, b, fields[std::size_t(a)][candidates[chosen[std::size_t(b)]]]);

  // A tour of a subset (indices into chosen, 0 first): ordered, its path, what it sees on the
  // way (views from path cells every sample_cells, cached) and at its viewpoints.
  struct Plan {
    std::vector<int> order;  ///< indices into chosen
    double length = 0.0;
    std::vector<Point2> path;
    std::size_t covered = 0;
  };
  const int sample_cells = std::max(1, int(std::lround(1.0 / g.resolution())));
  std::map<std::size_t, std::vector<std::uint32_t>> path_views;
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
    auto see = [&](const std::vector<std::uint32_t>& v) {
      for (std::uint32_t i : v)
        if (!seen[i]) seen[i] = 1, ++p.covered;
    };
    for (int k : p.order) see(views[chosen[std::size_t(k)]]);
    for (std::size_t k = 1; k < p.order.size(); ++k) {
      const std::size_t before = p.path.size();
      appendPath(g, standable, fields[std::size_t(p.order[k - 1])],
                 candidates[chosen[std::size_t(p.order[k])]], p.path);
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
