#pragma once
// The GVD graph: nodes at junctions and end points of the one-cell-wide diagram, plus nodes sampled
// along its edges, each with its radius (clearance, metres); edges with length and bottleneck
// clearance and the diagram cells they run through.

#include <cmath>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "gvdx/common/options.h"
#include "gvdx/grid/geometry.h"

namespace gvdx {

enum class GvdNodeKind : std::uint8_t { kJunction, kEndpoint, kSampled, kIsolated };

struct GvdNode {
  Cell cell;
  Point2 position;        ///< world metres, cell centre
  double radius_m = 0.0;  ///< clearance: distance from the cell centre to the nearest obstacle cell
  GvdNodeKind kind = GvdNodeKind::kSampled;
};

struct GvdEdge {
  int a = 0, b = 0;
  double length_m = 0.0;
  double min_clearance_m = 0.0;  ///< bottleneck: smallest clearance along the edge, ends included
  std::uint32_t cells_begin = 0, cells_end = 0;  ///< interior cells in edgeCells(), from a to b
};

struct GvdGraphOptions {
  /// Distance between nodes sampled along an edge (edges are split evenly, no piece longer).
  double node_spacing_m = 0.5;
  /// A spur (edge from an end point to a junction) is pruned when it is no longer than
  /// spur_factor * the junction's radius, unless it ends near unknown space.
  double spur_factor = 1.0;
  /// Unknown cells within (end point clearance + this margin) protect a spur from pruning.
  double unknown_margin_cells = 2.0;
  void visit(OptionVisitor& v) {
    v.field("node_spacing_m", node_spacing_m, "spacing of the nodes sampled along GVD edges (m)",
            kPositive);
    v.field("spur_factor", spur_factor,
            "prune spurs no longer than this times their junction's radius (0: keep all)",
            kNonNegative);
    v.field("unknown_margin_cells", unknown_margin_cells,
            "unknown cells within end-point clearance + this margin keep a spur", kNonNegative);
  }
};

/// What the graph builder reads: the diagram mask and the clearance of its cells.
struct GvdGraphInput {
  GridGeometry geometry;
  const std::uint8_t* gvd = nullptr;       ///< 1 = diagram cell
  const std::int32_t* sqdist = nullptr;    ///< squared clearance in cells, or
  const float* clearance_cells = nullptr;  ///< clearance in cells (one of the two)
  const std::uint8_t* unknown = nullptr;   ///< 1 = unknown cell (may be null)
  double clearanceCells(std::size_t i) const { return keyToCells(clearanceKey(i)); }
  /// A value monotone in the clearance (the squared distance when exact): cheap to compare.
  double clearanceKey(std::size_t i) const {
    if (sqdist) return double(sqdist[i]);
    const double c = clearance_cells ? double(clearance_cells[i]) : 0.0;
    return c * c;
  }
  double keyToCells(double key) const { return std::sqrt(key); }
};

/// v.reserve(n) for each vector v.
template <class... Vectors>
void reserveEach(std::size_t n, Vectors&... v) {
  (v.reserve(n), ...);
}

/// Connected components of a diagram's cells (mask: 1 = diagram cell), 8-connected: what the
/// graph's componentCount() equals (tests/gvd/connectivity_test.cpp).
int diagramComponents(const GridGeometry& geometry, const std::vector<std::uint8_t>& mask);

class GvdGraph {
 public:
  const std::vector<GvdNode>& nodes() const { return nodes_; }
  const std::vector<GvdEdge>& edges() const { return edges_; }
  std::size_t nodeCount() const { return nodes_.size(); }
  std::size_t edgeCount() const { return edges_.size(); }
  /// Connected components. Computed on the first call after a build or update (O(graph): the
  /// update itself patches only what changed, and nothing on the exploration path needs them).
  int componentCount() const;
  /// Component of node i, 0 .. componentCount()-1 (computed as componentCount()).
  int componentOf(int i) const;
  /// Sum of the edge lengths [m].
  double totalLength_m() const {
    double length_m = 0.0;
    for (const GvdEdge& e : edges_) length_m += e.length_m;
    return length_m;
  }
  /// Independent loops: edges - nodes + components.
  long cycleRank() const { return long(edges_.size()) - long(nodes_.size()) + componentCount(); }
  /// Edge indices incident to node i.
  std::span<const std::uint32_t> incident(int i) const {
    const std::size_t k = std::size_t(i);
    return {adj_.data() + adj_begin_[k], adj_count_[k]};
  }
  int other(const GvdEdge& e, int i) const { return e.a == i ? e.b : e.a; }
  /// Interior cells of edge e (cell indices), ordered from e.a to e.b.
  std::span<const std::int32_t> edgeCells(const GvdEdge& e) const {
    return {edge_cells_.data() + e.cells_begin, edge_cells_.data() + e.cells_end};
  }
  /// Node at cell index i, or -1.
  int nodeAtIndex(std::int32_t cell_index) const {
    return std::size_t(cell_index) < node_at_.size() ? node_at_[std::size_t(cell_index)] : -1;
  }
  /// Nodes whose cell lies in box (half-open).
  std::vector<int> nodesIn(const CellBox& box) const;
  /// For data kept by node index: every index whose node changed since generation() took its
  /// value (a node added there, or the last node moved there by a removal), in the order
  /// written, some more than once. A node's GvdNode fields never change otherwise (its edges
  /// do). generation() takes a new value, unique in the process, at each full build and when
  /// an update leaves the list longer than twice the node count + 4096 (it starts again): a
  /// reader that finds another generation than the one it read the list in reads every node
  /// again.
  std::span<const int> writtenNodes() const { return written_; }
  std::uint64_t generation() const { return generation_; }

