#pragma once
// A planar laser scanner: exact grid ray casting against the ground truth.

#include <random>
#include <vector>

#include "gvdx/common/options.h"
#include "gvdx/sim/world.h"

namespace gvdx {

struct LaserOptions {
  double range_max_m = 10.0;    // (paper)
  double fov_deg = 270.0;       // (paper)
  int beams = 811;              // as a SICK TiM561 (the paper's sensor): 1/3 degree steps
  double rate_hz = 15.0;        // as the TiM561
  double noise_stddev_m = 0.0;  ///< Gaussian range noise; 0 = off
  void visit(OptionVisitor& v);
  double angleMin() const;
  double angleIncrement() const;
};

/// One scan in the sensor frame, as sensor_msgs/LaserScan: ranges in metres; +infinity means
/// no return within range_max.
struct LaserScan {
  double angle_min = 0.0, angle_increment = 0.0, range_max = 0.0;
  std::vector<float> ranges;
};

/// Beam directions of a scan, rotated by the sensor yaw without a sin/cos per beam.
class BeamDirections {
 public:
  /// Unit directions of the beams of scan seen from yaw (cached between calls).
  const std::vector<Point2>& compute(const LaserScan& scan, double yaw);

 private:
  double angle_min_ = 0.0, increment_ = 0.0;
  std::vector<Point2> relative_, rotated_;
};

class Laser {
 public:
  explicit Laser(LaserOptions options) : options_(options) {}
  const LaserOptions& options() const { return options_; }
  /// Casts every beam from pose. rng is used only when noise is on.
  void scan(const World& world, Pose2 pose, std::mt19937_64& rng, LaserScan& out) const;
  /// The exact range (metres) of one ray along unit direction dir, +infinity if nothing is
  /// within range_max.
  double castRay(const World& world, Point2 origin_m, Point2 dir) const;

 private:
  LaserOptions options_;
  mutable BeamDirections directions_;
};

}  // namespace gvdx
