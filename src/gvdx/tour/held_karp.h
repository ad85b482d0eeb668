#pragma once
// Exact open-path TSP by Held-Karp dynamic programming over subsets of nodes 1..n-1:
// O(2^(n-1) n^2) time and O(2^(n-1) n) memory. The reference the heuristics are tested against.

#include "gvdx/tour/tour.h"

namespace gvdx {

class HeldKarpSolver final : public TourSolver {
 public:
  /// Largest n solved: 2^15 * 15 states, about 4 MB and a few milliseconds. Larger inputs throw
  /// std::invalid_argument rather than silently taking seconds and gigabytes.
  static constexpr int kMaxNodes = 16;

  /// An optimal tour (fewest infinite edges, then least cost; ties go to the first found).
  Tour solve(const CostMatrix& costs) const override;
};

}  // namespace gvdx
