#include "gvdx/grid/distance_transform.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "gvdx/common/error.h"
#include "gvdx/grid/feature_transform.h"

namespace gvdx {

std::vector<float> squaredDistanceTransform(const GridGeometry& g,
                                            const std::vector<std::uint8_t>& sources) {
  std::vector<float> out;
  squaredDistanceTransform(g, sources, out);
  return out;
}

void squaredDistanceTransform(const GridGeometry& g, const std::vector<std::uint8_t>& sources,
                              std::vector<float>& out) {
  const int w = g.width(), h = g.height();
  const std::size_t n = g.cellCount();
  out.assign(n, std::numeric_limits<float>::infinity());
  if (n == 0) return;
  // The one exact transform (feature_transform.h); its features are not needed here.
  thread_local std::vector<std::int32_t> nearest_row, sqdist, feature_x, feature_y;
  thread_local BoundedRowPasses row_passes;
  for (auto* v : {&nearest_row, &sqdist, &feature_x, &feature_y}) v->resize(n);
  nearestObstacleInColumns(sources.data(), w, h, nearest_row.data());
  row_passes.run(nearest_row.data(), w, h, sqdist.data(), feature_x.data(), feature_y.data());
  for (std::size_t i = 0; i < n; ++i)
    if (sqdist[i] != kInfiniteSqDistance) out[i] = float(sqdist[i]);
}

std::vector<float> clearanceCells(const GridGeometry& g, const std::vector<std::uint8_t>& blocked) {
  std::vector<float> clearance = squaredDistanceTransform(g, blocked);
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x) {
      const float edge = float(std::min({x + 1, y + 1, g.width() - x, g.height() - y}));
      float& d = clearance[g.index({x, y})];
      d = std::min(std::sqrt(d), edge);
    }
  return clearance;
}

Pose2 largestClearancePose(const OccupancyGrid& map) {
  const GridGeometry& g = map.geometry();
  std::vector<std::uint8_t> blocked(g.cellCount());
  for (std::size_t i = 0; i < blocked.size(); ++i) blocked[i] = !map.isFree(g.cellAt(i));
  const std::vector<float> clearance = clearanceCells(g, blocked);
  std::size_t best = g.cellCount();
  for (std::size_t i = 0; i < g.cellCount(); ++i) {
    if (!blocked[i] && (best == g.cellCount() || clearance[i] > clearance[best])) best = i;
  }
  if (best == g.cellCount()) throw InputError("the map has no free cell to start from");
  const Point2 p = g.centerOf(g.cellAt(best));
  return {p.x, p.y, 0.0};
}

}  // namespace gvdx
