#pragma once
// A planar laser scanner: exact grid ray casting against the ground truth, then an optional
// sensor model of a real lidar (docs/simulator.md, "Sensor models"): range noise with a part
// that grows with range, lost returns (more at glancing incidence), a minimum range, and how a
// beam with no return is reported.
//
// The ideal laser reports the distance to the face of the first blocked cell. With noise, the
// surface the noise scatters about lies in the middle of the beam's chord through that cell: a
// map's occupied cell holds a surface somewhere inside it, not on its edge. On the edge, half of
// any noise, however small, ended in the free cell in front, and every wall grew by a cell in
// the robot's map (turtlebot3_house's 0.4 m doors closed to a Burger at 0.05 m of noise).

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "gvdx/config/sim_options.h"
#include "gvdx/sim/world.h"

namespace gvdx {

/// One scan in the sensor frame, as sensor_msgs/LaserScan: ranges in metres. A reading at or
/// beyond range_max (+infinity, REP 117) is a beam with no return; one below range_min is
/// invalid.
struct LaserScan {
  double angle_min = 0.0, angle_increment = 0.0, range_min = 0.0, range_max = 0.0;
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
  /// Throws InputError if range_min_m is not below range_max_m.
  explicit Laser(LaserOptions options);
  const LaserOptions& options() const { return options_; }
  /// Casts every beam from pose, then applies the sensor model. rng is used only when noise or
  /// dropouts are on. If trace is given, it receives the beams' walks (for
  /// LogOddsMapper::integrate).
  void scan(const World& world, Pose2 pose, std::mt19937_64& rng, LaserScan& out,
            ScanTrace* trace = nullptr) const;

 private:
  /// The exact range (metres) of one ray from grid point start along unit direction dir,
  /// +infinity if nothing is within range_max. Writes the axis of each step of its walk to
  /// along_x (room for cellsCrossed over the range) and their number to steps.
  /// chord_m: for a hit, how far the beam runs inside the blocked cell it enters.
  double castRay(const World& world, Point2 start, Point2 dir, std::uint8_t* along_x,
                 std::size_t& steps, double& chord_m) const;
  /// castRay for 2 kPairs beams at once (dirs[0], dirs[1], ...), into along_x[k], steps[k],
  /// ranges_m[k], chords_m[k].
  template <int kPairs>
  void castBeams(const World& world, Point2 start, const Point2* dirs, std::uint8_t* const* along_x,
                 std::size_t* steps, double* ranges_m, double* chords_m) const;

  /// The reading of a beam whose surface lies range_m away (+infinity: nothing within range),
  /// which it met at cos_incidence, with the sensor model applied.
  float reading(double range_m, double cos_incidence, std::mt19937_64& rng,
                std::normal_distribution<double>& unit_noise) const;

  LaserOptions options_;
  float no_return_;  // options_.noReturnReading()
  mutable BeamDirections directions_;
  mutable ScanTrace scratch_;  // the trace when the caller wants none
};

}  // namespace gvdx
