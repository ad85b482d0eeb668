#pragma once
// Goals that failed (or were reached without clearing their frontier) are not chosen again
// until the map around them changes: an entry remembers how many cells near the goal were
// known when it was added and lapses once that count differs. After max_strikes entries at the
// same place it never lapses, so a goal that keeps failing is not retried forever.

#include <vector>

#include "gvdx/grid/occupancy_grid.h"

namespace gvdx {

class GoalBlacklist {
 public:
  explicit GoalBlacklist(double radius_m = 0.5, int max_strikes = 3)
      : radius_m_(radius_m), max_strikes_(max_strikes) {}

  void add(const OccupancyGrid& map, Point2 goal);
  /// Whether p lies within radius of a live entry. Entries whose surroundings changed lapse.
  bool contains(const OccupancyGrid& map, Point2 p);
  /// Whether p lies within radius of an entry that has been given up for good (max_strikes).
  bool permanentlyContains(Point2 p) const;
  void clear() { entries_.clear(); }
  /// Number of places ever blacklisted (live or lapsed).
  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    Point2 goal;
    int known_cells;
    int strikes;
    bool active;
  };
  int knownCellsAround(const OccupancyGrid& map, Point2 p) const;

  double radius_m_;
  int max_strikes_;
  std::vector<Entry> entries_;
};

}  // namespace gvdx
