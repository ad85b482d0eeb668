#include "gvdx/sim/floor_plan.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "gvdx/common/error.h"
#include "gvdx/grid/distance_transform.h"
#include "gvdx/sim/world.h"

namespace gvdx {

const char* floorPlanStyleName(FloorPlanStyle style) {
  switch (style) {
    case FloorPlanStyle::kRooms:
      return "rooms";
    case FloorPlanStyle::kOffice:
      return "office";
    case FloorPlanStyle::kMaze:
      return "maze";
    case FloorPlanStyle::kHall:
      return "hall";
  }
  return "?";
}

namespace {

struct Region {
  int x0, y0, x1, y1;  // half-open, free interior
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
};

class Builder {
 public:
  Builder(const FloorPlanOptions& o, std::uint64_t seed)
      : o_(o),
        rng_(seed),
        w_(int(std::lround(o.width_m / o.resolution_m))),
        h_(int(std::lround(o.height_m / o.resolution_m))),
        grid_(GridGeometry(w_, h_, o.resolution_m), kFree),
        zone_(std::size_t(w_) * std::size_t(h_), 0),
        corridor_(std::size_t(w_) * std::size_t(h_), 0) {
    t_ = std::max(1, cells(o.wall_m));
    min_room_ = std::max(cells(o.min_room_m), cells(o.door_max_m) + 4);
  }

  FloorPlan build() {
    const Region interior{t_, t_, w_ - t_, h_ - t_};
    box({0, 0, w_, h_}, kOccupied);  // the outer wall, t_ thick
    box(interior, kFree);
    switch (o_.style) {
      case FloorPlanStyle::kRooms:
        split(interior, 0);
        break;
      case FloorPlanStyle::kOffice:
        office(interior);
        break;
      case FloorPlanStyle::kMaze:
        maze(interior);
        break;
      case FloorPlanStyle::kHall:
        hall(interior);
        break;
    }
    clutter(interior, o_.style == FloorPlanStyle::kMaze ? 0.2 : 1.0);
    FloorPlan plan;
    plan.start = chooseStart();
    plan.grid = std::move(grid_);
    plan.options = o_;
    plan.doors = doors_;
    plan.narrow_doors = narrow_doors_;
    plan.clutter = clutter_;
    return plan;
  }

