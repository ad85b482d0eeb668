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

Neighbours::Neighbours(const Penalised& c, int k) {
  const int n = c.size();
  k_ = std::max(0, std::min(k, n - 2));
  pred_.resize(std::size_t(n) * std::size_t(k_));
  succ_.resize(std::size_t(n) * std::size_t(k_));
  std::vector<int> cand;
  for (int v = 0; v < n; ++v) {
    cand.clear();
    for (int u = 0; u < n; ++u)
      if (u != v) cand.push_back(u);
    const auto by_in = [&](int x, int y) {
      return c.at(x, v) < c.at(y, v) || (c.at(x, v) == c.at(y, v) && x < y);
    };
    const std::size_t kk = std::min(std::size_t(k_), cand.size());
    std::partial_sort(cand.begin(), cand.begin() + std::ptrdiff_t(kk), cand.end(), by_in);
    std::copy(cand.begin(), cand.begin() + std::ptrdiff_t(kk),
              pred_.begin() + std::ptrdiff_t(std::size_t(v) * std::size_t(k_)));
    cand.clear();
    for (int w = 1; w < n; ++w)
      if (w != v) cand.push_back(w);
    const auto by_out = [&](int x, int y) {
      return c.at(v, x) < c.at(v, y) || (c.at(v, x) == c.at(v, y) && x < y);
    };
    const std::size_t ks = std::min(std::size_t(k_), cand.size());
    std::partial_sort(cand.begin(), cand.begin() + std::ptrdiff_t(ks), cand.end(), by_out);
    // neighboursFor only asks for k < n - 2, so there are always k successors; pad defensively.
    for (std::size_t t = 0; t < std::size_t(k_); ++t)
      succ_[std::size_t(v) * std::size_t(k_) + t] = ks ? cand[std::min(t, ks - 1)] : 1;
  }
}

std::unique_ptr<Neighbours> neighboursFor(const Penalised& c, const LocalSearchOptions& options) {
  if (!options.or_opt || options.or_opt_neighbours <= 0 ||
      options.or_opt_neighbours >= c.size() - 2)
    return nullptr;
  return std::make_unique<Neighbours>(c, options.or_opt_neighbours);
}

double orOpt(const Penalised& c, std::vector<int>& o, int max_segment, const Neighbours* nb) {
  if (max_segment < 1) throw std::invalid_argument("orOpt: max_segment must be >= 1");
  const int n = int(o.size());
  double cost = pathCost(c, o);
  if (n < 3) return cost;
  std::vector<int> moved, pos(static_cast<std::size_t>(n));
  moved.reserve(std::size_t(n));
  for (int t = 0; t < n; ++t) pos[std::size_t(o[std::size_t(t)])] = t;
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
    // Tries inserting the segment between positions k and k + 1 (k = n - 1: at the open end).
    const auto tryInsert = [&](int k, bool reversed) {
      if (k >= i - 1 && k <= i + len - 1) return false;
      const int p = o[std::size_t(k)];
      const int q = k + 1 < n ? o[std::size_t(k + 1)] : -1;
      const int head = reversed ? s1 : s0;
      const int tail = reversed ? s0 : s1;
      const double paste = c.at(p, head) + (reversed ? inner_bwd : inner_fwd) +
                           (q >= 0 ? c.at(tail, q) - c.at(p, q) : 0.0);
      if (cut + paste >= -tol) return false;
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
      if (!(new_cost < cost)) return false;  // exact check: rounding never worsens the path
      o.swap(moved);
      cost = new_cost;
      for (int t = 0; t < n; ++t) pos[std::size_t(o[std::size_t(t)])] = t;
      return true;
    };
    for (int reversed = 0; reversed < (len > 1 ? 2 : 1) && !applied; ++reversed) {
      if (nb == nullptr) {
        for (int k = 0; k < n && !applied; ++k) applied = tryInsert(k, reversed);
        continue;
      }
      const int head = reversed ? s1 : s0;
      const int tail = reversed ? s0 : s1;
      const int* pred = nb->predecessors(head);
      const int* succ = nb->successors(tail);
      for (int r = 0; r < nb->k() && !applied; ++r) {
        applied = tryInsert(pos[std::size_t(pred[r])], reversed);
        if (!applied) applied = tryInsert(pos[std::size_t(succ[r])] - 1, reversed);
      }
      if (!applied) applied = tryInsert(n - 1, reversed);
    }
    if (applied) since = -1;  // a full cycle from here on must find nothing
    if (++i + len > n) {
      i = 1;
      len = len == max_len ? 1 : len + 1;
    }
  }
  return cost;
}

double localSearch(const Penalised& c, std::vector<int>& order, const LocalSearchOptions& options,
                   const Neighbours* neighbours) {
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
      const double next = orOpt(c, order, options.or_opt_max_segment, neighbours);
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

double orOpt(const CostMatrix& costs, std::vector<int>& order, int max_segment, int neighbours) {
  checkOrder(costs, order);
  if (neighbours < 0) throw std::invalid_argument("orOpt: neighbours must be >= 0");
  const tour_detail::Penalised c(costs);
  LocalSearchOptions o;
  o.or_opt_neighbours = neighbours;
  const auto nb = tour_detail::neighboursFor(c, o);
  tour_detail::orOpt(c, order, max_segment, nb.get());
  return pathCost(costs, order);
}

double localSearch(const CostMatrix& costs, std::vector<int>& order,
                   const LocalSearchOptions& options) {
  checkOrder(costs, order);
  if (options.or_opt && options.or_opt_max_segment < 1)
    throw std::invalid_argument("localSearch: or_opt_max_segment must be >= 1");
  if (options.or_opt_neighbours < 0)
    throw std::invalid_argument("localSearch: or_opt_neighbours must be >= 0");
  const tour_detail::Penalised c(costs);
  tour_detail::localSearch(c, order, options, tour_detail::neighboursFor(c, options).get());
  return pathCost(costs, order);
}

}  // namespace gvdx
