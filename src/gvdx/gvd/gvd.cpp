#include "gvdx/gvd/gvd.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "gvdx/common/error.h"
#include "gvdx/gvd/thinning.h"

namespace gvdx {

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

constexpr int kMaxSide = 32767;  // squared distances fit 32 bits

}  // namespace

Gvd::Gvd(GvdOptions options) : options_(options), pooling_engine_(options.engine == "pooling") {
  min_clearance_sq_ =
      std::int32_t(std::ceil(options_.min_clearance_cells * options_.min_clearance_cells - 1e-9));
  min_separation_sq_ =
      std::int32_t(std::ceil(options_.min_separation_cells * options_.min_separation_cells - 1e-9));
  options_.thinning_passes = std::clamp(options_.thinning_passes, 1, 16);
}

double Gvd::clearance(Cell c) const {
  const std::int32_t s = sqdist_[index(c)];
  if (s == kInfiniteSqDistance) return std::numeric_limits<double>::infinity();
  return std::sqrt(double(s)) * geometry_.resolution();
}

namespace {

// Obstacle and unknown flags of the cells in[0, n): exactly OccupancyThresholds::classify, without
// branches (8-bit lanes).
[[gnu::always_inline]] inline void binarizeRow(const std::int8_t* __restrict in, int n,
                                               std::int8_t occ, std::int8_t fre,
                                               std::uint8_t* __restrict ob,
                                               std::uint8_t* __restrict un) {
  for (int x = 0; x < n; ++x) {
    const std::int8_t v = in[x];
    const std::uint8_t nonneg = v >= 0;
    const std::uint8_t is_occ = nonneg & (v >= occ);
    const std::uint8_t is_free = nonneg & (is_occ ^ 1) & (v <= fre);
    ob[x] = is_free ^ 1;
    un[x] = (is_free | is_occ) ^ 1;
  }
}

std::uint64_t loadWord(const std::uint8_t* p) {
  std::uint64_t v;
  std::memcpy(&v, p, 8);
  return v;
}

}  // namespace

std::int8_t Gvd::occupiedMin() const {
  return std::int8_t(std::clamp(options_.thresholds.occupied_min, 0, 127));
}
std::int8_t Gvd::freeMax() const {
  return std::int8_t(std::clamp(options_.thresholds.free_max, -1, 127));
}

void Gvd::binarize(const OccupancyGrid& map, const CellBox& box) {
  const std::size_t w = std::size_t(geometry_.width());
  for (int y = box.y0; y < box.y1; ++y) {
    const std::size_t o = std::size_t(y) * w + std::size_t(box.x0);
    binarizeRow(map.data().data() + o, box.width(), occupiedMin(), freeMax(), obstacle_.data() + o,
                unknown_.data() + o);
  }
}

void Gvd::build(const OccupancyGrid& map) {
  const auto t0 = Clock::now();
  geometry_ = map.geometry();
  const std::size_t n = geometry_.cellCount();
  const int w = geometry_.width(), h = geometry_.height();
  // Every array is overwritten below: resize only (no clearing pass over the map).
  obstacle_.resize(n);
  unknown_.resize(n);
  nearest_row_.resize(n);
  sqdist_.resize(n);
  feature_x_.resize(n);
  feature_y_.resize(n);
  candidate_.resize(n);
  gvd_.resize(n);
  gvd_count_ = 0;
  graph_full_ = true;
  graph_change_ = {};
  timings_ = {};
  col_lo_.assign(std::size_t(w), INT_MAX);  // nothing recorded: refresh() has nothing to do
  col_hi_.assign(std::size_t(w), -1);
  pending_stats_ = {};
  pending_ms_ = 0.0;
  pending_cells_ = {};
  if (n == 0) return;
  if (w > kMaxSide || h > kMaxSide)
    throw InputError("map of " + std::to_string(w) + " x " + std::to_string(h) +
                     " cells: the GVD supports at most " + std::to_string(kMaxSide) + " a side");
  binarize(map, CellBox::of(geometry_));
  nearestObstacleInColumns(obstacle_.data(), w, h, nearest_row_.data());
  row_passes_.run(nearest_row_.data(), w, h, sqdist_.data(), feature_x_.data(), feature_y_.data());
  const auto t1 = Clock::now();
  timings_.distance_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  if (pooling_engine_) {
    drawPoolingDiagram(map);
  } else {
    computeCandidates(CellBox::of(geometry_), nullptr);
    thin(CellBox::of(geometry_));
  }
  timings_.voronoi_ms = msSince(t1);
}

