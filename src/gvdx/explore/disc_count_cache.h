#pragma once
// Algorithm 1's disc counts kept between extractions (heuristic_frontiers.h).
//
// Every decision the global extraction needs the unknown boundary cells in the disc of every
// GVD node: on a 200 m building some 60,000 discs, almost all of them in parts of the map that
// have not changed since the last decision. The cache keeps each node's count and mean, and
// reads a disc again only when the map changed within the cells the count reads (the disc's
// square grown by the cell of the 4-neighbour test) since it was counted, or when the node's
// cell or radius changed. Changes are tracked in blocks of kBlockCells a side, so a change can
// make a nearby disc read again too, never a changed disc be missed. The counts are therefore
// exactly countBoundaryUnknown's, and the frontiers exactly those of reading every disc.
//
// Counts are kept by the node's index in the graph (a slot). An index the graph has given to
// another node (a graph update moves its last node into a removed node's place) holds another
// cell: that node's disc is counted again.
//
// The global extraction does not even look at every node (countedNodes): each block lists the
// slots whose counts read it, so that the nodes to look at again are those the graph wrote
// since the last extraction (GvdGraph::writtenNodes) and those listed in the blocks the map
// changed in; the nodes whose discs hold unknown cells are kept in Algorithm 1's order
// (FusionRank), and the ones looked at again are sorted and merged in.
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

  /// A node whose disc holds unknown boundary cells, with their number and mean (where the
  /// node looks): what Algorithm 1 sorts and fuses.
  struct Counted {
    int node;
    int unknown;
    Point2 look_at;
  };

  /// The Gvd was updated with the cells of box (the map may differ only there).
  void changed(const GridGeometry& geometry, const CellBox& box);
  /// The Gvd was built anew: every disc is read again.
  void clear();
  /// countBoundaryUnknown(gvd, cell, radius_cells, margin_cells, mean_m), clear_inside; node is
  /// the graph index of the node at cell (any index >= 0 names a slot: it is kept there).
  int count(const Gvd& gvd, int node, Cell cell, double radius_cells, double margin_cells,
            Point2* mean_m);
  /// Every node of gvd's graph with a finite radius whose disc (its radius in cells, the
  /// margin) holds more than delta (>= 0) unknown boundary cells, with count()'s count and mean,
  /// in Algorithm 1's order (FusionRank).
  void countedNodes(const Gvd& gvd, double margin_cells, int delta, std::vector<Counted>& out);
  /// The slots that hold a count.
  std::size_t size() const { return size_; }

 private:
  struct Entry {
    std::int64_t key = -1;  // the node's cell index; -1: the slot holds no count
    double radius_cells = 0.0, margin_cells = 0.0;
    Point2 mean_m{};
    std::uint64_t revision = 0;  // revision_ when counted
    int unknown = 0;
    // The blocks of the cells the count read (inclusive; x0 > x1: none in the map).
    std::int32_t block_x0 = 0, block_y0 = 0, block_x1 = -1, block_y1 = -1;
    std::size_t blocks() const {
      return block_x1 < block_x0
                 ? 0
                 : std::size_t(block_x1 - block_x0 + 1) * std::size_t(block_y1 - block_y0 + 1);
    }
    bool reads(int block_x, int block_y) const {
      return block_x0 <= block_x && block_x <= block_x1 && block_y0 <= block_y &&
             block_y <= block_y1;
    }
  };
  void reset(const GridGeometry& geometry);
  /// Makes room for slot in the per-slot arrays.
  void holdSlot(std::size_t slot);
  bool changedSince(const Entry& e) const;
  /// fn(block index) for each block e read.
  template <class Fn>
  void forEachBlockOf(const Entry& e, Fn&& fn) const {
    for (int by = e.block_y0; by <= e.block_y1; ++by)
      for (int bx = e.block_x0; bx <= e.block_x1; ++bx)
        fn(std::size_t(by) * std::size_t(block_columns_) + std::size_t(bx));
  }
  /// Counts cell's disc into slot unless the slot holds that count as the map is now, and lists
  /// the slot in the blocks it read. Returns whether it counted. The cache is of gvd's geometry
  /// (count() and countedNodes() see to it once per call).
  bool bringUpToDate(const Gvd& gvd, int slot, Cell cell, double radius_cells, double margin_cells);
  /// bringUpToDate for graph node `node`, which joins the nodes looked at in this countedNodes.
  bool lookAgain(const Gvd& gvd, int node, double margin_cells);
  /// ranked_ without the nodes looked at again (and those gone), merged with those of them
  /// whose discs hold unknown cells.
  void rerank(const Gvd& gvd);
  /// The blocks the map changed in since the last countedNodes: their listed slots looked at.
  void lookInChangedBlocks(const Gvd& gvd, double margin_cells);
  /// Every slot listed again in the blocks its count read, once (the lists drop what is stale).
  void relistAll();

  GridGeometry geometry_;
  std::vector<std::uint64_t> stamps_;  // per block, row-major: the revision of its last change
  int block_columns_ = 0;
  std::uint64_t revision_ = 0;
  std::vector<Entry> entries_;  // by slot (node index)
  std::size_t size_ = 0;
  // Per block, the slots whose counts read it (and some that no longer do, or twice); and the
  // entries in all of them.
  std::vector<std::vector<std::int32_t>> block_slots_;
  std::size_t listed_ = 0;
  // The blocks the entries read, summed: listed_ without what is stale.
  std::size_t entry_blocks_ = 0;
  std::vector<std::int32_t> changed_blocks_;  // since the last countedNodes, each once
  std::vector<std::uint8_t> block_changed_;   // per block: in changed_blocks_
  std::vector<std::uint8_t> slot_seen_;       // per slot: scratch of lookInChangedBlocks
  // The nodes whose discs hold unknown cells, in Algorithm 1's order, for the graph of
  // synced_generation_ as of its writtenNodes()[0, synced_written_).
  struct Ranked {
    std::int32_t slot;
    FusionRank rank;
  };
  std::vector<Ranked> ranked_, reranked_, fresh_;  // fresh_: rerank()'s scratch
  std::vector<std::int32_t> block_scratch_;        // lookInChangedBlocks()'s
  // The slots to rank afresh at the next countedNodes, each once: those it looks at, and those
  // count() counted again since the last (perhaps for another cell or margin).
  std::vector<std::int32_t> looked_at_;
  std::vector<std::uint8_t> slot_looked_;  // per slot: in looked_at_
  std::uint64_t synced_generation_ = 0;    // 0: no countedNodes since the last clear()
  std::size_t synced_written_ = 0;
  double synced_margin_cells_ = 0.0;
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
