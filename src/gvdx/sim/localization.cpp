#include "gvdx/sim/localization.h"

#include <numbers>

namespace gvdx {

Pose2 mapperPose(const LocalizationOptions& options, Pose2 true_pose, std::mt19937_64& rng) {
  if (!options.jitters()) return true_pose;
  std::normal_distribution<double> unit(0.0, 1.0);
  const double dx = options.jitter_m * unit(rng), dy = options.jitter_m * unit(rng);
  const double dyaw = options.jitter_deg * std::numbers::pi / 180.0 * unit(rng);
  return {true_pose.x + dx, true_pose.y + dy, wrapAngle(true_pose.yaw + dyaw)};
}

}  // namespace gvdx
