#pragma once
// The pose the mapper integrates a scan at. A robot's SLAM knows its pose to a few centimetres,
// and the error changes from scan to scan; the simulator models it as seeded Gaussian jitter of
// the true pose, drawn afresh for each scan (it does not accumulate). The jitter only blurs the
// map, as a SLAM pose error does: navigation and the explorer never see it.
//
// Between loop closures a SLAM pose also drifts: scan matching adds a small error with every
// metre, and the map built meanwhile is built a little off. PoseDrift models it as a drift
// growing linearly with the distance driven, at a rate (x, y, heading) drawn afresh after each
// closure; at seeded random times (exponential, mean LocalizationOptions::correction_interval_s)
// a loop closure snaps the pose back. The pose graph's optimisation then puts every scan where
// it was taken: SimulatedTeam keeps the map of every scan at its true pose (with its jitter)
// beside the published one, and a closure publishes it (LogOddsMapper::adopt). The drifted pose
// is also the robot's believed pose, the one its navigation and explorer work with in the map's
// frame, as a real robot plans in its SLAM frame (PoseDrift::believed).

#include <cstdint>
#include <random>

#include "gvdx/config/sim_options.h"
#include "gvdx/grid/geometry.h"

namespace gvdx {

/// This scan's jitter, an offset (x, y, yaw) to add to the pose the mapper integrates it at:
/// zero when off (rng is then not used).
Pose2 scanJitter(const LocalizationOptions& options, std::mt19937_64& rng);

/// pose moved by a jitter offset (scanJitter); pose itself for a zero offset.
Pose2 jittered(Pose2 pose, Pose2 jitter);

class PoseDrift {
 public:
  /// Off (every pose the true one, no correction) unless options.drifts(); seeded.
  PoseDrift(const LocalizationOptions& options, std::uint64_t seed);

  struct Scan {
    Pose2 pose;              ///< where the mapper believes the robot is (before jitter)
    bool corrected = false;  ///< a loop closure happened at this scan: pose is the true one
  };
  /// The drifted pose of a scan taken at true_pose after path_m driven in all, at time_s.
  Scan atScan(Pose2 true_pose, double path_m, double time_s);
  /// Where the robot believes it is (the drifted pose, without any correction due) when it
  /// stands at true_pose after path_m driven in all: true_pose itself when off.
  Pose2 believed(Pose2 true_pose, double path_m) const;

  /// Loop closures so far.
  int corrections() const { return corrections_; }

 private:
  void restart(double path_m, double time_s);

  LocalizationOptions options_;
  std::mt19937_64 rng_;
  double rate_x_ = 0.0, rate_y_ = 0.0, rate_yaw_ = 0.0;  // per metre driven [m/m, rad/m]
  double since_path_m_ = 0.0, next_correction_s_ = 0.0;
  int corrections_ = 0;
};

}  // namespace gvdx