void Gvd::drawPoolingDiagram(const OccupancyGrid& map) {
  PoolingOptions po = options_.pooling;
  po.thresholds = options_.thresholds;
  PoolingGvd pooling(po);
  pooling.build(map);
  gvd_ = pooling.gvdMask();
  candidate_ = gvd_;
  gvd_count_ = pooling.gvdCellCount();
}

// The box's candidates before this pass (when the caller wants the changes), then cleared.
void Gvd::clearCandidates(const CellBox& box, bool keep_old) {
  const std::size_t w = std::size_t(geometry_.width()), bw = std::size_t(box.width());
  if (keep_old) {
    cand_old_.resize(box.area());
    for (int y = box.y0; y < box.y1; ++y)
      std::copy_n(candidate_.data() + std::size_t(y) * w + std::size_t(box.x0), bw,
                  cand_old_.data() + std::size_t(y - box.y0) * bw);
  }
  for (int y = box.y0; y < box.y1; ++y)
    std::fill_n(candidate_.data() + std::size_t(y) * w + std::size_t(box.x0), bw, std::uint8_t(0));
}

// Extends changed by the box's cells whose candidate flag differs from before the pass.
void Gvd::extendByChangedCandidates(const CellBox& box, CellBox& changed) const {
  const std::size_t w = std::size_t(geometry_.width()), bw = std::size_t(box.width());
  for (int y = box.y0; y < box.y1; ++y) {
    const std::uint8_t* now = candidate_.data() + std::size_t(y) * w + std::size_t(box.x0);
    const std::uint8_t* old = cand_old_.data() + std::size_t(y - box.y0) * bw;
    // Most words are unchanged: compare 8 cells at a time, single cells only where they differ.
    std::size_t x = 0;
    for (; x + 8 <= bw; x += 8) {
      std::uint64_t a, b;
      std::memcpy(&a, now + x, 8);
      std::memcpy(&b, old + x, 8);
      for (std::uint64_t d = a ^ b; d; d &= d - 1)
        changed.extend({box.x0 + int(x) + (__builtin_ctzll(d) >> 3), y});
    }
    for (; x < bw; ++x)
      if (now[x] != old[x]) changed.extend({box.x0 + int(x), y});
  }
}

