// Open-path TSP solvers on seeded random Euclidean instances (points uniform in 100 x 100 m).
// Each benchmark cycles through 16 instances of its size, so the time is a mean over instances.
// Run: tour_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

#include "gvdx/tour/ant_colony.h"
#include "gvdx/tour/held_karp.h"
#include "gvdx/tour/local_search.h"
#include "gvdx/tour/nearest_neighbour.h"

namespace {

std::vector<gvdx::CostMatrix> instances(int n) {
  std::mt19937_64 rng(1000 + std::uint64_t(n));
  std::uniform_real_distribution<double> coord(0.0, 100.0);
  std::vector<gvdx::CostMatrix> out;
  for (int k = 0; k < 16; ++k) {
    std::vector<gvdx::Point2> points(static_cast<std::size_t>(n));
    for (auto& p : points) p = {coord(rng), coord(rng)};
    out.push_back(gvdx::CostMatrix::euclidean(points));
  }
  return out;
}

void runSolver(benchmark::State& state, const gvdx::TourSolver& solver) {
  const auto cases = instances(int(state.range(0)));
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(solver.solve(cases[k]));
    k = (k + 1) % cases.size();
  }
}

void BM_AntColony(benchmark::State& state) {
  runSolver(state, gvdx::AntColonySolver());
}
BENCHMARK(BM_AntColony)->Arg(10)->Arg(20)->Arg(30)->Arg(50)->Unit(benchmark::kMillisecond);

void BM_HeldKarp(benchmark::State& state) {
  runSolver(state, gvdx::HeldKarpSolver());
}
BENCHMARK(BM_HeldKarp)->Arg(10)->Arg(14)->Unit(benchmark::kMillisecond);

void BM_NearestNeighbourLocalSearch(benchmark::State& state) {
  runSolver(state, gvdx::NearestNeighbourSolver());
}
BENCHMARK(BM_NearestNeighbourLocalSearch)->Arg(30)->Unit(benchmark::kMillisecond);

// 2-opt alone from a random order (the copy of 30 ints is part of the time, and negligible).
void BM_TwoOpt(benchmark::State& state) {
  const int n = int(state.range(0));
  const auto cases = instances(n);
  std::mt19937_64 rng(7);
  std::vector<std::vector<int>> starts;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    std::vector<int> order(static_cast<std::size_t>(n));
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin() + 1, order.end(), rng);
    starts.push_back(order);
  }
  std::size_t k = 0;
  for (auto _ : state) {
    std::vector<int> order = starts[k];
    benchmark::DoNotOptimize(gvdx::twoOpt(cases[k], order));
    k = (k + 1) % cases.size();
  }
}
BENCHMARK(BM_TwoOpt)->Arg(30)->Unit(benchmark::kMillisecond);

}  // namespace
