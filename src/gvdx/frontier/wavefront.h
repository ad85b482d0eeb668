#pragma once
// Classic frontiers (Yamauchi 1997) found by a wavefront from the robot (Keidar and Kaminka's
// WFD): free cells with an unknown 4-neighbour, reachable from the robot through known free
// space, grouped 8-connected. Each frontier gets a goal: the cell nearest to it that the robot
// can stand on (known free, clearance >= the inflation radius from occupied and unknown cells)
// and reach from its own cell; failing that, a reachable cell with that clearance from occupied
// cells only (a room seen through a narrow door, standing.h). Goals therefore never lie inside
// or beside a known wall.

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "gvdx/common/options.h"
#include "gvdx/frontier/frontier_rule.h"
#include "gvdx/frontier/standing.h"
#include "gvdx/grid/geometry.h"
#include "gvdx/grid/occupancy_grid.h"

namespace gvdx {

struct FrontierOptions {
  double min_size_m = 0.3;  ///< frontiers shorter than this (cells x resolution) are noise
  double goal_search_radius_m = 1.0;  ///< how far from the frontier a standing cell may be
  /// A frontier onto an unknown region closed by known cells within the map, of at most this
  /// area, is none (enclosed_unknown.h). 0: every frontier counts, as in explore_lite.
  double max_enclosed_unknown_m2 = 0.0;
  /// A search of a map of 2^16 cells or more computes the standing map and the flood from the
  /// robot on this many threads (1 or 2: the two are independent, the result the same either
  /// way; on smaller maps a thread's start costs more than it saves).
  int search_threads = 2;
  void visit(OptionVisitor& v);
};

struct Frontier {
  std::vector<Cell> cells;
  Cell goal;                    ///< where the robot should stand to observe it
  Point2 goal_m;                ///< the same in world metres (cell centre)
  Point2 centroid_m;            ///< mean of the cells
  double min_distance_m = 0.0;  ///< Euclidean distance from the robot to the nearest cell
  double size_m = 0.0;          ///< cell count x resolution, as explore_lite measures size
};

class WavefrontFrontierDetector {
 public:
  WavefrontFrontierDetector(Footprint footprint, FrontierOptions options)
      : footprint_(footprint), options_(options) {}

  /// Goals (world positions) the caller will not go to, such as blacklisted ones.
  using GoalFilter = std::function<bool(Point2)>;

  /// All frontiers reachable from robot, each with a reachable goal. A goal that rejected
  /// refuses is passed over for the next one; only when every candidate is refused does a
  /// frontier keep its nearest goal (so the caller's retry rules still see it).
  std::vector<Frontier> detect(const OccupancyGrid& map, Point2 robot,
                               const GoalFilter& rejected = {});
  /// The same with frontiers from min_size_m up instead of the options' min_size_m; with
  /// sq_distances_to_not_free, the standing map reads them (StandingMap::compute).
  std::vector<Frontier> detect(const OccupancyGrid& map, Point2 robot, const GoalFilter& rejected,
                               double min_size_m,
                               const std::vector<std::int32_t>* sq_distances_to_not_free = nullptr);
  const FrontierOptions& options() const { return options_; }

  /// The breadth-first step count (8-connected, every step 1) from the robot's cell to cell
  /// through the free cells of the last detect()'s map, +inf where the flood did not reach (or
  /// off the map): the flood that found the frontiers counted them. Valid until the next
  /// detect().
  float steps(Cell cell) const;

  /// The cells of the frontiers the last detect() gave no goal (nowhere to stand within
  /// goal_search_radius_m: seen through a gap the robot does not fit), and the standing map it
  /// computed; both valid until the next detect().
  const std::vector<std::vector<Cell>>& unstandable() const { return unstandable_; }
  const StandingMap& standing() const { return standing_; }

  /// Whether cell is free and has an unknown 4-neighbour.
  static bool isFrontierCell(const OccupancyGrid& map, Cell cell);

 private:
  Footprint footprint_;
  FrontierOptions options_;
  StandingMap standing_;  // reachable from the robot and safe to stand on
  /// The frontier cells connected to robot through known free space, in the order of
  /// floodCells from robot (first in, first out, kNeighbours8's order), into frontier_cells_;
  /// the reached cells stay in queue_, by step count (level_ends_).
  void floodFromRobot(const OccupancyGrid& map, Cell robot);

  // The scan of the map and robot cell last detected on: the standing map, frontier_cells_,
  // queue_ and level_ends_ depend on nothing else, so a detect() on the same map from the same cell
  // (the fallback's and the last look's searches in one decision) reuses them.
  OccupancyGrid scanned_map_;
  Cell scanned_robot_{-1, -1};
  std::vector<Cell> frontier_cells_;
  std::vector<std::int32_t> marks_;      // frontier-group flood marks
  std::vector<std::uint8_t> padded_;     // floodFromRobot: cell classes with a border
  std::vector<std::int32_t> queue_;      // floodFromRobot: padded indices
  std::vector<std::size_t> level_ends_;  // floodFromRobot: where each step count's cells end
  // steps()'s counts per padded cell, filled on its first call after a scan: the callers ask
  // for a few cells (the frontiers' goals), so the counts stay padded, read by padded index.
  mutable std::vector<float> padded_steps_;
  mutable bool steps_valid_ = false;
  std::vector<std::vector<Cell>> unstandable_;
};

}  // namespace gvdx