void Gvd::computeCandidates(const CellBox& box, CellBox* changed) {
  const int w = geometry_.width(), h = geometry_.height();
  const std::int32_t minc = std::max<std::int32_t>(min_clearance_sq_, 1),
                     minsep = min_separation_sq_;
  clearCandidates(box, changed != nullptr);
  const std::int32_t* sq = sqdist_.data();
  const std::int32_t* fx = feature_x_.data();
  const std::int32_t* fy = feature_y_.data();
  std::uint8_t* cand = candidate_.data();
  // Each 4-neighbour pair (p, q) once: when their nearest obstacles are separated, the one closer
  // to the bisector (both on a tie) is a candidate, if its clearance is large enough.
  // Called for the flagged pairs only (features not 8-adjacent: see the masks below). The flags are
  // set without branches: which side wins is data-dependent and would mispredict.
  auto pair = [&](std::size_t i, int x, int y, std::size_t j, int qx, int qy) {
    const std::int32_t dp = sq[i], dq = sq[j];
    const std::int32_t dx = fx[i] - fx[j], dy = fy[i] - fy[j];
    if (dp == 0 || dq == 0 || dp == kInfiniteSqDistance || dx * dx + dy * dy < minsep) return;
    const std::int32_t sp = (x - fx[j]) * (x - fx[j]) + (y - fy[j]) * (y - fy[j]) - dp;
    const std::int32_t sqq = (qx - fx[i]) * (qx - fx[i]) + (qy - fy[i]) * (qy - fy[i]) - dq;
    cand[i] |= std::uint8_t((sp <= sqq) & (dp >= minc) & box.contains({x, y}));
    cand[j] |= std::uint8_t((sqq <= sp) & (dq >= minc) & box.contains({qx, qy}));
  };
  // The common case (neighbouring features adjacent) is rejected by a branch-free, vectorizable
  // mask per row; only flagged pairs take the full test.
  sep_mask_.resize(std::size_t(w) + 8);
  std::uint8_t* mask = sep_mask_.data();
  auto scanMask = [&](int xa, int xb, auto&& f) {
    int x = xa;
    for (; x + 8 <= xb; x += 8) {
      std::uint64_t word;  // mask bytes are 0 or 1: one bit per flagged pair (no test per byte,
      std::memcpy(&word, mask + x, 8);  // which would mispredict)
      for (; word; word &= word - 1) f(x + (__builtin_ctzll(word) >> 3));
    }
    for (; x < xb; ++x)
      if (mask[x]) f(x);
  };
  // East pairs of row y and north pairs between rows y and y + 1 in one sweep, while row y is in
  // cache (pair() only sets flags: the order does not matter).
  const int ex0 = std::max(box.x0 - 1, 0), ex1 = std::min(box.x1, w - 1);
  const int ny0 = std::max(box.y0 - 1, 0), ny1 = std::min(box.y1, h - 1);
  for (int y = std::min(box.y0, ny0); y < std::max(box.y1, ny1); ++y) {
    const std::size_t o = std::size_t(y) * std::size_t(w);
    const std::int32_t* rx = fx + o;
    const std::int32_t* ry = fy + o;
    if (y >= box.y0 && y < box.y1) {
      for (int x = ex0; x < ex1; ++x) {
        const std::int32_t dx = rx[x] - rx[x + 1], dy = ry[x] - ry[x + 1];
        mask[x] = std::uint8_t((std::uint32_t(dx + 1) > 2u) | (std::uint32_t(dy + 1) > 2u));
      }
      scanMask(ex0, ex1,
               [&](int x) { pair(o + std::size_t(x), x, y, o + std::size_t(x) + 1, x + 1, y); });
    }
    if (y >= ny0 && y < ny1) {
      const std::int32_t* ux = fx + o + std::size_t(w);
      const std::int32_t* uy = fy + o + std::size_t(w);
      const int x0 = box.x0, x1 = box.x1;
      for (int x = x0; x < x1; ++x) {
        const std::int32_t dx = rx[x] - ux[x], dy = ry[x] - uy[x];
        mask[x] = std::uint8_t((std::uint32_t(dx + 1) > 2u) | (std::uint32_t(dy + 1) > 2u));
      }
      scanMask(box.x0, box.x1, [&](int x) {
        pair(o + std::size_t(x), x, y, o + std::size_t(x) + std::size_t(w), x, y + 1);
      });
    }
  }
  if (changed) extendByChangedCandidates(box, *changed);
}

