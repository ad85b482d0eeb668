#include "gvdx/tour/local_search.h"

#include <algorithm>
#include <stdexcept>

#include "gvdx/tour/detail.h"

namespace gvdx {
namespace tour_detail {
namespace {

// Moves must beat this to be tried: the relative noise of prefix-sum differences is ~1e-15.
double tolerance(double cost) {
  return 1e-12 * cost;
}

}  // namespace

double twoOpt(const Penalised& c, std::vector<int>& o) {
  const int n = int(o.size());
  double cost = pathCost(c, o);
  if (n < 3) return cost;
  std::vector<double> fwd(std::size_t(n), 0.0), bwd(std::size_t(n), 0.0);
  for (;;) {
    for (int t = 0; t + 1 < n; ++t) {
      fwd[std::size_t(t + 1)] =
          fwd[std::size_t(t)] + c.at(o[std::size_t(t)], o[std::size_t(t + 1)]);
      bwd[std::size_t(t + 1)] =
          bwd[std::size_t(t)] + c.at(o[std::size_t(t + 1)], o[std::size_t(t)]);
    }
    double best = -tolerance(cost);
    int bi = -1, bj = -1;
    for (int i = 1; i + 1 < n; ++i) {
      const int a = o[std::size_t(i - 1)];
      const int first = o[std::size_t(i)];
      for (int j = i + 1; j < n; ++j) {
        const int last = o[std::size_t(j)];
        double old_cost = c.at(a, first) + (fwd[std::size_t(j)] - fwd[std::size_t(i)]);
        double new_cost = c.at(a, last) + (bwd[std::size_t(j)] - bwd[std::size_t(i)]);
        if (j + 1 < n) {
          const int b = o[std::size_t(j + 1)];
          old_cost += c.at(last, b);
          new_cost += c.at(first, b);
        }
        const double delta = new_cost - old_cost;
        if (delta < best) {
          best = delta;
          bi = i;
          bj = j;
        }
      }
    }
    if (bi < 0) return cost;
    std::reverse(o.begin() + bi, o.begin() + bj + 1);
    const double new_cost = pathCost(c, o);
    if (!(new_cost < cost)) {  // rounding fooled the delta: undo and stop
      std::reverse(o.begin() + bi, o.begin() + bj + 1);
      return cost;
    }
    cost = new_cost;
  }
}

double orOpt(const Penalised& c, std::vector<int>& o, int max_segment) {
  if (max_segment < 1) throw std::invalid_argument("orOpt: max_segment must be >= 1");
  const int n = int(o.size());
  double cost = pathCost(c, o);
  if (n < 3) return cost;
  std::vector<int> moved;
  moved.reserve(std::size_t(n));
  // The (segment length, segment start) pairs are scanned cyclically; after a move the scan
  // goes on with the changed path, and stops once a full cycle of pairs finds nothing.
  const int max_len = std::min(max_segment, n - 2);
  int pairs = 0;
  for (int len = 1; len <= max_len; ++len) pairs += n - len;
  int len = 1, i = 1;
  for (int since = 0; since < pairs; ++since) {
    const int a = o[std::size_t(i - 1)];
    const int s0 = o[std::size_t(i)];
    const int s1 = o[std::size_t(i + len - 1)];
    const int b = i + len < n ? o[std::size_t(i + len)] : -1;
    double inner_fwd = 0.0, inner_bwd = 0.0;
    for (int t = i; t < i + len - 1; ++t) {
      inner_fwd += c.at(o[std::size_t(t)], o[std::size_t(t + 1)]);
      inner_bwd += c.at(o[std::size_t(t + 1)], o[std::size_t(t)]);
    }
    // Cutting the segment out and closing the gap.
    const double cut = (b >= 0 ? c.at(a, b) - c.at(s1, b) : 0.0) - c.at(a, s0) - inner_fwd;
    const double tol = tolerance(cost);
    bool applied = false;
    for (int k = 0; k < n && !applied; ++k) {
      if (k >= i - 1 && k <= i + len - 1) continue;
      const int p = o[std::size_t(k)];
      const int q = k + 1 < n ? o[std::size_t(k + 1)] : -1;
      const double gap = q >= 0 ? c.at(p, q) : 0.0;
      for (int reversed = 0; reversed < (len > 1 ? 2 : 1) && !applied; ++reversed) {
        const int head = reversed ? s1 : s0;
        const int tail = reversed ? s0 : s1;
        const double paste = c.at(p, head) + (reversed ? inner_bwd : inner_fwd) +
                             (q >= 0 ? c.at(tail, q) : 0.0) - gap;
        if (cut + paste >= -tol) continue;
        moved.clear();
        for (int t = 0; t < n; ++t) {
          if (t >= i && t < i + len) continue;
          moved.push_back(o[std::size_t(t)]);
          if (t == k) {
            if (reversed)
              for (int u = i + len - 1; u >= i; --u) moved.push_back(o[std::size_t(u)]);
            else
              for (int u = i; u < i + len; ++u) moved.push_back(o[std::size_t(u)]);
          }
        }
        const double new_cost = pathCost(c, moved);
        if (new_cost < cost) {  // exact check: rounding can never make a move worsen the path
          o.swap(moved);
          cost = new_cost;
          applied = true;
        }
      }
    }
    if (applied) since = -1;  // a full cycle from here on must find nothing
    if (++i + len > n) {
      i = 1;
      len = len == max_len ? 1 : len + 1;
    }
  }
  return cost;
}

double localSearch(const Penalised& c, std::vector<int>& order, const LocalSearchOptions& options) {
  double cost = pathCost(c, order);
  // Each neighbourhood runs to its local optimum; one only needs to run again after the other
  // changed the path.
  bool need_two = options.two_opt, need_or = options.or_opt;
  for (int round = 0; round < options.max_rounds && (need_two || need_or); ++round) {
    if (need_two) {
      const double next = twoOpt(c, order);
      need_two = false;
      if (next < cost) need_or = options.or_opt;
      cost = next;
    }
    if (need_or) {
      const double next = orOpt(c, order, options.or_opt_max_segment);
      need_or = false;
      if (next < cost) need_two = options.two_opt;
      cost = next;
    }
  }
  return cost;
}

}  // namespace tour_detail

double twoOpt(const CostMatrix& costs, std::vector<int>& order) {
  checkOrder(costs, order);
  tour_detail::twoOpt(tour_detail::Penalised(costs), order);
  return pathCost(costs, order);
}

double orOpt(const CostMatrix& costs, std::vector<int>& order, int max_segment) {
  checkOrder(costs, order);
  tour_detail::orOpt(tour_detail::Penalised(costs), order, max_segment);
  return pathCost(costs, order);
}

double localSearch(const CostMatrix& costs, std::vector<int>& order,
                   const LocalSearchOptions& options) {
  checkOrder(costs, order);
  if (options.or_opt && options.or_opt_max_segment < 1)
    throw std::invalid_argument("localSearch: or_opt_max_segment must be >= 1");
  tour_detail::localSearch(tour_detail::Penalised(costs), order, options);
  return pathCost(costs, order);
}

}  // namespace gvdx
