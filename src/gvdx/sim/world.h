#pragma once
// The ground truth the simulator senses and collides with. Cells that are not free in the
// ground-truth map (occupied or unknown) block the laser and the robot; everything outside the
// map blocks too.

#include <cstdint>
#include <vector>

#include "gvdx/grid/occupancy_grid.h"

namespace gvdx {

class World {
 public:
  explicit World(const OccupancyGrid& truth);

  const GridGeometry& geometry() const { return geometry_; }
  bool blocked(Cell c) const { return !geometry_.contains(c) || blocked_[geometry_.index(c)]; }
  /// Distance in cells from c's centre to the nearest blocked cell centre (0 in a blocked cell).
  float clearanceCells(Cell c) const { return clearance_[geometry_.index(c)]; }
  /// Blocked cells with a one-cell blocked border around the map, so that ray walks need no
  /// bounds checks: cell (x, y) is at (y + 1) * paddedWidth() + x + 1.
  const std::vector<std::uint8_t>& paddedBlocked() const { return padded_blocked_; }
  int paddedWidth() const { return geometry_.width() + 2; }
  /// Whether a disc at centre (world metres) overlaps any blocked cell: the exact test.
  bool discCollides(Point2 centre_m, double radius_m) const;

  /// Marks the ground-truth free cells 8-connected to start through free cells: the cells
  /// coverage counts (docs/simulator.md). Returns their number.
  std::size_t setCoverageStart(Point2 start_m);
  bool countsForCoverage(std::size_t index) const { return coverage_mask_[index] != 0; }
  std::size_t coverageCells() const { return coverage_cells_; }

 private:
  GridGeometry geometry_;
  std::vector<std::uint8_t> blocked_;
  std::vector<float> clearance_;
  std::vector<std::uint8_t> padded_blocked_;
  std::vector<std::uint8_t> coverage_mask_;
  std::size_t coverage_cells_ = 0;
};

}  // namespace gvdx
