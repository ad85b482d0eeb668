#include "gvdx/explore/disc_count_cache.h"

#include <algorithm>
#include <cmath>

namespace gvdx {

namespace {

constexpr std::size_t kFirstCapacity = 1024;

// Fibonacci hashing: node cells along a corridor have neighbouring indices, which linear
// probing would pile into one run.
std::size_t slotHash(std::uint64_t key, std::size_t mask) {
  return std::size_t((key * 0x9E3779B97F4A7C15ULL) >> 32) & mask;
}

}  // namespace

void DiscCountCache::reset(const GridGeometry& geometry) {
  geometry_ = geometry;
  clear();
  block_columns_ = (geometry.width() + kBlockCells - 1) / kBlockCells;
  const int rows = (geometry.height() + kBlockCells - 1) / kBlockCells;
  stamps_.assign(std::size_t(block_columns_) * std::size_t(std::max(0, rows)), revision_);
}

void DiscCountCache::changed(const GridGeometry& geometry, const CellBox& box) {
  if (!(geometry == geometry_)) reset(geometry);
  const CellBox b = box.clippedTo(geometry_);
  if (b.empty()) return;
  ++revision_;
  for (int by = b.y0 / kBlockCells; by <= (b.y1 - 1) / kBlockCells; ++by)
    for (int bx = b.x0 / kBlockCells; bx <= (b.x1 - 1) / kBlockCells; ++bx)
      stamps_[std::size_t(by) * std::size_t(block_columns_) + std::size_t(bx)] = revision_;
}

void DiscCountCache::clear() {
  entries_.clear();
  size_ = 0;
}

DiscCountCache::Entry& DiscCountCache::slotOf(std::uint64_t key) {
  const std::size_t mask = entries_.size() - 1;
  for (std::size_t i = slotHash(key, mask);; i = (i + 1) & mask)
    if (entries_[i].key == key || entries_[i].key == 0) return entries_[i];
}

void DiscCountCache::prefetch(Cell cell) const {
  if (entries_.empty() || !geometry_.contains(cell)) return;
  __builtin_prefetch(&entries_[slotHash(keyOf(cell), entries_.size() - 1)]);
}

template <class Keep>
void DiscCountCache::rehash(std::size_t capacity, Keep&& keep) {
  std::vector<Entry> old(capacity);
  old.swap(entries_);
  size_ = 0;
  for (const Entry& e : old)
    if (e.key != 0 && keep(e)) {
      slotOf(e.key) = e;
      ++size_;
    }
}

void DiscCountCache::reserveOne() {
  if (2 * (size_ + 1) <= entries_.size()) return;
  rehash(std::max(kFirstCapacity, 2 * entries_.size()), [](const Entry&) { return true; });
}

bool DiscCountCache::changedSince(const CellBox& box, std::uint64_t revision) const {
  const CellBox b = box.clippedTo(geometry_);
  for (int by = b.y0 / kBlockCells; !b.empty() && by <= (b.y1 - 1) / kBlockCells; ++by)
    for (int bx = b.x0 / kBlockCells; bx <= (b.x1 - 1) / kBlockCells; ++bx)
      if (stamps_[std::size_t(by) * std::size_t(block_columns_) + std::size_t(bx)] > revision)
        return true;
  return false;
}

int DiscCountCache::count(const Gvd& gvd, Cell cell, double radius_cells, double margin_cells,
                          Point2* mean_m) {
  if (!(gvd.geometry() == geometry_)) reset(gvd.geometry());
  // The cells countBoundaryUnknown reads: the disc's square and the 4-neighbours around it.
  const int reach = int(std::ceil(std::max(0.0, radius_cells) + std::max(0.0, margin_cells))) + 1;
  const CellBox read{cell.x - reach, cell.y - reach, cell.x + reach + 1, cell.y + reach + 1};
  reserveOne();
  const std::uint64_t key = keyOf(cell);
  Entry& e = slotOf(key);
  const bool added = e.key == 0;
  if (added) {
    e.key = key;
    ++size_;
  }
  if (added || e.radius_cells != radius_cells || e.margin_cells != margin_cells ||
      changedSince(read, e.revision)) {
    e.radius_cells = radius_cells;
    e.margin_cells = margin_cells;
    e.mean_m = {};
    e.unknown = countBoundaryUnknown(gvd, cell, radius_cells, margin_cells, &e.mean_m);
    e.revision = revision_;
  }
  e.used = use_;
  if (mean_m && e.unknown > 0) *mean_m = e.mean_m;  // as countBoundaryUnknown: only with cells
  return e.unknown;
}

void DiscCountCache::nextUse() {
  ++use_;
  if (use_ % kForgetAfterUses != 0) return;
  rehash(entries_.size(), [&](const Entry& e) { return use_ - e.used <= kForgetAfterUses; });
}

}  // namespace gvdx
