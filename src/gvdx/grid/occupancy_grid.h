#pragma once
// The occupancy grid every component reads: int8 cells as in nav_msgs/OccupancyGrid
// (-1 unknown, 0..100 occupancy probability in percent).

#include <cstdint>
#include <vector>

#include "gvdx/grid/geometry.h"

namespace gvdx {

inline constexpr std::int8_t kUnknown = -1;
inline constexpr std::int8_t kFree = 0;
inline constexpr std::int8_t kOccupied = 100;

enum class CellState : std::uint8_t { kFree, kOccupied, kUnknown };

/// How cell values map to states. The defaults read trinary maps exactly and probability maps
/// (SLAM output, 0..100) the way map_server's own thresholds do (occupied >= 65, free <= 19).
struct OccupancyThresholds {
  int occupied_min = 65;
  int free_max = 19;
  CellState classify(std::int8_t v) const {
    if (v < 0) return CellState::kUnknown;
    if (v >= occupied_min) return CellState::kOccupied;
    if (v <= free_max) return CellState::kFree;
    return CellState::kUnknown;
  }
  friend bool operator==(const OccupancyThresholds&, const OccupancyThresholds&) = default;
};

class OccupancyGrid {
 public:
  OccupancyGrid() = default;
  explicit OccupancyGrid(const GridGeometry& geometry, std::int8_t fill = kUnknown)
      : geometry_(geometry), cells_(geometry.cellCount(), fill) {}

  const GridGeometry& geometry() const { return geometry_; }
  int width() const { return geometry_.width(); }
  int height() const { return geometry_.height(); }

  std::int8_t at(Cell c) const { return cells_[geometry_.index(c)]; }
  std::int8_t& at(Cell c) { return cells_[geometry_.index(c)]; }
  std::int8_t operator[](std::size_t i) const { return cells_[i]; }
  std::int8_t& operator[](std::size_t i) { return cells_[i]; }
  const std::vector<std::int8_t>& data() const { return cells_; }
  std::vector<std::int8_t>& data() { return cells_; }

  bool isFree(Cell c, const OccupancyThresholds& t = {}) const {
    return t.classify(at(c)) == CellState::kFree;
  }
  bool isOccupied(Cell c, const OccupancyThresholds& t = {}) const {
    return t.classify(at(c)) == CellState::kOccupied;
  }
  bool isUnknown(Cell c, const OccupancyThresholds& t = {}) const {
    return t.classify(at(c)) == CellState::kUnknown;
  }

  /// Cells that are free or occupied (a full pass over the grid).
  std::size_t knownCellCount(const OccupancyThresholds& t = {}) const {
    std::size_t known = 0;
    for (std::int8_t v : cells_) known += t.classify(v) != CellState::kUnknown;
    return known;
  }

  friend bool operator==(const OccupancyGrid&, const OccupancyGrid&) = default;

 private:
  GridGeometry geometry_;
  std::vector<std::int8_t> cells_;
};

}  // namespace gvdx
