#pragma once
// Algorithm 1's disc counts kept between extractions (heuristic_frontiers.h).
//
// Every decision the global extraction counts the unknown boundary cells in the disc of every
// GVD node: on a 100 m building tens of thousands of discs, almost all of them in parts of the
// map that have not changed since the last decision. The cache keeps each node cell's count and
// mean, and reads a disc again only when the map changed within the cells the count reads (the
// disc's square grown by the cell of the 4-neighbour test) since it was counted, or when the
// node's radius changed. Changes are tracked in blocks of kBlockCells a side, so a change can
// make a nearby disc read again too, never a changed disc be missed. The counts are therefore
// exactly countBoundaryUnknown's, and the frontiers exactly those of reading every disc.
//
// The owner reports every change of what the Gvd reads: changed(box) after each Gvd::update
// with that box, clear() after each Gvd::build. One cache serves one Gvd.

#include <cstdint>
#include <vector>

#include "gvdx/explore/heuristic_frontiers.h"

namespace gvdx {

class DiscCountCache {
 public:
  static constexpr int kBlockCells = 16;
  /// Counts kept but not read for this many extractions (nextUse) are dropped.
  static constexpr std::uint32_t kForgetAfterUses = 64;

  /// The Gvd was updated with the cells of box (the map may differ only there).
  void changed(const GridGeometry& geometry, const CellBox& box);
  /// The Gvd was built anew: every disc is read again.
  void clear();
  /// countBoundaryUnknown(gvd, cell, radius_cells, margin_cells, mean_m), clear_inside.
  int count(const Gvd& gvd, Cell cell, double radius_cells, double margin_cells, Point2* mean_m);
  /// A hint that count() of cell follows soon: starts loading its slot, so that a loop over
  /// the nodes of the whole map waits for one slot's miss at a time no longer (no effect on
  /// any count).
  void prefetch(Cell cell) const;
  /// Once per extraction: drops the counts not read for kForgetAfterUses extractions.
  void nextUse();
  std::size_t size() const { return size_; }

 private:
  // One slot of the open-addressing table: a whole entry in one cache line, so that a lookup
  // (a node of the whole map at every decision) costs one miss, where std::unordered_map's
  // bucket, the node before and the node cost three (perf of the 200 m office's gvd run: 16 %
  // of the CPU in count(), almost all of it in those loads).
  struct alignas(64) Entry {
    std::uint64_t key = 0;  // node cell index + 1; 0: the slot is empty
    double radius_cells = 0.0, margin_cells = 0.0;
    Point2 mean_m{};
    std::uint64_t revision = 0;  // revision_ when counted
    int unknown = 0;
    std::uint32_t used = 0;  // use_ when last read
  };
  void reset(const GridGeometry& geometry);
  bool changedSince(const CellBox& box, std::uint64_t revision) const;
  /// The slot of key, or the empty slot where it goes (linear probing).
  Entry& slotOf(std::uint64_t key);
  /// A node cell's key: its index + 1 (0 marks an empty slot).
  std::uint64_t keyOf(Cell cell) const { return std::uint64_t(geometry_.index(cell)) + 1; }
  /// Makes room for one more entry: the table stays at most half full.
  void reserveOne();
  /// The table rebuilt at capacity slots with the entries keep() accepts.
  template <class Keep>
  void rehash(std::size_t capacity, Keep&& keep);

  GridGeometry geometry_;
  std::vector<std::uint64_t> stamps_;  // per block, row-major: the revision of its last change
  int block_columns_ = 0;
  std::uint64_t revision_ = 0;
  std::vector<Entry> entries_;  // a power of two slots, or none
  std::size_t size_ = 0;        // the slots in use
  std::uint32_t use_ = 0;
};

/// fuseHeuristicFrontiers, localHeuristicFrontiers and globalHeuristicFrontiers with the disc
/// counts read through cache: the same frontiers.
std::vector<HeuristicFrontier> fuseHeuristicFrontiers(const Gvd& gvd, const std::vector<int>& nodes,
                                                      const HeuristicFrontierOptions& options,
                                                      DiscCountCache& cache);
std::vector<HeuristicFrontier> localHeuristicFrontiers(const Gvd& gvd, Point2 centre,
                                                       double window_m,
                                                       const HeuristicFrontierOptions& options,
                                                       DiscCountCache& cache);
std::vector<HeuristicFrontier> globalHeuristicFrontiers(const Gvd& gvd,
                                                        const HeuristicFrontierOptions& options,
                                                        DiscCountCache& cache);

}  // namespace gvdx