 private:
  int cells(double m) const { return int(std::lround(m / o_.resolution_m)); }
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  int uniformInt(int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng_); }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }
  std::size_t index(int x, int y) const {
    return std::size_t(y) * std::size_t(w_) + std::size_t(x);
  }
  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < w_ && y < h_; }

  void box(const Region& r, std::int8_t v, bool frame_only = false) {
    for (int y = std::max(0, r.y0); y < std::min(h_, r.y1); ++y)
      for (int x = std::max(0, r.x0); x < std::min(w_, r.x1); ++x)
        if (!frame_only || x == r.x0 || y == r.y0 || x == r.x1 - 1 || y == r.y1 - 1)
          grid_.at({x, y}) = v;
  }
  void mark(std::vector<std::uint8_t>& mask, const Region& r) {
    for (int y = std::max(0, r.y0); y < std::min(h_, r.y1); ++y)
      for (int x = std::max(0, r.x0); x < std::min(w_, r.x1); ++x) mask[index(x, y)] = 1;
  }
  bool touches(const std::vector<std::uint8_t>& mask, const Region& r) const {
    for (int y = std::max(0, r.y0); y < std::min(h_, r.y1); ++y)
      for (int x = std::max(0, r.x0); x < std::min(w_, r.x1); ++x)
        if (mask[index(x, y)]) return true;
    return false;
  }

  int doorWidth() {
    if (chance(o_.narrow_share)) {
      ++narrow_doors_;
      return std::max(1, cells(uniform(o_.narrow_min_m, o_.narrow_max_m)));
    }
    return std::max(1, cells(uniform(o_.door_min_m, o_.door_max_m)));
  }

  // A door through the wall `wall` (a thin box) somewhere along its long side. Returns false
  // if the wall is too short.
  bool door(const Region& wall, int lo = -1, int hi = -1) {
    const bool vertical = wall.height() > wall.width();
    const int a0 = lo >= 0 ? lo : (vertical ? wall.y0 : wall.x0);
    const int a1 = hi >= 0 ? hi : (vertical ? wall.y1 : wall.x1);
    const int dw = doorWidth();
    if (a1 - a0 < dw + 2) return false;
    const int d = uniformInt(a0 + 1, a1 - 1 - dw);
    Region opening =
        vertical ? Region{wall.x0, d, wall.x1, d + dw} : Region{d, wall.y0, d + dw, wall.y1};
    box(opening, kFree);
    // No later wall or clutter may close it: a keep-out zone reaching 0.8 m to both sides.
    const int reach = cells(0.8), m = 2;
    mark(zone_, vertical ? Region{wall.x0 - reach, d - m, wall.x1 + reach, d + dw + m}
                         : Region{d - m, wall.y0 - reach, d + dw + m, wall.y1 + reach});
    ++doors_;
    return true;
  }

  // Binary space partition: split r by a wall with a door (and sometimes a second door) and
  // recurse; leaves are rooms.
  void split(const Region& r, int depth, std::vector<Region>* leaves = nullptr) {
    const bool can_v = r.width() >= 2 * min_room_ + t_, can_h = r.height() >= 2 * min_room_ + t_;
    const double area_m2 = r.width() * r.height() * o_.resolution_m * o_.resolution_m;
    if ((!can_v && !can_h) || (depth > 1 && area_m2 < 60.0 && chance(0.35))) {
      if (leaves) leaves->push_back(r);
      return;
    }
    bool vertical = can_v && (!can_h || (r.width() > r.height() ? !chance(0.2) : chance(0.2)));
    for (int attempt = 0; attempt < 12; ++attempt) {
      const int lo = (vertical ? r.x0 : r.y0) + min_room_;
      const int hi = (vertical ? r.x1 : r.y1) - min_room_ - t_;
      const int s = uniformInt(lo, hi);
      const Region wall = vertical ? Region{s, r.y0, s + t_, r.y1} : Region{r.x0, s, r.x1, s + t_};
      if (touches(zone_, wall)) continue;
      box(wall, kOccupied);
      door(wall);
      if (chance(o_.extra_door_share)) door(wall);
      if (vertical) {
        split({r.x0, r.y0, s, r.y1}, depth + 1, leaves);
        split({s + t_, r.y0, r.x1, r.y1}, depth + 1, leaves);
      } else {
        split({r.x0, r.y0, r.x1, s}, depth + 1, leaves);
        split({r.x0, s + t_, r.x1, r.y1}, depth + 1, leaves);
      }
      return;
    }
    if (leaves) leaves->push_back(r);  // every position would close a door: keep the room
  }

  // Rooms off corridors: a central corridor along the long side, cross corridors every 15 to
  // 30 m, each block of rooms partitioned, every room beside a corridor likely to get a door.
  void office(const Region& in) {
    const bool horizontal = in.width() >= in.height();
    const int cw = std::max(cells(1.2), cells(o_.corridor_m));
    const int along0 = horizontal ? in.x0 : in.y0, along1 = horizontal ? in.x1 : in.y1;
    const int across0 = horizontal ? in.y0 : in.x0, across1 = horizontal ? in.y1 : in.x1;
    auto reg = [&](int a0, int c0, int a1, int c1) {
      return horizontal ? Region{a0, c0, a1, c1} : Region{c0, a0, c1, a1};
    };
    const int mid = (across0 + across1) / 2 + uniformInt(-cw, cw);
    const int c0 = mid - cw / 2, c1 = c0 + cw;  // main corridor [c0, c1)
    // Cross corridors.
    std::vector<std::pair<int, int>> cross;
    for (int a = along0 + cells(uniform(12.0, 25.0)); a + cw + min_room_ < along1;
         a += cw + cells(uniform(15.0, 30.0)))
      cross.push_back({a, a + cw});
    mark(corridor_, reg(along0, c0, along1, c1));
    for (auto [a0, a1] : cross) mark(corridor_, reg(a0, across0, a1, across1));
    // Walls of the main corridor, open where cross corridors meet it.
    box(reg(along0, c0 - t_, along1, c0), kOccupied);
    box(reg(along0, c1, along1, c1 + t_), kOccupied);
    for (auto [a0, a1] : cross) {
      box(reg(a0 - t_, across0, a0, across1), kOccupied);
      box(reg(a1, across0, a1 + t_, across1), kOccupied);
    }
    for (auto [a0, a1] : cross) box(reg(a0, across0, a1, across1), kFree);
    box(reg(along0, c0, along1, c1), kFree);
    // Blocks between cross corridors, on both sides of the main corridor.
    std::vector<std::pair<int, int>> spans;
    int a = along0;
    for (auto [a0, a1] : cross) {
      spans.push_back({a, a0 - t_});
      a = a1 + t_;
    }
    spans.push_back({a, along1});
    std::vector<Region> leaves;
    for (auto [s0, s1] : spans) {
      if (s1 - s0 < min_room_) continue;
      for (Region block : {reg(s0, across0, s1, c0 - t_), reg(s0, c1 + t_, s1, across1)}) {
        if (block.width() < min_room_ / 2 || block.height() < min_room_ / 2) continue;
        const std::size_t first = leaves.size();
        split(block, 1, &leaves);
        bool connected = false;
        for (std::size_t i = first; i < leaves.size(); ++i)
          if (chance(0.75) || (!connected && i + 1 == leaves.size()))
            connected = corridorDoor(leaves[i]) || connected;
        for (std::size_t i = first; !connected && i < leaves.size(); ++i)
          connected = corridorDoor(leaves[i]);
      }
    }
  }

  // A door from room r through one of its walls into a corridor, if one lies behind a wall.
  bool corridorDoor(const Region& r) {
    struct Side {
      Region wall;
      int px, py;  // a probe cell beyond the wall, at the middle of the side
    };
    const int mx = (r.x0 + r.x1) / 2, my = (r.y0 + r.y1) / 2;
    const Side sides[] = {{{r.x0, r.y1, r.x1, r.y1 + t_}, mx, r.y1 + t_},
                          {{r.x0, r.y0 - t_, r.x1, r.y0}, mx, r.y0 - t_ - 1},
                          {{r.x1, r.y0, r.x1 + t_, r.y1}, r.x1 + t_, my},
                          {{r.x0 - t_, r.y0, r.x0, r.y1}, r.x0 - t_ - 1, my}};
    const int first = uniformInt(0, 3);
    for (int k = 0; k < 4; ++k) {
      const Side& s = sides[(first + k) % 4];
      if (!inside(s.px, s.py) || !corridor_[index(s.px, s.py)]) continue;
      if (door(s.wall)) return true;
    }
    return false;
  }

  // A maze by randomised depth-first search; a few extra openings make loops, some openings
  // are narrow.
  void maze(const Region& in) {
    const int p = std::max(cells(o_.maze_cell_m), t_ + cells(o_.door_min_m) + 1);
    const int nx = (in.width() - t_) / p, ny = (in.height() - t_) / p;
    box(in, kOccupied);
    if (nx < 1 || ny < 1) return;
    auto cell = [&](int i, int j) {
      return Region{in.x0 + t_ + i * p, in.y0 + t_ + j * p, in.x0 + (i + 1) * p,
                    in.y0 + (j + 1) * p};
    };
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) box(cell(i, j), kFree);
    auto open = [&](int i, int j, bool di, bool /*dj*/) {
      const Region a = cell(i, j);
      Region wall = di ? Region{a.x1, a.y0, a.x1 + t_, a.y1} : Region{a.x0, a.y1, a.x1, a.y1 + t_};
      if (chance(o_.narrow_share)) {
        door(wall);
      } else {
        box(wall, kFree);
      }
    };
    std::vector<std::uint8_t> seen(std::size_t(nx) * std::size_t(ny), 0);
    std::vector<std::pair<int, int>> stack{{uniformInt(0, nx - 1), uniformInt(0, ny - 1)}};
    seen[std::size_t(stack.back().second * nx + stack.back().first)] = 1;
    while (!stack.empty()) {
      auto [i, j] = stack.back();
      std::vector<std::pair<int, int>> next;
      for (auto [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        const int a = i + di, b = j + dj;
        if (a >= 0 && b >= 0 && a < nx && b < ny && !seen[std::size_t(b * nx + a)])
          next.push_back({a, b});
      }
      if (next.empty()) {
        stack.pop_back();
        continue;
      }
      auto [a, b] = next[std::size_t(uniformInt(0, int(next.size()) - 1))];
      open(std::min(i, a), std::min(j, b), a != i, b != j);
      seen[std::size_t(b * nx + a)] = 1;
      stack.push_back({a, b});
    }
    const int loops = int(o_.extra_door_share * 0.15 * nx * ny);
    for (int k = 0; k < loops; ++k) {
      const bool horiz = chance(0.5);
      if ((horiz && nx < 2) || (!horiz && ny < 2)) continue;
      const int i = uniformInt(0, nx - 1 - (horiz ? 1 : 0)),
                j = uniformInt(0, ny - 1 - (horiz ? 0 : 1));
      open(i, j, horiz, !horiz);
    }
  }

  // An open hall with pillars on a grid and a few free-standing wall pieces.
  void hall(const Region& in) {
    const int pitch = cells(uniform(3.0, 6.0)), size = std::max(1, cells(uniform(0.3, 0.6)));
    for (int y = in.y0 + pitch; y + size < in.y1 - pitch / 2; y += pitch)
      for (int x = in.x0 + pitch; x + size < in.x1 - pitch / 2; x += pitch)
        box({x, y, x + size, y + size}, kOccupied);
    const double area_m2 = in.width() * in.height() * o_.resolution_m * o_.resolution_m;
    const int pieces = int(area_m2 / 150.0);
    for (int k = 0; k < pieces; ++k) {
      const int len = cells(uniform(2.0, 6.0));
      const bool vertical = chance(0.5);
      const int x = uniformInt(in.x0 + 1, std::max(in.x0 + 1, in.x1 - 1 - (vertical ? t_ : len)));
      const int y = uniformInt(in.y0 + 1, std::max(in.y0 + 1, in.y1 - 1 - (vertical ? len : t_)));
      box(vertical ? Region{x, y, x + t_, y + len} : Region{x, y, x + len, y + t_}, kOccupied);
    }
  }

  void clutter(const Region& in, double scale) {
    const double area_m2 = in.width() * in.height() * o_.resolution_m * o_.resolution_m;
    const int n = int(std::lround(o_.clutter_per_100m2 * scale * area_m2 / 100.0));
    for (int k = 0; k < n; ++k) {
      const int bw = std::max(1, cells(uniform(0.2, 0.8))),
                bh = std::max(1, cells(uniform(0.2, 0.8)));
      if (in.width() <= bw + 2 || in.height() <= bh + 2) return;
      const int x = uniformInt(in.x0, in.x1 - bw), y = uniformInt(in.y0, in.y1 - bh);
      const Region b{x, y, x + bw, y + bh};
      if (touches(zone_, b)) continue;
      box(b, kOccupied);
      ++clutter_;
    }
  }

  Pose2 chooseStart() {
    const World world(grid_);
    const float need = float(0.45 / o_.resolution_m);
    std::vector<Cell> candidates;
    for (int y = 0; y < h_; ++y)
      for (int x = 0; x < w_; ++x)
        if (!world.blocked({x, y}) && world.clearanceCells({x, y}) >= need)
          candidates.push_back({x, y});
    if (candidates.empty()) {
      const Pose2 p = largestClearancePose(grid_);
      return {p.x, p.y, uniform(-std::numbers::pi, std::numbers::pi)};
    }
    const Cell c = candidates[std::size_t(uniformInt(0, int(candidates.size()) - 1))];
    const Point2 p = grid_.geometry().centerOf(c);
    return {p.x, p.y, uniform(-std::numbers::pi, std::numbers::pi)};
  }

  FloorPlanOptions o_;
  std::mt19937_64 rng_;
  int w_, h_, t_ = 1, min_room_ = 30;
  OccupancyGrid grid_;
  std::vector<std::uint8_t> zone_;      // keep-out around doors: no wall or clutter
  std::vector<std::uint8_t> corridor_;  // corridor cells (office)
  int doors_ = 0, narrow_doors_ = 0, clutter_ = 0;
};

}  // namespace

