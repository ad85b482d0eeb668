#include "gvdx/explore/gvd/policies/pockets.h"

#include <limits>

#include "gvdx/explore/gvd/classic_frontiers.h"

namespace gvdx {

const std::vector<GvdCandidate>& PocketSearch::pockets() {
  if (pockets_) return *pockets_;
  pockets_.emplace();
  std::vector<double> path_m;
  const std::vector<HeuristicFrontier> found =
      classicFrontiers(detector_, scene_, window_m_, &path_m);
  for (std::size_t i = 0; i < found.size(); ++i)
    if (!scene_.blocked.contains(scene_.map, found[i].position))
      pockets_->push_back({found[i], path_m[i], 0.0, -1});
  return *pockets_;
}

const GvdCandidate* passingPocket(PocketSearch& search, const std::vector<GvdCandidate>& current,
                                  double radius_m, double match_radius_m, const Heading& heading) {
  const GvdCandidate* nearest = nullptr;
  double nearest_cost = std::numeric_limits<double>::infinity();
  for (const GvdCandidate& c : search.pockets()) {
    if (!(c.cost_m <= radius_m)) continue;
    // The pocket the robot heads for stays a candidate even where a GVD frontier now shows it:
    // goal keeping keeps only a target that is still a candidate, and the frontier that shows a
    // pocket may stand beyond its opening, metres of path further. Dropped, it lost to another
    // pocket, and on the way there the same befell that one: two pockets swapped places every
    // few seconds, neither reached.
    bool shown = false;
    for (const GvdCandidate& r : current)
      shown = shown || withinDistance(r.f.look_at, c.f.look_at, match_radius_m);
    const double cost = c.cost_m - heading.bonus(c);
    if ((!shown || heading.isFor(c)) && cost < nearest_cost) {
      nearest = &c;
      nearest_cost = cost;
    }
  }
  return nearest;
}

namespace {

bool shownBy(const std::vector<GvdCandidate>& set, const GvdCandidate& c, double radius_m) {
  for (const GvdCandidate& r : set)
    if (withinDistance(r.f.look_at, c.f.look_at, radius_m)) return true;
  return false;
}

}  // namespace

const GvdCandidate* departurePocket(PocketSearch& search, const GvdCandidateSets& sets,
                                    const GvdCandidate& goal, const DepartureRule& rule) {
  const GvdCandidate* nearest = nullptr;
  for (const GvdCandidate& c : search.pockets()) {
    if (!(c.cost_m <= rule.radius_m) || !(c.cost_m < goal.cost_m)) continue;
    if (distance(c.f.position, goal.f.position) < rule.leave_m) continue;  // on the way back
    if (nearest && c.cost_m >= nearest->cost_m) continue;
    // A frontier the sets show is the strategies' to order; only what they cannot see would
    // be left behind.
    const double r = rule.match_radius_m;
    if (shownBy(sets.current, c, r) || shownBy(sets.local, c, r) || shownBy(sets.global, c, r))
      continue;
    nearest = &c;
  }
  return nearest;
}

const GvdCandidate* nearestPocket(PocketSearch& search, Point2 robot) {
  const GvdCandidate* nearest = nullptr;
  for (const GvdCandidate& c : search.pockets()) {
    const double d = distance(robot, c.f.position);
    if (!nearest || d < distance(robot, nearest->f.position)) nearest = &c;
  }
  return nearest;
}

}  // namespace gvdx
