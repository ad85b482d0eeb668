#include "gvdx/tour/held_karp.h"

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "gvdx/tour/detail.h"

namespace gvdx {

Tour HeldKarpSolver::solve(const CostMatrix& costs) const {
  const int n = costs.size();
  if (n > kMaxNodes)
    throw std::invalid_argument("HeldKarpSolver: " + std::to_string(n) +
                                " nodes exceeds the limit of " + std::to_string(kMaxNodes));
  if (n <= 2) return tour_detail::trivialTour(costs);
  const tour_detail::Penalised c(costs);
  // Node v in 1..n-1 is bit v - 1; dp[set * m + j] = cheapest path from 0 through exactly `set`
  // ending at node j + 1 (j in set).
  const int m = n - 1;
  const std::size_t sets = std::size_t(1) << m;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> dp(sets * std::size_t(m), kInf);
  std::vector<std::int8_t> parent(sets * std::size_t(m), -1);
  for (int j = 0; j < m; ++j)
    dp[(std::size_t(1) << j) * std::size_t(m) + std::size_t(j)] = c.at(0, j + 1);
  for (std::size_t set = 1; set < sets; ++set) {
    for (int j = 0; j < m; ++j) {
      if (!(set >> j & 1)) continue;
      const double here = dp[set * std::size_t(m) + std::size_t(j)];
      if (here == kInf) continue;
      for (int k = 0; k < m; ++k) {
        if (set >> k & 1) continue;
        const std::size_t next = (set | (std::size_t(1) << k)) * std::size_t(m) + std::size_t(k);
        const double via = here + c.at(j + 1, k + 1);
        if (via < dp[next]) {
          dp[next] = via;
          parent[next] = std::int8_t(j);
        }
      }
    }
  }
  const std::size_t full = sets - 1;
  int end = 0;
  for (int j = 1; j < m; ++j)
    if (dp[full * std::size_t(m) + std::size_t(j)] < dp[full * std::size_t(m) + std::size_t(end)])
      end = j;
  std::vector<int> order(std::size_t(n), 0);
  std::size_t set = full;
  for (int pos = n - 1, j = end; pos >= 1; --pos) {
    order[std::size_t(pos)] = j + 1;
    const int prev = parent[set * std::size_t(m) + std::size_t(j)];
    set &= ~(std::size_t(1) << j);
    j = prev;
  }
  return tour_detail::makeTour(costs, std::move(order));
}

}  // namespace gvdx
