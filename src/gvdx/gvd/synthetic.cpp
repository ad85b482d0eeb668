#include "gvdx/gvd/synthetic.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "gvdx/grid/feature_transform.h"

namespace gvdx {

std::uint64_t SeededRng::next() {
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

int SeededRng::uniform(int lo, int hi) {
  if (hi <= lo) return lo;
  return lo + int(next() % std::uint64_t(hi - lo + 1));
}

double SeededRng::uniform01() {
  return double(next() >> 11) * (1.0 / 9007199254740992.0);
}

namespace {

void fillRect(OccupancyGrid& g, int x0, int y0, int x1, int y1, std::int8_t v) {
  for (int y = std::max(0, y0); y < std::min(g.height(), y1); ++y)
    for (int x = std::max(0, x0); x < std::min(g.width(), x1); ++x) g.at({x, y}) = v;
}

struct Rect {
  int x0, y0, x1, y1;  // free interior, half-open
};

void divide(OccupancyGrid& g, Rect r, SeededRng& rng, std::vector<Rect>& rooms) {
  constexpr int kMinRoom = 36, kWall = 2;
  const int w = r.x1 - r.x0, h = r.y1 - r.y0;
  const bool split_x = w >= h;
  const int len = split_x ? w : h;
  if (len < 2 * kMinRoom + kWall || (len < 3 * kMinRoom && rng.uniform01() < 0.3)) {
    rooms.push_back(r);
    return;
  }
  const int at = rng.uniform(kMinRoom, len - kMinRoom - kWall);
  const int other = split_x ? h : w;
  const int doors = other > 80 ? 2 : 1;
  if (split_x) {
    const int wx = r.x0 + at;
    fillRect(g, wx, r.y0, wx + kWall, r.y1, kOccupied);
    for (int d = 0; d < doors; ++d) {
      const int dw = rng.uniform(8, 14);
      const int span = h / doors;
      const int dy = r.y0 + d * span + rng.uniform(2, std::max(2, span - dw - 2));
      fillRect(g, wx, dy, wx + kWall, dy + dw, kFree);
    }
    divide(g, {r.x0, r.y0, wx, r.y1}, rng, rooms);
    divide(g, {wx + kWall, r.y0, r.x1, r.y1}, rng, rooms);
  } else {
    const int wy = r.y0 + at;
    fillRect(g, r.x0, wy, r.x1, wy + kWall, kOccupied);
    for (int d = 0; d < doors; ++d) {
      const int dw = rng.uniform(8, 14);
      const int span = w / doors;
      const int dx = r.x0 + d * span + rng.uniform(2, std::max(2, span - dw - 2));
      fillRect(g, dx, wy, dx + dw, wy + kWall, kFree);
    }
    divide(g, {r.x0, r.y0, r.x1, wy}, rng, rooms);
    divide(g, {r.x0, wy + kWall, r.x1, r.y1}, rng, rooms);
  }
}

}  // namespace

OccupancyGrid makeRoomMap(int width, int height, std::uint64_t seed, double resolution_m) {
  OccupancyGrid g(GridGeometry(width, height, resolution_m), kFree);
  if (width <= 0 || height <= 0) return g;
  SeededRng rng(seed);
  constexpr int kWall = 2;
  fillRect(g, 0, 0, width, kWall, kOccupied);
  fillRect(g, 0, height - kWall, width, height, kOccupied);
  fillRect(g, 0, 0, kWall, height, kOccupied);
  fillRect(g, width - kWall, 0, width, height, kOccupied);
  std::vector<Rect> rooms;
  divide(g, {kWall, kWall, width - kWall, height - kWall}, rng, rooms);
  // Furniture and pillars, away from the walls so that doors stay open.
  for (const Rect& r : rooms) {
    const int rw = r.x1 - r.x0, rh = r.y1 - r.y0;
    if (rw < 24 || rh < 24) continue;
    const int items = rng.uniform(0, 2 + rw * rh / 2500);
    for (int i = 0; i < items; ++i) {
      const int bw = rng.uniform(2, std::min(10, rw / 4)),
                bh = rng.uniform(2, std::min(10, rh / 4));
      const int x = rng.uniform(r.x0 + 8, r.x1 - 8 - bw), y = rng.uniform(r.y0 + 8, r.y1 - 8 - bh);
      fillRect(g, x, y, x + bw, y + bh, kOccupied);
    }
  }
  return g;
}

ExplorationReplay::ExplorationReplay(const OccupancyGrid& truth, int scan_radius_cells,
                                     int step_cells, int lattice_cells)
    : truth_(truth), known_(truth.geometry(), kUnknown), radius_(std::max(1, scan_radius_cells)) {
  const int w = truth.width(), h = truth.height();
  if (w == 0 || h == 0) return;
  std::vector<std::uint8_t> obst(truth.geometry().cellCount());
  for (std::size_t i = 0; i < obst.size(); ++i) obst[i] = !(truth[i] >= 0 && truth[i] <= 19);
  std::vector<std::int32_t> sq, fx, fy;
  exactFeatureTransform(obst.data(), w, h, sq, fx, fy);
  const std::int32_t min_sq = 9;  // 3 cells of clearance along the path
  std::size_t best = 0;
  for (std::size_t i = 0; i < sq.size(); ++i)
    if (!obst[i] && (obst[best] || sq[i] > sq[best])) best = i;
  if (obst[best]) return;
  auto ok = [&](Cell c) {
    return c.x >= 0 && c.y >= 0 && c.x < w && c.y < h && !obst[truth.geometry().index(c)] &&
           sq[truth.geometry().index(c)] >= min_sq;
  };
  auto segmentOk = [&](Cell a, Cell b) {
    const int n = std::max(std::abs(b.x - a.x), std::abs(b.y - a.y));
    for (int k = 0; k <= n; ++k) {
      const Cell c{a.x + (b.x - a.x) * k / std::max(1, n), a.y + (b.y - a.y) * k / std::max(1, n)};
      if (!ok(c)) return false;
    }
    return true;
  };
  // Depth-first walk over lattice cells reachable from the start.
  const Cell start = truth.geometry().cellAt(best);
  const int L = std::max(2, lattice_cells);
  auto key = [&](Cell c) { return std::size_t(c.y) * std::size_t(w) + std::size_t(c.x); };
  std::vector<std::uint8_t> seen(truth.geometry().cellCount(), 0);
  std::vector<Cell> stack{start};
  seen[key(start)] = 1;
  std::vector<Cell> waypoints{start};
  const Cell dirs[4] = {{L, 0}, {0, L}, {-L, 0}, {0, -L}};
  while (!stack.empty()) {
    const Cell cur = stack.back();
    bool moved = false;
    for (const Cell& d : dirs) {
      const Cell nb = cur + d;
      if (!ok(nb) || seen[key(nb)] || !segmentOk(cur, nb)) continue;
      seen[key(nb)] = 1;
      stack.push_back(nb);
      waypoints.push_back(nb);
      moved = true;
      break;
    }
    if (!moved) {
      stack.pop_back();
      if (!stack.empty()) waypoints.push_back(stack.back());
    }
  }
  // Positions every step_cells along the waypoint polyline.
  const int s = std::max(1, step_cells);
  path_.push_back(start);
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    const Cell a = waypoints[i - 1], b = waypoints[i];
    const int n = std::max(std::abs(b.x - a.x), std::abs(b.y - a.y));
    for (int k = s; k <= n; k += s)
      path_.push_back({a.x + (b.x - a.x) * k / n, a.y + (b.y - a.y) * k / n});
  }
}

void ExplorationReplay::scan(Cell at, CellBox* changed) {
  const GridGeometry& g = truth_.geometry();
  const int rays = int(std::ceil(2.0 * std::numbers::pi * radius_ * 1.5));
  for (int r = 0; r < rays; ++r) {
    const double a = 2.0 * std::numbers::pi * r / rays;
    const double dx = std::cos(a), dy = std::sin(a);
    for (double t = 0.0; t <= radius_; t += 0.5) {
      const Cell c{int(std::floor(at.x + 0.5 + dx * t)), int(std::floor(at.y + 0.5 + dy * t))};
      if (!g.contains(c)) break;
      const std::int8_t v = truth_.at(c);
      std::int8_t& k = known_.at(c);
      if (k != v) {
        k = v;
        if (changed) changed->extend(c);
      }
      if (v != kFree) break;
    }
  }
}

ExplorationReplay::ExplorationReplay(const OccupancyGrid& truth, int radius_cells,
                                     std::vector<Cell> path)
    : truth_(truth),
      known_(truth.geometry(), kUnknown),
      radius_(std::max(1, radius_cells)),
      path_(std::move(path)),
      discs_(true) {}

ExplorationReplay ExplorationReplay::snake(const OccupancyGrid& truth, int disc_radius_cells,
                                           int step_cells, int row_spacing_cells) {
  const int w = truth.width(), h = truth.height();
  const int step = std::max(1, step_cells), spacing = std::max(1, row_spacing_cells);
  std::vector<Cell> path;
  for (int row = 0; w > 0 && row * spacing < h + spacing / 2; ++row) {
    const int y = std::min(h - 1, spacing / 2 + row * spacing);
    for (int k = 0; k * step < w + step - 1; ++k) {
      const int x = std::min(w - 1, k * step);
      path.push_back({row % 2 ? w - 1 - x : x, y});
    }
  }
  return ExplorationReplay(truth, disc_radius_cells, std::move(path));
}

double ExplorationReplay::knownFraction() const {
  const std::size_t n = known_.data().size();
  const auto unknown = std::count(known_.data().begin(), known_.data().end(), kUnknown);
  return n ? double(n - std::size_t(unknown)) / double(n) : 0.0;
}

void ExplorationReplay::reveal(Cell at, CellBox* changed) {
  const CellBox box =
      CellBox{at.x, at.y, at.x + 1, at.y + 1}.grown(radius_).clippedTo(truth_.geometry());
  const long r2 = long(radius_) * radius_;
  for (int y = box.y0; y < box.y1; ++y)
    for (int x = box.x0; x < box.x1; ++x) {
      const long dx = x - at.x, dy = y - at.y;
      if (dx * dx + dy * dy > r2) continue;
      std::int8_t& k = known_.at({x, y});
      if (k == truth_.at({x, y})) continue;
      k = truth_.at({x, y});
      if (changed) changed->extend({x, y});
    }
}

bool ExplorationReplay::step(CellBox* changed) {
  if (changed) *changed = {};
  if (next_ >= path_.size()) return false;
  const Cell at = path_[next_++];
  discs_ ? reveal(at, changed) : scan(at, changed);
  return true;
}

}  // namespace gvdx
