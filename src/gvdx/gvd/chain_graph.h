#pragma once
// Shortest distances over the GVD graph with its chains contracted: the searches that need
// distances only (the explorer's path costs at every decision, the global tour's matrix).
//
// Most graph nodes are samples along an edge (GvdGraphOptions::node_spacing_m): nodes the robot
// passes with exactly two passable edges. Such nodes lie on chains between hubs (the other
// nodes: junctions, end points, nodes where a too-narrow edge ends the way). A plain Dijkstra
// pops every node from its heap; this search pops only the hubs, the seeds and the nodes the
// caller wants, and when it settles one it walks each chain from it, adding the edge lengths one
// by one in the order a plain Dijkstra would (d + l1, then + l2, ...) and stopping where a walk
// no longer improves a node. A node's distance is then the least of those sums over the ways to
// it, as a plain Dijkstra's is: the distances are the same to the bit
// (`ChainGraph.DistancesAreThoseOfAPlainDijkstra`).

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "gvdx/gvd/graph.h"

namespace gvdx {

class ChainGraph {
 public:
  /// The edges of graph with min_clearance_m at or above min_clearance_m (the robot fits).
  ChainGraph(const GvdGraph& graph, double min_clearance_m);

  /// (node, distance in metres) where a search starts; a node listed twice keeps the least.
  using Seeds = std::span<const std::pair<int, double>>;

  /// Distance [m] from the seeds to every node, +inf where unreachable.
  std::vector<double> distances(Seeds seeds) const;
  /// The same distances for the listed nodes only, in their order: the search stops once it has
  /// settled them all.
  std::vector<double> distancesTo(Seeds seeds, std::span<const int> nodes) const;

  std::size_t hubCount() const { return hub_count_; }
  /// The clearance it was built for.
  double minClearanceM() const { return min_clearance_m_; }

 private:
  // Nodes are numbered again, chain by chain (a chain's nodes in a row, each hub where a chain
  // first reaches it), so that a walk reads and writes its distances in order; positions
  // below are in that numbering.
  struct Step {
    double length_m;    // the edge into the node
    std::int32_t node;  // the position reached; a chain's last step reaches its end hub
  };
  struct ChainEnd {
    std::int32_t chain;
    bool at_start;  // the hub is the chain's first node (else its last)
  };
  struct Search;
  static constexpr std::uint8_t kHub = 1, kWanted = 2;

  struct Build;
  /// The chain from hub `from` along passable edge `edge` to the next hub.
  void trace(const GvdGraph& graph, Build& build, int from, std::uint32_t edge);
  /// The robot fits through edge (the one test every step uses: a NaN clearance fails it).
  bool passable(const GvdEdge& edge) const { return edge.min_clearance_m >= min_clearance_m_; }
  Build gather(const GvdGraph& graph) const;
  /// node's position, given one if it has none yet.
  std::int32_t place(int node, const std::vector<std::uint8_t>& hub);
  void groupChainEnds();
  /// Settles the seeds' graph until `left` nodes flagged kWanted are settled (all: none flagged).
  std::vector<double> search(Seeds seeds, std::vector<std::uint8_t> flags, std::size_t left) const;

  double min_clearance_m_;
  std::vector<std::int32_t> position_of_;  // per node id
  std::vector<std::int32_t> node_at_;      // per position: the node id
  std::vector<std::uint8_t> hub_flags_;    // per position: kHub or 0
  std::vector<std::int32_t> first_;        // per chain: its first hub's position
  std::vector<std::uint32_t> begin_;       // per chain: its steps, [begin_[c], begin_[c + 1])
  std::vector<Step> steps_;
  std::vector<std::uint32_t> ends_begin_;  // per position: a hub's chain ends, [.., next)
  std::vector<ChainEnd> ends_;
  std::vector<std::int32_t> chain_of_;  // per position: an interior node's chain
  std::vector<std::uint32_t> step_of_;  // per position: an interior node's step in steps_
  std::size_t hub_count_ = 0;
};

}  // namespace gvdx
