// Cost of one view-pose search (view_pose.h) by the lattice's pitch: a 6 x 3 m room, mapped,
// above a 0.2 m slot in a wall, with a 6 x 2 m room beyond it unknown but for the cone seen
// through the slot (soak plan 462 in small). The frontier is the cone's edges; candidates are the
// standing cells within the range of its targets.

#include <benchmark/benchmark.h>

#include "gvdx/frontier/view_pose.h"
#include "gvdx/frontier/wavefront.h"

namespace gvdx {
namespace {

struct Scene {
  OccupancyGrid map{GridGeometry(60, 60, 0.1), kUnknown};
  StandingMap standing;
  std::vector<Cell> frontier;
  Scene() {
    for (int y = 30; y < 60; ++y)
      for (int x = 0; x < 60; ++x) {
        const bool border = x == 0 || x == 59 || y == 59;
        const bool wall = y <= 31 && x != 29 && x != 30;
        map.at({x, y}) = border || wall ? kOccupied : kFree;
      }
    for (int y = 10; y < 30; ++y)  // the cone seen through the slot
      for (int x = 29 - (30 - y) / 4; x <= 30 + (30 - y) / 4; ++x) map.at({x, y}) = kFree;
    standing.compute(map, Footprint{0.18, 0.25}, {1.0, 5.0});
    const GridGeometry& g = map.geometry();
    for (std::size_t i = 0; i < g.cellCount(); ++i)
      if (WavefrontFrontierDetector::isFrontierCell(map, g.cellAt(i)))
        frontier.push_back(g.cellAt(i));
  }
};

void BM_BestViewPose(benchmark::State& state) {
  static const Scene scene;
  ViewPoseOptions options;
  options.stride_cells = int(state.range(0));
  int visible = 0;
  for (auto _ : state) {
    const auto pose = bestViewPose(scene.map, scene.standing, scene.frontier, options);
    visible = pose ? pose->visible : 0;
    benchmark::DoNotOptimize(visible);
  }
  state.counters["visible"] = visible;
  state.counters["frontier_cells"] = double(scene.frontier.size());
}
BENCHMARK(BM_BestViewPose)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace gvdx
