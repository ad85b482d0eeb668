#include "gvdx/grid/feature_transform.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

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

namespace {

// Vector lanes (GCC/Clang vector extensions: SSE2 on x86-64, NEON on ARM, scalar elsewhere).
constexpr int kLanes = 8;
typedef std::int16_t Lanes16 __attribute__((vector_size(2 * kLanes)));
typedef std::uint16_t LanesU16 __attribute__((vector_size(2 * kLanes)));  // wrapping arithmetic
typedef std::int32_t Lanes32 __attribute__((vector_size(4 * kLanes)));

// A block searched with reach R has squared distances below (R + 1)^2 (see run()), so squared row
// distances g^2 may be clamped at any cap >= (R + 1)^2: a clamped column never wins.
//
// Near blocks (R <= 21): one 16-bit key per column, ((min(g^2, 512) << 6) + (b - x + 32)) - 32768:
// the minimum key has the smallest squared distance, then the smallest column (the canonical
// tie-break), so the search is a plain minimum. Stored minus 32768 so that the signed minimum
// (pminsw) orders them as the unsigned values they are; the largest key (cap + R^2, the offset)
// still fits 16 bits.
constexpr int kNearReach = 21, kNearShift = 6, kNearBias = 32, kNearCap = 512, kNearMaxDy = 23;
constexpr int kNearStored = -32768;
static_assert((kNearReach + 1) * (kNearReach + 1) <= kNearCap &&
                  kNearMaxDy * kNearMaxDy >= kNearCap && kNearReach < kNearBias &&
                  2 * kNearBias <= (1 << kNearShift) &&
                  ((kNearCap + kNearReach * kNearReach) << kNearShift) + 2 * kNearBias <= 65535,
              "near key layout");
// Far blocks (R <= 127): min(g^2, 16384) per column, and the offset of the best column kept beside
// the minimum (right candidates replace it when strictly lower, left ones on a tie too: every
// earlier candidate lies between them). 16384 + 127^2 fits a signed 16-bit lane.
constexpr int kFarReach = 127, kFarMaxDy = 128;
static_assert((kFarReach + 1) * (kFarReach + 1) <= kFarMaxDy * kFarMaxDy &&
                  kFarMaxDy * kFarMaxDy + kFarReach * kFarReach <= 32767,
              "far layout");

// Padding of the key rows: the widest reach on each side, and the last block's spare lanes.
constexpr int kPad = kFarReach + kLanes;

// Relative cost of one step of the reach per block (two loads, two adds, two minima; the far
// search also keeps the offsets) against the envelope per block (RowPass: about 80 instructions
// per cell with mispredicted pops). Only the choice of method depends on these: every method gives
// the same output.
constexpr long kCostNearStep = 2, kCostFarStep = 5, kCostEnvelopeBlock = 150;

Lanes16 load16(const std::int16_t* p) {
  Lanes16 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

// |y - r| clamped to max_dy (max_dy where the column has no obstacle, r < 0), 8 columns at a
// time, in 16-bit lanes: y - r fits them exactly (sides are at most 32767, r >= -1).
Lanes16 clampedRowDistance(const std::int32_t* nr, std::int16_t y, std::int16_t max_dy) {
  Lanes32 r;
  std::memcpy(&r, nr, sizeof r);
  const Lanes16 r16 = __builtin_convertvector(r, Lanes16);
  const Lanes16 t = y - r16;
  Lanes16 a = t > -t ? t : -t;
  const Lanes16 none = (r16 < 0) & max_dy;  // max_dy, or 0
  a = a > none ? a : none;
  return a < max_dy ? a : max_dy;
}

// The key rows of row y (see the layouts above), columns [b0, b1).
[[gnu::always_inline]] inline void fillRows(const std::int32_t* nr, int y, int b0, int b1,
                                            std::int16_t* near, std::int16_t* far) {
  const std::int16_t y16 = std::int16_t(y);
  int b = b0;
  for (; b + kLanes <= b1; b += kLanes) {
    const Lanes16 d = clampedRowDistance(nr + b, y16, kNearMaxDy);
    const Lanes16 sq = d * d;
    // The unsigned key, then minus 32768 as a bit pattern: in unsigned lanes, since the key
    // itself (up to 65535) does not fit the signed ones.
    const LanesU16 capped = LanesU16(sq < kNearCap ? sq : kNearCap);
    const Lanes16 key = Lanes16((capped << kNearShift) + std::uint16_t(32768));
    std::memcpy(near + b, &key, sizeof key);
    if (far) {
      const Lanes16 f = clampedRowDistance(nr + b, y16, kFarMaxDy);
      const Lanes16 fsq = f * f;
      std::memcpy(far + b, &fsq, sizeof fsq);
    }
  }
  for (; b < b1; ++b) {  // the same, one column at a time
    const std::int32_t r = nr[b];
    const std::int32_t dy = r < 0 ? kFarMaxDy : std::min(std::abs(y - r), kFarMaxDy);
    const std::int32_t d = std::min(dy, kNearMaxDy);
    near[b] = std::int16_t((std::min(d * d, kNearCap) << kNearShift) + kNearStored);
    if (far) far[b] = std::int16_t(dy * dy);
  }
}

// Per step d, as whole vectors (so that the search loops are loads, adds and minima only): what
// the step adds to the near keys on the right and on the left, d^2 and +-d for the far search.
struct Steps {
  Lanes16 near_right[kNearReach + 1], near_left[kNearReach + 1];
  Lanes16 far_sq[kFarReach + 1], far_right[kFarReach + 1], far_left[kFarReach + 1];
  Steps() {
    for (int d = 0; d <= kFarReach; ++d)
      for (int i = 0; i < kLanes; ++i) {
        if (d <= kNearReach) {
          near_right[d][i] = std::int16_t((d * d << kNearShift) + kNearBias + d);
          near_left[d][i] = std::int16_t((d * d << kNearShift) + kNearBias - d);
        }
        far_sq[d][i] = std::int16_t(d * d);
        far_right[d][i] = std::int16_t(d);
        far_left[d][i] = std::int16_t(-d);
      }
  }
};
const Steps kSteps;

// The largest of the 8 lanes (Lanes16 or Lanes32).
template <class V>
auto horizontalMax(V v) {
  V a = __builtin_shufflevector(v, v, 4, 5, 6, 7, 0, 1, 2, 3);
  v = v > a ? v : a;
  a = __builtin_shufflevector(v, v, 2, 3, 0, 1, 6, 7, 4, 5);
  v = v > a ? v : a;
  a = __builtin_shufflevector(v, v, 1, 0, 3, 2, 5, 4, 7, 6);
  v = v > a ? v : a;
  return v[0];
}

// The block of 8 cells at x0 searched with the given reach (near keys up to kNearReach, else the
// far layout): squared distances and feature columns; returns the block's largest squared distance.
// Inlined into both callers: the search loops are the hot part of the build.
[[gnu::always_inline]] inline std::int32_t searchBlock(const std::int16_t* near,
                                                       const std::int16_t* far, int x0, int reach,
                                                       const Lanes32& iota, Lanes32& sq_block,
                                                       Lanes32& fx_block) {
  if (reach <= kNearReach) {
    const std::int16_t* at = near + x0;
    Lanes16 best = load16(at) + kSteps.near_right[0];
    for (int d = 1; d <= reach; ++d) {
      const Lanes16 right = load16(at + d) + kSteps.near_right[d];
      const Lanes16 left = load16(at - d) + kSteps.near_left[d];
      best = right < best ? right : best;
      best = left < best ? left : best;
    }
    const Lanes32 key = __builtin_convertvector(best, Lanes32) - kNearStored;
    sq_block = key >> kNearShift;
    fx_block = (key & ((1 << kNearShift) - 1)) + (iota + (x0 - kNearBias));
    return (std::int32_t(horizontalMax(best)) - kNearStored) >> kNearShift;
  }
  const std::int16_t* at = far + x0;
  Lanes16 best = load16(at), offset = kSteps.far_right[0];
  for (int d = 1; d <= reach; ++d) {
    const Lanes16 right = load16(at + d) + kSteps.far_sq[d];
    const Lanes16 left = load16(at - d) + kSteps.far_sq[d];
    const Lanes16 take_right = right < best;
    best = take_right ? right : best;
    offset = take_right ? kSteps.far_right[d] : offset;
    const Lanes16 take_left = left <= best;
    best = take_left ? left : best;
    offset = take_left ? kSteps.far_left[d] : offset;
  }
  sq_block = __builtin_convertvector(best, Lanes32);
  fx_block = __builtin_convertvector(offset, Lanes32) + (iota + x0);
  return horizontalMax(best);
}

// Writes the lanes x0 + i < width of a block (squared distances, feature columns and rows).
[[gnu::always_inline]] inline void storeBlock(const Lanes32& sq, const Lanes32& fx, int x0,
                                              int width, const std::int32_t* nr,
                                              std::int32_t* sqdist, std::int32_t* feature_x,
                                              std::int32_t* feature_y) {
  if (x0 + kLanes <= width) {
    std::memcpy(sqdist + x0, &sq, sizeof sq);
    std::memcpy(feature_x + x0, &fx, sizeof fx);
    for (int i = 0; i < kLanes; ++i) feature_y[x0 + i] = nr[fx[i]];
    return;
  }
  for (int i = 0; x0 + i < width; ++i) {
    sqdist[x0 + i] = sq[i];
    feature_x[x0 + i] = fx[i];
    feature_y[x0 + i] = nr[fx[i]];
  }
}

}  // namespace

void BoundedRowPasses::preparePadding(std::size_t padded) {
  // The padding holds no column: the largest near key (0 once stored), the far cap.
  near_.assign(padded, std::int16_t((kNearCap << kNearShift) + kNearStored));
  far_.assign(padded, std::int16_t(kFarMaxDy * kFarMaxDy));
}

void BoundedRowPasses::runRow(const std::int32_t* nr, const std::int32_t* sq_above, int y,
                              int width, int height, int changed_lo, int changed_hi,
                              std::int32_t* sq, std::int32_t* fx, std::int32_t* fy, int* x_begin,
                              int* x_end) {
  *x_begin = 0;
  *x_end = width;
  if (width <= 0) return;
  const int blocks = (width + kLanes - 1) / kLanes;
  const std::size_t padded = std::size_t(blocks) * kLanes + 2 * kPad;
  // fillRows() writes only the row's columns, so the padding set here stays valid across rows
  // (and across calls while the width is the same).
  if (near_.size() != padded) preparePadding(padded);
  block_reach_.resize(std::size_t(blocks));
  if (!sq_above || width > 32767 || height > 32767) {
    envelope_.run(nr, y, width, sq, fx, fy);
    return;
  }
  // Reach of each block from the row above (see run()); a block without a bound (unbounded reach)
  // may depend on any column, so it always meets the changed ones.
  constexpr int kUnbounded = 1 << 30;
  int k_first = blocks, k_last = -1;
  for (int k = 0; k < blocks; ++k) {
    const int x0 = k * kLanes;
    std::int32_t m = 0;
    if (x0 + kLanes <= width) {  // a vector maximum: this loop runs over every block of the row
      Lanes32 v;
      std::memcpy(&v, sq_above + x0, sizeof v);
      m = horizontalMax(v);
    } else {
      for (int x = x0; x < width; ++x) m = std::max(m, sq_above[x]);
    }
    const int reach = m >= kFarReach * kFarReach ? kUnbounded : int(std::sqrt(float(m))) + 1;
    block_reach_[std::size_t(k)] = reach;
    if (x0 - reach <= changed_hi && x0 + kLanes - 1 + reach >= changed_lo) {
      k_first = std::min(k_first, k);
      k_last = k;
    }
  }
  long cost = 0;
  bool any_far = false;
  int fill_lo = width, fill_hi = 0;
  for (int k = k_first; k <= k_last; ++k) {
    const int reach = block_reach_[std::size_t(k)];
    if (reach == kUnbounded) {
      envelope_.run(nr, y, width, sq, fx, fy);
      return;
    }
    any_far |= reach > kNearReach;
    cost += reach <= kNearReach ? kCostNearStep * reach : kCostFarStep * reach;
    fill_lo = std::min(fill_lo, k * kLanes - reach);
    fill_hi = std::max(fill_hi, (k + 1) * kLanes + reach);
  }
  if (cost > kCostEnvelopeBlock * blocks) {
    envelope_.run(nr, y, width, sq, fx, fy);
    return;
  }
  *x_begin = std::min(k_first * kLanes, width);
  *x_end = std::min((k_last + 1) * kLanes, width);
  if (k_last < k_first) return;
  std::int16_t* near = near_.data() + kPad;
  std::int16_t* far = far_.data() + kPad;
  // Only the columns the span's windows read.
  fillRows(nr, y, std::max(fill_lo, 0), std::min(fill_hi, width), near, any_far ? far : nullptr);
  Lanes32 iota;
  for (int i = 0; i < kLanes; ++i) iota[i] = i;
  for (int k = k_first; k <= k_last; ++k) {
    const int x0 = k * kLanes;
    Lanes32 sq_block, fx_block;
    searchBlock(near, far, x0, block_reach_[std::size_t(k)], iota, sq_block, fx_block);
    storeBlock(sq_block, fx_block, x0, width, nr, sq, fx, fy);
  }
}

void BoundedRowPasses::run(const std::int32_t* nearest_row, int width, int height,
                           std::int32_t* sqdist, std::int32_t* feature_x, std::int32_t* feature_y) {
  if (width <= 0 || height <= 0) return;
  const int blocks = (width + kLanes - 1) / kLanes;
  const std::size_t padded = std::size_t(blocks) * kLanes + 2 * kPad;
  preparePadding(padded);
  block_max_.assign(std::size_t(blocks), 0);
  block_reach_.resize(std::size_t(blocks));
  std::int16_t* near = near_.data() + kPad;
  std::int16_t* far = far_.data() + kPad;
  Lanes32 iota;
  for (int i = 0; i < kLanes; ++i) iota[i] = i;
  bool have_bounds = false;  // block_max_ holds the row above
  // Rows and columns must fit the 16-bit lanes (the engine's maps do: at most 32767 a side).
  const bool fits16 = width <= 32767 && height <= 32767;
  for (int y = 0; y < height; ++y) {
    const std::size_t o = std::size_t(y) * std::size_t(width);
    const std::int32_t* nr = nearest_row + o;
    std::int32_t* sq = sqdist + o;
    std::int32_t* fx = feature_x + o;
    std::int32_t* fy = feature_y + o;
    // Reach of each block: a cell's clearance is at most that of the cell above + 1, so a block
    // whose row above had squared distances <= m has clearances below sqrt(m) + 1: its nearest
    // obstacles lie within reach = floor(sqrt(m)) + 1 columns, at squared distances below
    // (reach + 1)^2. (The float square root is monotone and exact on squares, so its floor is
    // never below the exact one: at worst one step too many.)
    long cost = 0;
    bool any_far = false, too_far = !have_bounds || !fits16;
    for (int k = 0; k < blocks && !too_far; ++k) {
      const std::int32_t m = block_max_[std::size_t(k)];
      too_far = m >= kFarReach * kFarReach;
      const int reach = too_far ? 0 : int(std::sqrt(float(m))) + 1;
      block_reach_[std::size_t(k)] = reach;
      any_far |= reach > kNearReach;
      cost += reach <= kNearReach ? kCostNearStep * reach : kCostFarStep * reach;
    }
    if (too_far || cost > kCostEnvelopeBlock * blocks) {
      envelope_.run(nr, y, width, sq, fx, fy);
      for (int k = 0; k < blocks; ++k) {
        std::int32_t m = 0;
        for (int x = k * kLanes; x < std::min(width, (k + 1) * kLanes); ++x) m = std::max(m, sq[x]);
        block_max_[std::size_t(k)] = m;
      }
      have_bounds = true;
      continue;
    }
    fillRows(nr, y, 0, width, near, any_far ? far : nullptr);
    for (int k = 0; k < blocks; ++k) {
      const int x0 = k * kLanes;
      Lanes32 sq_block, fx_block;
      block_max_[std::size_t(k)] =
          searchBlock(near, far, x0, block_reach_[std::size_t(k)], iota, sq_block, fx_block);
      storeBlock(sq_block, fx_block, x0, width, nr, sq, fx, fy);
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
  BoundedRowPasses().run(nearest_row.data(), width, height, sqdist.data(), feature_x.data(),
                         feature_y.data());
}

}  // namespace gvdx
