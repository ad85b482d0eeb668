#include "gvdx/grid/distance_transform.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "gvdx/common/error.h"

namespace gvdx {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr double kInfD = std::numeric_limits<double>::infinity();

// Where the parabolas rooted at q and p (p < q) intersect.
double intersect(const float* f, int q, int p) {
  return ((double(f[q]) + double(q) * q) - (double(f[p]) + double(p) * p)) / (2.0 * (q - p));
}

// 1D lower envelope of parabolas over f (length n), written to d. v and z are scratch.
void transform1d(const float* f, float* d, int n, std::vector<int>& v, std::vector<double>& z) {
  int k = 0;
  v[0] = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] == kInf) continue;
    if (v[0] < 0) {
      v[0] = q;
      z[0] = -kInfD;
      z[1] = kInfD;
      continue;
    }
    // z[0] = -inf stops the loop at k = 0 at the latest.
    double s = intersect(f, q, v[k]);
    while (s <= z[k]) s = intersect(f, q, v[--k]);
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInfD;
  }
  if (v[0] < 0) {
    for (int q = 0; q < n; ++q) d[q] = kInf;
    return;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < double(q)) ++k;
    float dq = float(q - v[k]);
    d[q] = dq * dq + f[v[k]];
  }
}

}  // namespace

std::vector<float> squaredDistanceTransform(const GridGeometry& g,
                                            const std::vector<std::uint8_t>& sources) {
  std::vector<float> out;
  squaredDistanceTransform(g, sources, out);
  return out;
}

void squaredDistanceTransform(const GridGeometry& g, const std::vector<std::uint8_t>& sources,
                              std::vector<float>& out) {
  const int w = g.width(), h = g.height();
  out.assign(g.cellCount(), kInf);
  if (w == 0 || h == 0) return;
  const int n = std::max(w, h);
  std::vector<int> v(n + 1);
  std::vector<double> z(n + 2);
  std::vector<float> f(n), d(n);
  // Columns: 1D transform of the source indicator along y.
  for (int x = 0; x < w; ++x) {
    for (int y = 0; y < h; ++y) f[y] = sources[std::size_t(y) * w + x] ? 0.0f : kInf;
    transform1d(f.data(), d.data(), h, v, z);
    for (int y = 0; y < h; ++y) out[std::size_t(y) * w + x] = d[y];
  }
  // Rows: combine.
  for (int y = 0; y < h; ++y) {
    float* row = out.data() + std::size_t(y) * w;
    transform1d(row, d.data(), w, v, z);
    std::copy(d.begin(), d.begin() + w, row);
  }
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
