#include "gvdx/explore/gvd/strategies.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "gvdx/explore/gvd/path_costs.h"

namespace gvdx {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

AntColonyOptions seeded(AntColonyOptions o, std::uint64_t seed) {
  o.seed = int((std::uint64_t(o.seed) + seed * 7919ULL) % 2147483647ULL);
  return o;
}

// Path lengths between the clusters' frontiers: on the GVD, or the straight line without one.
// Clusters the diagram does not connect (another component) get twice the straight line, which
// keeps the order sensible; the robot's own row decides reachability.
std::vector<std::vector<double>> clusterDistances(const std::vector<Point2>& points, const Gvd* gvd,
                                                  Footprint footprint, int threads) {
  std::vector<std::vector<double>> m;
  if (gvd) m = costPlanner(*gvd, footprint).distanceMatrix(points, threads);
  m.resize(points.size(), std::vector<double>(points.size(), kInf));
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t j = 0; j < points.size(); ++j) {
      const double straight = distance(points[i], points[j]);
      if (!gvd)
        m[i][j] = straight;
      else if (!std::isfinite(m[i][j]))
        m[i][j] = 2.0 * straight;
    }
  return m;
}

}  // namespace

AssignmentCost::AssignmentCost(const GvdCostOptions& options, double resolution_m)
    : gamma_(options.gamma), resolution_m_(resolution_m), cells_(options.units == "cells") {}

double AssignmentCost::reward(double gain_m2) const {
  // In cells: gamma I_cells cells = gamma (gain / res^2) res metres.
  return cells_ ? gamma_ * gain_m2 / resolution_m_ : gamma_ * gain_m2;
}

double AssignmentCost::operator()(double g_m, double gain_m2, double lambda_m) const {
  return g_m < lambda_m ? g_m : g_m - reward(gain_m2);
}

std::size_t lowestCost(const std::vector<GvdCandidate>& set, const AssignmentCost& cost,
                       double lambda_m, const std::function<double(const GvdCandidate&)>& bonus) {
  std::size_t best = 0;
  double best_cost = kInf;
  for (std::size_t i = 0; i < set.size(); ++i) {
    const double c = cost(set[i].cost_m, set[i].gain_m2, lambda_m) - bonus(set[i]);
    if (c < best_cost) {
      best_cost = c;
      best = i;
    }
  }
  return best;
}

GlobalTour::GlobalTour(GvdGlobalOptions options, double lambda_global_m, std::uint64_t seed)
    : options_(options),
      lambda_global_m_(lambda_global_m),
      greedy_(options.order == "greedy"),
      colony_(seeded(options.ant_colony, seed)) {}

std::vector<std::size_t> GlobalTour::clusterSeeds(
    const std::vector<GvdCandidate>& candidates) const {
  // Seeds in decreasing gain, each absorbing the unassigned frontiers within the radius.
  std::vector<std::size_t> order(candidates.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (candidates[a].gain_m2 != candidates[b].gain_m2)
      return candidates[a].gain_m2 > candidates[b].gain_m2;
    return candidates[a].cost_m < candidates[b].cost_m;
  });
  std::vector<std::uint8_t> taken(candidates.size(), 0);
  std::vector<std::size_t> seeds;
  for (std::size_t k : order) {
    if (taken[k]) continue;
    taken[k] = 1;
    seeds.push_back(k);
    for (std::size_t j = 0; j < candidates.size(); ++j)
      if (!taken[j] && withinDistance(candidates[j].f.position, candidates[k].f.position,
                                      options_.cluster_radius_m))
        taken[j] = 1;
    if (int(seeds.size()) >= options_.max_clusters) break;
  }
  return seeds;
}

std::size_t GlobalTour::lowestCostSeed(const std::vector<GvdCandidate>& candidates,
                                       const std::vector<std::size_t>& seeds,
                                       const AssignmentCost& cost) const {
  std::size_t first = seeds.front();
  double best = kInf;
  for (std::size_t k : seeds) {
    const double c = cost(candidates[k].cost_m, candidates[k].gain_m2, lambda_global_m_);
    if (c < best) {
      best = c;
      first = k;
    }
  }
  return first;
}

std::size_t GlobalTour::solve(const std::vector<GvdCandidate>& candidates, Point2 robot,
                              const AssignmentCost& cost, const Gvd* planner_gvd,
                              Footprint footprint, std::vector<Point2>& tour) const {
  const std::vector<std::size_t> seeds = clusterSeeds(candidates);
  tour.clear();
  if (greedy_ || seeds.size() == 1) {
    const std::size_t first = lowestCostSeed(candidates, seeds, cost);
    tour = {robot, candidates[first].f.position};
    return first;
  }
  std::vector<Point2> points;
  for (std::size_t k : seeds) points.push_back(candidates[k].f.position);
  const std::vector<std::vector<double>> between =
      clusterDistances(points, planner_gvd, footprint, options_.matrix_threads);
  // The paper's reward for each frontier: an arc into cluster j costs gamma I_j less. Every
  // cluster is entered exactly once, so the reward (and the shift that keeps arcs
  // non-negative) changes every open tour's cost by the same sum: it steers the colony's
  // greedy visibility 1/c towards gain, not which tour is optimal.
  std::vector<double> reward(seeds.size(), 0.0);
  double shift = 0.0;
  if (options_.frontier_reward)
    for (std::size_t j = 0; j < seeds.size(); ++j) {
      reward[j] = cost.reward(candidates[seeds[j]].gain_m2);
      shift = std::max(shift, reward[j]);
    }
  const int n = int(seeds.size()) + 1;
  CostMatrix costs(n);  // row and column 0: the robot, the virtual start (returns cost 0)
  for (int j = 1; j < n; ++j)
    costs.set(0, j,
              candidates[seeds[std::size_t(j - 1)]].cost_m - reward[std::size_t(j - 1)] + shift);
  for (int i = 1; i < n; ++i)
    for (int j = 1; j < n; ++j)
      if (i != j)
        costs.set(
            i, j,
            between[std::size_t(i - 1)][std::size_t(j - 1)] - reward[std::size_t(j - 1)] + shift);
  const Tour solved = colony_.solve(costs);
  tour.push_back(robot);
  for (std::size_t k = 1; k < solved.order.size(); ++k)
    tour.push_back(points[std::size_t(solved.order[k] - 1)]);
  return seeds[std::size_t(solved.order[1] - 1)];
}

}  // namespace gvdx
