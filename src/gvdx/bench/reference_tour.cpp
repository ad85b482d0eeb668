#include "gvdx/bench/reference_tour.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <queue>

#include "gvdx/common/error.h"
#include "gvdx/sim/world.h"
#include "gvdx/tour/ant_colony.h"
#include "gvdx/tour/held_karp.h"

namespace gvdx {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Octile shortest-path lengths in metres from source through cells where passable != 0.
std::vector<double> shortestPaths(const GridGeometry& g, const std::vector<std::uint8_t>& passable,
                                  std::size_t source) {
  std::vector<double> dist(g.cellCount(), kInf);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[source] = 0.0;
  open.push({0.0, source});
  const double straight = g.resolution(), diagonal = g.resolution() * std::numbers::sqrt2;
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > dist[i]) continue;
    const Cell c = g.cellAt(i);
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (!dx && !dy) continue;
        const Cell n{c.x + dx, c.y + dy};
        if (!g.contains(n)) continue;
        const std::size_t j = g.index(n);
        if (!passable[j]) continue;
        // No corner cutting: a diagonal step needs both side cells passable.
        if (dx && dy && (!passable[g.index({c.x + dx, c.y})] || !passable[g.index({c.x, c.y + dy})]))
          continue;
        const double nd = d + (dx && dy ? diagonal : straight);
        if (nd < dist[j]) {
          dist[j] = nd;
          open.push({nd, j});
        }
      }
  }
  return dist;
}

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
        if (!passable[j] || (dx && dy && (!passable[g.index({c.x + dx, c.y})] ||
                                          !passable[g.index({c.x, c.y + dy})])))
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
  const double min_clearance =
      config.nav.inflationRadius(config.robot) / g.resolution() + 0.5;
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
  std::vector<std::vector<std::uint32_t>> views(candidates.size());
  std::vector<std::uint32_t> stamp(g.cellCount(), 0);
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const std::uint32_t mark = std::uint32_t(k + 1);
    const Cell c = g.cellAt(candidates[k]);
    const double ox = c.x + 0.5, oy = c.y + 0.5;
    std::vector<std::uint32_t>& view = views[k];
    for (int r = 0; r < rays; ++r) {
      const double a = 2.0 * std::numbers::pi * r / rays;
      const double dx = std::cos(a) * 0.5, dy = std::sin(a) * 0.5;
      const int steps = int(range_cells * 2.0);
      for (int s = 0; s <= steps; ++s) {
        const Cell p{int(std::floor(ox + dx * s)), int(std::floor(oy + dy * s))};
        if (!g.contains(p) || world.blocked(p)) break;
        const std::size_t i = g.index(p);
        if (stamp[i] == mark) continue;
        stamp[i] = mark;
        if (world.countsForCoverage(i)) view.push_back(std::uint32_t(i));
      }
    }
  }

  // Greedy set cover from the start's view (lazy: gains only shrink).
  std::vector<std::uint8_t> seen(g.cellCount(), 0);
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
  const double goal = options.coverage_target * double(targets);
  using Gain = std::pair<std::size_t, std::size_t>;  // (gain, -index for ties) as a max-heap
  std::priority_queue<std::pair<std::size_t, std::size_t>> heap;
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

  // Order the viewpoints: open path from the start through octile path costs.
  const int n = int(chosen.size());
  CostMatrix costs(n);
  for (int a = 0; a < n; ++a) {
    const std::vector<double> d =
        a == 0 ? from_start : shortestPaths(g, standable, candidates[chosen[std::size_t(a)]]);
    for (int b = 0; b < n; ++b)
      if (a != b) costs.set(a, b, d[candidates[chosen[std::size_t(b)]]]);
  }
  Tour tour;
  if (n <= 12) {
    tour = HeldKarpSolver().solve(costs);
  } else {
    tour = AntColonySolver().solve(costs);
  }

  ReferenceTour out;
  out.length_m = tour.cost;
  for (int k : tour.order) out.viewpoints.push_back(g.centerOf(g.cellAt(candidates[chosen[std::size_t(k)]])));
  if (!out.viewpoints.empty()) out.viewpoints.front() = start.position();
  for (std::size_t k = 1; k < tour.order.size(); ++k) {
    const std::size_t from = candidates[chosen[std::size_t(tour.order[k - 1])]];
    const std::size_t to = candidates[chosen[std::size_t(tour.order[k])]];
    appendPath(g, standable, k == 1 && from == start_index ? from_start
                                                           : shortestPaths(g, standable, from),
               to, out.path);
  }
  out.covered = targets ? double(covered) / double(targets) : 1.0;
  out.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return out;
}

}  // namespace gvdx
