#pragma once
// A differential-drive (unicycle) robot with a disc footprint.

#include "gvdx/common/options.h"
#include "gvdx/grid/geometry.h"

namespace gvdx {

struct RobotOptions {
  double radius_m = 0.18;        // Turtlebot2 (paper)
  double max_linear_mps = 0.3;   // (paper)
  double max_angular_rps = 2.0;  // (paper)
  void visit(OptionVisitor& v);
};

struct Twist {
  double linear_mps = 0.0;
  double angular_rps = 0.0;
};

/// Clamps the command to the limits and integrates it exactly (along an arc) for dt seconds.
Pose2 integrateUnicycle(Pose2 pose, Twist command, double dt_s, const RobotOptions& limits);

}  // namespace gvdx
