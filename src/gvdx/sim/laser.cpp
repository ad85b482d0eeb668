#include "gvdx/sim/laser.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>


namespace gvdx {

void LaserOptions::visit(OptionVisitor& v) {
  v.field("range_max_m", range_max_m, "maximum range [m] (paper: 10)", kPositive);
  v.field("fov_deg", fov_deg, "field of view [deg] (paper: 270)", {1.0, 360.0});
  v.field("beams", beams, "beams per scan", {1, 100000});
  v.field("rate_hz", rate_hz, "scans per second", {0.1, 1000.0});
  v.field("noise_stddev_m", noise_stddev_m, "Gaussian range noise, 0 = off [m]", kNonNegative);
}

double LaserOptions::angleMin() const { return -0.5 * fov_deg * std::numbers::pi / 180.0; }

double LaserOptions::angleIncrement() const {
  return beams > 1 ? fov_deg * std::numbers::pi / 180.0 / double(beams - 1) : 0.0;
}

// Sphere tracing on the ground-truth clearance, with an exact cell walk near obstacles. A point
// in a cell of clearance D (cell centre to the nearest blocked cell centre) is at least
// D - sqrt(2) from any blocked cell, so the ray may jump that far without missing one. Where
// clearance is small, the walk visits every cell the ray pierces (Amanatides and Woo) until it
// hits a blocked cell (clearance 0) or reaches open space again.
double Laser::castRay(const World& world, Point2 origin_m, Point2 dir) const {
  const GridGeometry& g = world.geometry();
  const float* clearance = world.paddedClearance().data();
  const long stride = world.paddedWidth();
  const Point2 start = g.toGrid(origin_m);
  const double range = options_.range_max_m / g.resolution();
  constexpr double kSafety = 1.4143;  // sqrt(2), rounded up
  constexpr double kJumpAbove = 2.5;  // clearance worth jumping from
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const int step_x = dir.x > 0 ? 1 : -1;
  const int step_y = dir.y > 0 ? 1 : -1;
  const double delta_x = dir.x != 0.0 ? std::abs(1.0 / dir.x) : kInf;
  const double delta_y = dir.y != 0.0 ? std::abs(1.0 / dir.y) : kInf;
  double t = 0.0;
  while (t < range) {
    const double px = start.x + t * dir.x, py = start.y + t * dir.y;
    const int cx = int(std::floor(px)), cy = int(std::floor(py));
    if (cx < -1 || cy < -1 || cx > g.width() || cy > g.height()) return t * g.resolution();
    long index = long(cy + 1) * stride + long(cx + 1);
    const double d = clearance[index];
    if (d == 0.0) return t * g.resolution();
    if (d > kJumpAbove) {
      t += d - kSafety;
      continue;
    }
    // Walk cell by cell from here.
    double next_x = dir.x != 0.0 ? t + (dir.x > 0 ? (cx + 1 - px) : (px - cx)) * delta_x : kInf;
    double next_y = dir.y != 0.0 ? t + (dir.y > 0 ? (cy + 1 - py) : (py - cy)) * delta_y : kInf;
    while (true) {
      double t_enter;
      if (next_x < next_y) {
        t_enter = next_x;
        next_x += delta_x;
        index += step_x;
      } else {
        t_enter = next_y;
        next_y += delta_y;
        index += step_y * stride;
      }
      if (t_enter >= range) return kInf;
      const double dc = clearance[index];
      if (dc == 0.0) return t_enter * g.resolution();
      if (dc > kJumpAbove + 1.0) {  // open space again: jump from this cell
        t = t_enter + dc - kSafety;
        break;
      }
    }
  }
  return kInf;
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
    rotated_[i] = {c * relative_[i].x - s * relative_[i].y, s * relative_[i].x + c * relative_[i].y};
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
