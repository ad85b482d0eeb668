#include "gvdx/tour/ant_colony.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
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

// One solve's colony: the heuristic and pheromone matrices, and the ants' scratch space.
class Colony {
 public:
  Colony(const tour_detail::Penalised& c, const AntColonyOptions& o)
      : c_(c),
        o_(o),
        n_(std::size_t(c.size())),
        rng_(std::uint64_t(o.seed) * 0x2545f4914f6cdd1dULL + 1),
        floor_cost_(1e-3 * c.minPositive()),
        heuristic_(n_ * n_, 0.0),
        neighbours_(tour_detail::neighboursFor(c, o.local)),
        weight_(n_) {
    // eta^beta; a zero cost counts as a thousandth of the cheapest positive one.
    for (std::size_t i = 0; i < n_; ++i)
      for (std::size_t j = 1; j < n_; ++j)
        if (i != j)
          heuristic_[i * n_ + j] =
              std::pow(1.0 / std::max(c.at(int(i), int(j)), floor_cost_), o.beta);
    rest_.reserve(n_);
  }

  /// Starts the pheromone at tau0 = 1 / (n L_nn); returns the nearest-neighbour path after
  /// local search, the first best-so-far.
  std::vector<int> start(double& best_cost) {
    std::vector<int> best = tour_detail::nearestNeighbourOrder(c_);
    const double nn_cost = tour_detail::pathCost(c_, best);
    best_cost = localSearch(best);
    tau0_ = 1.0 / (double(n_) * std::max(nn_cost, double(n_) * floor_cost_));
    tau_.assign(n_ * n_, tau0_);
    return best;
  }

  /// One ant's path from node 0, with the ACS local update on every edge it takes.
  void construct(std::vector<int>& path) {
    rest_.clear();
    for (int j = 1; j < int(n_); ++j) rest_.push_back(j);
    path[0] = 0;
    int cur = 0;
    for (std::size_t step = 1; step < n_; ++step) {
      const std::size_t row = std::size_t(cur) * n_;
      const std::size_t pick = pickFrom(row);
      const int next = rest_[pick];
      rest_[pick] = rest_.back();
      rest_.pop_back();
      double& t = tau_[row + std::size_t(next)];
      t = (1.0 - o_.xi) * t + o_.xi * tau0_;
      path[step] = next;
      cur = next;
    }
  }

  /// The global update on the best-so-far path's edges.
  void deposit(const std::vector<int>& best, double best_cost) {
    const double amount = o_.rho / std::max(best_cost, double(n_) * floor_cost_);
    for (std::size_t s = 1; s < n_; ++s) {
      double& t = tau_[std::size_t(best[s - 1]) * n_ + std::size_t(best[s])];
      t = (1.0 - o_.rho) * t + amount;
    }
  }

  double localSearch(std::vector<int>& path) const {
    return tour_detail::localSearch(c_, path, o_.local, neighbours_.get());
  }

 private:
  // The position in rest_ of the next node: the best-weighted with probability q0, else sampled.
  std::size_t pickFrom(std::size_t row) {
    const int k = int(rest_.size());
    double total = 0.0;
    for (int r = 0; r < k; ++r) {
      const std::size_t e = row + std::size_t(rest_[std::size_t(r)]);
      const double t = o_.alpha == 1.0 ? tau_[e] : std::pow(tau_[e], o_.alpha);
      weight_[std::size_t(r)] = t * heuristic_[e];
      total += weight_[std::size_t(r)];
    }
    // Every weight underflowed: any choice is as good.
    if (!(total > 0.0) || !std::isfinite(total)) return std::size_t(rng_.below(k));
    int pick = 0;
    if (rng_.uniform() < o_.q0) {
      for (int r = 1; r < k; ++r)
        if (weight_[std::size_t(r)] > weight_[std::size_t(pick)]) pick = r;
      return std::size_t(pick);
    }
    double x = rng_.uniform() * total;
    for (int r = 0; r < k; ++r) {
      x -= weight_[std::size_t(r)];
      if (x < 0.0) return std::size_t(r);
    }
    return std::size_t(k - 1);
  }

  const tour_detail::Penalised& c_;
  const AntColonyOptions& o_;
  const std::size_t n_;
  SplitMix64 rng_;
  const double floor_cost_;
  std::vector<double> heuristic_, tau_;
  double tau0_ = 0.0;
  std::unique_ptr<tour_detail::Neighbours> neighbours_;
  std::vector<double> weight_;
  std::vector<int> rest_;
};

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
  Colony colony(c, o);
  double best_cost = 0.0;
  std::vector<int> best = colony.start(best_cost);
  const std::size_t nodes = static_cast<std::size_t>(n);
  std::vector<int> path(nodes), iter_best(nodes);
  std::unordered_set<std::uint64_t> searched;
  int stall = 0;
  for (int iter = 0; iter < o.iterations; ++iter) {
    double iter_cost = std::numeric_limits<double>::infinity();
    for (int ant = 0; ant < o.ants; ++ant) {
      colony.construct(path);
      double cost = 0.0;
      if (o.local_search == "all") {
        // Ants often rebuild a path already searched in this solve: skip the repeat, its
        // result has already competed for the best.
        if (!searched.insert(pathHash(path)).second) continue;
        cost = colony.localSearch(path);
      } else {
        cost = tour_detail::pathCost(c, path);
      }
      if (cost < iter_cost) {
        iter_cost = cost;
        iter_best = path;
      }
    }
    if (o.local_search == "iteration_best") iter_cost = colony.localSearch(iter_best);
    if (iter_cost < best_cost) {
      best_cost = iter_cost;
      best = iter_best;
      stall = 0;
    } else {
      ++stall;
    }
    colony.deposit(best, best_cost);
    if (o.stall_iterations > 0 && stall >= o.stall_iterations) break;
    if (o.time_limit_ms > 0.0 &&
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_time)
                .count() >= o.time_limit_ms)
      break;
  }
  return tour_detail::makeTour(costs, std::move(best));
}

}  // namespace gvdx
