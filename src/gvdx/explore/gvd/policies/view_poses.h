#pragma once
// View poses (not in the paper, a step of the fallback): a frontier whose goal could not see it
// (blacklisted) or with nowhere to stand near it is looked at from the standing cell that sees
// most of the unknown cells beyond it (view_pose.h). A room seen through a door narrower than
// the robot is mapped only in the cone of the first look; its corners on either side are seen
// through the door at a slant. Each pose is tried once (the blacklist's radius would rule out
// every other pose by a door after one look); the finish rules bound the series.

#include <cstdint>
#include <unordered_set>
#include <vector>

#include "gvdx/explore/gvd/classic_frontiers.h"
#include "gvdx/explore/gvd/options.h"

namespace gvdx {

class ViewPoses {
 public:
  explicit ViewPoses(ViewPosesPolicy options) : options_(options) {}

  /// The view poses of the leftovers and of the frontiers the detector's last search gave no
  /// goal, costed by the free-space steps of that search (detector.steps()); poses tried before,
  /// and poses within min_distance_m of the robot (reached where it stands), are passed over.
  std::vector<GvdCandidate> candidates(const WavefrontFrontierDetector& detector,
                                       const GvdScene& scene, const ClassicLeftovers& leftovers);
  /// Records that the pose at goal was chosen.
  void tried(const GridGeometry& g, Point2 goal);

 private:
  ViewPosesPolicy options_;
  std::unordered_set<std::int64_t> tried_;  // world cell keys
};

}  // namespace gvdx
