// rrt's filter on the built-in Env-6 (30 x 30 m): a full deterministic run from the default
// start, reporting how large the filter's point set got (it must stay bounded: only cluster
// centres survive a pass) and the per-pass cost of the mean-shift filter on the largest set.

#include <benchmark/benchmark.h>

#include <random>

#include "gvdx/explore/rrt_explorer.h"
#include "gvdx/io/environments.h"
#include "gvdx/io/map_io.h"
#include "gvdx/sim/simulation.h"

namespace gvdx {
namespace {

void BM_RrtFullRunEnv6(benchmark::State& state) {
  const auto envs = loadEnvironmentList(defaultMapsDirectory());
  const auto& e = findEnvironment(envs, "env-6");
  const OccupancyGrid truth = loadMap(e.map_file).grid;
  for (auto _ : state) {
    Simulation sim(truth, RunConfig{}, {"rrt", e.start, 1, true, {}});
    const RunResult r = sim.run();
    const auto& rrt = dynamic_cast<const RrtExplorer&>(sim.explorer());
    const auto filter = summarize(r.profile.stages().at("frontiers"));
    state.counters["sim_time_s"] = r.time_s;
    state.counters["coverage"] = r.coverage;
    state.counters["decisions"] = r.decisions;
    state.counters["filter_passes"] = double(rrt.stats().filter_passes);
    state.counters["detections"] = double(rrt.stats().detections);
    state.counters["max_points_in"] = double(rrt.stats().max_points_in);
    state.counters["max_points_kept"] = double(rrt.stats().max_points_kept);
    state.counters["filter_median_ms"] = filter.median;
    state.counters["filter_p95_ms"] = filter.p95;
    state.counters["filter_max_ms"] = filter.max;
    state.counters["global_tree"] = double(rrt.globalTreeSize());
  }
}
BENCHMARK(BM_RrtFullRunEnv6)->Iterations(1)->Unit(benchmark::kSecond);

// The clustering alone on an unbounded input: what the filter would cost without the bound.
void BM_MeanShift(benchmark::State& state) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 30.0);
  std::vector<Point2> points(std::size_t(state.range(0)));
  for (auto& p : points) p = {u(rng), u(rng) * 0.2};  // a band, as frontier points lie
  for (auto _ : state) benchmark::DoNotOptimize(meanShiftCentres(points, 0.3));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_MeanShift)->RangeMultiplier(4)->Range(64, 16384)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace gvdx
