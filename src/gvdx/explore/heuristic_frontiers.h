#pragma once
// Heuristic frontiers on the GVD (paper, section III-B, Algorithm 1).
//
// A GVD node G_i with radius r_i (its clearance: the distance to the nearest obstacle cell, where
// unknown cells count as obstacles) is a heuristic frontier when more than delta unknown cells lie
// within its radius. Fusion: take the nodes in decreasing radius; a node with more than delta
// unknown cells is kept and every remaining node within its radius is removed; otherwise the node
// alone is removed.
//
// The disc boundary. Every cell strictly closer than r_i to the node is free by construction (the
// clearance is measured to unknown cells too), so "unknown cells within the radius" can only mean
// the cells on the disc's boundary. We count the cells whose centre lies within r_i + margin
// (margin = disc_margin_cells, default 2 cells: the closed disc grown by two cells) and that are
// unknown AND 4-adjacent to a known free cell: the unknown side of a free/unknown boundary. The
// adjacency rule keeps the count from crossing obstacles, as the paper intends: a laser maps a
// wall as one cell of occupied hits with unknown space behind it, and those unknown cells border
// only occupied or unknown cells, so a node beside a wall does not count what lies behind it.
// Only the annulus [r_i - 0.5, r_i + margin] is scanned, so the cost per node is O(r_i * margin).
//
// No full-map pass: the local version reads the nodes of an M x M window, the global version all
// nodes of the (incrementally maintained) GVD graph; both read only the cells of node discs.
// Through a DiscCountCache (disc_count_cache.h) the global version looks only at the nodes whose
// discs or nodes changed since it last ran.
// Cell states are read from the Gvd's binarization (free / unknown / occupied), so the map the
// Gvd was last built or updated with is the map these functions see.

#include <vector>

#include "gvdx/gvd/gvd.h"

namespace gvdx {

/// Set from the gvd explorer's options (explorer.gvd.frontiers), where the defaults live.
struct HeuristicFrontierOptions {
  int delta;                 ///< a node needs more than this many unknown cells (paper: delta)
  double disc_margin_cells;  ///< the disc boundary: cells within r_i + this are counted
};

/// One fused heuristic frontier: a GVD node.
struct HeuristicFrontier {
  int node = -1;            ///< index in the GVD graph it was extracted from (-1: not a GVD node)
  Cell cell;                ///< the node's cell
  Point2 position;          ///< the node's position (world metres): where the robot goes
  double radius_m = 0.0;    ///< the node's radius (clearance)
  int unknown = 0;          ///< unknown boundary cells within the disc (> delta)
  Point2 look_at;           ///< mean of those cells: the direction to face on arrival
  std::vector<Cell> cells;  ///< a classic frontier's cells (empty for GVD nodes)
};

/// Unknown cells adjacent to known free space whose centres lie within radius_cells + margin of
/// cell; optionally their mean. With clear_inside (a GVD node, whose disc is free by
/// construction) only the annulus from radius_cells - 0.5 outwards is scanned.
int countBoundaryUnknown(const Gvd& gvd, Cell cell, double radius_cells, double margin_cells,
                         Point2* mean_m = nullptr, bool clear_inside = true);

/// The cells countBoundaryUnknown counts for a GVD node (clear_inside): the unknown side of its
/// frontier.
std::vector<Cell> boundaryUnknownCells(const Gvd& gvd, Cell cell, double radius_cells,
                                       double margin_cells);

/// Whether cell is unknown and has a free 4-neighbour.
bool isBoundaryUnknown(const Gvd& gvd, Cell cell);

/// Where a node comes in Algorithm 1's order (fuseHeuristicFrontiers): radius decreasing, then
/// unknown count decreasing, then cell index.
struct FusionRank {
  double radius_m;
  int unknown;
  std::size_t cell_index;
  /// Whether a node ranked a is fused before one ranked b.
  friend bool fusedBefore(const FusionRank& a, const FusionRank& b) {
    if (a.radius_m != b.radius_m) return a.radius_m > b.radius_m;
    if (a.unknown != b.unknown) return a.unknown > b.unknown;
    return a.cell_index < b.cell_index;
  }
};

/// Algorithm 1 on the given graph nodes (indices into gvd.graph().nodes()). Deterministic: equal
/// radii (common: a corridor of constant width) are ordered by decreasing unknown count, then by
/// cell index, so the node facing an opening, not the first one in memory, represents it. The
/// output is ordered by decreasing radius.
std::vector<HeuristicFrontier> fuseHeuristicFrontiers(const Gvd& gvd, const std::vector<int>& nodes,
                                                      const HeuristicFrontierOptions& options);

/// The local version: nodes whose cell lies in the window_m x window_m square centred on centre.
std::vector<HeuristicFrontier> localHeuristicFrontiers(const Gvd& gvd, Point2 centre,
                                                       double window_m,
                                                       const HeuristicFrontierOptions& options);

/// The global version: all nodes.
std::vector<HeuristicFrontier> globalHeuristicFrontiers(const Gvd& gvd,
                                                        const HeuristicFrontierOptions& options);

}  // namespace gvdx
