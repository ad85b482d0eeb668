#pragma once
// Goal keeping (not in the paper). Asked again on the way (a new frontier appeared), the robot
// keeps heading for its frontier unless another costs switch_margin_m less: without it two
// frontiers of nearly equal cost on either side swap places as the robot turns, and it reaches
// neither. A global goal is kept while its frontier is still a global candidate, instead of
// solving the tour again from where the robot stands: an open tour solved mid-way can start at
// the other end of the map, and the robot swings between the two.

#include <optional>
#include <vector>

#include "gvdx/explore/gvd/candidate.h"

namespace gvdx {

/// The frontier the robot was heading for when asked again on the way, if any.
class Heading {
 public:
  Heading() = default;
  Heading(Point2 frontier, double match_radius_m, double switch_margin_m)
      : frontier_(frontier), match_radius_m_(match_radius_m), margin_m_(switch_margin_m) {}

  bool any() const { return frontier_.has_value(); }
  /// Whether c is that frontier (within the match radius).
  bool isFor(const GvdCandidate& c) const {
    return frontier_ && distance(c.f.position, *frontier_) <= match_radius_m_;
  }
  /// The cost advantage c gets for being it.
  double bonus(const GvdCandidate& c) const { return isFor(c) ? margin_m_ : 0.0; }
  /// The global candidate nearest that frontier within the match radius; null if none.
  const GvdCandidate* keptAmong(const std::vector<GvdCandidate>& global) const;
  /// Whether c lies on that frontier itself: no other candidate is nearer it.
  bool isAt(const GvdCandidate& c) const {
    return frontier_ && distance(c.f.position, *frontier_) == 0.0;
  }

 private:
  std::optional<Point2> frontier_;
  double match_radius_m_ = 0.0;
  double margin_m_ = 0.0;
};

}  // namespace gvdx
