#include "gvdx/tour/tour.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "gvdx/tour/detail.h"

namespace gvdx {
namespace {

void checkEntry(double v) {
  if (std::isnan(v)) throw std::invalid_argument("CostMatrix: NaN cost");
  if (v < 0.0) throw std::invalid_argument("CostMatrix: negative cost " + std::to_string(v));
}

}  // namespace

CostMatrix::CostMatrix(int n) {
  if (n < 0) throw std::invalid_argument("CostMatrix: negative size");
  n_ = n;
  values_.assign(std::size_t(n) * std::size_t(n), 0.0);
}

CostMatrix::CostMatrix(int n, std::vector<double> row_major) {
  if (n < 0) throw std::invalid_argument("CostMatrix: negative size");
  if (row_major.size() != std::size_t(n) * std::size_t(n))
    throw std::invalid_argument("CostMatrix: expected n * n values");
  for (double v : row_major) checkEntry(v);
  n_ = n;
  values_ = std::move(row_major);
}

CostMatrix CostMatrix::euclidean(const std::vector<Point2>& points) {
  const int n = int(points.size());
  CostMatrix m(n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      m.set(i, j, distance(points[std::size_t(i)], points[std::size_t(j)]));
  return m;
}

void CostMatrix::set(int from, int to, double cost) {
  if (from < 0 || to < 0 || from >= n_ || to >= n_)
    throw std::invalid_argument("CostMatrix::set: index out of range");
  checkEntry(cost);
  values_[index(from, to)] = cost;
}

void checkOrder(const CostMatrix& costs, const std::vector<int>& order) {
  const int n = costs.size();
  if (int(order.size()) != n) throw std::invalid_argument("tour order: wrong length");
  if (n == 0) return;
  if (order[0] != 0) throw std::invalid_argument("tour order: must start at node 0");
  std::vector<char> seen(std::size_t(n), 0);
  for (int v : order) {
    if (v < 0 || v >= n || seen[std::size_t(v)])
      throw std::invalid_argument("tour order: not a permutation of 0..n-1");
    seen[std::size_t(v)] = 1;
  }
}

double pathCost(const CostMatrix& costs, const std::vector<int>& order) {
  checkOrder(costs, order);
  double total = 0.0;
  for (std::size_t k = 1; k < order.size(); ++k) total += costs.at(order[k - 1], order[k]);
  return total;
}

TourSolver::~TourSolver() = default;

namespace tour_detail {

Penalised::Penalised(const CostMatrix& costs) : n_(costs.size()) {
  double max_finite = 0.0;
  double min_positive = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n_; ++i)
    for (int j = 1; j < n_; ++j) {
      const double v = costs.at(i, j);
      if (i == j || !std::isfinite(v)) continue;
      max_finite = std::max(max_finite, v);
      if (v > 0.0) min_positive = std::min(min_positive, v);
    }
  min_positive_ = std::isfinite(min_positive) ? min_positive : 1.0;
  const double penalty = double(n_) * max_finite + 1.0;
  if (!std::isfinite(penalty))
    throw std::invalid_argument("CostMatrix: finite costs too large to penalise infinite ones");
  c_.resize(costs.values().size());
  for (std::size_t k = 0; k < c_.size(); ++k) {
    const double v = costs.values()[k];
    c_[k] = std::isfinite(v) ? v : penalty;
  }
  // Column 0 is never used; zero it so it can never poison a sum.
  for (int i = 0; i < n_; ++i) c_[std::size_t(i) * std::size_t(n_)] = 0.0;
}

double pathCost(const Penalised& c, const std::vector<int>& order) {
  double total = 0.0;
  for (std::size_t k = 1; k < order.size(); ++k) total += c.at(order[k - 1], order[k]);
  return total;
}

std::vector<int> nearestNeighbourOrder(const Penalised& c) {
  const int n = c.size();
  std::vector<int> order;
  if (n == 0) return order;
  order.reserve(std::size_t(n));
  std::vector<char> visited(std::size_t(n), 0);
  int current = 0;
  visited[0] = 1;
  order.push_back(0);
  for (int step = 1; step < n; ++step) {
    int best = -1;
    for (int j = 1; j < n; ++j)
      if (!visited[std::size_t(j)] && (best < 0 || c.at(current, j) < c.at(current, best)))
        best = j;
    visited[std::size_t(best)] = 1;
    order.push_back(best);
    current = best;
  }
  return order;
}

Tour makeTour(const CostMatrix& costs, std::vector<int> order) {
  Tour t;
  t.cost = pathCost(costs, order);
  t.order = std::move(order);
  return t;
}

Tour trivialTour(const CostMatrix& costs) {
  std::vector<int> order;
  for (int i = 0; i < costs.size(); ++i) order.push_back(i);
  return makeTour(costs, std::move(order));
}

}  // namespace tour_detail
}  // namespace gvdx
