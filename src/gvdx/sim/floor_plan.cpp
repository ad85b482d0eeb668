#include "gvdx/sim/floor_plan.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "gvdx/common/error.h"
#include "gvdx/grid/cell_loops.h"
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
    case FloorPlanStyle::kCave:
      return "cave";
    case FloorPlanStyle::kLab:
      return "lab";
    case FloorPlanStyle::kGrid:
      return "grid";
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
      case FloorPlanStyle::kCave:
        cave(interior);
        break;
      case FloorPlanStyle::kLab:
        lab(interior);
        break;
      case FloorPlanStyle::kGrid:
        grid(interior);
        break;
    }
    clutter(interior, clutterScale());
    // The older styles keep their plans byte for byte; the newer ones promise one free region
    // and a start disc of 0.45 m clear of every blocked cell's square (the older rule's 0.45 m
    // to cell centres can leave a cell's corner inside that disc).
    const bool newer = o_.style == FloorPlanStyle::kCave || o_.style == FloorPlanStyle::kLab ||
                       o_.style == FloorPlanStyle::kGrid;
    if (newer) keepLargestFreeRegion();
    FloorPlan plan;
    plan.start = chooseStart(newer ? float(std::sqrt(0.5)) : 0.0f);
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

  // Clutter per style: mazes have little room for it; caves and labs are crowded already; a
  // grid's corridors keep some of theirs clear.
  double clutterScale() const {
    switch (o_.style) {
      case FloorPlanStyle::kMaze:
        return 0.2;
      case FloorPlanStyle::kCave:
      case FloorPlanStyle::kLab:
        return 0.3;
      case FloorPlanStyle::kGrid:
        return 0.5;
      default:
        return 1.0;
    }
  }

  // 4-connected free regions of the grid: a label per cell (-1 for occupied) and each region's
  // size, labelled in row order from the bottom.
  std::vector<std::size_t> labelFree(std::vector<int>& label) const {
    label.assign(std::size_t(w_) * std::size_t(h_), -1);
    std::vector<std::size_t> sizes;
    std::vector<Cell> stack;
    for (int y = 0; y < h_; ++y)
      for (int x = 0; x < w_; ++x) {
        if (grid_.at({x, y}) != kFree || label[index(x, y)] >= 0) continue;
        const int id = int(sizes.size());
        sizes.push_back(0);
        label[index(x, y)] = id;
        stack.push_back({x, y});
        while (!stack.empty()) {
          const Cell c = stack.back();
          stack.pop_back();
          ++sizes.back();
          for (Cell d : {Cell{1, 0}, Cell{-1, 0}, Cell{0, 1}, Cell{0, -1}}) {
            const Cell n = c + d;
            if (!inside(n.x, n.y) || grid_.at(n) != kFree || label[index(n.x, n.y)] >= 0) continue;
            label[index(n.x, n.y)] = id;
            stack.push_back(n);
          }
        }
      }
    return sizes;
  }

  // Free cells outside the largest region (the first of equals) become occupied.
  void keepLargestFreeRegion() {
    std::vector<int> label;
    const std::vector<std::size_t> sizes = labelFree(label);
    if (sizes.empty()) return;
    const int keep = int(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
    for (int y = 0; y < h_; ++y)
      for (int x = 0; x < w_; ++x)
        if (label[index(x, y)] >= 0 && label[index(x, y)] != keep) grid_.at({x, y}) = kOccupied;
  }

  // A cave: seeded rock noise on a coarse grid, smoothed by a cellular automaton into chambers,
  // drawn at full resolution with rough walls, then the chambers joined by winding passages.
  void cave(const Region& in) {
    const int k = std::max(1, cells(o_.cave_cell_m));
    const int cw = std::max(1, in.width() / k), ch = std::max(1, in.height() / k);
    drawCave(in, caveChambers(cw, ch), cw, ch, k);
    smoothCaveWalls(in);
    joinChambers(in);
  }

  // Rock (1) or open (0) per coarse cell: noise, then five rounds of the usual cave rule (rock
  // where more than 4 of the 8 neighbours are rock, open where fewer than 4; outside is rock).
  std::vector<std::uint8_t> caveChambers(int cw, int ch) {
    std::vector<std::uint8_t> rock(std::size_t(cw) * std::size_t(ch));
    for (auto& r : rock) r = chance(o_.cave_rock_share) ? 1 : 0;
    auto at = [&](int i, int j) {
      return i < 0 || j < 0 || i >= cw || j >= ch ? 1 : int(rock[std::size_t(j * cw + i)]);
    };
    for (int round = 0; round < 5; ++round) {
      std::vector<std::uint8_t> next(rock.size());
      for (int j = 0; j < ch; ++j)
        for (int i = 0; i < cw; ++i) {
          int n = -at(i, j);
          for (int dj = -1; dj <= 1; ++dj)
            for (int di = -1; di <= 1; ++di) n += at(i + di, j + dj);
          next[std::size_t(j * cw + i)] = std::uint8_t(n > 4 ? 1 : n < 4 ? 0 : at(i, j));
        }
      rock.swap(next);
    }
    return rock;
  }

  // The coarse chambers at full resolution: rock where the bilinear blend of the coarse cells,
  // plus a finer random field for rough walls, exceeds one half.
  void drawCave(const Region& in, const std::vector<std::uint8_t>& rock, int cw, int ch, int k) {
    const int fk = std::max(1, k / 2), fw = in.width() / fk + 2, fh = in.height() / fk + 2;
    std::vector<double> rough(std::size_t(fw) * std::size_t(fh));
    for (double& r : rough) r = uniform(-0.45, 0.45);
    auto coarse = [&](int i, int j) {
      return i < 0 || j < 0 || i >= cw || j >= ch ? 1.0 : double(rock[std::size_t(j * cw + i)]);
    };
    auto fine = [&](int i, int j) {
      return rough[std::size_t(std::clamp(j, 0, fh - 1) * fw + std::clamp(i, 0, fw - 1))];
    };
    for (int y = in.y0; y < in.y1; ++y)
      for (int x = in.x0; x < in.x1; ++x) {
        const double v =
            bilinear(coarse, (x - in.x0 + 0.5) / k - 0.5, (y - in.y0 + 0.5) / k - 0.5) +
            bilinear(fine, (x - in.x0 + 0.5) / fk, (y - in.y0 + 0.5) / fk);
        grid_.at({x, y}) = v > 0.5 ? kOccupied : kFree;
      }
  }

  template <class At>
  static double bilinear(At&& at, double u, double v) {
    const int i = int(std::floor(u)), j = int(std::floor(v));
    const double fu = u - i, fv = v - j;
    return (1 - fv) * ((1 - fu) * at(i, j) + fu * at(i + 1, j)) +
           fv * ((1 - fu) * at(i, j + 1) + fu * at(i + 1, j + 1));
  }

  // One 3 x 3 majority round: the finer field's single-cell specks go, its bumps stay.
  void smoothCaveWalls(const Region& in) {
    OccupancyGrid next = grid_;
    for (int y = in.y0; y < in.y1; ++y)
      for (int x = in.x0; x < in.x1; ++x) {
        int rock = 0;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) rock += grid_.at({x + dx, y + dy}) == kOccupied;
        if (rock >= 5) next.at({x, y}) = kOccupied;
        if (rock <= 3) next.at({x, y}) = kFree;
      }
    grid_ = std::move(next);
  }

  // Chambers under 1.5 m2 are filled; the others are joined along a minimum spanning tree of
  // their centres by winding passages, plus a few more passages that make loops.
  void joinChambers(const Region& in) {
    std::vector<int> label;
    const std::vector<std::size_t> sizes = labelFree(label);
    std::vector<std::uint8_t> kept(sizes.size());
    for (std::size_t id = 0; id < sizes.size(); ++id)
      kept[id] = double(sizes[id]) * o_.resolution_m * o_.resolution_m >= 1.5;
    for (int y = 0; y < h_; ++y)
      for (int x = 0; x < w_; ++x)
        if (const int id = label[index(x, y)]; id >= 0 && !kept[std::size_t(id)])
          grid_.at({x, y}) = kOccupied;
    const std::vector<Cell> centres = chamberCentres(label, sizes, kept);
    if (centres.empty()) {  // all rock: one chamber in the middle
      const Point2 c = grid_.geometry().centerOf({(in.x0 + in.x1) / 2, (in.y0 + in.y1) / 2});
      carve(c, 0.4 * std::min(in.width(), in.height()) * o_.resolution_m, in);
      return;
    }
    const std::vector<int> parent = spanningTree(centres);
    for (std::size_t i = 1; i < centres.size(); ++i)
      passage(centres[i], centres[std::size_t(parent[i])], in);
    const int loops = int(o_.extra_door_share * 0.3 * double(centres.size()));
    for (int k = 0; k < loops; ++k) {
      const int a = uniformInt(0, int(centres.size()) - 1),
                b = uniformInt(0, int(centres.size()) - 1);
      if (a != b) passage(centres[std::size_t(a)], centres[std::size_t(b)], in);
    }
  }

  // Per kept chamber, in label order: its cell nearest its centroid (a concave chamber's
  // centroid may lie in rock). Two passes over the grid, whatever the number of chambers.
  std::vector<Cell> chamberCentres(const std::vector<int>& label,
                                   const std::vector<std::size_t>& sizes,
                                   const std::vector<std::uint8_t>& kept) const {
    std::vector<Point2> mean(sizes.size(), Point2{0.0, 0.0});
    for (int y = 0; y < h_; ++y)
      for (int x = 0; x < w_; ++x)
        if (const int id = label[index(x, y)]; id >= 0) {
          mean[std::size_t(id)].x += double(x) / double(sizes[std::size_t(id)]);
          mean[std::size_t(id)].y += double(y) / double(sizes[std::size_t(id)]);
        }
    std::vector<Cell> best(sizes.size(), Cell{0, 0});
    std::vector<double> best_d2(sizes.size(), std::numeric_limits<double>::infinity());
    for (int y = 0; y < h_; ++y)
      for (int x = 0; x < w_; ++x)
        if (const int id = label[index(x, y)]; id >= 0) {
          const Point2 m = mean[std::size_t(id)];
          const double d2 = (x - m.x) * (x - m.x) + (y - m.y) * (y - m.y);
          if (d2 < best_d2[std::size_t(id)])
            best_d2[std::size_t(id)] = d2, best[std::size_t(id)] = {x, y};
        }
    std::vector<Cell> centres;
    for (std::size_t id = 0; id < sizes.size(); ++id)
      if (kept[id]) centres.push_back(best[id]);
    return centres;
  }

  // Prim's tree over the points (straight-line lengths): parent[i] for i > 0, grown from point 0.
  static std::vector<int> spanningTree(const std::vector<Cell>& p) {
    const std::size_t n = p.size();
    std::vector<int> parent(n, 0);
    std::vector<double> d2(n, std::numeric_limits<double>::infinity());
    std::vector<std::uint8_t> in_tree(n, 0);
    std::size_t last = 0;
    in_tree[0] = 1;
    for (std::size_t added = 1; added < n; ++added) {
      std::size_t next = 0;
      double next_d2 = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < n; ++i) {
        if (in_tree[i]) continue;
        const double dx = p[i].x - p[last].x, dy = p[i].y - p[last].y;
        if (dx * dx + dy * dy < d2[i]) d2[i] = dx * dx + dy * dy, parent[i] = int(last);
        if (d2[i] < next_d2) next_d2 = d2[i], next = i;
      }
      in_tree[next] = 1;
      last = next;
    }
    return parent;
  }

  // A winding passage from a to b: a heading that wanders and is steered back towards b, a
  // disc carved at every step. A share narrow_share are narrow (narrow_min_m to narrow_max_m,
  // held), the others 0.9 to 2 m wide, their width wandering between 0.8 and 2.4 m.
  void passage(Cell a, Cell b, const Region& in) {
    const bool narrow = chance(o_.narrow_share);
    double width_m = narrow ? uniform(o_.narrow_min_m, o_.narrow_max_m) : uniform(0.9, 2.0);
    ++doors_;
    if (narrow) ++narrow_doors_;
    const GridGeometry& g = grid_.geometry();
    const Point2 to = g.centerOf(b);
    Point2 at = g.centerOf(a);
    double heading = std::atan2(to.y - at.y, to.x - at.x) + uniform(-1.0, 1.0);
    const double step_m = o_.resolution_m;
    const int wander_steps = int(3.0 * distance(at, to) / step_m) + 10;
    const Point2 lo = g.centerOf({in.x0, in.y0}), hi = g.centerOf({in.x1 - 1, in.y1 - 1});
    for (int step = 0;; ++step) {
      const double left_m = distance(at, to);
      if (left_m <= step_m) break;
      carve(at, width_m / 2.0, in);
      // Past wander_steps the passage heads straight for b, so that it always arrives.
      // Steered harder near b, so that it does not circle it.
      const double turn =
          std::remainder(std::atan2(to.y - at.y, to.x - at.x) - heading, 2.0 * std::numbers::pi);
      if (step < wander_steps)
        heading += std::min(1.0, 0.03 + 0.5 * step_m / left_m) * turn + uniform(-0.25, 0.25);
      else
        heading += turn;
      at.x = std::clamp(at.x + step_m * std::cos(heading), lo.x, hi.x);
      at.y = std::clamp(at.y + step_m * std::sin(heading), lo.y, hi.y);
      if (!narrow) width_m = std::clamp(width_m + uniform(-0.05, 0.05), 0.8, 2.4);
    }
    carve(to, width_m / 2.0, in);
  }

  void carve(Point2 centre_m, double radius_m, const Region& in) {
    forEachCellInDiscAround(grid_.geometry(), centre_m, radius_m, [&](Cell c) {
      if (c.x >= in.x0 && c.y >= in.y0 && c.x < in.x1 && c.y < in.y1) grid_.at(c) = kFree;
    });
  }

  // A lab room off the corridor, in its own frame: u across its width [u0, u1), t its depth from
  // the corridor wall (t = 0, the row beside it) to the far wall (t = depth); rows run v0 + sign t.
  struct LabRoom {
    bool horizontal;  // the corridor runs along x
    int u0, u1, v0, sign, depth;
  };
  Region labBox(const LabRoom& r, int u0, int u1, int t0, int t1) const {
    const int v0 = r.sign > 0 ? r.v0 + t0 : r.v0 - t1 + 1,
              v1 = r.sign > 0 ? r.v0 + t1 : r.v0 - t0 + 1;
    return r.horizontal ? Region{u0, v0, u1, v1} : Region{v0, u0, v1, u1};
  }

  // A laboratory wing: a corridor along the long side (in the middle when rooms at least 10 m
  // deep fit on both sides, else along one outer wall), and long narrow rooms off it.
  void lab(const Region& in) {
    const bool horizontal = in.width() >= in.height();
    const int cw = std::max(cells(1.2), cells(o_.corridor_m));
    const int along0 = horizontal ? in.x0 : in.y0, along1 = horizontal ? in.x1 : in.y1;
    const int across0 = horizontal ? in.y0 : in.x0, across1 = horizontal ? in.y1 : in.x1;
    const bool both = across1 - across0 >= 2 * (cells(10.0) + t_) + cw;
    const int c0 = both ? (across0 + across1 - cw) / 2 : chance(0.5) ? across0 : across1 - cw;
    const int c1 = c0 + cw;
    // Rooms below the corridor (t grows downwards from c0 - t_ - 1) and above it.
    const LabRoom sides[] = {{horizontal, 0, 0, c0 - t_ - 1, -1, c0 - t_ - across0},
                             {horizontal, 0, 0, c1 + t_, 1, across1 - c1 - t_}};
    for (LabRoom side : sides) {
      if (side.depth < cells(3.0)) continue;
      for (int a = along0; a < along1;) {
        int width = cells(uniform(o_.lab_room_min_m, o_.lab_room_max_m));
        if (along1 - a - width - t_ < cells(o_.lab_room_min_m)) width = along1 - a;
        LabRoom room = side;
        room.u0 = a;
        room.u1 = a + width;
        const Region wall = labBox(room, a, a + width, -t_, 0);  // onto the corridor
        box(wall, kOccupied);
        box(labBox(room, a + width, a + width + t_, -t_, room.depth), kOccupied);
        door(wall);
        if (chance(o_.extra_door_share)) door(wall);
        labBenches(room);
        a += width + t_;
      }
    }
  }

  // Bench rows along the room's depth, aisle_min_m to aisle_max_m apart, some against the side
  // walls; clear of the door end; cabinets with nooks between them at the far wall.
  void labBenches(const LabRoom& r) {
    const int entry = cells(1.4), cabinet = cells(0.6);
    const bool cabinets = chance(0.6);
    const int end =
        r.depth - cells(uniform(o_.aisle_min_m, o_.aisle_max_m)) - (cabinets ? cabinet : 0);
    const int aisle_min = std::max(1, cells(o_.aisle_min_m));
    int u = r.u0;
    if (chance(0.6)) {
      labRow(r, u, u + cells(0.6), entry, end);  // against the side wall
      u += cells(0.6);
    }
    for (;;) {
      const int aisle = std::max(aisle_min, cells(uniform(o_.aisle_min_m, o_.aisle_max_m)));
      const int bench = cells(uniform(0.6, 1.2));
      if (u + aisle + bench + aisle_min > r.u1) break;
      labRow(r, u + aisle, u + aisle + bench, entry, end);
      u += aisle + bench;
    }
    if (r.u1 - u - cells(0.6) >= aisle_min && chance(0.6))
      labRow(r, r.u1 - cells(0.6), r.u1, entry, end);  // against the other side wall
    for (int c = r.u0 + cells(uniform(0.0, 0.8)); cabinets;) {
      const int wide = cells(uniform(0.5, 1.0));
      if (c + wide > r.u1) break;
      const Region b = labBox(r, c, c + wide, r.depth - cabinet, r.depth);
      if (!touches(zone_, b)) box(b, kOccupied);
      c += wide + cells(uniform(0.6, 1.0));
    }
  }

  // One bench row from depth t0 to t1, in pieces of 2 to 4 m, some with a cross aisle between.
  void labRow(const LabRoom& r, int u0, int u1, int t0, int t1) {
    for (int t = t0; t < t1;) {
      const int piece = std::min(t1, t + cells(uniform(2.0, 4.0)));
      const Region b = labBox(r, u0, u1, t, piece);
      if (!touches(zone_, b)) box(b, kOccupied);
      t = piece + (chance(0.5) ? cells(uniform(o_.aisle_min_m, o_.aisle_max_m)) : 0);
    }
  }

  // A symmetric grid: corridors grid_pitch_m apart both ways, centred so that the outer blocks
  // on opposite sides are alike; between them solid blocks or rooms with doors onto corridors.
  void grid(const Region& in) {
    const int cw = std::max(cells(1.2), cells(o_.corridor_m));
    const int pitch = std::max(cw + 2 * t_ + cells(1.0), cells(o_.grid_pitch_m));
    const std::vector<int> xs = gridLines(in.x0, in.x1, cw, pitch);
    const std::vector<int> ys = gridLines(in.y0, in.y1, cw, pitch);
    box(in, kOccupied);
    for (int x : xs) mark(corridor_, {x, in.y0, x + cw, in.y1});
    for (int y : ys) mark(corridor_, {in.x0, y, in.x1, y + cw});
    for (int x : xs) box({x, in.y0, x + cw, in.y1}, kFree);
    for (int y : ys) box({in.x0, y, in.x1, y + cw}, kFree);
    // Block spans: before the first line, between lines, after the last.
    auto spans = [&](const std::vector<int>& lines, int lo, int hi) {
      std::vector<std::pair<int, int>> out{{lo, lines.front()}};
      for (std::size_t i = 0; i + 1 < lines.size(); ++i)
        out.push_back({lines[i] + cw, lines[i + 1]});
      out.push_back({lines.back() + cw, hi});
      return out;
    };
    for (auto [y0, y1] : spans(ys, in.y0, in.y1))
      for (auto [x0, x1] : spans(xs, in.x0, in.x1)) {
        const Region room{x0 + t_, y0 + t_, x1 - t_, y1 - t_};
        if (room.width() < cells(1.5) || room.height() < cells(1.5) || !chance(o_.grid_room_share))
          continue;
        box(room, kFree);
        if (!corridorDoor(room)) {
          box(room, kOccupied);  // no corridor behind any wall: a solid block after all
          continue;
        }
        if (chance(o_.extra_door_share)) corridorDoor(room);
      }
  }

  // Corridor starts (lowest cell) pitch apart between lo and hi, as many as leave blocks of at
  // least 2 m at both ends, centred.
  std::vector<int> gridLines(int lo, int hi, int cw, int pitch) const {
    const int n = 1 + std::max(0, (hi - lo - cw - 2 * cells(2.0)) / pitch);
    const int first = lo + (hi - lo - (n - 1) * pitch - cw) / 2;
    std::vector<int> lines;
    for (int k = 0; k < n; ++k) lines.push_back(first + k * pitch);
    return lines;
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

  // A random cell with 0.45 m (plus margin_cells) from its centre to every blocked cell centre.
  Pose2 chooseStart(float margin_cells) {
    const World world(grid_);
    const float need = float(0.45 / o_.resolution_m) + margin_cells;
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
  if (!(o.cave_cell_m >= o.resolution_m && o.cave_cell_m <= 10.0 && o.cave_rock_share >= 0.0 &&
        o.cave_rock_share <= 1.0))
    throw InputError(
        "floor plan cave cell must be in [resolution, 10] m, its rock share in [0, 1]");
  if (!(o.lab_room_min_m > 0 && o.lab_room_min_m <= o.lab_room_max_m && o.aisle_min_m > 0 &&
        o.aisle_min_m <= o.aisle_max_m))
    throw InputError("floor plan lab room widths and aisles must be positive and ordered");
  if (!(o.grid_pitch_m > 0 && o.grid_pitch_m <= 1000.0 && o.grid_room_share >= 0.0 &&
        o.grid_room_share <= 1.0))
    throw InputError("floor plan grid pitch must be in (0, 1000] m, its room share in [0, 1]");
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
