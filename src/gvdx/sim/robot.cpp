#include "gvdx/sim/robot.h"

#include <algorithm>
#include <cmath>

namespace gvdx {

Pose2 integrateUnicycle(Pose2 pose, Twist cmd, double dt, const RobotOptions& limits) {
  const double v = std::clamp(cmd.linear_mps, -limits.max_linear_mps, limits.max_linear_mps);
  const double w = std::clamp(cmd.angular_rps, -limits.max_angular_rps, limits.max_angular_rps);
  Pose2 out = pose;
  if (std::abs(w) < 1e-9) {
    out.x += v * dt * std::cos(pose.yaw);
    out.y += v * dt * std::sin(pose.yaw);
  } else {
    const double yaw1 = pose.yaw + w * dt;
    out.x += v / w * (std::sin(yaw1) - std::sin(pose.yaw));
    out.y -= v / w * (std::cos(yaw1) - std::cos(pose.yaw));
  }
  out.yaw = wrapAngle(pose.yaw + w * dt);
  return out;
}

}  // namespace gvdx
