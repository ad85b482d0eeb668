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
double Laser::castRay(const World& world, Point2 origin_m, Point2 dir) const {
  const GridGeometry& g = world.geometry();
  const std::uint8_t* blocked = world.paddedBlocked().data();
  const Point2 start = g.toGrid(origin_m) + Point2{1.0, 1.0};  // padded grid coordinates
  const double range = options_.range_max_m / g.resolution();
  if (start.x < 0.0 || start.y < 0.0 || start.x >= g.width() + 2.0 || start.y >= g.height() + 2.0)
    return 0.0;
  long index = long(std::floor(start.y)) * world.paddedWidth() + long(std::floor(start.x));
  if (blocked[index]) return 0.0;
  RayWalk walk(start, dir, world.paddedWidth());
  const long steps = cellsCrossed(start, start + range * dir);
  for (long k = 0; k < steps; ++k) {
    const double t = walk.advance(index);
    if (blocked[index]) return t * g.resolution();
  }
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

void Laser::scan(const World& world, Pose2 pose, std::mt19937_64& rng, LaserScan& out) const {
  out.angle_min = options_.angleMin();
  out.angle_increment = options_.angleIncrement();
  out.range_max = options_.range_max_m;
  out.ranges.resize(std::size_t(options_.beams));
  std::normal_distribution<double> noise(0.0, options_.noise_stddev_m);
  const std::vector<Point2>& dirs = directions_.compute(out, pose.yaw);
  for (int i = 0; i < options_.beams; ++i) {
    double r = castRay(world, pose.position(), dirs[std::size_t(i)]);
    if (options_.noise_stddev_m > 0.0 && std::isfinite(r))
      r = std::clamp(r + noise(rng), 0.0, options_.range_max_m);
    out.ranges[std::size_t(i)] = float(r);
  }
}

}  // namespace gvdx
