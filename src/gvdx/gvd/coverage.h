#pragma once
// How completely a GVD graph covers its diagram: which diagram cells lie more than one cell from
// every graph node and edge cell ("far" cells), and whether each piece of them is one the graph
// leaves out on purpose. The graph leaves out three kinds of diagram cells:
//  - pruned spurs: dead ends no longer than spur_factor x their junction's radius
//    (GvdGraphOptions::spur_factor);
//  - artefacts a couple of cells long: the cells of a node cluster other than its representative
//    cell, loops of fewer than 6 cells around one node, and duplicate short edges between the
//    same two nodes;
//  - nothing else.
// A far piece is explained when it hangs off the covered diagram (some of its cells are next to
// covered diagram cells) and reaches no further along the diagram than an artefact
// (kArtefactReachCells) or a pruned spur of a junction within kBaseSearchCells of where it hangs
// (spur_factor x that node's radius + kSpurSlackCells): a piece reaching further than 3 cells
// must hang next to a graph node. A graph that drops a real branch (a dead end longer than that,
// or a connection longer than twice that) has unexplained cells; a dropped bridge also splits the
// graph's components (diagramComponents). Not checked: that a piece hangs at one place only. A
// spur pruned beside a kept edge (staircase walls at 10-30 degrees) dips in and out of the kept
// edge's neighbourhood and touches it at several places, as a lost short loop would.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "gvdx/gvd/graph.h"

namespace gvdx {

struct GvdCoverage {
  std::size_t diagram_cells = 0;
  std::size_t far_cells = 0;           ///< no node or edge cell in their 3 x 3 neighbourhood
  std::size_t far_pieces = 0;          ///< 8-connected pieces of far cells
  double far_reach_max_cells = 0.0;    ///< farthest far cell, along the diagram, from a near one
  std::size_t unexplained_cells = 0;   ///< far cells in pieces that are not left out on purpose
  std::size_t unexplained_pieces = 0;  ///< such pieces
};

/// Reach of the artefacts (cluster cells, tiny loops, duplicate short edges), in cells along the
/// diagram from the covered cells: with pruning off, at most 2.8 (two diagonal steps) on every
/// map of tests/gvd/connectivity_test.cpp.
inline constexpr double kArtefactReachCells = 3.0;
/// A spur's end-point cluster may stick out past the end point the spur's length is measured to.
inline constexpr double kSpurSlackCells = 2.0;
/// Where a piece hangs, the graph nodes this close (cells) are the candidates for its junction
/// (the junction's cluster can be a few cells across; its node sits at its widest cell).
inline constexpr double kBaseSearchCells = 4.0;

/// mask: the diagram (1 = diagram cell) the graph was built from; spur_factor: the graph's
/// GvdGraphOptions::spur_factor. O(map) time and memory.
GvdCoverage measureGraphCoverage(const GridGeometry& geometry,
                                 const std::vector<std::uint8_t>& mask, const GvdGraph& graph,
                                 double spur_factor);

}  // namespace gvdx
