#pragma once
// Classic (wavefront) frontiers for the additions that need them: pockets, passing pockets,
// global pockets, the fallback and the last look, and the wavefront-source ablation. Each is a
// HeuristicFrontier without a node (node -1), its goal the detector's standing cell.

#include <limits>
#include <vector>

#include "gvdx/explore/gvd/candidate.h"
#include "gvdx/frontier/wavefront.h"

namespace gvdx {

/// The cost of a classic frontier the 8-connected search from the robot does not reach (the
/// robot's cell may lie in an inflated corner): after every reachable one, nearest first.
inline constexpr double kUnreachableCost_m = 1e6;

/// The classic frontiers reachable from the robot that are not blocked, over the whole map or
/// (window_m > 0) over the window_m square around it only, from min_size_m up (NaN: the
/// detector's own min_size_m). path_m (optional) receives, for each, the 8-connected step count
/// from the robot to its goal through known free space of the searched area, in metres (+inf
/// where there is none: the detector's steps(), a ranking, not an exact length, at a fraction of
/// a Dijkstra's cost).
std::vector<HeuristicFrontier> classicFrontiers(
    WavefrontFrontierDetector& detector, const GvdScene& scene, double window_m = 0.0,
    std::vector<double>* path_m = nullptr,
    double min_size_m = std::numeric_limits<double>::quiet_NaN());

/// What a search over the whole map found besides its candidates.
struct ClassicLeftovers {
  std::vector<GvdCandidate> retry;     ///< blacklisted, but not given up for good
  std::vector<GvdCandidate> given_up;  ///< blacklisted for good: their goals cannot see them
};

/// The classic frontiers of the whole map as candidates, costed by the free-space path (the
/// wavefront's own reachability; the GVD often has no edge beside such a frontier), their gain
/// their cell area; the blocked ones go to leftovers (when given) instead. min_size_m as for
/// classicFrontiers.
std::vector<GvdCandidate> classicCandidates(
    WavefrontFrontierDetector& detector, const GvdScene& scene, ClassicLeftovers* leftovers,
    double min_size_m = std::numeric_limits<double>::quiet_NaN());

}  // namespace gvdx
