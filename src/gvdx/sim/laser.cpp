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

double LaserOptions::angleMin() const { return -0.5 * fov_deg * std::numbers::pi / 180.0; }

double LaserOptions::angleIncrement() const {
  return beams > 1 ? fov_deg * std::numbers::pi / 180.0 / double(beams - 1) : 0.0;
}

// Sphere tracing on the ground-truth clearance, then an exact cell walk near obstacles: a point
// whose cell has clearance D (cell centre to blocked cell centre) is at least D - sqrt(2) from
// any blocked cell, so the ray can jump that far without missing one.
double Laser::castRay(const World& world, Point2 origin_m, double angle_rad) const {
  const GridGeometry& g = world.geometry();
  const Point2 start = g.toGrid(origin_m);
  const Point2 dir{std::cos(angle_rad), std::sin(angle_rad)};
  const double range = options_.range_max_m / g.resolution();
  constexpr double kSafety = 1.4143;  // sqrt(2), rounded up
  constexpr double kWalk = 4.0;       // cells walked exactly before jumping again
  double t = 0.0;
  while (t < range) {
    const Point2 p{start.x + t * dir.x, start.y + t * dir.y};
    const Cell c{int(std::floor(p.x)), int(std::floor(p.y))};
    if (world.blocked(c)) return t * g.resolution();
    const double jump = world.clearanceCells(c) - kSafety;
    if (jump > 1.0) {
      t += jump;
      continue;
    }
    bool hit = false;
    const double walk = std::min(kWalk, range - t);
    const double stop = traverseRay(p, dir, walk, [&](Cell cell, double) {
      hit = world.blocked(cell);
      return !hit;
    });
    if (hit) return (t + stop) * g.resolution();
    t += walk;
  }
  return std::numeric_limits<double>::infinity();
}

void Laser::scan(const World& world, Pose2 pose, std::mt19937_64& rng, LaserScan& out) const {
  out.angle_min = options_.angleMin();
  out.angle_increment = options_.angleIncrement();
  out.range_max = options_.range_max_m;
  out.ranges.resize(std::size_t(options_.beams));
  std::normal_distribution<double> noise(0.0, options_.noise_stddev_m);
  for (int i = 0; i < options_.beams; ++i) {
    double r = castRay(world, pose.position(), pose.yaw + out.angle_min + i * out.angle_increment);
    if (options_.noise_stddev_m > 0.0 && std::isfinite(r))
      r = std::clamp(r + noise(rng), 0.0, options_.range_max_m);
    out.ranges[std::size_t(i)] = float(r);
  }
}

}  // namespace gvdx
