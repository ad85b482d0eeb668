#pragma once
// Where the robot can stand: known free cells at least the footprint's inflation radius from
// occupied and unknown cells, that it can reach from its own cell moving as the planner does.
// Every explorer snaps its goals to these cells, so that no goal lies inside or beside a wall or
// in a pocket the robot cannot enter.

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "gvdx/grid/geometry.h"
#include "gvdx/grid/occupancy_grid.h"

namespace gvdx {

/// The robot's footprint as the navigation sees it.
struct Footprint {
  double radius_m = 0.18;
  double inflation_m = 0.25;   ///< radius + planner margin: the clearance a goal needs
  bool margin_lethal = false;  ///< the planner's rule for the margin (traversability.h)
};

class StandingMap {
 public:
  /// Recomputes the standing cells of map for a robot at robot_m (see traversability.h for how
  /// a robot already inside the inflation gets out). sq_distances_to_not_free, when given, holds
  /// for every cell of map the squared distance (cells^2, centre to centre) to the nearest cell
  /// that is not free, as Gvd::sqDistances() keeps them for the same map with the same classes:
  /// read instead of computed (the same standing map, one distance transform less).
  void compute(const OccupancyGrid& map, const Footprint& footprint, Point2 robot_m,
               const std::vector<std::int32_t>* sq_distances_to_not_free = nullptr);

  bool standing(Cell c) const {
    return geometry_.contains(c) && (standing_[geometry_.index(c)] & kStanding);
  }
  bool standing(std::size_t index) const { return standing_[index] & kStanding; }
  /// Whether the robot's centre can get to cell c from its own cell (through known free cells
  /// it may pass, traversability.h), standing there or not.
  bool reachable(Cell c) const {
    return geometry_.contains(c) && (standing_[geometry_.index(c)] & kReachable);
  }

  /// The first standing cell a breadth-first search (8-connected) from seeds meets within
  /// max_steps steps, moving through free cells (and unknown ones too when through_unknown),
  /// never through occupied ones. Nothing if there is none.
  std::optional<Cell> nearest(const OccupancyGrid& map, const std::vector<Cell>& seeds,
                              int max_steps, bool through_unknown = false);

  /// A goal for a frontier, in one search through free cells from its cells: the first cell met
  /// of the best rank, in this order: standing and not rejected; beside unknown space and not
  /// rejected; standing; beside unknown space. "Beside unknown space" is a reachable free cell
  /// with the inflation radius of clearance from occupied cells only: what the robot saw of a
  /// room through a narrow door is a few rays wide, no cell of it that far from unknown, yet
  /// the robot can drive in and look. rejected (optional) refuses cells, such as blacklisted
  /// goals; a rejected cell is taken only when nothing else is left.
  std::optional<Cell> goal(const OccupancyGrid& map, const std::vector<Cell>& seeds, int max_steps,
                           const std::function<bool(Cell)>& rejected = {});

 private:
  bool startSearch(const OccupancyGrid& map);  // false: no map computed for this geometry
  static constexpr std::uint8_t kStanding = 1, kBesideUnknown = 2, kReachable = 4;  // bits
  GridGeometry geometry_;
  std::vector<std::uint8_t> standing_;
  std::vector<std::int32_t> marks_;
  // compute()'s scratch, kept between decisions so that it is not reallocated every time.
  std::vector<std::uint8_t> occupied_, not_free_, passable_;
  std::vector<float> d2_, d2_not_free_;
  std::vector<long> queue_;
  std::int32_t stamp_ = 0;
};

}  // namespace gvdx
