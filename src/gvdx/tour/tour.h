#pragma once
// The open-path travelling-salesman problem the explorer solves when it orders global frontier
// clusters (paper, section III-C): node 0 is the robot, the path starts there and visits every
// other node exactly once, with no return. The paper models this as a closed tour through a
// virtual start whose incoming costs are 0; dropping the closing edge is the same thing, so the
// costs into node 0 (column 0) are never read.
//
// Contract shared by every TourSolver (and by pathCost and the local search):
//  - Costs are a square matrix, row-major, costs.at(i, j) = cost of travelling from i to j. It
//    may be asymmetric. The diagonal and column 0 are never used.
//  - Every entry must be >= 0 or +infinity; NaN or a negative entry (including -infinity) makes
//    CostMatrix's constructor and set() throw std::invalid_argument, so a CostMatrix is always
//    valid by construction.
//  - +infinity means "unreachable". Solvers treat an infinite edge as a huge finite penalty
//    larger than any finite path, so they first minimise the number of infinite edges and then
//    the finite cost: a finite path is returned whenever the solver finds one (Held-Karp always
//    does when one exists). When every path needs an infinite edge the order is still a full
//    permutation and Tour::cost is +infinity.
//  - n = 0: order {} and cost 0. n = 1: order {0} and cost 0. n = 2: order {0, 1} and cost
//    costs.at(0, 1).
//  - The result's order starts with 0 and is a permutation of 0..n-1; its cost equals
//    pathCost(costs, order) exactly.

#include <cstddef>
#include <vector>

#include "gvdx/grid/geometry.h"

namespace gvdx {

/// A square matrix of non-negative (possibly infinite) travel costs, row-major.
class CostMatrix {
 public:
  CostMatrix() = default;
  /// An n x n matrix of zeros. Throws std::invalid_argument if n < 0.
  explicit CostMatrix(int n);
  /// An n x n matrix from row-major values (size n * n). Throws std::invalid_argument on a size
  /// mismatch, a NaN or a negative entry.
  CostMatrix(int n, std::vector<double> row_major);

  /// The Euclidean distance matrix of the points (symmetric; point 0 is the start).
  static CostMatrix euclidean(const std::vector<Point2>& points);

  int size() const { return n_; }
  double at(int from, int to) const { return values_[index(from, to)]; }
  /// Sets one entry. Throws std::invalid_argument on NaN or a negative value.
  void set(int from, int to, double cost);
  const std::vector<double>& values() const { return values_; }

  friend bool operator==(const CostMatrix&, const CostMatrix&) = default;

 private:
  std::size_t index(int from, int to) const {
    return std::size_t(from) * std::size_t(n_) + std::size_t(to);
  }
  int n_ = 0;
  std::vector<double> values_;
};

/// A visiting order starting at node 0 and its open-path cost (no return edge).
struct Tour {
  std::vector<int> order;
  double cost = 0.0;
  friend bool operator==(const Tour&, const Tour&) = default;
};

/// Throws std::invalid_argument unless order is a permutation of 0..n-1 starting with 0
/// (empty when n = 0).
void checkOrder(const CostMatrix& costs, const std::vector<int>& order);

/// The open-path cost of order: the sum of costs.at(order[k], order[k + 1]). +infinity if any
/// edge is infinite. Throws std::invalid_argument if order fails checkOrder.
double pathCost(const CostMatrix& costs, const std::vector<int>& order);

/// Solves the open-path TSP from node 0 under the contract at the top of this header.
/// Implementations are const and deterministic: the same input gives the same Tour.
class TourSolver {
 public:
  virtual ~TourSolver();
  virtual Tour solve(const CostMatrix& costs) const = 0;
};

}  // namespace gvdx