void Gvd::thin(const CellBox& write_box) {
  const int w = geometry_.width(), h = geometry_.height();
  const int reach = 4 * options_.thinning_passes;  // one cell per subiteration
  const CellBox whole = CellBox::of(geometry_);
  const bool all = write_box == whole;
  const CellBox buf_box = all ? whole : write_box.grown(reach).clippedTo(geometry_);
  const int bw = buf_box.width(), bh = buf_box.height();
  if (bw <= 0 || bh <= 0) return;
  thin_buf_.resize(std::size_t(bw) * std::size_t(bh));
  for (int y = buf_box.y0; y < buf_box.y1; ++y)
    std::copy_n(candidate_.data() + std::size_t(y) * std::size_t(w) + std::size_t(buf_box.x0),
                std::size_t(bw), thin_buf_.data() + std::size_t(y - buf_box.y0) * std::size_t(bw));
  // Fill one-cell holes: a free non-candidate cell p whose 4 neighbours are candidates (p - 1 in
  // the buffer, the others in the map). Candidates and obstacles are 0/1 bytes, so 8 cells at a
  // time are the bytes of one word: no branch per cell (a test per cell mispredicted).
  const std::uint8_t* cand = candidate_.data();
  const std::uint8_t* obst = obstacle_.data();
  auto word = [](const std::uint8_t* p) {
    std::uint64_t v;
    std::memcpy(&v, p, 8);
    return v;
  };
  const int px0 = std::max(buf_box.x0 + 1, 1), px1 = std::min(buf_box.x1, w - 1);
  for (int y = std::max(buf_box.y0, 1); y < std::min(buf_box.y1, h - 1); ++y) {
    const std::size_t o = std::size_t(y) * std::size_t(w);
    const std::uint8_t* c = cand + o;
    const std::uint8_t* ob = obst + o;
    std::uint8_t* out = thin_buf_.data() + std::size_t(y - buf_box.y0) * std::size_t(bw);
    int p = px0;
    for (; p + 8 <= px1; p += 8) {
      const std::uint64_t hole = word(c + p - 1) & word(c + p + 1) & word(c + p - w) &
                                 word(c + p + w) & ~(word(c + p) | word(ob + p));
      if (!hole) continue;
      const std::uint64_t v = word(out + (p - buf_box.x0)) | hole;
      std::memcpy(out + (p - buf_box.x0), &v, 8);
    }
    for (; p < px1; ++p)
      out[p - buf_box.x0] |=
          std::uint8_t(c[p - 1] & c[p + 1] & c[p - w] & c[p + w] & ~(c[p] | ob[p]) & 1);
  }
  thinSubfields(thin_buf_.data(), bw, bh, buf_box.x0, buf_box.y0, options_.thinning_passes);
  graph_change_.diagram.unite(write_box);
  if (all) {
    gvd_.swap(thin_buf_);
    // Bytes are 0 or 1: the product's top byte sums the 8 bytes of a word (std::count compares
    // byte by byte).
    std::size_t count = 0, i = 0;
    for (; i + 8 <= gvd_.size(); i += 8) {
      std::uint64_t word;
      std::memcpy(&word, gvd_.data() + i, 8);
      count += std::size_t((word * 0x0101010101010101ull) >> 56);
    }
    for (; i < gvd_.size(); ++i) count += gvd_[i];
    gvd_count_ = count;
    return;
  }
  // The count in a local (a member would be reloaded after every byte store, which may alias it),
  // summed before the row is copied.
  const std::uint8_t* b = thin_buf_.data();
  std::ptrdiff_t delta = 0;
  const std::size_t n = std::size_t(write_box.width());
  for (int y = write_box.y0; y < write_box.y1; ++y) {
    std::uint8_t* g = gvd_.data() + std::size_t(y) * std::size_t(w) + std::size_t(write_box.x0);
    const std::uint8_t* src =
        b + std::size_t(y - buf_box.y0) * std::size_t(bw) + std::size_t(write_box.x0 - buf_box.x0);
    for (std::size_t x = 0; x < n; ++x) delta += int(src[x]) - int(g[x]);
    std::memcpy(g, src, n);
  }
  gvd_count_ = std::size_t(std::ptrdiff_t(gvd_count_) + delta);
}

// Step 1 of update() (record()): binarizes box of map into the flags, counting the cells whose
// obstacle state changed (stats, cells_changed) and widening each column's changed rows
// (col_lo_, col_hi_) to hold them.
void Gvd::markChangedCells(const OccupancyGrid& map, const CellBox& box, GvdUpdateStats& stats,
                           CellBox& cells_changed) {
  const int w = geometry_.width();
  std::vector<int>& lo = col_lo_;
  std::vector<int>& hi = col_hi_;
  // The scan's box is mostly unchanged: binarize each row of it branch-free into scratch, and look
  // at single cells only in the 8-cell words that differ from the current flags.
  const int bw = box.width();
  row_ob_.resize(std::size_t(bw) + 8);
  row_un_.resize(std::size_t(bw) + 8);
  for (int y = box.y0; y < box.y1; ++y) {
    const std::size_t o = std::size_t(y) * std::size_t(w) + std::size_t(box.x0);
    binarizeRow(map.data().data() + o, bw, occupiedMin(), freeMax(), row_ob_.data(),
                row_un_.data());
    for (int x = box.x0; x < box.x1; ++x) {
      const int bx = x - box.x0;
      const std::size_t i = o + std::size_t(bx);
      if (bx % 8 == 0 && bx + 8 <= bw &&
          loadWord(row_ob_.data() + bx) == loadWord(obstacle_.data() + i) &&
          loadWord(row_un_.data() + bx) == loadWord(unknown_.data() + i)) {
        x += 7;
        continue;
      }
      const std::uint8_t unk = row_un_[std::size_t(bx)];
      if (unknown_[i] != unk) {
        unknown_[i] = unk;
        graph_change_.unknown.extend({x, y});  // pruning near unknown space may change
      }
      const std::uint8_t obs = row_ob_[std::size_t(bx)];
      if (obstacle_[i] == obs) continue;
      obstacle_[i] = obs;
      ++stats.changed_cells;
      cells_changed.extend({x, y});
      int& l = lo[std::size_t(x)];
      int& u = hi[std::size_t(x)];
      l = std::min(l, y);
      u = std::max(u, y);
    }
  }
}

