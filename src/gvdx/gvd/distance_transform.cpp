#include "gvdx/gvd/distance_transform.h"

#include <algorithm>
#include <cmath>

namespace gvdx {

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

void RowPass::run(const std::int32_t* __restrict nr, int y, int width,
                  std::int32_t* __restrict sqdist, std::int32_t* __restrict feature_x,
                  std::int32_t* __restrict feature_y) {
  // Lower envelope of the parabolas f_b(x) = (x - b)^2 + g(b)^2, one per column b that has an
  // obstacle, built left to right without divisions: parabola b (between a and u) leaves the
  // envelope when the region where it is strictly lowest is empty, s(b, u) <= s(a, b) with
  // s(a, b) = (F_b - F_a) / (2 (b - a)), F_b = g(b)^2 + b^2, compared by cross-multiplication.
  // A parabola that is lowest only at isolated points is dominated there by a smaller column,
  // so the scan below (advance only on a strict improvement) yields the canonical feature.
  const std::size_t w = std::size_t(width);
  if (s_.size() < w) {
    s_.resize(w);
    g2_.resize(w);
  }
  std::int32_t* s = s_.data();   // envelope columns
  std::int64_t* F = g2_.data();  // and their F_b = g(b)^2 + b^2, stored alongside
  // The top two entries live in registers: each test would otherwise wait on the store of the
  // entry pushed just before it.
  int n = 0;
  std::int64_t tb = 0, tf = 0, pb = 0, pf = 0;  // top entry, and the one below it when n >= 2
  for (int u = 0; u < width; ++u) {
    const std::int32_t r = nr[u];
    if (r < 0) continue;
    const std::int64_t fu = std::int64_t(y - r) * (y - r) + std::int64_t(u) * u;
    while (n >= 2 && (fu - tf) * (tb - pb) <= (tf - pf) * (u - tb)) {
      --n;
      tb = pb;
      tf = pf;
      if (n >= 2) {
        pb = s[n - 2];
        pf = F[n - 2];
      }
    }
    s[n] = u;
    F[n] = fu;
    ++n;
    pb = tb;
    pf = tf;
    tb = u;
    tf = fu;
  }
  if (n == 0) {
    std::fill(sqdist, sqdist + w, kInfiniteSqDistance);
    std::fill(feature_x, feature_x + w, kNoObstacle);
    std::fill(feature_y, feature_y + w, kNoObstacle);
    return;
  }
  // f_b(x) = F_b - 2 b x + x^2. Entry k + 1 takes over from entry k at the first x where it is
  // strictly lower (on a tie the smaller column stays: the canonical feature):
  // F_1 - 2 b_1 x < F_0 - 2 b_0 x  <=>  x > (F_1 - F_0) / (2 (b_1 - b_0)), b_1 > b_0. The envelope
  // is then written run by run (one division per entry instead of an unpredictable test per cell).
  int x = 0;
  for (int k = 0; k < n; ++k) {
    int x_end = width;
    if (k + 1 < n) {
      const std::int64_t num = F[k + 1] - F[k], den = 2 * std::int64_t(s[k + 1] - s[k]);
      std::int64_t q = num / den;
      if (num % den != 0 && num < 0) --q;  // floor
      x_end = int(std::clamp<std::int64_t>(q + 1, 0, width));
    }
    const std::int64_t b = s[k], f = F[k];
    const std::int32_t by = nr[b];
    for (; x < x_end; ++x) {
      sqdist[x] = std::int32_t(f - 2 * b * x + std::int64_t(x) * x);
      feature_x[x] = std::int32_t(b);
      feature_y[x] = by;
    }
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
