#include "gvdx/sim/laser.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "gvdx/grid/ray.h"

namespace gvdx {

void LaserOptions::visit(OptionVisitor& v) {
  v.field("range_max_m", range_max_m, "maximum range [m] (paper: 10)", kPositive);
  v.field("fov_deg", fov_deg, "field of view [deg] (paper: 270)", {1.0, 360.0});
  v.field("beams", beams, "beams per scan", {1, 100000});
  v.field("rate_hz", rate_hz, "scans per second", {0.1, 1000.0});
  v.field("noise_stddev_m", noise_stddev_m, "Gaussian range noise, 0 = off [m]", kNonNegative);
}

double LaserOptions::angleMin() const {
  return -0.5 * fov_deg * std::numbers::pi / 180.0;
}

double LaserOptions::angleIncrement() const {
  return beams > 1 ? fov_deg * std::numbers::pi / 180.0 / double(beams - 1) : 0.0;
}

// An exact walk through every cell the beam pierces (Amanatides and Woo) on the ground truth
// padded with a blocked border, so the loop needs no bounds checks: the border stops every beam.
// The walk starts from the unpadded grid point, as the mapper's walks do, so that its steps are
// exactly the ones the mapper would take (the padding only offsets the index).
double Laser::castRay(const World& world, Point2 start, Point2 dir, std::uint8_t* along_x,
                      std::size_t& steps) const {
  const GridGeometry& g = world.geometry();
  const std::uint8_t* blocked = world.paddedBlocked().data();
  const double range = options_.range_max_m / g.resolution();
  steps = 0;
  const Point2 padded = start + Point2{1.0, 1.0};
  if (padded.x < 0.0 || padded.y < 0.0 || padded.x >= g.width() + 2.0 ||
      padded.y >= g.height() + 2.0)
    return 0.0;
  long index = long(std::floor(padded.y)) * world.paddedWidth() + long(std::floor(padded.x));
  if (blocked[index]) return 0.0;
  RayWalk walk(start, dir, world.paddedWidth());
  const long max_steps = cellsCrossed(start, start + range * dir);
  for (long k = 0; k < max_steps; ++k) {
    const double t = walk.advance(index, along_x[k]);
    if (blocked[index]) {
      steps = std::size_t(k + 1);
      return t * g.resolution();
    }
  }
  steps = std::size_t(max_steps);
  return std::numeric_limits<double>::infinity();
}

const std::vector<Point2>& BeamDirections::compute(const LaserScan& scan, double yaw) {
  const std::size_t n = scan.ranges.size();
  if (relative_.size() != n || angle_min_ != scan.angle_min || increment_ != scan.angle_increment) {
    angle_min_ = scan.angle_min;
    increment_ = scan.angle_increment;
    relative_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double a = angle_min_ + double(i) * increment_;
      relative_[i] = {std::cos(a), std::sin(a)};
    }
  }
  const double c = std::cos(yaw), s = std::sin(yaw);
  rotated_.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    rotated_[i] = {c * relative_[i].x - s * relative_[i].y,
                   s * relative_[i].x + c * relative_[i].y};
  return rotated_;
}

void Laser::scan(const World& world, Pose2 pose, std::mt19937_64& rng, LaserScan& out,
                 ScanTrace* trace) const {
  out.angle_min = options_.angleMin();
  out.angle_increment = options_.angleIncrement();
  out.range_max = options_.range_max_m;
  out.ranges.resize(std::size_t(options_.beams));
  ScanTrace& tr = trace ? *trace : scratch_;
  const GridGeometry& g = world.geometry();
  tr.origin_grid = g.toGrid(pose.position());
  tr.yaw = pose.yaw;
  tr.angle_min = out.angle_min;
  tr.angle_increment = out.angle_increment;
  tr.begin.resize(out.ranges.size() + 1);
  // Room for the longest walk of every beam (cellsCrossed over the range is at most
  // 2 ceil(range) + 2), so that the walks write without a capacity test.
  const auto per_beam = std::size_t(2.0 * std::ceil(options_.range_max_m / g.resolution()) + 2.0);
  tr.along_x.resize(out.ranges.size() * per_beam);
  std::normal_distribution<double> noise(0.0, options_.noise_stddev_m);
  const std::vector<Point2>& dirs = directions_.compute(out, pose.yaw);
  std::size_t used = 0;
  for (std::size_t i = 0; i < out.ranges.size(); ++i) {
    tr.begin[i] = used;
    std::size_t steps = 0;
    double r = castRay(world, tr.origin_grid, dirs[i], tr.along_x.data() + used, steps);
    used += steps;
    if (options_.noise_stddev_m > 0.0 && std::isfinite(r))
      r = std::clamp(r + noise(rng), 0.0, options_.range_max_m);
    out.ranges[i] = float(r);
  }
  tr.begin.back() = used;
}

}  // namespace gvdx
