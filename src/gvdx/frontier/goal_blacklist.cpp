#include "gvdx/frontier/goal_blacklist.h"

namespace gvdx {

int GoalBlacklist::knownCellsAround(const OccupancyGrid& map, Point2 p) const {
  const auto& g = map.geometry();
  const Cell c = g.cellOf(p);
  const int r = g.cellsCeil(radius_m_);
  int known = 0;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      Cell n{c.x + dx, c.y + dy};
      if (dx * dx + dy * dy <= r * r && g.contains(n) && !map.isUnknown(n)) ++known;
    }
  return known;
}

void GoalBlacklist::addFailedGoal(const OccupancyGrid& map, Point2 goal) {
  add(map, goal, std::nullopt);
}

void GoalBlacklist::addUnresolvedFrontier(const OccupancyGrid& map, Point2 goal,
                                          Point2 centroid) {
  add(map, goal, centroid);
}

void GoalBlacklist::add(const OccupancyGrid& map, Point2 goal, std::optional<Point2> centroid) {
  for (Entry& e : entries_) {
    if (distance(e.goal, goal) > radius_m_ || e.centroid.has_value() != centroid.has_value())
      continue;
    if (centroid && distance(*e.centroid, *centroid) > 2.0 * radius_m_) continue;
    e = {goal, centroid, knownCellsAround(map, goal), e.strikes + 1, true};
    return;
  }
  entries_.push_back({goal, centroid, knownCellsAround(map, goal), 1, true});
}

bool GoalBlacklist::contains(const OccupancyGrid& map, Point2 goal, Point2 centroid) {
  bool hit = false;
  for (Entry& e : entries_) {
    if (!e.active) continue;
    const bool permanent = e.strikes >= max_strikes_;
    if (!permanent && knownCellsAround(map, e.goal) != e.known_cells) {
      e.active = false;  // the map changed there: worth another try (strikes are kept)
      continue;
    }
    const bool near_goal = distance(e.goal, goal) <= radius_m_;
    const bool same_frontier = !e.centroid || distance(*e.centroid, centroid) <= 2.0 * radius_m_;
    hit = hit || (near_goal && same_frontier);
  }
  return hit;
}

}  // namespace gvdx
