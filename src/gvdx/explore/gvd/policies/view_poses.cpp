#include "gvdx/explore/gvd/policies/view_poses.h"

#include <algorithm>
#include <cmath>

#include "gvdx/frontier/view_pose.h"

namespace gvdx {
namespace {

// A cell's key in whole world cells: the same after the map's origin moves by whole cells.
std::int64_t worldCellKey(const GridGeometry& g, Cell c) {
  const Point2 p = g.centerOf(c);
  const auto ix = std::int64_t(std::floor(p.x / g.resolution()));
  const auto iy = std::int64_t(std::floor(p.y / g.resolution()));
  return (ix << 32) ^ (iy & 0xffffffff);
}

}  // namespace

void ViewPoses::tried(const GridGeometry& g, Point2 goal) {
  tried_.insert(worldCellKey(g, g.cellOf(goal)));
}

std::vector<GvdCandidate> ViewPoses::candidates(const WavefrontFrontierDetector& detector,
                                                const GvdScene& scene,
                                                const ClassicLeftovers& leftovers) {
  const GridGeometry& g = scene.map.geometry();
  const double res = g.resolution();
  const auto rejected = [&](Cell c) {
    return distance(g.centerOf(c), scene.robot) < options_.min_distance_m ||
           tried_.contains(worldCellKey(g, c));
  };
  // Long frontiers in tiles of twice the range: the targets are thinned per tile, and a pose
  // can be credited with all of a tile's.
  const int tile_cells = std::max(1, int(std::lround(2.0 * options_.search.range_m / res)));
  std::vector<const std::vector<Cell>*> frontiers;
  for (const auto* set : {&leftovers.given_up, &leftovers.retry})
    for (const GvdCandidate& c : *set) frontiers.push_back(&c.f.cells);
  for (const std::vector<Cell>& cells : detector.unstandable()) frontiers.push_back(&cells);
  std::vector<GvdCandidate> out;
  for (const std::vector<Cell>* cells : frontiers)
    for (std::vector<Cell>& tile : splitIntoTiles(*cells, tile_cells)) {
      const auto pose =
          bestViewPose(scene.map, detector.standing(), tile, options_.search, rejected);
      if (!pose) continue;
      HeuristicFrontier f;
      f.cell = pose->cell;
      f.position = g.centerOf(pose->cell);
      f.radius_m = scene.footprint.inflation_m;
      f.unknown = pose->visible;
      f.look_at = pose->look_at_m;
      f.cells = std::move(tile);  // observed when none of them is a frontier cell any more
      const double step_m = double(detector.steps(pose->cell)) * res;
      const double cost_m =
          std::isfinite(step_m) ? step_m : kUnreachableCost_m + distance(scene.robot, f.position);
      out.push_back({std::move(f), cost_m, double(pose->visible) * res * res, -1});
    }
  return out;
}

}  // namespace gvdx
