// Cost of one view-pose search (view_pose.h) by the lattice's pitch: a 6 x 3 m room, mapped,
// above a 0.2 m slot in a wall, with a 6 x 2 m room beyond it unknown but for the cone seen
// through the slot (soak plan 462 in small). The frontier is the cone's edges; candidates are the
// standing cells within the range of its targets.

#include <benchmark/benchmark.h>

#include "../tests/sim/test_maps.h"
#include "gvdx/frontier/view_pose.h"

namespace gvdx {
namespace {

struct Scene {
  OccupancyGrid map = testing::roomAboveSlots(60, {29}, true, 20, /*cone=*/true);
  StandingMap standing;
  std::vector<Cell> frontier;
  Scene() {
    standing.compute(map, Footprint{0.18, 0.25}, {1.0, 5.0});
    frontier = testing::frontierCells(map);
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
