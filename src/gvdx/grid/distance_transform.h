#pragma once
// Exact squared Euclidean distance transform, in cells, from every cell centre to the nearest
// cell centre marked as a source (linear time: feature_transform.h, the one transform gvdx has,
// without its nearest-obstacle features), and the clearance built on it.

#include <cstdint>
#include <vector>

#include "gvdx/grid/geometry.h"
#include "gvdx/grid/occupancy_grid.h"

namespace gvdx {

/// sources[i] != 0 marks a source cell. Returns squared distances in cells^2 (as float);
/// with no source at all every value is +infinity.
std::vector<float> squaredDistanceTransform(const GridGeometry& g,
                                            const std::vector<std::uint8_t>& sources);
/// The same into out, reusing its memory: callers that transform every decision avoid
/// reallocating (and page-faulting in) a fresh map-sized buffer each time.
void squaredDistanceTransform(const GridGeometry& g, const std::vector<std::uint8_t>& sources,
                              std::vector<float>& out);

/// Distance in cells from each cell centre to the nearest blocked cell centre, where the map
/// edge blocks too (a cell's clearance never exceeds its distance to the edge); 0 in blocked
/// cells.
std::vector<float> clearanceCells(const GridGeometry& g, const std::vector<std::uint8_t>& blocked);

/// The free cell of largest clearance from anything not free (the first such cell in row-major
/// order on ties), as a pose with yaw 0: the default start on a plain map. Throws InputError if
/// the map has no free cell.
Pose2 largestClearancePose(const OccupancyGrid& map);

}  // namespace gvdx
