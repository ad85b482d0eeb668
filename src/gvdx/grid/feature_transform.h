#pragma once
// Exact Euclidean distance transform with a nearest-obstacle (feature) index, on a binary grid.
//
// Separable and linear time: a column pass finds, for every cell, the nearest obstacle cell in its
// column; a row pass (Meijster, Roerdink and Hesselink 2000) takes the lower envelope of the
// parabolas (x - q)^2 + g(q)^2 of each row. All arithmetic is integer, so the result is exact.
//
// Ties are broken canonically, so that the feature of a cell is a function of the obstacle set
// alone (not of the algorithm, the order of work, or which part of the map was recomputed): among
// all obstacle cells at the minimal distance, the one with the smallest column wins, and within
// that column the lower row. The incremental update relies on this to equal a rebuild exactly.

#include <cstdint>
#include <limits>
#include <vector>

namespace gvdx {

inline constexpr std::int32_t kNoObstacle = -1;
/// Squared distance of a cell when the grid has no obstacle cell at all.
inline constexpr std::int32_t kInfiniteSqDistance = std::numeric_limits<std::int32_t>::max();

/// Column pass over the whole grid: nearest_row[y * width + x] = row of the nearest obstacle cell
/// in column x (ties: the lower row), or kNoObstacle. obstacle is row-major, 1 = obstacle.
void nearestObstacleInColumns(const std::uint8_t* obstacle, int width, int height,
                              std::int32_t* nearest_row);

/// Recomputes the column pass of column x after the cells of rows [changed_lo, changed_hi] of that
/// column changed. Writes only rows whose value can have changed, calls on_changed(y) for each row
/// whose value did change, and returns nothing else.
template <class OnChanged>
void updateNearestObstacleInColumn(const std::uint8_t* obstacle, int width, int height, int x,
                                   int changed_lo, int changed_hi, std::int32_t* nearest_row,
                                   OnChanged&& on_changed);

/// Row pass for one row. nearest_row_of_row points at the row's slice of the column pass. Writes
/// sqdist (kInfiniteSqDistance where no obstacle exists) and the feature (fx, fy; kNoObstacle).
class RowPass {
 public:
  void run(const std::int32_t* nearest_row_of_row, int y, int width, std::int32_t* sqdist,
           std::int32_t* feature_x, std::int32_t* feature_y);

 private:
  std::vector<std::int32_t> s_;
  std::vector<std::int64_t> g2_;
};

/// The row passes of a whole grid, top to bottom: the same output as RowPass on every row, faster
/// where clearances are small (the common case of indoor maps, whose unknown space counts as
/// obstacle). The clearance of a cell is at most the clearance of the cell above it + 1 (distances
/// are 1-Lipschitz), so the previous row bounds how far, D, the nearest obstacle of each block of 8
/// cells can be along the row. The block then takes the minimum of (x - b)^2 + g(b)^2 over the
/// columns b in [x - D, x + D] directly, 8 cells at a time in 16-bit vector lanes (8 per SSE2
/// instruction), with no data-dependent branch, keeping the smallest column on ties exactly as
/// RowPass's canonical rule. A row whose bounds make the direct search dearer than the envelope
/// (large open space, D > 127, the first row, no obstacle at all) runs RowPass.
class BoundedRowPasses {
 public:
  void run(const std::int32_t* nearest_row, int width, int height, std::int32_t* sqdist,
           std::int32_t* feature_x, std::int32_t* feature_y);
  /// One row of an incremental update: row y of a width x height grid, whose column pass
  /// (nearest_row_of_row) changed only in columns [changed_lo, changed_hi], given the final
  /// squared distances of row y - 1 (sq_above; null for the first row). The row above bounds each
  /// block's reach as in run(), and a cell none of whose candidate columns changed keeps its value
  /// (its old nearest obstacle, at a squared distance below (reach + 1)^2, was inside its window
  /// too). So only the span of blocks whose windows meet the changed columns is computed, into
  /// [*x_begin, *x_end) of the width-long outputs, the same values as RowPass; the rest of the
  /// row is not written and keeps its old values. A span without bounds takes RowPass on the whole
  /// row (*x_begin = 0, *x_end = width).
  void runRow(const std::int32_t* nearest_row_of_row, const std::int32_t* sq_above, int y,
              int width, int height, int changed_lo, int changed_hi, std::int32_t* sqdist,
              std::int32_t* feature_x, std::int32_t* feature_y, int* x_begin, int* x_end);

 private:
  void preparePadding(std::size_t padded);

  RowPass envelope_;
  std::vector<std::int16_t> near_, far_;  // the row's columns, padded, in the two layouts
  std::vector<std::int32_t> block_max_;   // largest squared distance per block, row above
  std::vector<int> block_reach_;
};

/// The whole transform in one call (column pass, then every row).
void exactFeatureTransform(const std::uint8_t* obstacle, int width, int height,
                           std::vector<std::int32_t>& sqdist, std::vector<std::int32_t>& feature_x,
                           std::vector<std::int32_t>& feature_y);

// ---------------------------------------------------------------------------------------------

template <class OnChanged>
void updateNearestObstacleInColumn(const std::uint8_t* obstacle, int width, int height, int x,
                                   int changed_lo, int changed_hi, std::int32_t* nearest_row,
                                   OnChanged&& on_changed) {
  const auto at = [&](int y) { return std::size_t(y) * std::size_t(width) + std::size_t(x); };
  // Unchanged obstacles just outside the changed rows bound the rows that can change.
  int lo = changed_lo - 1;
  while (lo >= 0 && !obstacle[at(lo)]) --lo;
  int hi = changed_hi + 1;
  while (hi < height && !obstacle[at(hi)]) ++hi;
  // Forward: nearest obstacle at or below; store it temporarily (rows lo+1 .. hi-1).
  // Backward: nearest at or above, then choose (ties: lower row), exactly as the full pass.
  int below = lo;  // -1 when none
  thread_local std::vector<std::int32_t> tmp;
  const int n = hi - lo - 1;
  if (n <= 0) return;
  if (int(tmp.size()) < n) tmp.resize(std::size_t(n));
  for (int y = lo + 1; y < hi; ++y) {
    if (obstacle[at(y)]) below = y;
    tmp[std::size_t(y - lo - 1)] = below;
  }
  int above = hi < height ? hi : -1;
  for (int y = hi - 1; y > lo; --y) {
    if (obstacle[at(y)]) above = y;
    const int b = tmp[std::size_t(y - lo - 1)];
    int r;
    if (b < 0)
      r = above;
    else if (above < 0)
      r = b;
    else
      r = (y - b) <= (above - y) ? b : above;
    std::int32_t& slot = nearest_row[at(y)];
    if (slot != r) {
      slot = r;
      on_changed(y);
    }
  }
}

}  // namespace gvdx