FloorPlan generateFloorPlan(const FloorPlanOptions& o, std::uint64_t seed) {
  if (!(o.resolution_m >= 0.01 && o.resolution_m <= 1.0))
    throw InputError("floor plan resolution must be in [0.01, 1] m");
  if (!(o.width_m >= 4.0 && o.height_m >= 4.0 && o.width_m <= 1000.0 && o.height_m <= 1000.0))
    throw InputError("floor plan sides must be in [4, 1000] m");
  if (!(o.door_min_m > 0 && o.door_min_m <= o.door_max_m && o.narrow_min_m > 0 &&
        o.narrow_min_m <= o.narrow_max_m && o.wall_m > 0 && o.min_room_m > 0))
    throw InputError("floor plan door, wall and room sizes must be positive and ordered");
  return Builder(o, seed).build();
}

FloorPlanOptions randomFloorPlanOptions(std::mt19937_64& rng, double min_side_m,
                                        double max_side_m) {
  auto uniform = [&](double a, double b) {
    return std::uniform_real_distribution<double>(a, b)(rng);
  };
  FloorPlanOptions o;
  const double pick = uniform(0.0, 1.0);
  o.style = pick < 0.35  ? FloorPlanStyle::kRooms
            : pick < 0.6 ? FloorPlanStyle::kOffice
            : pick < 0.8 ? FloorPlanStyle::kMaze
                         : FloorPlanStyle::kHall;
  // Mazes are slow to explore at full size: at most 30 m a side.
  const double hi = o.style == FloorPlanStyle::kMaze ? std::min(max_side_m, 30.0) : max_side_m;
  const double lo = std::min(min_side_m, hi);
  const double area = std::exp(uniform(std::log(lo * lo), std::log(hi * hi)));
  const double aspect = uniform(1.0, 2.0);
  double a = std::sqrt(area * aspect), b = std::sqrt(area / aspect);
  a = std::clamp(a, lo, hi);
  b = std::clamp(b, lo, hi);
  if (uniform(0.0, 1.0) < 0.5) std::swap(a, b);
  o.width_m = std::round(a * 10.0) / 10.0;
  o.height_m = std::round(b * 10.0) / 10.0;
  o.wall_m = uniform(0.0, 1.0) < 0.5 ? 0.1 : 0.2;
  o.min_room_m = uniform(2.5, 5.0);
  o.narrow_share = uniform(0.0, 0.3);
  o.extra_door_share = uniform(0.0, 0.6);
  o.clutter_per_100m2 = uniform(0.0, 6.0);
  o.corridor_m = uniform(1.4, 3.0);
  o.maze_cell_m = uniform(1.2, 2.0);
  return o;
}

FloorPlanOptions hospitalFloorPlanOptions(double width_m, double height_m) {
  FloorPlanOptions o;
  o.style = FloorPlanStyle::kOffice;
  o.width_m = width_m;
  o.height_m = height_m;
  o.wall_m = 0.2;
  o.min_room_m = 4.0;
  o.narrow_share = 0.05;
  o.extra_door_share = 0.2;
  o.clutter_per_100m2 = 2.0;
  o.corridor_m = 2.4;
  return o;
}

}  // namespace gvdx
