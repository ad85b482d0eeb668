#include "gvdx/tour/ant_colony.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_set>
#include <utility>

#include "gvdx/tour/detail.h"

namespace gvdx {
namespace {

// Checks every field against the bounds and choices its visit() declares.
class BoundsChecker final : public OptionVisitor {
 public:
  void field(std::string_view key, double& value, std::string_view, Bounds b) override {
    if (!(value >= b.lo && value <= b.hi)) fail(key);
  }
  void field(std::string_view key, int& value, std::string_view, Bounds b) override {
    if (!(value >= b.lo && value <= b.hi)) fail(key);
  }
  void field(std::string_view, bool&, std::string_view) override {}
  void field(std::string_view key, std::string& value, std::string_view,
             const std::vector<std::string>& choices) override {
    if (!choices.empty() && std::find(choices.begin(), choices.end(), value) == choices.end())
      fail(key);
  }
  void beginSection(std::string_view, std::string_view) override {}
  void endSection() override {}

 private:
  static void fail(std::string_view key) {
    throw std::invalid_argument("AntColonyOptions: " + std::string(key) + " out of range");
  }
};

// SplitMix64 (Steele, Lea & Flood 2014): tiny, fast, and fully specified, so results do not
// depend on the standard library's distributions.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1).
  double uniform() { return double(next() >> 11) * 0x1.0p-53; }
  int below(int n) { return int(uniform() * n); }

 private:
  std::uint64_t state_;
};

std::uint64_t pathHash(const std::vector<int>& path) {
  std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a over the node ids
  for (int v : path) h = (h ^ std::uint64_t(v)) * 0x100000001b3ULL;
  return h;
}

}  // namespace

AntColonySolver::AntColonySolver(AntColonyOptions options) : options_(std::move(options)) {
  BoundsChecker check;
  options_.visit(check);
}

Tour AntColonySolver::solve(const CostMatrix& costs) const {
  const int n = costs.size();
  if (n <= 2) return tour_detail::trivialTour(costs);
  const AntColonyOptions& o = options_;
  const tour_detail::Penalised c(costs);
  const auto start_time = std::chrono::steady_clock::now();
  SplitMix64 rng(std::uint64_t(o.seed) * 0x2545f4914f6cdd1dULL + 1);
  const std::size_t nn = std::size_t(n);

  // eta^beta; a zero cost counts as a thousandth of the cheapest positive one.
  const double floor_cost = 1e-3 * c.minPositive();
  std::vector<double> heuristic(nn * nn, 0.0);
  for (int i = 0; i < n; ++i)
    for (int j = 1; j < n; ++j)
      if (i != j)
        heuristic[std::size_t(i) * nn + std::size_t(j)] =
            std::pow(1.0 / std::max(c.at(i, j), floor_cost), o.beta);

  std::vector<int> best = tour_detail::nearestNeighbourOrder(c);
  const double nn_cost = tour_detail::pathCost(c, best);
  const auto neighbours = tour_detail::neighboursFor(c, o.local);
  double best_cost = tour_detail::localSearch(c, best, o.local, neighbours.get());
  const double tau0 = 1.0 / (double(n) * std::max(nn_cost, double(n) * floor_cost));
  std::vector<double> tau(nn * nn, tau0);
  const bool unit_alpha = o.alpha == 1.0;
  const bool search_all = o.local_search == "all";
  const bool search_best = o.local_search == "iteration_best";

  std::vector<int> path(nn), iter_best(nn), rest;
  std::vector<double> weight(nn);
  rest.reserve(nn);
  std::unordered_set<std::uint64_t> searched;
  int stall = 0;
  for (int iter = 0; iter < o.iterations; ++iter) {
    double iter_cost = std::numeric_limits<double>::infinity();
    for (int ant = 0; ant < o.ants; ++ant) {
      rest.clear();
      for (int j = 1; j < n; ++j) rest.push_back(j);
      path[0] = 0;
      int cur = 0;
      for (int step = 1; step < n; ++step) {
        const std::size_t row = std::size_t(cur) * nn;
        const int k = int(rest.size());
        int pick = 0;
        double total = 0.0;
        for (int r = 0; r < k; ++r) {
          const std::size_t e = row + std::size_t(rest[std::size_t(r)]);
          const double t = unit_alpha ? tau[e] : std::pow(tau[e], o.alpha);
          weight[std::size_t(r)] = t * heuristic[e];
          total += weight[std::size_t(r)];
        }
        if (!(total > 0.0) || !std::isfinite(total)) {
          pick = rng.below(k);  // every weight underflowed: any choice is as good
        } else if (rng.uniform() < o.q0) {
          for (int r = 1; r < k; ++r)
            if (weight[std::size_t(r)] > weight[std::size_t(pick)]) pick = r;
        } else {
          double x = rng.uniform() * total;
          pick = k - 1;
          for (int r = 0; r < k; ++r) {
            x -= weight[std::size_t(r)];
            if (x < 0.0) {
              pick = r;
              break;
            }
          }
        }
        const int next = rest[std::size_t(pick)];
        rest[std::size_t(pick)] = rest.back();
        rest.pop_back();
        double& t = tau[row + std::size_t(next)];
        t = (1.0 - o.xi) * t + o.xi * tau0;
        path[std::size_t(step)] = next;
        cur = next;
      }
      double cost = 0.0;
      if (search_all) {
        // Ants often rebuild a path already searched in this solve: skip the repeat, its
        // result has already competed for the best.
        if (!searched.insert(pathHash(path)).second) continue;
        cost = tour_detail::localSearch(c, path, o.local, neighbours.get());
      } else {
        cost = tour_detail::pathCost(c, path);
      }
      if (cost < iter_cost) {
        iter_cost = cost;
        iter_best = path;
      }
    }
    if (search_best) iter_cost = tour_detail::localSearch(c, iter_best, o.local, neighbours.get());
    if (iter_cost < best_cost) {
      best_cost = iter_cost;
      best = iter_best;
      stall = 0;
    } else {
      ++stall;
    }
    const double deposit = o.rho / std::max(best_cost, double(n) * floor_cost);
    for (int s = 1; s < n; ++s) {
      double& t =
          tau[std::size_t(best[std::size_t(s - 1)]) * nn + std::size_t(best[std::size_t(s)])];
      t = (1.0 - o.rho) * t + deposit;
    }
    if (o.stall_iterations > 0 && stall >= o.stall_iterations) break;
    if (o.time_limit_ms > 0.0 &&
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_time)
                .count() >= o.time_limit_ms)
      break;
  }
  return tour_detail::makeTour(costs, std::move(best));
}

}  // namespace gvdx
