#pragma once
// Internal to src/gvdx/tour: a finite copy of a CostMatrix in which +infinity is replaced by a
// penalty larger than any finite open path, so every solver can do plain arithmetic and still
// prefers paths with fewer unreachable edges.

#include <memory>
#include <vector>

#include "gvdx/tour/local_search.h"
#include "gvdx/tour/tour.h"

namespace gvdx::tour_detail {

class Penalised {
 public:
  /// Throws std::invalid_argument if the penalty n * max_finite + 1 overflows.
  explicit Penalised(const CostMatrix& costs);
  int size() const { return n_; }
  double at(int from, int to) const {
    return c_[std::size_t(from) * std::size_t(n_) + std::size_t(to)];
  }
  /// Smallest positive finite off-diagonal entry (1 if none): the scale for "almost zero".
  double minPositive() const { return min_positive_; }

 private:
  int n_ = 0;
  std::vector<double> c_;
  double min_positive_ = 1.0;
};

/// For each node, its k cheapest predecessors (any node, 0 included) and k cheapest successors
/// (node 0 excluded: nothing is ever inserted before the start); ties by index.
class Neighbours {
 public:
  Neighbours(const Penalised& c, int k);
  int k() const { return k_; }
  const int* predecessors(int v) const { return &pred_[std::size_t(v) * std::size_t(k_)]; }
  const int* successors(int v) const { return &succ_[std::size_t(v) * std::size_t(k_)]; }

 private:
  int k_ = 0;
  std::vector<int> pred_, succ_;
};

double pathCost(const Penalised& c, const std::vector<int>& order);
/// Local search on the penalised costs; order must already be valid. Returns the penalised cost.
/// Or-opt tries every destination when neighbours is null, else only those next to a neighbour.
double localSearch(const Penalised& c, std::vector<int>& order, const LocalSearchOptions& options,
                   const Neighbours* neighbours);
double twoOpt(const Penalised& c, std::vector<int>& order);
double orOpt(const Penalised& c, std::vector<int>& order, int max_segment,
             const Neighbours* neighbours);
/// The Neighbours the options ask for (null when or_opt_neighbours is 0 or covers every node).
std::unique_ptr<Neighbours> neighboursFor(const Penalised& c, const LocalSearchOptions& options);
/// Greedy path from 0: always the cheapest unvisited node next (lowest index on ties).
std::vector<int> nearestNeighbourOrder(const Penalised& c);
/// The Tour of a valid order: pathCost on the original (possibly infinite) costs.
Tour makeTour(const CostMatrix& costs, std::vector<int> order);
/// The answer for n <= 2, which every solver shares.
Tour trivialTour(const CostMatrix& costs);

}  // namespace gvdx::tour_detail
