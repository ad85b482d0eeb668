#pragma once
// The cheap baseline: greedy nearest neighbour from node 0, then local search. O(n^2) to build,
// plus the local search (see local_search.h).

#include "gvdx/tour/local_search.h"
#include "gvdx/tour/tour.h"

namespace gvdx {

class NearestNeighbourSolver final : public TourSolver {
 public:
  /// Pass LocalSearchOptions{.two_opt = false, .or_opt = false} for the bare greedy path.
  explicit NearestNeighbourSolver(LocalSearchOptions local_search = {});
  Tour solve(const CostMatrix& costs) const override;

 private:
  LocalSearchOptions local_search_;
};

}  // namespace gvdx
