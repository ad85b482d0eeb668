#pragma once
// Internal to src/gvdx/tour: a finite copy of a CostMatrix in which +infinity is replaced by a
// penalty larger than any finite open path, so every solver can do plain arithmetic and still
// prefers paths with fewer unreachable edges.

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

double pathCost(const Penalised& c, const std::vector<int>& order);
/// Local search on the penalised costs; order must already be valid. Returns the penalised cost.
double localSearch(const Penalised& c, std::vector<int>& order, const LocalSearchOptions& options);
double twoOpt(const Penalised& c, std::vector<int>& order);
double orOpt(const Penalised& c, std::vector<int>& order, int max_segment);
/// Greedy path from 0: always the cheapest unvisited node next (lowest index on ties).
std::vector<int> nearestNeighbourOrder(const Penalised& c);
/// The Tour of a valid order: pathCost on the original (possibly infinite) costs.
Tour makeTour(const CostMatrix& costs, std::vector<int> order);
/// The answer for n <= 2, which every solver shares.
Tour trivialTour(const CostMatrix& costs);

}  // namespace gvdx::tour_detail
