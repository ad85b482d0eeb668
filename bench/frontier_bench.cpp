// The whole-map classic frontier search the gvd explorer's global strategy runs at each of its
// decisions (classicFrontiers with no window): the standing map, the wavefront's flood, the
// frontiers' grouping and goals, and the flood's step count at each goal (the path cost).
// Map: a seeded room map (gvdx/gvd/synthetic.h) whose right half is still unknown; the robot
// alternates between two cells so that each iteration scans anew. Arg 0: the standing map
// computes both its distance transforms; 1: it reads the Gvd's distances to not-free cells.
// Run: frontier_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include "gvdx/frontier/wavefront.h"
#include "gvdx/gvd/gvd.h"
#include "gvdx/gvd/synthetic.h"

namespace gvdx {
namespace {

struct HalfKnown {
  OccupancyGrid map;
  Gvd gvd;
  Point2 robots[2];
  explicit HalfKnown(int size) : map(makeRoomMap(size, size, 42)) {
    for (int y = 0; y < size; ++y)
      for (int x = size / 2; x < size; ++x) map.at({x, y}) = kUnknown;
    gvd.build(map);
    const GridGeometry& g = map.geometry();
    int found = 0;
    for (std::size_t i = 0; i < g.cellCount() && found < 2; ++i) {
      const Cell c = g.cellAt(i);
      if (c.x > size / 8 && c.y > size / 2 && gvd.sqDistance(c) > 100)
        robots[found++] = g.centerOf(c);
    }
  }
};

void BM_WholeMapFrontiers(benchmark::State& state) {
  static const HalfKnown scene(2000);
  WavefrontFrontierDetector detector(Footprint{}, FrontierOptions{});
  const bool read_gvd = state.range(0) == 1;
  std::size_t frontiers = 0, k = 0;
  double cost_m = 0.0;
  for (auto _ : state) {
    const Point2 robot = scene.robots[k++ % 2];
    const auto found =
        detector.detect(scene.map, robot, {}, 0.3, read_gvd ? &scene.gvd.sqDistances() : nullptr);
    for (const Frontier& f : found) cost_m += double(detector.steps(f.goal));
    frontiers = found.size();
  }
  benchmark::DoNotOptimize(cost_m);
  state.counters["frontiers"] = double(frontiers);
  state.counters["cells"] = double(scene.map.geometry().cellCount());
}
BENCHMARK(BM_WholeMapFrontiers)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace gvdx
