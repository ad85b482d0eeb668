#include "gvdx/explore/gvd/policies/last_look.h"

#include "gvdx/grid/ray.h"

namespace gvdx {
namespace {

// Whether a ray from the frontier's goal through one of its unknown 4-neighbours runs depth_m
// through unknown cells of the map from that cell on: an opening onto unmapped space, not a
// wall corner whose far side is mapped or the map's edge.
bool opensOntoUnknown(const OccupancyGrid& map, const HeuristicFrontier& f, double depth_m) {
  const GridGeometry& g = map.geometry();
  const double depth_cells = depth_m / g.resolution();
  constexpr Cell kSides[4] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  for (Cell c : f.cells)
    for (Cell d : kSides) {
      const Cell u = c + d;
      if (!g.contains(u) || !map.isUnknown(u)) continue;
      const Point2 from = g.toGrid(g.centerOf(u));
      const Point2 dir = from - g.toGrid(f.position);
      const double len = norm(dir);
      if (len < 1e-9) continue;
      const double run = traverseRay(from, (1.0 / len) * dir, depth_cells, [&](Cell p, double) {
        return g.contains(p) && map.isUnknown(p);
      });
      if (run >= depth_cells) return true;
    }
  return false;
}

}  // namespace

std::vector<GvdCandidate> LastLook::candidates(WavefrontFrontierDetector& classic,
                                               const GvdScene& scene) {
  std::vector<GvdCandidate> out;
  for (const GvdCandidate& c : classicCandidates(classic, scene, nullptr, options_.min_size_m))
    if (opensOntoUnknown(scene.map, c.f, options_.depth_m)) out.push_back(c);
  return out;
}

}  // namespace gvdx
