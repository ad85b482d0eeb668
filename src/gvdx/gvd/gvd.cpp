#include "gvdx/gvd/gvd.h"

#include "gvdx/gvd/thinning.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <climits>
#include <cmath>
#include <limits>

namespace gvdx {

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}


}  // namespace

Gvd::Gvd(GvdOptions options) : options_(options) {
  min_clearance_sq_ = std::int32_t(std::ceil(options_.min_clearance_cells *
                                             options_.min_clearance_cells - 1e-9));
  min_separation_sq_ = std::int32_t(std::ceil(options_.min_separation_cells *
                                              options_.min_separation_cells - 1e-9));
  options_.thinning_passes = std::clamp(options_.thinning_passes, 1, 16);
}

double Gvd::clearance(Cell c) const {
  const std::int32_t s = sqdist_[index(c)];
  if (s == kInfiniteSqDistance) return std::numeric_limits<double>::infinity();
  return std::sqrt(double(s)) * geometry_.resolution();
}

void Gvd::binarize(const OccupancyGrid& map, const CellBox& box) {
  const int w = geometry_.width();
  for (int y = box.y0; y < box.y1; ++y) {
    for (int x = box.x0; x < box.x1; ++x) {
      const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
      const CellState s = options_.thresholds.classify(map[i]);
      obstacle_[i] = s != CellState::kFree;
      unknown_[i] = s == CellState::kUnknown;
    }
  }
}

void Gvd::build(const OccupancyGrid& map) {
  const auto t0 = Clock::now();
  geometry_ = map.geometry();
  const std::size_t n = geometry_.cellCount();
  const int w = geometry_.width(), h = geometry_.height();
  obstacle_.assign(n, 0);
  unknown_.assign(n, 0);
  nearest_row_.assign(n, kNoObstacle);
  sqdist_.assign(n, kInfiniteSqDistance);
  feature_x_.assign(n, kNoObstacle);
  feature_y_.assign(n, kNoObstacle);
  candidate_.assign(n, 0);
  gvd_.assign(n, 0);
  gvd_count_ = 0;
  graph_dirty_ = true;
  timings_ = {};
  if (n == 0) return;
  binarize(map, CellBox::of(geometry_));
  nearestObstacleInColumns(obstacle_.data(), w, h, nearest_row_.data());
  for (int y = 0; y < h; ++y) {
    const std::size_t o = std::size_t(y) * std::size_t(w);
    row_pass_.run(nearest_row_.data() + o, y, w, sqdist_.data() + o, feature_x_.data() + o,
                  feature_y_.data() + o);
  }
  const auto t1 = Clock::now();
  timings_.distance_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  computeCandidates(CellBox::of(geometry_), nullptr);
  thin(CellBox::of(geometry_));
  timings_.voronoi_ms = msSince(t1);
}

void Gvd::computeCandidates(const CellBox& box, CellBox* changed) {
  const int w = geometry_.width(), h = geometry_.height();
  const std::int32_t minc = min_clearance_sq_, minsep = min_separation_sq_;
  static constexpr int kQx[4] = {1, -1, 0, 0};
  static constexpr int kQy[4] = {0, 0, 1, -1};
  for (int y = box.y0; y < box.y1; ++y) {
    for (int x = box.x0; x < box.x1; ++x) {
      const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
      std::uint8_t c = 0;
      const std::int32_t dp = sqdist_[i];
      if (!obstacle_[i] && dp >= minc && dp != kInfiniteSqDistance) {
        const int px = feature_x_[i], py = feature_y_[i];
        for (int k = 0; k < 4; ++k) {
          const int qx = x + kQx[k], qy = y + kQy[k];
          if (qx < 0 || qy < 0 || qx >= w || qy >= h) continue;
          const std::size_t j = std::size_t(qy) * std::size_t(w) + std::size_t(qx);
          if (obstacle_[j]) continue;
          const int ox = feature_x_[j], oy = feature_y_[j];
          const int dx = px - ox, dy = py - oy;
          if (std::max(std::abs(dx), std::abs(dy)) <= 1 || dx * dx + dy * dy < minsep) continue;
          const std::int64_t sp = std::int64_t(x - ox) * (x - ox) + std::int64_t(y - oy) * (y - oy) - dp;
          const std::int64_t sq = std::int64_t(qx - px) * (qx - px) +
                                  std::int64_t(qy - py) * (qy - py) - sqdist_[j];
          if (sp <= sq) {
            c = 1;
            break;
          }
        }
      }
      if (candidate_[i] != c) {
        candidate_[i] = c;
        if (changed) changed->extend({x, y});
      }
    }
  }
}

void Gvd::thin(const CellBox& write_box) {
  const int w = geometry_.width(), h = geometry_.height();
  const int reach = 4 * options_.thinning_passes;  // one cell per subiteration
  const CellBox whole = CellBox::of(geometry_);
  const CellBox buf_box = write_box == whole ? whole : write_box.grown(reach).clippedTo(geometry_);
  const int bw = buf_box.width(), bh = buf_box.height();
  if (bw <= 0 || bh <= 0) return;
  thin_buf_.assign(std::size_t(bw) * std::size_t(bh), 0);
  auto candAt = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < w && y < h &&
           candidate_[std::size_t(y) * std::size_t(w) + std::size_t(x)];
  };
  // Candidates with one-cell holes filled.
  for (int y = buf_box.y0; y < buf_box.y1; ++y) {
    for (int x = buf_box.x0; x < buf_box.x1; ++x) {
      const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
      bool v = candidate_[i];
      if (!v && !obstacle_[i])
        v = candAt(x + 1, y) && candAt(x - 1, y) && candAt(x, y + 1) && candAt(x, y - 1);
      if (v)
        thin_buf_[std::size_t(y - buf_box.y0) * std::size_t(bw) + std::size_t(x - buf_box.x0)] = 1;
    }
  }
  thinSubfields(thin_buf_.data(), bw, bh, buf_box.x0, buf_box.y0, options_.thinning_passes);
  const std::uint8_t* b = thin_buf_.data();
  // Write back.
  for (int y = write_box.y0; y < write_box.y1; ++y) {
    for (int x = write_box.x0; x < write_box.x1; ++x) {
      const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
      const std::uint8_t v = b[std::size_t(y - buf_box.y0) * std::size_t(bw) + std::size_t(x - buf_box.x0)];
      if (gvd_[i] != v) {
        gvd_count_ = gvd_count_ + v - gvd_[i];
        gvd_[i] = v;
        graph_dirty_ = true;
      }
    }
  }
}