 private:
  friend class GvdGraphBuilder;
  void clear() {
    for (const GvdNode& n : nodes_)  // the lookup keeps its size: clear only what was set
      if (std::size_t(n.cell.y) * std::size_t(lookup_width_) + std::size_t(n.cell.x) <
          node_at_.size())
        node_at_[std::size_t(n.cell.y) * std::size_t(lookup_width_) + std::size_t(n.cell.x)] = -1;
    nodes_.clear();
    edges_.clear();
    edge_cells_.clear();
    adj_.clear();
    adj_begin_.clear();
    adj_count_.clear();
    adj_cap_.clear();
    garbage_cells_ = garbage_adj_ = 0;
    components_ = -1;
    newGeneration();
  }
  void newGeneration() {
    written_.clear();
    generation_ = nextGeneration();
  }
  static std::uint64_t nextGeneration();
  // Room to grow into for a map of `cells` cells (see GvdGraphBuilder's pools).
  void reserve(std::size_t cells) {
    reserveEach(cells / 16, nodes_, edges_, adj_begin_, adj_count_, adj_cap_);
    reserveEach(cells / 8, edge_cells_);
    reserveEach(cells / 4, adj_);
  }
  std::vector<GvdNode> nodes_;
  std::vector<GvdEdge> edges_;
  std::vector<std::int32_t> edge_cells_;  // pool: each edge's range; ranges of removed edges dead
  // Incidence: node i's edges are adj_[adj_begin_[i] ..+ adj_count_[i]], room for adj_cap_[i].
  std::vector<std::uint32_t> adj_, adj_begin_;
  std::vector<std::uint16_t> adj_count_, adj_cap_;
  std::size_t garbage_cells_ = 0, garbage_adj_ = 0;  // dead entries in the two pools
  std::vector<std::int32_t> node_at_;                // per map cell: node there, or -1
  int lookup_width_ = 0;
  std::vector<int> written_;  // writtenNodes()
  std::uint64_t generation_ = nextGeneration();
  std::uint64_t stamp_ = 0;      // which builder output this is (update() patches only its own)
  mutable int components_ = -1;  // -1: not computed since the last change
  mutable std::vector<int> component_;
};

/// Where the diagram's input changed since the graph was last built (half-open cell boxes).
struct GvdGraphChange {
  CellBox diagram;    ///< cells whose diagram membership may have changed
  CellBox clearance;  ///< cells whose clearance (distance) changed
  CellBox unknown;    ///< cells whose unknown flag changed (spur pruning reads them)
  bool empty() const { return diagram.empty() && clearance.empty() && unknown.empty(); }
  void unite(const GvdGraphChange& o) {
    diagram.unite(o.diagram);
    clearance.unite(o.clearance);
    unknown.unite(o.unknown);
  }
};

/// What the last build or update re-extracted.
struct GvdGraphUpdateStats {
  bool full = false;               ///< the whole graph was extracted
  std::size_t cells_retraced = 0;  ///< diagram cells whose nodes and edges were re-extracted
  std::size_t bases_repruned = 0;  ///< nodes whose spurs were pruned again
  bool compacted = false;          ///< the dead topology was dropped first (update() only)
};

/// Builds graphs and keeps the topology (node cell clusters, traced lines) of the last one, so that
/// update() re-extracts only the part of the graph the changed cells touch. One per engine, not
/// thread-safe.
///
/// Locality (why update() equals build()): the graph is a function of units. A cluster (8-connected
/// node cells) depends only on its cells. A line component (8-connected line cells, crossing number
/// 2) is traced only by launches from its adjacent clusters, in the global order (cluster by its
/// lowest cell index, then its breadth-first cell order, then direction), and loops left untraced
/// are cut at their lowest cell index: all of that is local to the component and its adjacent
/// clusters. Spur pruning is sequential per base node, in that same launch order. update()
/// therefore invalidates every unit that has a cell in the changed boxes, closes the set (a dirty
/// cluster makes its adjacent line components dirty; a dirty unit's old nodes and edges go), and
/// re-runs the same extraction on it, with the clean adjacent clusters launching again in their
/// original order. Nodes and edges come out in another order than build() gives (tests compare
/// canonically).
class GvdGraphBuilder {
 public:
  GvdGraphBuilder();
  ~GvdGraphBuilder();
  GvdGraphBuilder(GvdGraphBuilder&&) noexcept;
  GvdGraphBuilder& operator=(GvdGraphBuilder&&) noexcept;
  /// Full extraction. `recycle`: a graph whose memory may be reused (pass the previous graph to
  /// avoid allocating, and page-faulting, fresh arrays on every build).
  GvdGraph build(const GvdGraphInput& in, const GvdGraphOptions& options, GvdGraph recycle = {});
  /// Local re-extraction after the input changed only inside `change` (relative to the input of the
  /// last build/update), patched into `recycle`, which must be the graph the last build/update
  /// returned (else, or on a new geometry or options, or when enough dead topology has
  /// accumulated to be worth compacting, it falls back to build()). Same graph as build(in), up
  /// to the order of nodes and edges.
  GvdGraph update(const GvdGraphInput& in, const GvdGraphOptions& options,
                  const GvdGraphChange& change, GvdGraph recycle = {});
  const GvdGraphUpdateStats& lastStats() const { return stats_; }

 private:
  struct State;
  std::unique_ptr<State> s_;
  GvdGraphUpdateStats stats_;
};

}  // namespace gvdx
