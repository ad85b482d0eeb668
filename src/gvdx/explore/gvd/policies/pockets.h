#pragma once
// Pockets and passing pockets (not in the paper). A pocket is a classic frontier the GVD does
// not show: too few unknown cells for delta, or no node with the inflation clearance beside
// it. Left alone, pockets wait for the fallback at the end of the run, with the robot far away.
//  - passing_pockets: the nearest pocket within radius_m of free-space path that no real-time
//    GVD frontier shows joins V_current, so the robot clears it as it drives past;
//  - departure_pockets: before a goal that lies leave_m or more from a pocket, the nearest such
//    pocket no candidate shows, within radius_m of path and nearer than the goal, is cleared
//    first (the robot leaves a room by real-time frontiers with a nook of it unseen: at the end
//    of the run, that nook is a trip across the map and back);
//  - pockets: with V_current empty, the pockets of the window around the robot are visited,
//    the nearest first, before the local and global strategies take the robot elsewhere.
// Both read one search of the pocket window, made at most once per decision.

#include <optional>

#include "gvdx/explore/gvd/candidate.h"
#include "gvdx/explore/gvd/policies/goal_keeping.h"
#include "gvdx/frontier/wavefront.h"

namespace gvdx {

class PocketSearch {
 public:
  PocketSearch(WavefrontFrontierDetector& detector, const GvdScene& scene, double window_m)
      : detector_(detector), scene_(scene), window_m_(window_m) {}
  /// The classic frontiers of the window that are not blocked, costed by free-space path.
  const std::vector<GvdCandidate>& pockets();

 private:
  WavefrontFrontierDetector& detector_;
  const GvdScene& scene_;
  double window_m_;
  std::optional<std::vector<GvdCandidate>> pockets_;
};

/// The nearest pocket within radius_m of path that no frontier of `current` shows (within
/// match_radius_m of its look-at point); the one the robot heads for counts even where one
/// does. Null if none.
const GvdCandidate* passingPocket(PocketSearch& search, const std::vector<GvdCandidate>& current,
                                  double radius_m, double match_radius_m, const Heading& heading);

/// Departure pockets: the nearest pocket within radius_m of path, nearer than goal and leave_m
/// or more from it, that no candidate of sets shows (within match_radius_m of its look-at
/// point). Null if none.
struct DepartureRule {
  double leave_m = 0.0;
  double radius_m = 0.0;
  double match_radius_m = 0.0;
};
const GvdCandidate* departurePocket(PocketSearch& search, const GvdCandidateSets& sets,
                                    const GvdCandidate& goal, const DepartureRule& rule);

/// The pocket nearest the robot in a straight line; null if none.
const GvdCandidate* nearestPocket(PocketSearch& search, Point2 robot);

}  // namespace gvdx
