#pragma once
// Start poses for robots 2..k of a team (docs/multi-robot.md), drawn as Explore-Bench draws its
// two variants: close (the others around robot 1, in the free space nearest to it) and far
// (seeded and spread out: each the reachable place farthest from the starts chosen before).
// Every start is reachable from robot 1's through free space the robot fits through, and clear of
// walls and of the other robots.

#include <cstdint>
#include <string>
#include <vector>

#include "gvdx/config/sim_options.h"
#include "gvdx/sim/world.h"

namespace gvdx {

/// robots - 1 start poses. variant: close | far. Throws InputError when the free space reachable
/// from first cannot hold that many robots apart.
std::vector<Pose2> teammateStarts(const World& world, Pose2 first, int robots,
                                  const std::string& variant, const RobotOptions& robot,
                                  std::uint64_t seed);

}  // namespace gvdx
