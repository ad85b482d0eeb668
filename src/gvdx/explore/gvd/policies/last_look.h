#pragma once
// Last look (not in the paper, the fallback's last step): with nothing else left, the classic
// frontiers from min_size_m up (shorter than classic.min_size_m) that open onto unknown space
// (a ray from the goal through one of their unknown cells runs depth_m through unknown cells)
// are visited, the nearest first, before the run finishes. A door narrower than the robot shows
// only such a frontier, while a wall corner the laser missed has the wall's far side, mapped,
// behind it.

#include <vector>

#include "gvdx/explore/gvd/classic_frontiers.h"
#include "gvdx/explore/gvd/options.h"

namespace gvdx {

class LastLook {
 public:
  explicit LastLook(LastLookPolicy options) : options_(options) {}
  /// The search runs with the fallback's detector, min_size_m and up: the fallback searched the
  /// same map from the same cell just before, and the detector reuses that scan.
  std::vector<GvdCandidate> candidates(WavefrontFrontierDetector& classic, const GvdScene& scene);

 private:
  LastLookPolicy options_;
};

}  // namespace gvdx
