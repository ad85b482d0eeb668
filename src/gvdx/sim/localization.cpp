#include "gvdx/sim/localization.h"

#include <numbers>

namespace gvdx {

void LocalizationOptions::visit(OptionVisitor& v) {
  v.field("jitter_m", jitter_m, "per-scan Gaussian error of the mapper's x and y, 0 = off [m]",
          {0.0, 10.0});
  v.field("jitter_deg", jitter_deg,
          "per-scan Gaussian error of the mapper's heading, 0 = off [deg]", {0.0, 90.0});
}

Pose2 LocalizationOptions::mapperPose(Pose2 true_pose, std::mt19937_64& rng) const {
  if (!jitters()) return true_pose;
  std::normal_distribution<double> unit(0.0, 1.0);
  const double dx = jitter_m * unit(rng), dy = jitter_m * unit(rng);
  const double dyaw = jitter_deg * std::numbers::pi / 180.0 * unit(rng);
  return {true_pose.x + dx, true_pose.y + dy, wrapAngle(true_pose.yaw + dyaw)};
}

}  // namespace gvdx
