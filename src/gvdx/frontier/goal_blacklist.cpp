#include "gvdx/frontier/goal_blacklist.h"

#include "gvdx/grid/cell_loops.h"

namespace gvdx {

int GoalBlacklist::knownCellsAround(const OccupancyGrid& map, Point2 p) const {
  const auto& g = map.geometry();
  const Cell c = g.cellOf(p);
  const int r = g.cellsCeil(radius_m_);
  int known = 0;
  forEachCellInDisc(c, r, [&](Cell n) { known += g.contains(n) && !map.isUnknown(n); });
  return known;
}

void GoalBlacklist::add(const OccupancyGrid& map, Point2 goal) {
  for (Entry& e : entries_) {
    if (!withinDistance(e.goal, goal, radius_m_)) continue;
    // Another strike at this place. The entry keeps its position, so that every goal ever
    // added stays within the radius of an entry (moving it to the newer goal uncovered the
    // older one, and two neighbouring goals could then fail in turn forever).
    e = {e.goal, knownCellsAround(map, e.goal), e.strikes + 1, true};
    return;
  }
  entries_.push_back({goal, knownCellsAround(map, goal), 1, true});
}

bool GoalBlacklist::contains(const OccupancyGrid& map, Point2 p) {
  // Only entries within reach of p are checked for a change: a far entry cannot decide the
  // answer, and counting its surroundings for every candidate a frontier search asks about cost
  // a fifth of a run on large maps. It lapses the next time it is asked about.
  bool hit = false;
  for (Entry& e : entries_) {
    if (!e.active || !withinDistance(e.goal, p, radius_m_)) continue;
    const bool permanent = e.strikes >= max_strikes_;
    if (!permanent && knownCellsAround(map, e.goal) != e.known_cells) {
      e.active = false;  // the map changed there: worth another try (strikes are kept)
      continue;
    }
    hit = true;
  }
  return hit;
}

bool GoalBlacklist::permanentlyContains(Point2 p) const {
  for (const Entry& e : entries_)
    if (e.active && e.strikes >= max_strikes_ && withinDistance(e.goal, p, radius_m_)) return true;
  return false;
}

}  // namespace gvdx
