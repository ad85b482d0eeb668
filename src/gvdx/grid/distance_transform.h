#pragma once
// Exact squared Euclidean distance transform (Felzenszwalb and Huttenlocher 2012), in cells,
// from every cell centre to the nearest cell centre marked as a source. Linear time.

#include <cstdint>
#include <vector>

#include "gvdx/grid/geometry.h"

namespace gvdx {

/// sources[i] != 0 marks a source cell. Returns squared distances in cells^2 (as float);
/// with no source at all every value is +infinity.
std::vector<float> squaredDistanceTransform(const GridGeometry& g,
                                            const std::vector<std::uint8_t>& sources);
/// The same into out, reusing its memory: callers that transform every decision avoid
/// reallocating (and page-faulting in) a fresh map-sized buffer each time.
void squaredDistanceTransform(const GridGeometry& g, const std::vector<std::uint8_t>& sources,
                              std::vector<float>& out);

}  // namespace gvdx