GvdUpdateStats Gvd::update(const OccupancyGrid& map, const CellBox& changed) {
  GvdUpdateStats stats;
  if (!(map.geometry() == geometry_) || map.data().size() != geometry_.cellCount()) {
    build(map);
    stats.full_rebuild = true;
    stats.distance_changed = stats.gvd_changed = CellBox::of(geometry_);
    return stats;
  }
  const CellBox box = changed.clippedTo(geometry_);
  if (box.empty()) return stats;
  if (double(box.area()) > options_.full_rebuild_fraction * double(geometry_.cellCount())) {
    build(map);
    stats.full_rebuild = true;
    stats.distance_changed = stats.gvd_changed = CellBox::of(geometry_);
    return stats;
  }
  const auto t0 = Clock::now();
  const int w = geometry_.width(), h = geometry_.height();
  // 1. Which cells changed state.
  std::vector<int> lo(std::size_t(box.width()), INT_MAX), hi(std::size_t(box.width()), -1);
  CellBox cells_changed;
  for (int y = box.y0; y < box.y1; ++y) {
    for (int x = box.x0; x < box.x1; ++x) {
      const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
      const CellState s = options_.thresholds.classify(map[i]);
      const std::uint8_t unk = s == CellState::kUnknown;
      if (unknown_[i] != unk) {
        unknown_[i] = unk;
        graph_dirty_ = true;  // pruning near unknown space may change
      }
      const std::uint8_t obs = s != CellState::kFree;
      if (obstacle_[i] == obs) continue;
      obstacle_[i] = obs;
      ++stats.changed_cells;
      cells_changed.extend({x, y});
      int& l = lo[std::size_t(x - box.x0)];
      int& u = hi[std::size_t(x - box.x0)];
      l = std::min(l, y);
      u = std::max(u, y);
    }
  }
  if (stats.changed_cells == 0) {
    timings_.distance_ms = msSince(t0);
    timings_.voronoi_ms = 0.0;
    return stats;
  }
  // 2. Column segments bounded by unchanged obstacles.
  std::vector<std::uint8_t> row_dirty(std::size_t(h), 0);
  int ymin = INT_MAX, ymax = -1;
  for (int x = box.x0; x < box.x1; ++x) {
    const int l = lo[std::size_t(x - box.x0)];
    if (l == INT_MAX) continue;
    updateNearestObstacleInColumn(obstacle_.data(), w, h, x, l, hi[std::size_t(x - box.x0)],
                                  nearest_row_.data(), [&](int y) {
                                    row_dirty[std::size_t(y)] = 1;
                                    ymin = std::min(ymin, y);
                                    ymax = std::max(ymax, y);
                                  });
  }
  // 3. Row passes where the column data changed.
  row_sq_.resize(std::size_t(w));
  row_fx_.resize(std::size_t(w));
  row_fy_.resize(std::size_t(w));
  CellBox dist_changed;
  for (int y = ymin; y <= ymax; ++y) {
    if (!row_dirty[std::size_t(y)]) continue;
    ++stats.rows_recomputed;
    const std::size_t o = std::size_t(y) * std::size_t(w);
    row_pass_.run(nearest_row_.data() + o, y, w, row_sq_.data(), row_fx_.data(), row_fy_.data());
    int x0 = INT_MAX, x1 = -1;
    for (int x = 0; x < w; ++x) {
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
  // Cells whose obstacle state changed matter to the diagram even when their distance did not.
  for (int x = box.x0; x < box.x1; ++x) {
    const int l = lo[std::size_t(x - box.x0)];
    if (l == INT_MAX) continue;
    dist_changed.extend({x, l});
    dist_changed.extend({x, hi[std::size_t(x - box.x0)]});
  }
  stats.distance_changed = dist_changed;
  const auto t1 = Clock::now();
  timings_.distance_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  // 4. Candidates, then thinning, in the boxes they can change.
  CellBox cand_changed;
  computeCandidates(dist_changed.grown(1).clippedTo(geometry_), &cand_changed);
  // A changed obstacle cell changes hole filling around it too.
  cand_changed.unite(cells_changed);
  if (!cand_changed.empty()) {
    const CellBox write = cand_changed.grown(1 + 4 * options_.thinning_passes).clippedTo(geometry_);
    thin(write);
    stats.gvd_changed = write;
  }
  timings_.voronoi_ms = msSince(t1);
  return stats;
}

const GvdGraph& Gvd::graph() const {
  if (graph_dirty_) {
    const auto t0 = Clock::now();
    GvdGraphInput in;
    in.geometry = geometry_;
    in.gvd = gvd_.data();
    in.sqdist = sqdist_.data();
    in.unknown = unknown_.data();
    graph_ = graph_builder_.build(in, options_.graph);
    graph_dirty_ = false;
    timings_.graph_ms = msSince(t0);
  }
  return graph_;
}

}  // namespace gvdx
