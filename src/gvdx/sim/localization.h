#pragma once
// The pose the mapper integrates a scan at. A robot's SLAM knows its pose to a few centimetres,
// and the error changes from scan to scan; the simulator models it as seeded Gaussian jitter of
// the true pose, drawn afresh for each scan (it does not accumulate). Navigation and the
// explorer use the true pose: the jitter only blurs the map, as a SLAM pose error does.

#include <random>

#include "gvdx/config/sim_options.h"
#include "gvdx/grid/geometry.h"

namespace gvdx {

/// true_pose with this scan's jitter (true_pose itself when off; rng is then not used).
Pose2 mapperPose(const LocalizationOptions& options, Pose2 true_pose, std::mt19937_64& rng);

}  // namespace gvdx
