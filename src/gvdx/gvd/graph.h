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
  int component = 0;  ///< connected component of the graph, 0 .. componentCount()-1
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

class GvdGraph {
 public:
  const std::vector<GvdNode>& nodes() const { return nodes_; }
  const std::vector<GvdEdge>& edges() const { return edges_; }
  std::size_t nodeCount() const { return nodes_.size(); }
  std::size_t edgeCount() const { return edges_.size(); }
  int componentCount() const { return components_; }
  /// Independent loops: edges - nodes + components.
  long cycleRank() const { return long(edges_.size()) - long(nodes_.size()) + components_; }
  /// Edge indices incident to node i.
  std::span<const std::uint32_t> incident(int i) const {
    return {adj_.data() + adj_begin_[std::size_t(i)], adj_.data() + adj_begin_[std::size_t(i) + 1]};
  }
  int other(const GvdEdge& e, int i) const { return e.a == i ? e.b : e.a; }
  /// Interior cells of edge e (cell indices), ordered from e.a to e.b.
  std::span<const std::int32_t> edgeCells(const GvdEdge& e) const {
    return {edge_cells_.data() + e.cells_begin, edge_cells_.data() + e.cells_end};
  }
  /// Node at cell index i, or -1.
  int nodeAtIndex(std::int32_t cell_index) const;
  /// Nodes whose cell lies in box (half-open).
  std::vector<int> nodesIn(const CellBox& box) const;

 private:
  friend class GvdGraphBuilder;
  std::vector<GvdNode> nodes_;
  std::vector<GvdEdge> edges_;
  std::vector<std::int32_t> edge_cells_;
  std::vector<std::uint32_t> adj_begin_, adj_;
  std::vector<std::pair<std::int32_t, std::int32_t>> node_lookup_;  // sorted (cell index, node)
  int components_ = 0;
};

/// Builds graphs; keeps its work arrays between builds (one per engine, not thread-safe).
class GvdGraphBuilder {
 public:
  GvdGraphBuilder();
  ~GvdGraphBuilder();
  GvdGraphBuilder(GvdGraphBuilder&&) noexcept;
  GvdGraphBuilder& operator=(GvdGraphBuilder&&) noexcept;
  /// `recycle`: a graph whose memory may be reused (pass the previous graph to avoid
  /// allocating, and page-faulting, fresh arrays on every build).
  GvdGraph build(const GvdGraphInput& in, const GvdGraphOptions& options, GvdGraph recycle = {});

 private:
  struct Workspace;
  std::unique_ptr<Workspace> ws_;
  std::vector<std::int32_t> label_;
  std::vector<std::uint8_t> border_;
  int border_w_ = -1, border_h_ = -1;
};

}  // namespace gvdx