// Step 2 of update(): the column pass of every column with changed cells, between the unchanged
// obstacles around them; row_lo_/row_hi_ get the columns each row's data changed in, and
// [ymin, ymax] the rows.
void Gvd::updateColumns(const CellBox& box, int& ymin, int& ymax) {
  const int w = geometry_.width(), h = geometry_.height();
  const std::vector<int>& lo = col_lo_;
  const std::vector<int>& hi = col_hi_;
  row_lo_.assign(std::size_t(h), INT_MAX);
  row_hi_.assign(std::size_t(h), -1);
  ymin = INT_MAX;
  ymax = -1;
  for (int x = box.x0; x < box.x1; ++x) {
    const int l = lo[std::size_t(x)];
    if (l == INT_MAX) continue;
    updateNearestObstacleInColumn(obstacle_.data(), w, h, x, l, hi[std::size_t(x)],
                                  nearest_row_.data(), [&](int y) {
                                    row_lo_[std::size_t(y)] = std::min(row_lo_[std::size_t(y)], x);
                                    row_hi_[std::size_t(y)] = std::max(row_hi_[std::size_t(y)], x);
                                    ymin = std::min(ymin, y);
                                    ymax = std::max(ymax, y);
                                  });
  }
}

// Step 3 of update(): the row passes where the column data changed, top to bottom (the row above
// is then final, recomputed already or unchanged, and bounds which cells of the row can change);
// returns the box of cells whose distance or feature changed.
CellBox Gvd::updateRows(int ymin, int ymax, GvdUpdateStats& stats) {
  const int w = geometry_.width(), h = geometry_.height();
  row_sq_.resize(std::size_t(w));
  row_fx_.resize(std::size_t(w));
  row_fy_.resize(std::size_t(w));
  CellBox dist_changed;
  for (int y = ymin; y <= ymax; ++y) {
    if (row_hi_[std::size_t(y)] < 0) continue;
    ++stats.rows_recomputed;
    const std::size_t o = std::size_t(y) * std::size_t(w);
    int xb = 0, xe = 0;
    row_update_.runRow(nearest_row_.data() + o,
                       y > 0 ? sqdist_.data() + o - std::size_t(w) : nullptr, y, w, h,
                       row_lo_[std::size_t(y)], row_hi_[std::size_t(y)], row_sq_.data(),
                       row_fx_.data(), row_fy_.data(), &xb, &xe);
    int x0 = INT_MAX, x1 = -1;
    for (int x = xb; x < xe; ++x) {
      const std::size_t i = o + std::size_t(x);
      if (sqdist_[i] != row_sq_[std::size_t(x)] || feature_x_[i] != row_fx_[std::size_t(x)] ||
          feature_y_[i] != row_fy_[std::size_t(x)]) {
        sqdist_[i] = row_sq_[std::size_t(x)];
        feature_x_[i] = row_fx_[std::size_t(x)];
        feature_y_[i] = row_fy_[std::size_t(x)];
        x0 = std::min(x0, x);
        x1 = x;
      }
    }
    if (x1 >= 0) {
      dist_changed.extend({x0, y});
      dist_changed.extend({x1, y});
    }
  }
  return dist_changed;
}

GvdUpdateStats Gvd::update(const OccupancyGrid& map, const CellBox& changed) {
  record(map, changed);
  return refresh();
}

