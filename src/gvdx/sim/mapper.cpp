#include "gvdx/sim/mapper.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "gvdx/grid/ray.h"

namespace gvdx {
namespace {

int toUnits(double logodds) { return int(std::lround(logodds * 100.0)); }
double logit(double p) { return std::log(p / (1.0 - p)); }

}  // namespace

void MapperOptions::visit(OptionVisitor& v) {
  v.field("hit_logodds", hit_logodds, "log-odds added by a hit", {0.01, 10.0});
  v.field("miss_logodds", miss_logodds, "log-odds added by a miss", {-10.0, -0.01});
  v.field("min_logodds", min_logodds, "lower clamp", {-20.0, -0.01});
  v.field("max_logodds", max_logodds, "upper clamp", {0.01, 20.0});
  v.field("occupied_prob", occupied_prob, "published occupied at or above", {0.5, 0.999});
  v.field("free_prob", free_prob, "published free at or below", {0.001, 0.5});
}

LogOddsMapper::LogOddsMapper(const GridGeometry& geometry, MapperOptions options)
    : options_(options),
      map_(geometry, kUnknown),
      logodds_(geometry.cellCount(), 0),
      stamp_(geometry.cellCount(), 0),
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
    const double h = (p <= 0.0 || p >= 1.0) ? 0.0 : -(p * std::log2(p) + (1 - p) * std::log2(1 - p));
    entropy_table_[std::size_t(l - lo_)] = std::llround(h * 1000.0);
  }
  entropy_millibits_ = std::int64_t(geometry.cellCount()) * entropy_table_[std::size_t(-lo_)];
}

double LogOddsMapper::probability(Cell c) const {
  return 1.0 / (1.0 + std::exp(-logodds_[map_.geometry().index(c)] / 100.0));
}

void LogOddsMapper::update(std::size_t i, int delta) {
  const int old_l = logodds_[i];
  const int l = std::clamp(old_l + delta, lo_, hi_);
  if (l == old_l) return;
  logodds_[i] = std::int16_t(l);
  entropy_millibits_ += entropy_table_[std::size_t(l - lo_)] - entropy_table_[std::size_t(old_l - lo_)];
  const std::int8_t v = l >= occ_thresh_ ? kOccupied : (l <= free_thresh_ ? kFree : kUnknown);
  if (v == map_[i]) return;
  update_.previous.push_back(map_[i]);
  map_[i] = v;
  update_.changed.push_back(i);
  update_.box.extend(map_.geometry().cellAt(i));
  if (v == kOccupied) update_.newly_occupied.push_back(i);
}

const MapUpdate& LogOddsMapper::integrate(Pose2 pose, const LaserScan& scan) {
  update_.box = {};
  update_.changed.clear();
  update_.previous.clear();
  update_.newly_occupied.clear();
  if (++scan_id_ == 0) {  // wrapped: forget old stamps
    std::fill(stamp_.begin(), stamp_.end(), 0);
    scan_id_ = 1;
  }
  const GridGeometry& g = map_.geometry();
  const Point2 origin = g.toGrid(pose.position());
  const double range_max = scan.range_max / g.resolution();
  // Hits first, then misses that skip cells already updated by this scan.
  for (std::size_t b = 0; b < scan.ranges.size(); ++b) {
    const double r = scan.ranges[b] / g.resolution();
    if (!(r < range_max)) continue;
    const double a = pose.yaw + scan.angle_min + double(b) * scan.angle_increment;
    // Ranges arrive as float (as in sensor_msgs/LaserScan): step a little past the surface so
    // that rounding never puts the hit in the free cell before it.
    constexpr double kIntoSurface = 1e-3;  // cells
    const Cell c{int(std::floor(origin.x + (r + kIntoSurface) * std::cos(a))),
                 int(std::floor(origin.y + (r + kIntoSurface) * std::sin(a)))};
    if (!g.contains(c)) continue;
    const std::size_t i = g.index(c);
    if (stamp_[i] == scan_id_) continue;
    stamp_[i] = scan_id_;
    update(i, hit_);
  }
  for (std::size_t b = 0; b < scan.ranges.size(); ++b) {
    const double r = std::min(double(scan.ranges[b]) / g.resolution(), range_max);
    const double a = pose.yaw + scan.angle_min + double(b) * scan.angle_increment;
    traverseRay(origin, {std::cos(a), std::sin(a)}, r, [&](Cell c, double t_enter) {
      if (t_enter >= r - 1e-3 || !g.contains(c)) return false;
      const std::size_t i = g.index(c);
      if (logodds_[i] == lo_) return true;  // saturated free: a miss changes nothing
      if (stamp_[i] == scan_id_) return true;
      stamp_[i] = scan_id_;
      update(i, miss_);
      return true;
    });
  }
  return update_;
}

}  // namespace gvdx
