#include "gvdx/sim/mapper.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "gvdx/grid/ray.h"

namespace gvdx {
namespace {

int toUnits(double logodds) {
  return int(std::lround(logodds * 100.0));
}
double logit(double p) {
  return std::log(p / (1.0 - p));
}

}  // namespace

void MapperOptions::visit(OptionVisitor& v) {
  v.field("hit_logodds", hit_logodds, "log-odds added by a hit", {0.01, 10.0});
  v.field("miss_logodds", miss_logodds, "log-odds added by a miss", {-10.0, -0.01});
  v.field("min_logodds", min_logodds, "lower clamp", {-20.0, -0.01});
  v.field("max_logodds", max_logodds, "upper clamp", {0.01, 20.0});
  v.field("occupied_prob", occupied_prob, "published occupied at or above", {0.5, 0.999});
  v.field("free_prob", free_prob, "published free at or below", {0.001, 0.5});
  v.field("hysteresis", hysteresis,
          "a cell between the thresholds keeps its last published class (false: unknown)");
}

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
  cells_[i].hits = 0;
  cells_[i].misses = 0;
  touched_[touched_count_++] = i;
}

// Counts a miss in every cell the ray pierces before `length` (cells). The walk is clipped to the
// map first, so it needs no bounds checks.
void LogOddsMapper::integrateMisses(Point2 origin, Point2 dir, double length) {
  const GridGeometry& g = map_.geometry();
  // Clip [0, length) to the map rectangle (slab method); the origin lies inside the map.
  double t_exit = length - 1e-3;  // stop short of the hit cell
  if (dir.x > 0) t_exit = std::min(t_exit, (g.width() - 1e-9 - origin.x) / dir.x);
  if (dir.x < 0) t_exit = std::min(t_exit, -origin.x / dir.x);
  if (dir.y > 0) t_exit = std::min(t_exit, (g.height() - 1e-9 - origin.y) / dir.y);
  if (dir.y < 0) t_exit = std::min(t_exit, -origin.y / dir.y);
  const int cx = int(std::floor(origin.x)), cy = int(std::floor(origin.y));
  if (cx < 0 || cy < 0 || cx >= g.width() || cy >= g.height() || !(t_exit > 0.0)) return;
  long index = long(cy) * g.width() + cx;
  RayWalk walk(origin, dir, g.width());
  const long steps = cellsCrossed(origin, origin + t_exit * dir);
  // The walk takes exactly the steps between the start and end cells, which both lie in the map;
  // the index test keeps memory safe even if rounding ever disagreed with that count.
  // Members copied into locals: the cell writes (16-bit) could alias them, which made the
  // compiler reload them every cell.
  const auto cell_count = std::size_t(g.cellCount());
  const std::uint16_t id = scan_id_;
  const int lo = lo_;
  std::size_t* touched = touched_.data();
  std::size_t count = touched_count_;
  for (long k = 0;; ++k) {
    const auto i = std::size_t(index);
    if (i >= cell_count) break;
    CellState& cell = cells_[i];
    if (cell.stamp == id) {
      cell.misses += cell.misses < 255;
    } else if (cell.logodds != lo) {  // saturated free and not hit: a miss changes nothing
      cell.stamp = id;                // as touch()
      cell.hits = 0;
      cell.misses = 1;
      touched[count++] = i;
    }
    if (k == steps) break;
    walk.advance(index);
  }
  touched_count_ = count;
}

const MapUpdate& LogOddsMapper::integrate(Pose2 pose, const LaserScan& scan) {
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
  for (std::size_t b = 0; b < scan.ranges.size(); ++b) {
    const double r = scan.ranges[b] / g.resolution();
    if (!(r < range_max)) continue;
    const Point2 d = dirs[b];
    // Ranges arrive as float (as in sensor_msgs/LaserScan): step a little past the surface so
    // that rounding never puts the hit in the free cell before it.
    constexpr double kIntoSurface = 1e-3;  // cells
    const Cell c{int(std::floor(origin.x + (r + kIntoSurface) * d.x)),
                 int(std::floor(origin.y + (r + kIntoSurface) * d.y))};
    if (!g.contains(c)) continue;
    const std::size_t i = g.index(c);
    if (cells_[i].stamp != scan_id_) touch(i);
    cells_[i].hits += cells_[i].hits < 255;
  }
  for (std::size_t b = 0; b < scan.ranges.size(); ++b)
    integrateMisses(origin, dirs[b], std::min(double(scan.ranges[b]) / g.resolution(), range_max));
  // One update per cell and scan, a hit wherever a beam ended: a wall grazed by neighbouring
  // beams stays a wall. (Voting hits against misses kept free cells beside walls free under
  // range noise but let noisy beams open gaps in thin walls that the robot then drove into:
  // the soak test counted collisions, so walls win.)
  for (std::size_t k = 0; k < touched_count_; ++k) {
    const std::size_t i = touched_[k];
    update(i, cells_[i].hits > 0 ? hit_ : miss_);
  }
  return update_;
}

}  // namespace gvdx
