// Algorithm 1 over every node of a large map's GVD, as the gvd explorer runs it at each of its
// decisions (globalHeuristicFrontiers through its DiscCountCache), after a small change of the
// map: a 24 x 24 cell box at the border of the unknown half is revealed, then hidden again, in
// turn. Map: a seeded room map of 2000 x 2000 cells (the 200 m office's size at 0.1 m) whose
// right half is unknown. The map change and the GVD's distance update are not timed; the graph's
// update, which the extraction's first read of the graph makes, is.
// Run: explore_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include "gvdx/explore/disc_count_cache.h"
#include "gvdx/gvd/synthetic.h"

namespace gvdx {
namespace {

struct HalfKnown {
  OccupancyGrid truth, map;
  Gvd gvd;
  explicit HalfKnown(int size) : truth(makeRoomMap(size, size, 42)), map(truth) {
    for (int y = 0; y < size; ++y)
      for (int x = size / 2; x < size; ++x) map.at({x, y}) = kUnknown;
    gvd.build(map);
  }
};

void BM_GlobalHeuristicFrontiers(benchmark::State& state) {
  static HalfKnown scene(2000);
  const HeuristicFrontierOptions options{8, 2.0};
  DiscCountCache cache;
  globalHeuristicFrontiers(scene.gvd, options, cache);  // every disc counted once
  const int x0 = scene.map.geometry().width() / 2, y0 = scene.map.geometry().height() / 2;
  const CellBox box{x0, y0, x0 + 24, y0 + 24};
  std::size_t frontiers = 0, k = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const bool reveal = k++ % 2 == 0;
    for (int y = box.y0; y < box.y1; ++y)
      for (int x = box.x0; x < box.x1; ++x)
        scene.map.at({x, y}) = reveal ? scene.truth.at({x, y}) : kUnknown;
    scene.gvd.update(scene.map, box);
    cache.changed(scene.map.geometry(), box);
    state.ResumeTiming();
    frontiers = globalHeuristicFrontiers(scene.gvd, options, cache).size();
  }
  if (k % 2 == 1) {  // leave the map as it was for the next run
    for (int y = box.y0; y < box.y1; ++y)
      for (int x = box.x0; x < box.x1; ++x) scene.map.at({x, y}) = kUnknown;
    scene.gvd.update(scene.map, box);
  }
  state.counters["nodes"] = double(scene.gvd.graph().nodeCount());
  state.counters["frontiers"] = double(frontiers);
}
BENCHMARK(BM_GlobalHeuristicFrontiers)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace gvdx
