#include "gvdx/gvd/thinning.h"

#include <array>
#include <cstring>

namespace gvdx {

namespace {

constexpr int kDx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr int kDy[8] = {0, 1, 1, 1, 0, -1, -1, -1};

// Simple (8-connected foreground, 4-connected background: Yokoi's connectivity number == 1) and
// not an end point (at least two neighbours): deleting such a cell keeps the topology.
struct DeletableTable {
  std::array<std::uint8_t, 256> deletable{};
  DeletableTable() {
    for (int m = 0; m < 256; ++m) {
      auto xb = [&](int k) { return 1 - ((m >> (k & 7)) & 1); };  // complement, x1 = bit 0
      int n8 = 0;
      for (int k = 0; k < 8; k += 2) n8 += xb(k) - xb(k) * xb(k + 1) * xb(k + 2);
      deletable[std::size_t(m)] = std::uint8_t(n8 == 1 && __builtin_popcount(unsigned(m)) >= 2);
    }
  }
};
const DeletableTable kDeletable;

}  // namespace

std::size_t thinSubfields(std::uint8_t* b, int bw, int bh, int ox, int oy, int passes) {
  // One list per subfield, interior cells (all 8 neighbours inside the buffer: no bounds test)
  // apart from the cells on the buffer's edge. The order within a subfield does not matter (its
  // cells are never 8-adjacent).
  thread_local std::vector<std::int32_t> inner[4], edge[4];
  for (auto& l : inner) l.clear();
  for (auto& l : edge) l.clear();
  for (int by = 0; by < bh; ++by) {
    const std::uint8_t* row = b + std::size_t(by) * std::size_t(bw);
    const bool edge_row = by == 0 || by + 1 == bh;
    auto add = [&](int bx) {
      const int sub = ((ox + bx) & 1) + 2 * ((oy + by) & 1);
      (edge_row || bx == 0 || bx + 1 == bw ? edge : inner)[sub].push_back(by * bw + bx);
    };
    int bx = 0;
    for (; bx + 8 <= bw; bx += 8) {  // the candidates are sparse: visit the set bytes only
      std::uint64_t word;            // (bytes are 0 or 1: one bit each)
      std::memcpy(&word, row + bx, 8);
      for (; word; word &= word - 1) add(bx + (__builtin_ctzll(word) >> 3));
    }
    for (; bx < bw; ++bx)
      if (row[bx]) add(bx);
  }
  std::int32_t off[8];
  for (int k = 0; k < 8; ++k) off[k] = kDx[k] + kDy[k] * bw;
  auto innerMask = [&](std::int32_t bi) {
    unsigned m = 0;
    for (int k = 0; k < 8; ++k) m |= unsigned(b[bi + off[k]]) << k;
    return m;
  };
  auto edgeMask = [&](std::int32_t bi) {
    const int bx = bi % bw, by = bi / bw;
    unsigned m = 0;
    for (int k = 0; k < 8; ++k) {
      const int nx = bx + kDx[k], ny = by + kDy[k];
      if (nx >= 0 && ny >= 0 && nx < bw && ny < bh) m |= unsigned(b[ny * bw + nx]) << k;
    }
    return m;
  };
  // Without branches: whether a cell goes is data-dependent (a test would mispredict). Writing
  // b[bi] and list[keep] unconditionally is safe: b[bi] is 1 until now, keep <= the index read.
  auto sweep = [&](std::vector<std::int32_t>& list, auto&& mask_of) {
    std::size_t keep = 0;
    std::int32_t* l = list.data();
    const std::size_t n = list.size();
    for (std::size_t k = 0; k < n; ++k) {
      const std::int32_t bi = l[k];
      const std::uint8_t del = kDeletable.deletable[mask_of(bi)];
      b[bi] = std::uint8_t(del ^ 1);
      l[keep] = bi;
      keep += del ^ 1u;
    }
    list.resize(keep);
    return n - keep;
  };
  std::size_t total = 0;
  for (int pass = 0; pass < passes; ++pass) {
    std::size_t deleted = 0;
    for (int sub = 0; sub < 4; ++sub)
      deleted += sweep(inner[sub], innerMask) + sweep(edge[sub], edgeMask);
    total += deleted;
    if (deleted == 0) break;  // a pass that deletes nothing: later passes would not either
  }
  return total;
}

}  // namespace gvdx