void Gvd::record(const OccupancyGrid& map, const CellBox& changed) {
  if (!(map.geometry() == geometry_) || map.data().size() != geometry_.cellCount()) {
    rebuild(map);
    return;
  }
  const CellBox box = changed.clippedTo(geometry_);
  if (box.empty()) return;
  // The pooling model is not incremental: every update is a full build.
  if (pooling_engine_ ||
      double(box.area()) > options_.full_rebuild_fraction * double(geometry_.cellCount())) {
    rebuild(map);
    return;
  }
  // 1. Which cells changed state: the masks now, the rest at refresh().
  const auto t0 = Clock::now();
  markChangedCells(map, box, pending_stats_, pending_cells_);
  pending_ms_ += msSince(t0);
}

void Gvd::rebuild(const OccupancyGrid& map) {
  build(map);
  pending_stats_.full_rebuild = true;
  pending_stats_.distance_changed = pending_stats_.gvd_changed = CellBox::of(geometry_);
}

GvdUpdateStats Gvd::refresh() {
  GvdUpdateStats stats = std::exchange(pending_stats_, {});
  const CellBox cells_changed = std::exchange(pending_cells_, {});
  const double marking_ms = std::exchange(pending_ms_, 0.0);
  if (cells_changed.empty()) {
    if (!stats.full_rebuild) {  // else the timings are build()'s
      timings_.distance_ms = marking_ms;
      timings_.voronoi_ms = 0.0;
    }
    return stats;
  }
  const auto t0 = Clock::now();
  // 2. Column segments bounded by unchanged obstacles; 3. row passes where they changed.
  int ymin = 0, ymax = -1;
  updateColumns(cells_changed, ymin, ymax);
  CellBox dist_changed = updateRows(ymin, ymax, stats);
  // Cells whose obstacle state changed matter to the diagram even when their distance did not.
  for (int x = cells_changed.x0; x < cells_changed.x1; ++x) {
    int& l = col_lo_[std::size_t(x)];
    int& h = col_hi_[std::size_t(x)];
    if (l == INT_MAX) continue;
    dist_changed.extend({x, l});
    dist_changed.extend({x, h});
    l = INT_MAX;  // recorded no more
    h = -1;
  }
  stats.distance_changed.unite(dist_changed);  // after a rebuild: every cell already
  graph_change_.clearance.unite(dist_changed);
  const auto t1 = Clock::now();
  timings_.distance_ms = marking_ms + std::chrono::duration<double, std::milli>(t1 - t0).count();
  // 4. Candidates, then thinning, in the boxes they can change.
  CellBox cand_changed;
  computeCandidates(dist_changed.grown(1).clippedTo(geometry_), &cand_changed);
  // A changed obstacle cell changes hole filling around it too.
  cand_changed.unite(cells_changed);
  if (!cand_changed.empty()) {
    const CellBox write = cand_changed.grown(1 + 4 * options_.thinning_passes).clippedTo(geometry_);
    thin(write);
    stats.gvd_changed.unite(write);
  }
  timings_.voronoi_ms = msSince(t1);
  return stats;
}

const GvdGraph& Gvd::graph() const {
  if (!refreshed()) throw std::logic_error("Gvd::graph() after record() without refresh()");
  if (graph_full_ || !graph_change_.empty()) {
    const auto t0 = Clock::now();
    GvdGraphInput in;
    in.geometry = geometry_;
    in.gvd = gvd_.data();
    in.sqdist = sqdist_.data();
    in.unknown = unknown_.data();
    graph_ = graph_full_
                 ? graph_builder_.build(in, options_.graph, std::move(graph_))
                 : graph_builder_.update(in, options_.graph, graph_change_, std::move(graph_));
    graph_full_ = false;
    graph_change_ = {};
    chains_.reset();
    timings_.graph_ms = msSince(t0);
  }
  return graph_;
}

const ChainGraph& Gvd::chains(double min_clearance_m) const {
  const GvdGraph& g = graph();
  if (!chains_ || chains_->minClearanceM() != min_clearance_m) chains_.emplace(g, min_clearance_m);
  return *chains_;
}

int Gvd::diagramComponentCount() const {
  return diagramComponents(geometry_, gvd_);
}

}  // namespace gvdx
