#include "gvdx/sim/localization.h"

#include <cmath>
#include <numbers>

namespace gvdx {

Pose2 scanJitter(const LocalizationOptions& options, std::mt19937_64& rng) {
  if (!options.jitters()) return {0.0, 0.0, 0.0};
  std::normal_distribution<double> unit(0.0, 1.0);
  const double dx = options.jitter_m * unit(rng), dy = options.jitter_m * unit(rng);
  return {dx, dy, options.jitter_deg * std::numbers::pi / 180.0 * unit(rng)};
}

Pose2 jittered(Pose2 pose, Pose2 jitter) {
  if (jitter == Pose2{}) return pose;  // off: the pose exactly as given, its heading unwrapped
  return {pose.x + jitter.x, pose.y + jitter.y, wrapAngle(pose.yaw + jitter.yaw)};
}

PoseDrift::PoseDrift(const LocalizationOptions& options, std::uint64_t seed)
    : options_(options), rng_(seed) {
  if (options_.drifts()) restart(0.0, 0.0);
}

void PoseDrift::restart(double path_m, double time_s) {
  std::normal_distribution<double> unit(0.0, 1.0);
  rate_x_ = options_.drift_m_per_m * unit(rng_);
  rate_y_ = options_.drift_m_per_m * unit(rng_);
  rate_yaw_ = options_.drift_deg_per_m * std::numbers::pi / 180.0 * unit(rng_);
  std::exponential_distribution<double> wait(1.0 / options_.correction_interval_s);
  since_path_m_ = path_m;
  next_correction_s_ = time_s + wait(rng_);
}

Pose2 PoseDrift::believed(Pose2 true_pose, double path_m) const {
  if (!options_.drifts()) return true_pose;
  const double driven_m = path_m - since_path_m_;
  return {true_pose.x + rate_x_ * driven_m, true_pose.y + rate_y_ * driven_m,
          wrapAngle(true_pose.yaw + rate_yaw_ * driven_m)};
}

PoseDrift::Scan PoseDrift::atScan(Pose2 true_pose, double path_m, double time_s) {
  if (!options_.drifts()) return {true_pose, false};
  if (time_s < next_correction_s_) return {believed(true_pose, path_m), false};
  ++corrections_;
  restart(path_m, time_s);
  return {true_pose, true};
}

}  // namespace gvdx
