// Per-scan cost of the simulator's laser (exact ray casting) and mapper (log-odds integration),
// and the planner, on the built-in Env-6 (30 x 30 m) from its default start.

#include <benchmark/benchmark.h>

#include <optional>

#include "gvdx/io/environments.h"
#include "gvdx/io/map_io.h"
#include "gvdx/sim/simulation.h"

namespace gvdx {
namespace {

struct Env6 {
  OccupancyGrid truth;
  Pose2 start;
  Env6() {
    const auto envs = loadEnvironmentList(defaultMapsDirectory());
    const auto& e = findEnvironment(envs, "env-6");
    truth = loadMap(e.map_file).grid;
    start = e.start;
  }
};

const Env6& env6() {
  static const Env6 env;
  return env;
}

// Poses along the main corridor, so that scans see varied geometry.
Pose2 poseAt(int i) {
  const Pose2 s = env6().start;
  return {s.x + 0.2 * (i % 100), s.y, 0.05 * i};
}

void BM_LaserScan(benchmark::State& state) {
  const World world(env6().truth);
  const Laser laser(LaserOptions{});
  std::mt19937_64 rng(1);
  LaserScan scan;
  int i = 0;
  for (auto _ : state) {
    laser.scan(world, poseAt(i++), rng, scan);
    benchmark::DoNotOptimize(scan.ranges.data());
  }
  state.counters["beams"] = double(scan.ranges.size());
}
BENCHMARK(BM_LaserScan)->Unit(benchmark::kMicrosecond);

// Arg 0: the mapper walks every beam itself; 1: it replays the laser's walks (ScanTrace), as the
// simulator does. The map starts empty every 100 scans, so that scans meet unknown, partly known
// and saturated cells as in a run, not only saturated ones.
void BM_MapperIntegrate(benchmark::State& state) {
  const World world(env6().truth);
  const Laser laser(LaserOptions{});
  std::mt19937_64 rng(1);
  std::vector<LaserScan> scans(100);
  std::vector<ScanTrace> traces(100);
  for (std::size_t i = 0; i < 100; ++i)
    laser.scan(world, poseAt(int(i)), rng, scans[i], &traces[i]);
  const bool replay = state.range(0) != 0;
  std::optional<LogOddsMapper> mapper;
  std::size_t i = 0;
  for (auto _ : state) {
    if (i % 100 == 0) {
      state.PauseTiming();
      mapper.emplace(env6().truth.geometry(), MapperOptions{});
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(mapper->integrate(poseAt(int(i % 100)), scans[i % 100],
                                               replay ? &traces[i % 100] : nullptr));
    ++i;
  }
  state.SetLabel(replay ? "replays the laser's walks" : "walks itself");
}
BENCHMARK(BM_MapperIntegrate)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_PlanAcrossEnv6(benchmark::State& state) {
  GridPlanner planner(NavOptions{}, RobotOptions{});
  planner.setMap(env6().truth, CellBox::of(env6().truth.geometry()));
  const Point2 from = env6().start.position();
  const Point2 to{27.0, 3.0};
  for (auto _ : state) benchmark::DoNotOptimize(planner.plan(from, to, 0.3));
}
BENCHMARK(BM_PlanAcrossEnv6)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace gvdx
