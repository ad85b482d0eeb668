#include "gvdx/gvd/pooling.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "gvdx/gvd/thinning.h"

namespace gvdx {

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}
constexpr float kSqrt2f = 1.41421356237f;

}  // namespace

int poolingDistance(const std::vector<std::uint8_t>& obstacle, int width, int height, int layers,
                    bool early_exit, std::vector<float>& distance) {
  const std::size_t n = std::size_t(width) * std::size_t(height);
  distance.assign(n, PoolingGvd::kUnreached);
  if (n == 0) return 0;
  // Negated distance on a padded grid: 0 at obstacles, -kUnreached elsewhere and on the padding.
  const int pw = width + 2, ph = height + 2;
  std::vector<float> a(std::size_t(pw) * std::size_t(ph), -PoolingGvd::kUnreached);
  std::vector<float> b = a;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      a[std::size_t(y + 1) * std::size_t(pw) + std::size_t(x + 1)] =
          obstacle[std::size_t(y) * std::size_t(width) + std::size_t(x)] ? 0.0f
                                                                         : -PoolingGvd::kUnreached;
  int run = 0;
  for (int layer = 0; layer < layers; ++layer) {
    int changed = 0;
    for (int y = 1; y <= height; ++y) {
      const float* __restrict up = a.data() + std::size_t(y + 1) * std::size_t(pw);
      const float* __restrict mid = a.data() + std::size_t(y) * std::size_t(pw);
      const float* __restrict dn = a.data() + std::size_t(y - 1) * std::size_t(pw);
      float* __restrict out = b.data() + std::size_t(y) * std::size_t(pw);
      for (int x = 1; x <= width; ++x) {
        float m = mid[x];
        m = std::max(m, mid[x - 1] - 1.0f);
        m = std::max(m, mid[x + 1] - 1.0f);
        m = std::max(m, up[x] - 1.0f);
        m = std::max(m, dn[x] - 1.0f);
        m = std::max(m, up[x - 1] - kSqrt2f);
        m = std::max(m, up[x + 1] - kSqrt2f);
        m = std::max(m, dn[x - 1] - kSqrt2f);
        m = std::max(m, dn[x + 1] - kSqrt2f);
        out[x] = m;
      }
      if (early_exit) {
        for (int x = 1; x <= width; ++x) changed |= out[x] != mid[x];
      }
    }
    std::swap(a, b);
    ++run;
    if (early_exit && !changed) break;
  }
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const float v = -a[std::size_t(y + 1) * std::size_t(pw) + std::size_t(x + 1)];
      distance[std::size_t(y) * std::size_t(width) + std::size_t(x)] =
          v >= PoolingGvd::kUnreached * 0.5f ? PoolingGvd::kUnreached : v;
    }
  return run;
}

std::vector<float> chamferDistance(const std::vector<std::uint8_t>& obstacle, int width,
                                   int height) {
  const std::size_t n = std::size_t(width) * std::size_t(height);
  std::vector<float> d(n);
  const float inf = PoolingGvd::kUnreached;
  for (std::size_t i = 0; i < n; ++i) d[i] = obstacle[i] ? 0.0f : inf;
  auto at = [&](int x, int y) -> float {
    if (x < 0 || y < 0 || x >= width || y >= height) return inf;
    return d[std::size_t(y) * std::size_t(width) + std::size_t(x)];
  };
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      float& v = d[std::size_t(y) * std::size_t(width) + std::size_t(x)];
      v = std::min({v, at(x - 1, y) + 1.0f, at(x, y - 1) + 1.0f, at(x - 1, y - 1) + kSqrt2f,
                    at(x + 1, y - 1) + kSqrt2f});
    }
  for (int y = height - 1; y >= 0; --y)
    for (int x = width - 1; x >= 0; --x) {
      float& v = d[std::size_t(y) * std::size_t(width) + std::size_t(x)];
      v = std::min({v, at(x + 1, y) + 1.0f, at(x, y + 1) + 1.0f, at(x + 1, y + 1) + kSqrt2f,
                    at(x - 1, y + 1) + kSqrt2f});
    }
  for (float& v : d)
    if (v >= inf * 0.5f) v = inf;
  return d;
}

void PoolingGvd::build(const OccupancyGrid& map) {
  const auto t0 = Clock::now();
  geometry_ = map.geometry();
  const int w = geometry_.width(), h = geometry_.height();
  const std::size_t n = geometry_.cellCount();
  std::vector<std::uint8_t> obstacle(n);
  unknown_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const CellState s = options_.thresholds.classify(map[i]);
    obstacle[i] = s != CellState::kFree;
    unknown_[i] = s == CellState::kUnknown;
  }
  const int layers = options_.layers > 0 ? options_.layers : std::max(w, h) / 2;
  layers_run_ = poolingDistance(obstacle, w, h, layers, options_.early_exit, distance_);
  distance_ms_ = msSince(t0);
  const auto t1 = Clock::now();
  laplacian_.assign(n, 0.0f);
  gvd_.assign(n, 0);
  const float thr = float(options_.laplacian_threshold);
  const float minc = float(options_.min_clearance_cells);
  for (int y = 1; y + 1 < h; ++y) {
    const float* up = distance_.data() + std::size_t(y + 1) * std::size_t(w);
    const float* mid = distance_.data() + std::size_t(y) * std::size_t(w);
    const float* dn = distance_.data() + std::size_t(y - 1) * std::size_t(w);
    float* lap = laplacian_.data() + std::size_t(y) * std::size_t(w);
    std::uint8_t* g = gvd_.data() + std::size_t(y) * std::size_t(w);
    for (int x = 1; x + 1 < w; ++x) {
      const float l = up[x] + dn[x] + mid[x - 1] + mid[x + 1] - 4.0f * mid[x];
      lap[x] = l;
      g[x] = std::uint8_t((l <= thr) & (mid[x] >= minc) & (mid[x] < kUnreached));
    }
  }
  // Connect: close one-cell gaps between extremum edges (a cell between two opposite ones).
  std::vector<std::uint8_t> joined = gvd_;
  for (int y = 1; y + 1 < h; ++y)
    for (int x = 1; x + 1 < w; ++x) {
      const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
      if (gvd_[i] || obstacle[i] || distance_[i] < minc) continue;
      auto at = [&](int dx, int dy) { return gvd_[i + std::size_t(dy * w + dx)] != 0; };
      if ((at(1, 0) && at(-1, 0)) || (at(0, 1) && at(0, -1)) || (at(1, 1) && at(-1, -1)) ||
          (at(1, -1) && at(-1, 1)))
        joined[i] = 1;
    }
  gvd_.swap(joined);
  thinSubfields(gvd_.data(), w, h, 0, 0, 3);
  gvd_count_ = std::size_t(std::count(gvd_.begin(), gvd_.end(), std::uint8_t(1)));
  voronoi_ms_ = msSince(t1);
  graph_dirty_ = true;
}

const GvdGraph& PoolingGvd::graph() const {
  if (graph_dirty_) {
    const auto t0 = Clock::now();
    GvdGraphInput in;
    in.geometry = geometry_;
    in.gvd = gvd_.data();
    in.clearance_cells = distance_.data();
    in.unknown = unknown_.data();
    graph_ = builder_.build(in, options_.graph, std::move(graph_));
    graph_dirty_ = false;
    graph_ms_ = msSince(t0);
  }
  return graph_;
}

}  // namespace gvdx
