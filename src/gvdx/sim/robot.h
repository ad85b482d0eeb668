#pragma once
// A differential-drive (unicycle) robot with a disc footprint.

#include "gvdx/config/sim_options.h"
#include "gvdx/grid/geometry.h"

namespace gvdx {

struct Twist {
  double linear_mps = 0.0;
  double angular_rps = 0.0;
};

/// Clamps the command to the limits and integrates it exactly (along an arc) for dt seconds.
Pose2 integrateUnicycle(Pose2 pose, Twist command, double dt_s, const RobotOptions& limits);

}  // namespace gvdx
