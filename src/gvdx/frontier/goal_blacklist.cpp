#include "gvdx/frontier/goal_blacklist.h"

#include <cmath>

#include "gvdx/grid/cell_loops.h"

namespace gvdx {
namespace {

// distance(a, b) <= radius_m, the box test first: a distance is at least either coordinate's
// difference, so the far entries, almost all of them, need no hypot. contains() is asked about
// every cell of every goal search (the detector's rejected filter), for each entry: hypot alone
// took 13 % of the CPU of the 100 m office's nearest run.
bool within(Point2 a, Point2 b, double radius_m) {
  return std::abs(a.x - b.x) <= radius_m && std::abs(a.y - b.y) <= radius_m &&
         distance(a, b) <= radius_m;
}

}  // namespace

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
    if (!within(e.goal, goal, radius_m_)) continue;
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
    if (!e.active || !within(e.goal, p, radius_m_)) continue;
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
    if (e.active && e.strikes >= max_strikes_ && within(e.goal, p, radius_m_)) return true;
  return false;
}

}  // namespace gvdx
