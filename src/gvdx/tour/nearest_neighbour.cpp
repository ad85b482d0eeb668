#include "gvdx/tour/nearest_neighbour.h"

#include <stdexcept>

#include "gvdx/tour/detail.h"

namespace gvdx {

NearestNeighbourSolver::NearestNeighbourSolver(LocalSearchOptions local_search)
    : local_search_(local_search) {
  if (local_search_.or_opt_max_segment < 1 || local_search_.max_rounds < 1 ||
      local_search_.or_opt_neighbours < 0)
    throw std::invalid_argument("NearestNeighbourSolver: invalid local search options");
}

Tour NearestNeighbourSolver::solve(const CostMatrix& costs) const {
  if (costs.size() <= 2) return tour_detail::trivialTour(costs);
  const tour_detail::Penalised c(costs);
  std::vector<int> order = tour_detail::nearestNeighbourOrder(c);
  tour_detail::localSearch(c, order, local_search_,
                           tour_detail::neighboursFor(c, local_search_).get());
  return tour_detail::makeTour(costs, std::move(order));
}

}  // namespace gvdx
