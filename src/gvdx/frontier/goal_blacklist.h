#pragma once
// Goals that failed, and frontiers whose goal was reached without clearing them, are not chosen
// again until the map around them changes: an entry remembers how many cells near the goal were
// known when it was added and lapses once that count differs. After max_strikes entries at the
// same place it never lapses, so nothing is retried forever.
//
// A failed goal blocks every goal near it (the place cannot be reached). A reached but
// unresolved frontier blocks only frontiers near both its goal and its centroid, so that other
// frontiers observed from the same spot stay available.

#include <optional>
#include <vector>

#include "gvdx/grid/occupancy_grid.h"

namespace gvdx {

class GoalBlacklist {
 public:
  explicit GoalBlacklist(double radius_m = 0.5, int max_strikes = 3)
      : radius_m_(radius_m), max_strikes_(max_strikes) {}

  /// A goal that could not be reached.
  void addFailedGoal(const OccupancyGrid& map, Point2 goal);
  /// A frontier (goal and centroid) that stayed a frontier when its goal was reached.
  void addUnresolvedFrontier(const OccupancyGrid& map, Point2 goal, Point2 centroid);
  /// Whether a frontier with this goal and centroid is blocked. Entries whose surroundings
  /// changed lapse.
  bool contains(const OccupancyGrid& map, Point2 goal, Point2 centroid);
  void clear() { entries_.clear(); }
  /// Number of places ever blacklisted (live or lapsed).
  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    Point2 goal;
    std::optional<Point2> centroid;  // set for an unresolved frontier
    int known_cells;
    int strikes;
    bool active;
  };
  void add(const OccupancyGrid& map, Point2 goal, std::optional<Point2> centroid);
  int knownCellsAround(const OccupancyGrid& map, Point2 p) const;

  double radius_m_;
  int max_strikes_;
  std::vector<Entry> entries_;
};

}  // namespace gvdx
