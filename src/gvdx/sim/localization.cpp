#include "gvdx/sim/localization.h"

#include <cmath>
#include <numbers>

namespace gvdx {

Pose2 mapperPose(const LocalizationOptions& options, Pose2 true_pose, std::mt19937_64& rng) {
  if (!options.jitters()) return true_pose;
  std::normal_distribution<double> unit(0.0, 1.0);
  const double dx = options.jitter_m * unit(rng), dy = options.jitter_m * unit(rng);
  const double dyaw = options.jitter_deg * std::numbers::pi / 180.0 * unit(rng);
  return {true_pose.x + dx, true_pose.y + dy, wrapAngle(true_pose.yaw + dyaw)};
}

Point2 transformed(const Pose2& t, Point2 p) {
  const double c = std::cos(t.yaw), s = std::sin(t.yaw);
  return {c * p.x - s * p.y + t.x, s * p.x + c * p.y + t.y};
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
  if (!options_.drifts()) return {true_pose, false, {}};
  const Pose2 drifted = believed(true_pose, path_m);
  if (time_s < next_correction_s_) return {drifted, false, {}};
  // The transform T with T(drifted) = true: rotate by the heading error, then move the drifted
  // position onto the true one.
  Pose2 t{0.0, 0.0, wrapAngle(true_pose.yaw - drifted.yaw)};
  const Point2 moved = transformed(t, drifted.position());
  t.x = true_pose.x - moved.x;
  t.y = true_pose.y - moved.y;
  ++corrections_;
  restart(path_m, time_s);
  return {true_pose, true, t};
}

}  // namespace gvdx
