#include "gvdx/sim/mapper.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "gvdx/grid/ray.h"
#include "gvdx/sim/localization.h"

namespace gvdx {
namespace {

int toUnits(double logodds) {
  return int(std::lround(logodds * 100.0));
}
double logit(double p) {
  return std::log(p / (1.0 - p));
}

// How many leading steps two recorded walks (RayWalk::advance's along_x, one byte a step) have in
// common, at most limit; along_x receives how many of those went along x. Eight steps at a time.
std::size_t sharedSteps(const std::uint8_t* a, const std::uint8_t* b, std::size_t limit,
                        std::size_t& along_x) {
  std::size_t n = 0;
  along_x = 0;
  for (; n + 8 <= limit; n += 8) {
    std::uint64_t wa, wb;
    std::memcpy(&wa, a + n, 8);
    std::memcpy(&wb, b + n, 8);
    if (wa != wb) break;
    along_x += std::size_t((wa * 0x0101010101010101ull) >> 56);  // sum of the 0/1 bytes
  }
  for (; n < limit && a[n] == b[n]; ++n) along_x += a[n];
  return n;
}

}  // namespace

LogOddsMapper::LogOddsMapper(const GridGeometry& geometry, MapperOptions options)
    : options_(options),
      map_(geometry, kUnknown),
      cells_(geometry.cellCount()),
      hit_(toUnits(options.hit_logodds)),
      miss_(toUnits(options.miss_logodds)),
      lo_(toUnits(options.min_logodds)),
      hi_(toUnits(options.max_logodds)),
      occ_thresh_(int(std::ceil(logit(options.occupied_prob) * 100.0 - 1e-9))),
      free_thresh_(int(std::floor(logit(options.free_prob) * 100.0 + 1e-9))) {
  if (lo_ >= free_thresh_ || hi_ < occ_thresh_)
    throw std::invalid_argument("mapper clamps must lie beyond the publishing thresholds");
  entropy_table_.resize(std::size_t(hi_ - lo_ + 1));
  for (int l = lo_; l <= hi_; ++l) {
    const double p = 1.0 / (1.0 + std::exp(-l / 100.0));
    const double h =
        (p <= 0.0 || p >= 1.0) ? 0.0 : -(p * std::log2(p) + (1 - p) * std::log2(1 - p));
    entropy_table_[std::size_t(l - lo_)] = std::llround(h * 1000.0);
  }
  entropy_millibits_ = std::int64_t(geometry.cellCount()) * entropy_table_[std::size_t(-lo_)];
}

double LogOddsMapper::probability(Cell c) const {
  return 1.0 / (1.0 + std::exp(-cells_[map_.geometry().index(c)].logodds / 100.0));
}

void LogOddsMapper::update(std::size_t i, int delta) {
  const int old_l = cells_[i].logodds;
  const int l = std::clamp(old_l + delta, lo_, hi_);
  if (l == old_l) return;
  cells_[i].logodds = std::int16_t(l);
  entropy_millibits_ +=
      entropy_table_[std::size_t(l - lo_)] - entropy_table_[std::size_t(old_l - lo_)];
  const std::int8_t in_band = options_.hysteresis ? map_[i] : kUnknown;
  const std::int8_t v = l >= occ_thresh_ ? kOccupied : (l <= free_thresh_ ? kFree : in_band);
  if (v == map_[i]) return;
  update_.previous.push_back(map_[i]);
  map_[i] = v;
  update_.changed.push_back(i);
  update_.box.extend(map_.geometry().cellAt(i));
  if (v == kOccupied) update_.newly_occupied.push_back(i);
}

void LogOddsMapper::touch(std::size_t i) {
  cells_[i].stamp = scan_id_;
  cells_[i].hits = cells_[i].misses = 0;
  touched_[touched_count_++] = i;
}

namespace {

// [0, length) clipped to the map rectangle (slab method); origin lies inside the map.
double clippedToMap(const GridGeometry& g, Point2 origin, Point2 dir, double length) {
  double t = length;
  if (dir.x > 0) t = std::min(t, (g.width() - 1e-9 - origin.x) / dir.x);
  if (dir.x < 0) t = std::min(t, -origin.x / dir.x);
  if (dir.y > 0) t = std::min(t, (g.height() - 1e-9 - origin.y) / dir.y);
  if (dir.y < 0) t = std::min(t, -origin.y / dir.y);
  return t;
}

}  // namespace

// The hit cells the previous beam passed in the steps this one shares with it (and skips): this
// beam passed them too, so their votes count its miss again.
void LogOddsMapper::recountSharedCrossings(std::size_t shared_steps, long own_hit) {
  for (const CrossedHit& c : crossed_previous_) {
    if (c.step >= shared_steps) break;
    if (long(c.index) == own_hit) continue;
    std::uint16_t& misses = cells_[c.index].misses;
    misses += misses != kMaxCount;
    crossed_.push_back(c);
  }
}

// Counts a miss in every cell the ray pierces before `length` (cells). The walk is clipped to the
// map first, so it needs no bounds checks. If the laser's walk of this beam (traced) covers the
// cells, they are replayed from it, else walked.
LogOddsMapper::TracedWalk LogOddsMapper::integrateMisses(Point2 origin, Point2 dir, double length,
                                                         long own_hit, bool lost_return,
                                                         TracedWalk traced,
                                                         const TracedWalk& previous) {
  traced.visited = 0;
  crossed_previous_.swap(crossed_);
  crossed_.clear();
  const GridGeometry& g = map_.geometry();
  const double t_exit = clippedToMap(g, origin, dir, length - 1e-3);  // short of the hit cell
  const int cx = int(std::floor(origin.x)), cy = int(std::floor(origin.y));
  if (cx < 0 || cy < 0 || cx >= g.width() || cy >= g.height() || !(t_exit > 0.0)) return traced;
  long index = long(cy) * g.width() + cx;
  const auto steps = std::size_t(cellsCrossed(origin, origin + t_exit * dir));
  // The walk takes exactly the steps between the start and end cells, which both lie in the map;
  // the index test keeps memory safe even if rounding ever disagreed with that count.
  // Members copied into locals: the cell writes (16-bit) could alias them, which made the
  // compiler reload them every cell.
  const auto cell_count = std::size_t(g.cellCount());
  const std::uint16_t id = scan_id_;
  const int lo = lo_;
  std::size_t* touched = touched_.data();
  std::size_t count = touched_count_;
  // Visits the cells from the one of step `first` (where index is) on; next(k, index) moves index
  // into the cell of step k. kStopAtWalls: a lost return's walk, which ends at the first cell the
  // map holds occupied (a template argument: the other walks do not test it every cell).
  auto walk_cells = [&]<bool kStopAtWalls>(std::size_t first, auto&& next) {
    for (std::size_t k = first;; ++k) {
      const auto i = std::size_t(index);
      if (i >= cell_count || (kStopAtWalls && map_[i] == kOccupied)) break;
      // A cell not yet touched by this scan is touched (as touch()) unless it is saturated free,
      // where a miss changes nothing. (A branch-free form, stamping every cell walked, was
      // slower in whole runs: most cells walked are already stamped or saturated.)
      CellState& cell = cells_[i];
      if (cell.stamp != id) {
        if (cell.logodds != lo) {
          cell.hits = cell.misses = 0;
          cell.stamp = id;
          touched[count++] = i;
        }
      } else if (cell.hits != 0 && long(i) != own_hit) {  // another beam ended here
        cell.misses += cell.misses != kMaxCount;
        crossed_.push_back({k, i});
      }
      traced.visited = k + 1;
      if (k == steps) break;
      next(k, index);
    }
  };
  auto walk = [&](std::size_t first, auto&& next) {
    if (lost_return)
      walk_cells.template operator()<true>(first, next);
    else
      walk_cells.template operator()<false>(first, next);
  };
  const long step_x = dir.x > 0 ? 1 : -1, step_y = dir.y > 0 ? g.width() : -g.width();
  traced.step_x = step_x;
  traced.step_y = step_y;
  if (traced.along_x && steps <= traced.steps) {
    // Neighbouring beams share their first cells (with the default 811 beams over 270 degrees
    // and 0.1 m cells the beams are denser than the cells out to 17 m): the cells of the steps
    // both walks begin with, the same axes in the same directions, were visited by the previous
    // beam, so are touched or saturated free, and visiting them again would change nothing.
    // Start after them. (Beams either side of an axis step the other way along it: those share
    // nothing here.)
    std::size_t first = 0, first_along_x = 0;
    if (!lost_return && previous.along_x && previous.visited > 0 && previous.step_x == step_x &&
        previous.step_y == step_y)
      first = sharedSteps(traced.along_x, previous.along_x,
                          std::min({steps, previous.steps, previous.visited - 1}), first_along_x);
    index += long(first_along_x) * step_x + long(first - first_along_x) * step_y;
    recountSharedCrossings(first, own_hit);
    walk(first,
         [&](std::size_t k, long& i) { i = replayStep(i, traced.along_x[k], step_x, step_y); });
  } else {
    RayWalk ray(origin, dir, g.width());
    walk(0, [&](std::size_t, long& i) { ray.advance(i); });
  }
  touched_count_ = count;
  return traced;
}

namespace {

bool validReading(const LaserScan& scan, double r) {
  return r >= scan.range_min && r > 0.0;
}
bool returned(const LaserScan& scan, double r) {
  return validReading(scan, r) && r < scan.range_max;
}

}  // namespace

double LogOddsMapper::clearedRange_m(const LaserScan& scan, std::size_t b) const {
  const double r = scan.ranges[b];
  if (!validReading(scan, r)) return 0.0;
  const int k = options_.no_return_neighbours;
  if (r < scan.range_max || k == 0) return r;
  // The nearest return within k beams on each side; a full circle wraps round, and at the edge
  // of a partial one the side that has beams decides alone.
  const long n = long(scan.ranges.size());
  const bool circle = std::abs(double(n) * scan.angle_increment - 2.0 * std::numbers::pi) < 1e-6;
  auto nearest_return = [&](long step) {
    for (long d = 1; d <= k; ++d) {
      long j = long(b) + step * d;
      if (circle) j = (j + n) % n;
      if (j < 0 || j >= n) return d == 1 ? -1.0 : 0.0;  // -1: no beams on this side
      if (returned(scan, scan.ranges[std::size_t(j)])) return double(scan.ranges[std::size_t(j)]);
    }
    return 0.0;
  };
  const double left = nearest_return(-1), right = nearest_return(1);
  if (left == 0.0 || right == 0.0) return r;  // open space on a side
  if (left < 0.0 && right < 0.0) return r;
  return left < 0.0 ? right : (right < 0.0 ? left : std::min(left, right));
}

void LogOddsMapper::integrateHits(Point2 origin, const LaserScan& scan,
                                  const std::vector<Point2>& dirs) {
  const GridGeometry& g = map_.geometry();
  const double range_max = scan.range_max / g.resolution();
  hit_cell_.assign(scan.ranges.size(), -1);
  for (std::size_t b = 0; b < scan.ranges.size(); ++b) {
    const double reading_m = scan.ranges[b];
    if (!validReading(scan, reading_m)) continue;
    const double r = reading_m / g.resolution();
    if (!(r < range_max)) continue;  // no return
    const Point2 d = dirs[b];
    // Ranges arrive as float (as in sensor_msgs/LaserScan): step a little past the surface so
    // that rounding never puts the hit in the free cell before it.
    constexpr double kIntoSurface = 1e-3;  // cells
    const Cell c{int(std::floor(origin.x + (r + kIntoSurface) * d.x)),
                 int(std::floor(origin.y + (r + kIntoSurface) * d.y))};
    if (!g.contains(c)) continue;
    const std::size_t i = g.index(c);
    if (cells_[i].stamp != scan_id_) touch(i);
    cells_[i].hits += cells_[i].hits != kMaxCount;
    hit_cell_[b] = long(i);
  }
}

const LaserScan& LogOddsMapper::readAsNoReturns(const LaserScan& scan) {
  if (!options_.short_reading_is_no_return) return scan;
  read_scan_ = scan;
  for (float& r : read_scan_.ranges)
    if (r < scan.range_min || r == 0.0f) r = std::numeric_limits<float>::infinity();
  return read_scan_;
}

const MapUpdate& LogOddsMapper::integrate(Pose2 pose, const LaserScan& driver_scan,
                                          const ScanTrace* trace) {
  const LaserScan& scan = readAsNoReturns(driver_scan);
  update_.box = {};
  update_.changed.clear();
  update_.previous.clear();
  update_.newly_occupied.clear();
  touched_count_ = 0;
  if (++scan_id_ == 0) {  // wrapped: forget old stamps
    for (CellState& c : cells_) c.stamp = 0;
    scan_id_ = 1;
  }
  const GridGeometry& g = map_.geometry();
  const Point2 origin = g.toGrid(pose.position());
  const double range_max = scan.range_max / g.resolution();
  const std::vector<Point2>& dirs = directions_.compute(scan, pose.yaw);
  // Room for every cell this scan can touch, so that the walks append without a capacity test:
  // each cell once at most, and each beam its hit and the cells its walk crosses (at most
  // 2 range + 2) plus the first.
  const double per_beam = 2.0 * std::ceil(range_max) + 4.0;
  touched_.resize(
      std::size_t(std::min(double(g.cellCount()), double(scan.ranges.size()) * per_beam)));
  // Hits first, then misses that skip cells already updated by this scan.
  integrateHits(origin, scan, dirs);
  if (trace && !trace->recordedFor(scan, origin, pose.yaw)) trace = nullptr;
  TracedWalk previous;
  crossed_.clear();
  for (std::size_t b = 0; b < scan.ranges.size(); ++b) {
    const double r = clearedRange_m(scan, b);
    if (!(r > 0.0)) continue;  // invalid: no information
    TracedWalk traced;
    if (trace)
      traced = {trace->along_x.data() + trace->begin[b], trace->begin[b + 1] - trace->begin[b]};
    // A beam with no return stops clearing at a wall the map holds: it lost its return there.
    const bool lost_return = options_.no_return_stops_at_walls && !returned(scan, scan.ranges[b]);
    previous = integrateMisses(origin, dirs[b], std::min(r / g.resolution(), range_max),
                               hit_cell_[b], lost_return, traced, previous);
  }
  // One update per cell and scan, by the vote of the beams that ended in it or passed it.
  for (std::size_t k = 0; k < touched_count_; ++k) {
    const std::size_t i = touched_[k];
    const CellState& c = cells_[i];
    const bool hit = c.hits != 0 && c.hits >= options_.scan_hit_share * (c.hits + c.misses);
    update(i, hit ? hit_ : miss_);
  }
  return update_;
}

const MapUpdate& LogOddsMapper::adopt(const LogOddsMapper& optimised) {
  update_.box = {};
  update_.changed.clear();
  update_.previous.clear();
  update_.newly_occupied.clear();
  const OccupancyGrid& next = optimised.map_;
  for (std::size_t i = 0; i < cells_.size(); ++i) {
    if (next[i] == map_[i]) continue;
    update_.changed.push_back(i);
    update_.previous.push_back(map_[i]);
    update_.box.extend(map_.geometry().cellAt(i));
    if (next[i] == kOccupied) update_.newly_occupied.push_back(i);
  }
  cells_ = optimised.cells_;
  map_ = next;
  scan_id_ = optimised.scan_id_;
  entropy_millibits_ = optimised.entropy_millibits_;
  return update_;
}

}  // namespace gvdx
