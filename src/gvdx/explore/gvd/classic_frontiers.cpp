#include "gvdx/explore/gvd/classic_frontiers.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gvdx {
namespace {

// Breadth-first steps (8-connected, every step 1) from s through free cells. The walk reads a
// copy of the free cells padded with a blocked border, by index, so it needs no bounds checks
// and no cell classification per neighbour: the whole-map search runs at every global decision.
std::vector<float> breadthFirstSteps(const OccupancyGrid& map, Cell s) {
  const GridGeometry& g = map.geometry();
  std::vector<float> dist(g.cellCount(), std::numeric_limits<float>::infinity());
  if (!g.contains(s)) return dist;
  const long w = g.width(), pw = w + 2;
  std::vector<std::uint8_t> open(std::size_t(pw * (g.height() + 2)), 0);
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < w; ++x) open[std::size_t((y + 1) * pw + x + 1)] = map.isFree({x, y});
  // Each open cell is queued once (its padded index), with its unpadded one beside it (int32:
  // the queue holds every reachable cell; int32 as the planners' cell indices).
  std::vector<std::pair<std::int32_t, std::int32_t>> queue;
  queue.reserve(g.cellCount() / 4);
  const long offsets[8] = {1, -1, pw, -pw, pw + 1, pw - 1, -pw + 1, -pw - 1};
  const long shifts[8] = {1, -1, w, -w, w + 1, w - 1, -w + 1, -w - 1};
  const long start = long(g.index(s));
  dist[std::size_t(start)] = 0.0f;
  const long padded_start = (s.y + 1) * pw + s.x + 1;
  open[std::size_t(padded_start)] = 0;  // taken: each cell is queued once
  queue.push_back({std::int32_t(padded_start), std::int32_t(start)});
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const long p = queue[head].first, i = queue[head].second;
    const float nd = dist[std::size_t(i)] + 1.0f;
    for (int k = 0; k < 8; ++k) {
      const long pn = p + offsets[k];
      if (!open[std::size_t(pn)]) continue;
      open[std::size_t(pn)] = 0;
      dist[std::size_t(i + shifts[k])] = nd;
      queue.push_back({std::int32_t(pn), std::int32_t(i + shifts[k])});
    }
  }
  return dist;
}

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

}  // namespace

std::vector<float> freeSpaceSteps(const OccupancyGrid& map, Point2 robot) {
  return breadthFirstSteps(map, map.geometry().cellOf(robot));
}

std::vector<HeuristicFrontier> classicFrontiers(WavefrontFrontierDetector& detector,
                                                const GvdScene& scene, double window_m,
                                                std::vector<double>* path_m,
                                                std::vector<float>* steps_out) {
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
  std::vector<float> steps;
  if (path_m) {
    path_m->clear();
    steps = freeSpaceSteps(*searched, scene.robot);
  }
  const auto blocked = [&](Point2 goal) { return scene.blocked.contains(map, goal); };
  for (Frontier& f : detector.detect(*searched, scene.robot, blocked)) {
    if (path_m) path_m->push_back(double(steps[sg.index(f.goal)]) * sg.resolution());
    out.push_back(asHeuristicFrontier(f, shift, map.geometry(), scene.footprint));
  }
  if (steps_out) *steps_out = std::move(steps);
  return out;
}

std::vector<GvdCandidate> classicCandidates(WavefrontFrontierDetector& detector,
                                            const GvdScene& scene, ClassicLeftovers* leftovers) {
  std::vector<double> path_m;
  const std::vector<HeuristicFrontier> classic =
      classicFrontiers(detector, scene, 0.0, &path_m, leftovers ? &leftovers->steps : nullptr);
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
