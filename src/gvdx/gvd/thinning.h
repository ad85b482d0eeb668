#pragma once
// Topology-preserving thinning by 4 subfields (Golay/Preston): in each subiteration only cells with
// one parity of (x, y) may be deleted; no two of them are 8-adjacent, so deleting all simple ones
// at once is the same as deleting them one by one, which keeps the topology (8-connected diagram,
// 4-connected background). A cell is deleted when it is simple (Yokoi's 8-connectivity number is 1)
// and not an end point (>= 2 neighbours). Each subiteration moves information one cell, so after
// `passes` passes a cell depends only on its (4 * passes)-neighbourhood.

#include <cstdint>
#include <vector>

namespace gvdx {

/// Thins the 0/1 buffer (bw x bh, row-major) in place; (ox, oy) is the absolute position of its
/// first cell (parity is taken there, so a window gives the same result as the whole map).
/// Returns the number of cells deleted.
std::size_t thinSubfields(std::uint8_t* buf, int bw, int bh, int ox, int oy, int passes);

}  // namespace gvdx
