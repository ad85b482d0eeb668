#include "gvdx/gvd/distance_transform.h"

#include <algorithm>

namespace gvdx {

namespace {

std::int64_t floorDiv(std::int64_t a, std::int64_t b) {  // b > 0
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}

}  // namespace

void nearestObstacleInColumns(const std::uint8_t* obstacle, int width, int height,
                              std::int32_t* nearest_row) {
  const std::size_t w = std::size_t(width);
  std::vector<std::int32_t> run(w, kNoObstacle);
  // Upward sweep: nearest obstacle at or below, row by row (contiguous, vectorizable).
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* o = obstacle + std::size_t(y) * w;
    std::int32_t* out = nearest_row + std::size_t(y) * w;
    for (std::size_t x = 0; x < w; ++x) {
      run[x] = o[x] ? y : run[x];
      out[x] = run[x];
    }
  }
  // Downward sweep: nearest at or above; keep the lower one on ties.
  std::fill(run.begin(), run.end(), kNoObstacle);
  for (int y = height - 1; y >= 0; --y) {
    const std::uint8_t* o = obstacle + std::size_t(y) * w;
    std::int32_t* out = nearest_row + std::size_t(y) * w;
    for (std::size_t x = 0; x < w; ++x) {
      run[x] = o[x] ? y : run[x];
      const std::int32_t b = out[x], a = run[x];
      const bool take_above = b < 0 || (a >= 0 && (a - y) < (y - b));
      out[x] = take_above ? a : b;
    }
  }
}

void RowPass::run(const std::int32_t* nr, int y, int width, std::int32_t* sqdist,
                  std::int32_t* feature_x, std::int32_t* feature_y) {
  const std::size_t w = std::size_t(width);
  if (s_.size() < w) {
    s_.resize(w);
    t_.resize(w);
    g2_.resize(w);
  }
  std::int32_t* s = s_.data();
  std::int32_t* t = t_.data();
  std::int64_t* g2 = g2_.data();
  int q = -1;
  for (int u = 0; u < width; ++u) {
    if (nr[u] < 0) continue;
    const std::int64_t g = y - nr[u];
    g2[u] = g * g;
    while (q >= 0) {
      const std::int64_t tq = t[q], sq = s[q];
      const std::int64_t fs = (tq - sq) * (tq - sq) + g2[sq];
      const std::int64_t fu = (tq - u) * (tq - u) + g2[u];
      if (fs > fu)
        --q;
      else
        break;
    }
    if (q < 0) {
      q = 0;
      s[0] = u;
      t[0] = 0;
    } else {
      const std::int64_t sq = s[q];
      const std::int64_t num = std::int64_t(u) * u - sq * sq + g2[u] - g2[sq];
      const std::int64_t sep = floorDiv(num, 2 * (u - sq));
      const std::int64_t start = sep + 1;
      if (start < width) {
        ++q;
        s[q] = u;
        t[q] = std::int32_t(start);
      }
    }
  }
  if (q < 0) {
    std::fill(sqdist, sqdist + w, kInfiniteSqDistance);
    std::fill(feature_x, feature_x + w, kNoObstacle);
    std::fill(feature_y, feature_y + w, kNoObstacle);
    return;
  }
  for (int x = width - 1; x >= 0; --x) {
    const std::int32_t sv = s[q];
    const std::int64_t dx = x - sv;
    sqdist[x] = std::int32_t(dx * dx + g2[sv]);
    feature_x[x] = sv;
    feature_y[x] = nr[sv];
    if (x == t[q]) --q;
  }
}

void exactFeatureTransform(const std::uint8_t* obstacle, int width, int height,
                           std::vector<std::int32_t>& sqdist, std::vector<std::int32_t>& feature_x,
                           std::vector<std::int32_t>& feature_y) {
  const std::size_t n = std::size_t(width) * std::size_t(height);
  std::vector<std::int32_t> nearest_row(n);
  sqdist.resize(n);
  feature_x.resize(n);
  feature_y.resize(n);
  if (n == 0) return;
  nearestObstacleInColumns(obstacle, width, height, nearest_row.data());
  RowPass pass;
  for (int y = 0; y < height; ++y) {
    const std::size_t o = std::size_t(y) * std::size_t(width);
    pass.run(nearest_row.data() + o, y, width, sqdist.data() + o, feature_x.data() + o,
             feature_y.data() + o);
  }
}

}  // namespace gvdx
