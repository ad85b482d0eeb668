#include "gvdx/explore/gvd/classic_frontiers.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gvdx {
namespace {

// The map's cells in the window_m square around robot (same resolution, origin moved), so the
// wavefront costs the window's area, not the map's; `box` receives the window's cells.
OccupancyGrid windowAround(const OccupancyGrid& map, Point2 robot, double window_m, CellBox& box) {
  const GridGeometry& g = map.geometry();
  const double res = g.resolution();
  const Cell c = g.cellOf(robot);
  const int half = std::max(1, int(std::lround(0.5 * window_m / res)));
  box = CellBox{c.x - half, c.y - half, c.x + half + 1, c.y + half + 1}.clippedTo(g);
  if (box.empty()) return OccupancyGrid();
  OccupancyGrid crop(GridGeometry(box.width(), box.height(), res,
                                  g.origin() + res * Point2{double(box.x0), double(box.y0)}));
  for (int y = box.y0; y < box.y1; ++y)
    for (int x = box.x0; x < box.x1; ++x) crop.at({x - box.x0, y - box.y0}) = map.at({x, y});
  return crop;
}

HeuristicFrontier asHeuristicFrontier(Frontier& f, Cell shift, const GridGeometry& g,
                                      Footprint footprint) {
  for (Cell& c : f.cells) c = c + shift;
  HeuristicFrontier h;
  h.cell = f.goal + shift;
  h.position = f.goal_m;
  h.look_at = f.centroid_m;
  h.unknown = int(f.cells.size());
  h.cells = f.cells;
  // The disc that reaches the frontier's cells from the goal: used to see it explored.
  double reach = 0.0;
  for (Cell c : f.cells) reach = std::max(reach, distance(g.centerOf(c), f.goal_m));
  h.radius_m = std::max(footprint.inflation_m, reach) + g.resolution();
  return h;
}

// The Gvd's squared distances to the nearest obstacle, where they are the standing map's
// distances to not-free cells (StandingMap::compute): of the same cells, its obstacles the
// cells not free by the standing map's classes. The explorer keeps its Gvd in step with the map.
const std::vector<std::int32_t>* gvdDistancesToNotFree(const GvdScene& scene) {
  const bool same_classes = scene.gvd.options().thresholds == OccupancyThresholds{};
  if (scene.gvd.empty() || !same_classes || scene.gvd.geometry() != scene.map.geometry())
    return nullptr;
  return &scene.gvd.sqDistances();
}

}  // namespace

std::vector<HeuristicFrontier> classicFrontiers(WavefrontFrontierDetector& detector,
                                                const GvdScene& scene, double window_m,
                                                std::vector<double>* path_m, double min_size_m) {
  std::vector<HeuristicFrontier> out;
  const OccupancyGrid& map = scene.map;
  // Cells beyond the window's edge do not exist for the detector, so the edge makes no
  // frontier; reachability is judged inside the window.
  CellBox box = CellBox::of(map.geometry());
  OccupancyGrid crop;
  const OccupancyGrid* searched = &map;
  if (window_m > 0.0) {
    crop = windowAround(map, scene.robot, window_m, box);
    if (box.empty()) return out;
    searched = &crop;
  }
  const Cell shift{box.x0, box.y0};
  const GridGeometry& sg = searched->geometry();
  const auto blocked = [&](Point2 goal) { return scene.blocked.contains(map, goal); };
  std::vector<Frontier> found =
      detector.detect(*searched, scene.robot, blocked,
                      std::isnan(min_size_m) ? detector.options().min_size_m : min_size_m,
                      searched == &map ? gvdDistancesToNotFree(scene) : nullptr);
  if (path_m) path_m->clear();
  for (Frontier& f : found) {
    HeuristicFrontier h = asHeuristicFrontier(f, shift, map.geometry(), scene.footprint);
    // The detector judged enclosure within the window: a region its edge cuts is judged on the
    // whole map here (on the whole map the detector's verdict is final).
    if (searched != &map && scene.enclosed.contains(map, scene.gvd, h)) continue;
    if (path_m) path_m->push_back(double(detector.steps(f.goal)) * sg.resolution());
    out.push_back(std::move(h));
  }
  return out;
}

std::vector<GvdCandidate> classicCandidates(WavefrontFrontierDetector& detector,
                                            const GvdScene& scene, ClassicLeftovers* leftovers,
                                            double min_size_m) {
  std::vector<double> path_m;
  const std::vector<HeuristicFrontier> classic =
      classicFrontiers(detector, scene, 0.0, &path_m, min_size_m);
  const double res = scene.map.geometry().resolution();
  std::vector<GvdCandidate> out;
  for (std::size_t i = 0; i < classic.size(); ++i) {
    const HeuristicFrontier& f = classic[i];
    const double d = std::isfinite(path_m[i])
                         ? path_m[i]
                         : kUnreachableCost_m + distance(scene.robot, f.position);
    const GvdCandidate c{f, d, double(f.cells.size()) * res * res, -1};
    if (!scene.blocked.contains(scene.map, f.position))
      out.push_back(c);
    else if (leftovers)
      (scene.blocked.givenUp(f.position) ? leftovers->given_up : leftovers->retry).push_back(c);
  }
  return out;
}

}  // namespace gvdx
