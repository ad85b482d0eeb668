#include "gvdx/explore/disc_count_cache.h"

#include <algorithm>
#include <cmath>

namespace gvdx {

void DiscCountCache::reset(const GridGeometry& geometry) {
  geometry_ = geometry;
  block_columns_ = (geometry.width() + kBlockCells - 1) / kBlockCells;
  const int rows = (geometry.height() + kBlockCells - 1) / kBlockCells;
  const std::size_t blocks = std::size_t(block_columns_) * std::size_t(std::max(0, rows));
  stamps_.assign(blocks, revision_);
  block_slots_.assign(blocks, {});
  block_changed_.assign(blocks, 0);
  changed_blocks_.clear();
  clear();
}

void DiscCountCache::changed(const GridGeometry& geometry, const CellBox& box) {
  if (!(geometry == geometry_)) reset(geometry);
  const CellBox b = box.clippedTo(geometry_);
  if (b.empty()) return;
  ++revision_;
  for (int by = b.y0 / kBlockCells; by <= (b.y1 - 1) / kBlockCells; ++by)
    for (int bx = b.x0 / kBlockCells; bx <= (b.x1 - 1) / kBlockCells; ++bx) {
      const std::size_t block = std::size_t(by) * std::size_t(block_columns_) + std::size_t(bx);
      stamps_[block] = revision_;
      if (!block_changed_[block]) changed_blocks_.push_back(std::int32_t(block));
      block_changed_[block] = 1;
    }
}

void DiscCountCache::clear() {
  entries_.clear();
  size_ = 0;
  for (std::vector<std::int32_t>& slots : block_slots_) slots.clear();
  listed_ = entry_blocks_ = 0;
  ranked_.clear();
  looked_at_.clear();
  slot_looked_.clear();
  slot_seen_.clear();
  synced_generation_ = 0;
}

void DiscCountCache::holdSlot(std::size_t slot) {
  if (slot < entries_.size()) return;
  entries_.resize(slot + 1);
  slot_looked_.resize(slot + 1, 0);
  slot_seen_.resize(slot + 1, 0);
}

bool DiscCountCache::changedSince(const Entry& e) const {
  for (int by = e.block_y0; by <= e.block_y1; ++by) {
    const std::uint64_t* row = stamps_.data() + std::size_t(by) * std::size_t(block_columns_);
    for (int bx = e.block_x0; bx <= e.block_x1; ++bx)
      if (row[bx] > e.revision) return true;
  }
  return false;
}

bool DiscCountCache::bringUpToDate(const Gvd& gvd, int slot, Cell cell, double radius_cells,
                                   double margin_cells) {
  const auto s = std::size_t(slot);
  holdSlot(s);
  Entry& e = entries_[s];
  const auto key = std::int64_t(geometry_.index(cell));
  if (e.key == key && e.radius_cells == radius_cells && e.margin_cells == margin_cells &&
      !changedSince(e))
    return false;
  size_ += e.key < 0;
  if (e.key >= 0) entry_blocks_ -= e.blocks();
  e.key = key;
  // The cells countBoundaryUnknown reads: the disc's square and the 4-neighbours around it.
  const int reach = int(std::ceil(std::max(0.0, radius_cells) + std::max(0.0, margin_cells))) + 1;
  const CellBox read =
      CellBox{cell.x - reach, cell.y - reach, cell.x + reach + 1, cell.y + reach + 1}.clippedTo(
          geometry_);
  e.block_x0 = read.x0 / kBlockCells;
  e.block_y0 = read.y0 / kBlockCells;
  e.block_x1 = read.empty() ? -1 : (read.x1 - 1) / kBlockCells;
  e.block_y1 = read.empty() ? -1 : (read.y1 - 1) / kBlockCells;
  e.radius_cells = radius_cells;
  e.margin_cells = margin_cells;
  e.mean_m = {};
  e.unknown = countBoundaryUnknown(gvd, cell, radius_cells, margin_cells, &e.mean_m);
  e.revision = revision_;
  forEachBlockOf(e, [&](std::size_t b) { block_slots_[b].push_back(slot); });
  listed_ += e.blocks();
  entry_blocks_ += e.blocks();
  return true;
}

int DiscCountCache::count(const Gvd& gvd, int node, Cell cell, double radius_cells,
                          double margin_cells, Point2* mean_m) {
  if (!(gvd.geometry() == geometry_)) reset(gvd.geometry());
  if (bringUpToDate(gvd, node, cell, radius_cells, margin_cells) &&
      !slot_looked_[std::size_t(node)]) {
    looked_at_.push_back(node);  // the next countedNodes ranks it afresh, from its own count
    slot_looked_[std::size_t(node)] = 1;
  }
  const Entry& e = entries_[std::size_t(node)];
  if (mean_m && e.unknown > 0) *mean_m = e.mean_m;  // as countBoundaryUnknown: only with cells
  return e.unknown;
}

bool DiscCountCache::lookAgain(const Gvd& gvd, int node, double margin_cells) {
  const auto s = std::size_t(node);
  holdSlot(s);
  if (!slot_looked_[s]) looked_at_.push_back(node);
  slot_looked_[s] = 1;
  const GvdNode& n = gvd.graph().nodes()[s];
  if (!std::isfinite(n.radius_m)) return false;  // no disc: the extraction leaves the node out
  return bringUpToDate(gvd, node, n.cell, n.radius_m / gvd.geometry().resolution(), margin_cells);
}

void DiscCountCache::rerank(const Gvd& gvd) {
  const std::vector<GvdNode>& all = gvd.graph().nodes();
  std::vector<Ranked>& fresh = fresh_;
  fresh.clear();
  for (const std::int32_t slot : looked_at_) {
    const auto s = std::size_t(slot);
    if (s >= all.size()) continue;  // a slot count() used, past the graph's nodes
    const GvdNode& n = all[s];
    if (entries_[s].unknown > 0 && std::isfinite(n.radius_m))
      fresh.push_back({slot, {n.radius_m, entries_[s].unknown, geometry_.index(n.cell)}});
  }
  const auto before = [](const Ranked& a, const Ranked& b) { return fusedBefore(a.rank, b.rank); };
  std::sort(fresh.begin(), fresh.end(), before);
  reranked_.clear();
  auto f = fresh.begin();
  for (const Ranked& r : ranked_) {
    const auto s = std::size_t(r.slot);
    if (s >= all.size() || slot_looked_[s]) continue;  // gone, or ranked afresh
    for (; f != fresh.end() && before(*f, r); ++f) reranked_.push_back(*f);
    reranked_.push_back(r);
  }
  reranked_.insert(reranked_.end(), f, fresh.end());
  ranked_.swap(reranked_);
  for (const std::int32_t slot : looked_at_) slot_looked_[std::size_t(slot)] = 0;
  looked_at_.clear();
}

void DiscCountCache::lookInChangedBlocks(const Gvd& gvd, double margin_cells) {
  const auto nodes = std::int32_t(gvd.graph().nodeCount());
  std::vector<std::int32_t>& slots = block_scratch_;
  for (const std::int32_t block : changed_blocks_) {
    const auto b = std::size_t(block);
    block_changed_[b] = 0;
    slots.swap(block_slots_[b]);
    block_slots_[b].clear();
    listed_ -= slots.size();
    const int bx = block % block_columns_, by = block / block_columns_;
    for (const std::int32_t slot : slots) {
      const auto s = std::size_t(slot);
      if (slot_seen_[s] || entries_[s].key < 0 || !entries_[s].reads(bx, by)) continue;  // stale
      slot_seen_[s] = 1;
      // Counted again, the slot is listed in the blocks it read; else it stays listed here.
      // Slots past the graph's nodes keep their counts (and listings) for a node to come.
      const bool counted = slot < nodes && lookAgain(gvd, slot, margin_cells);
      if (!counted) {
        block_slots_[b].push_back(slot);
        ++listed_;
      }
    }
    for (const std::int32_t slot : slots) slot_seen_[std::size_t(slot)] = 0;
  }
  changed_blocks_.clear();
}

void DiscCountCache::relistAll() {
  for (std::vector<std::int32_t>& slots : block_slots_) slots.clear();
  listed_ = 0;
  for (std::size_t s = 0; s < entries_.size(); ++s) {
    const Entry& e = entries_[s];
    if (e.key < 0) continue;
    forEachBlockOf(e, [&](std::size_t b) { block_slots_[b].push_back(std::int32_t(s)); });
    listed_ += e.blocks();
  }
}

void DiscCountCache::countedNodes(const Gvd& gvd, double margin_cells, int delta,
                                  std::vector<Counted>& out) {
  out.clear();
  if (!(gvd.geometry() == geometry_)) reset(gvd.geometry());
  const GvdGraph& graph = gvd.graph();
  const auto nodes = int(graph.nodeCount());
  const std::span<const int> written = graph.writtenNodes();
  if (synced_generation_ != graph.generation() || synced_margin_cells_ != margin_cells) {
    for (const std::int32_t block : changed_blocks_) block_changed_[std::size_t(block)] = 0;
    changed_blocks_.clear();
    for (const std::int32_t slot : looked_at_) slot_looked_[std::size_t(slot)] = 0;
    looked_at_.clear();
    ranked_.clear();
    for (int i = 0; i < nodes; ++i) lookAgain(gvd, i, margin_cells);
  } else {
    // The slots count() counted again: each brought back to its node's count.
    for (std::size_t k = 0, recounted = looked_at_.size(); k < recounted; ++k)
      if (looked_at_[k] < nodes) lookAgain(gvd, looked_at_[k], margin_cells);
    for (std::size_t k = synced_written_; k < written.size(); ++k)
      if (written[k] < nodes) lookAgain(gvd, written[k], margin_cells);
    lookInChangedBlocks(gvd, margin_cells);
  }
  rerank(gvd);
  synced_generation_ = graph.generation();
  synced_written_ = written.size();
  synced_margin_cells_ = margin_cells;
  // Stale listings pile up where the map stays the same (slots that went to nodes elsewhere).
  if (listed_ > 2 * entry_blocks_ + 4096) relistAll();
  for (const Ranked& r : ranked_) {
    const Entry& e = entries_[std::size_t(r.slot)];
    if (e.unknown > delta) out.push_back({r.slot, e.unknown, e.mean_m});
  }
}

}  // namespace gvdx
