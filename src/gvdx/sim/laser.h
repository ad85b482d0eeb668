#pragma once
// A planar laser scanner: exact grid ray casting against the ground truth.

#include <cstdint>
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

/// The cells the beams of one scan walked through, recorded by the laser so that the mapper can
/// replay the walks instead of repeating them: the serial ray walk (each step depends on the last
/// one's comparison) was most of the cost of both. Per beam, the axis of each step of its RayWalk
/// from the sensor's cell, up to and including the step into the cell that stopped the beam.
struct ScanTrace {
  Point2 origin_grid;  ///< where the walks started, in grid coordinates (cells)
  double yaw = 0.0;    ///< sensor yaw: with the scan's angles it gives each beam's direction
  double angle_min = 0.0, angle_increment = 0.0;
  std::vector<std::size_t> begin;     ///< beam b's steps are along_x[begin[b], begin[b + 1])
  std::vector<std::uint8_t> along_x;  ///< RayWalk::advance's along_x, beam after beam
  /// Whether these are the walks of `scan` taken from grid point origin_grid at yaw: the same
  /// start and directions give the same walks whatever the grid's size.
  bool recordedFor(const LaserScan& scan, Point2 origin, double sensor_yaw) const {
    return begin.size() == scan.ranges.size() + 1 && origin_grid == origin && yaw == sensor_yaw &&
           angle_min == scan.angle_min && angle_increment == scan.angle_increment;
  }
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
  /// Casts every beam from pose. rng is used only when noise is on. If trace is given, it
  /// receives the beams' walks (for LogOddsMapper::integrate).
  void scan(const World& world, Pose2 pose, std::mt19937_64& rng, LaserScan& out,
            ScanTrace* trace = nullptr) const;

 private:
  /// The exact range (metres) of one ray from grid point start along unit direction dir,
  /// +infinity if nothing is within range_max. Writes the axis of each step of its walk to
  /// along_x (room for cellsCrossed over the range) and their number to steps.
  double castRay(const World& world, Point2 start, Point2 dir, std::uint8_t* along_x,
                 std::size_t& steps) const;
  /// castRay for two beams at once (dirs[0], dirs[1]), into along_x[k], steps[k], ranges_m[k].
  void castPair(const World& world, Point2 start, const Point2* dirs, std::uint8_t* const* along_x,
                std::size_t* steps, double* ranges_m) const;

  LaserOptions options_;
  mutable BeamDirections directions_;
  mutable ScanTrace scratch_;  // the trace when the caller wants none
};

}  // namespace gvdx
