#pragma once
// The exact, incrementally updated GVD engine.
//
//   Gvd gvd;                      // options: GvdOptions
//   gvd.build(map);               // full build: distance + Voronoi (graph on first graph() call)
//   gvd.update(map, changed_box); // after a scan: only the changed cells are processed
//   const GvdGraph& g = gvd.graph();   // nodes (cell, position, radius_m), edges
//
// Binarization (paper): obstacle = occupied or unknown, free = free (OccupancyThresholds).
// Distance: exact Euclidean, cell centre to the nearest obstacle cell centre, with that cell
// (canonical tie-break: smallest column, then lowest row; see distance_transform.h).
// Diagram: a free cell p is a candidate when, for a 4-neighbour q, the nearest obstacles of p and
// q are separated (Chebyshev distance > 1 and Euclidean >= min_separation_cells) and p is at
// least as close to the bisector as q (Lau et al. 2010's test), and p's clearance is at least
// min_clearance_cells. One-cell holes in the candidates are filled, then the candidates (only
// they) are thinned to one cell width by topology-preserving subfield thinning (4 subfields, a
// fixed number of passes, so that every output cell depends only on a bounded neighbourhood:
// that is what lets a local update equal a rebuild exactly).
// Incremental: the changed cells re-run the column pass only in the column segments they bound,
// the row pass only in the rows whose column data changed, and the diagram only in the box where
// the distance data changed (grown by the bounded dependency radius). Result == rebuild, exactly.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gvdx/common/options.h"
#include "gvdx/grid/feature_transform.h"
#include "gvdx/grid/occupancy_grid.h"
#include "gvdx/gvd/chain_graph.h"
#include "gvdx/gvd/graph.h"
#include "gvdx/gvd/pooling.h"

namespace gvdx {

struct GvdOptions {
  /// exact: the exact incremental diagram below. pooling: the paper's mapping model (pooling.h)
  /// draws the diagram, rebuilt in full at every update (the model is not incremental); the
  /// clearances (node radii, planning) stay exact Euclidean.
  std::string engine = "exact";
  PoolingOptions pooling{};
  /// Cells closer than this to an obstacle never join the diagram. 1.5 (the default, as Lau et
  /// al.'s squared distance > 2) keeps cells adjacent to walls out: passages narrower than 3 cells
  /// carry no diagram, and the planner bridges them through free space (see planner.h).
  double min_clearance_cells = 1.5;
  /// The two nearest obstacle cells of a diagram cell and its neighbour must be at least this far
  /// apart (and never adjacent).
  double min_separation_cells = 2.0;
  /// Passes of 4-subfield thinning over the candidate cells (each pass = 4 subiterations).
  int thinning_passes = 3;
  /// update() rebuilds from scratch when the changed box covers more than this fraction of the map.
  double full_rebuild_fraction = 0.5;
  OccupancyThresholds thresholds{};
  GvdGraphOptions graph{};

  void visit(OptionVisitor& v) {
    v.field("engine", engine,
            "the diagram: exact (incremental, exact Euclidean) or pooling (the paper's model, "
            "rebuilt at every update)",
            {"exact", "pooling"});
    v.field("min_clearance_cells", min_clearance_cells,
            "cells closer than this to an obstacle never join the GVD", {0.0, 1e6});
    v.field("min_separation_cells", min_separation_cells,
            "minimal distance between the two nearest obstacles of a GVD cell", {1.0, 1e6});
    v.field("thinning_passes", thinning_passes, "passes of subfield thinning of GVD candidates",
            {1, 16});
    v.field("full_rebuild_fraction", full_rebuild_fraction,
            "update() rebuilds when the changed box covers more than this fraction of the map",
            {0.0, 1.0});
    v.section("graph", graph, "the GVD graph");
    v.beginSection("pooling", "the paper's pooling model (engine pooling)");
    pooling.visitModel(v);
    v.endSection();
  }
};

/// Wall-clock time of the last build or update, by stage (milliseconds).
struct GvdTimings {
  double distance_ms = 0.0;
  double voronoi_ms = 0.0;
  double graph_ms = 0.0;  ///< of the last graph() (re)build
};

struct GvdUpdateStats {
  bool full_rebuild = false;
  std::size_t changed_cells = 0;    ///< cells whose obstacle/free state changed
  std::size_t rows_recomputed = 0;  ///< row passes re-run
  CellBox distance_changed;         ///< cells whose distance or nearest obstacle changed
  CellBox gvd_changed;              ///< cells whose diagram membership may have changed
};

class Gvd {
 public:
  explicit Gvd(GvdOptions options = {});

  const GvdOptions& options() const { return options_; }
  /// Full build from map. Any geometry is accepted (an empty map gives an empty diagram).
  void build(const OccupancyGrid& map);
  /// Incremental update: `changed` bounds the cells that changed since the last build, update
  /// or record (cells outside it must be unchanged). A new geometry (size, resolution or origin: a
  /// grown or shifted map) rebuilds. Result identical to build(map). record() then refresh().
  GvdUpdateStats update(const OccupancyGrid& map, const CellBox& changed);
  /// update()'s first half: the masks (isObstacle, isUnknown, isFree, obstacleMask, unknownMask)
  /// take the cells of `changed` now; the distances, the diagram and the graph stay as they were
  /// until refresh(), which does the work of every record() since the last refresh at once (the
  /// changes of a few scans cost about what one scan's do). A new geometry, or a box update()
  /// would rebuild for, rebuilds here at once.
  void record(const OccupancyGrid& map, const CellBox& changed);
  /// Brings the distances and the diagram up to what record() took: then exactly build() of the
  /// map last recorded. The stats are of everything refreshed.
  GvdUpdateStats refresh();
  /// Nothing recorded waits for refresh(). graph() and chains() throw std::logic_error if not.
  bool refreshed() const { return pending_cells_.empty(); }

  const GridGeometry& geometry() const { return geometry_; }
  bool empty() const { return geometry_.cellCount() == 0; }

  bool isObstacle(Cell c) const { return obstacle_[index(c)] != 0; }
  bool isUnknown(Cell c) const { return unknown_[index(c)] != 0; }
  bool isFree(Cell c) const { return obstacle_[index(c)] == 0; }
  /// Squared distance in cells to the nearest obstacle cell (0 on obstacles; kInfiniteSqDistance
  /// when there is no obstacle at all).
  std::int32_t sqDistance(Cell c) const { return sqdist_[index(c)]; }
  /// Clearance in metres (centre to nearest obstacle centre; +inf without obstacles).
  double clearance(Cell c) const;
  /// Nearest obstacle cell, or {-1, -1} when there is none.
  Cell nearestObstacle(Cell c) const { return {feature_x_[index(c)], feature_y_[index(c)]}; }
  bool isGvd(Cell c) const { return gvd_[index(c)] != 0; }
  std::size_t gvdCellCount() const { return gvd_count_; }
  /// Connected components of the diagram's cells, 8-connected (diagramComponents, graph.h): what
  /// graph().componentCount() equals.
  int diagramComponentCount() const;

  /// Row-major arrays, cellCount() long.
  const std::vector<std::uint8_t>& obstacleMask() const { return obstacle_; }
  const std::vector<std::uint8_t>& unknownMask() const { return unknown_; }
  const std::vector<std::int32_t>& sqDistances() const { return sqdist_; }
  const std::vector<std::uint8_t>& gvdMask() const { return gvd_; }
  const std::vector<std::uint8_t>& candidateMask() const { return candidate_; }

  /// The graph of the current diagram, brought up to date lazily: extracted in full after a
  /// build(), re-extracted only where the diagram, clearances or unknown cells changed after
  /// update()s (GvdGraphBuilder::update; same graph as a full extraction, up to the order of nodes
  /// and edges).
  const GvdGraph& graph() const;
  /// graph()'s edges with min_clearance_m or more, chains contracted (ChainGraph), built on
  /// first use and kept until the graph changes or another clearance is asked for: the path
  /// costs and the tour's matrix of one decision search one ChainGraph, built once. Valid until
  /// the next update(), build() or chains() with another clearance.
  const ChainGraph& chains(double min_clearance_m) const;
  /// What the last graph() extraction did (full or local, how many diagram cells it re-traced).
  const GvdGraphUpdateStats& graphStats() const { return graph_builder_.lastStats(); }
  const GvdTimings& timings() const { return timings_; }

 private:
  std::size_t index(Cell c) const { return geometry_.index(c); }
  void binarize(const OccupancyGrid& map, const CellBox& box);
  std::int8_t occupiedMin() const;  // the thresholds clamped to the map's value range
  std::int8_t freeMax() const;
  void rebuild(const OccupancyGrid& map);  // build(), its stats those of a full update
  void markChangedCells(const OccupancyGrid& map, const CellBox& box, GvdUpdateStats& stats,
                        CellBox& cells_changed);
  void updateColumns(const CellBox& box, int& ymin, int& ymax);
  CellBox updateRows(int ymin, int ymax, GvdUpdateStats& stats);
  void computeCandidates(const CellBox& box, CellBox* changed);
  void clearCandidates(const CellBox& box, bool keep_old);
  void extendByChangedCandidates(const CellBox& box, CellBox& changed) const;
  void thin(const CellBox& write_box);
  void drawPoolingDiagram(const OccupancyGrid& map);

  GvdOptions options_;
  bool pooling_engine_ = false;
  GridGeometry geometry_;
  std::vector<std::uint8_t> obstacle_, unknown_;
  std::vector<std::int32_t> nearest_row_, sqdist_, feature_x_, feature_y_;
  std::vector<std::uint8_t> candidate_, gvd_;
  std::size_t gvd_count_ = 0;
  std::int32_t min_clearance_sq_ = 3;
  std::int32_t min_separation_sq_ = 4;
  BoundedRowPasses row_passes_;  // build()
  BoundedRowPasses row_update_;  // update(): single rows, only where their column data changed
  std::vector<std::int32_t> row_sq_, row_fx_, row_fy_;
  // Recorded, not refreshed yet: per map column the rows whose obstacle state changed (INT_MAX
  // and -1: none), the box of those cells, and their count in the stats.
  std::vector<int> col_lo_, col_hi_;
  CellBox pending_cells_;
  GvdUpdateStats pending_stats_;
  double pending_ms_ = 0.0;  // the records' marking time, for timings_.distance_ms
  // refresh() scratch, kept between calls (no allocation per scan): per map row, the columns
  // whose column pass changed.
  std::vector<int> row_lo_, row_hi_;
  std::vector<std::uint8_t> row_ob_, row_un_;  // one row of the changed box, binarized
  std::vector<std::uint8_t> thin_buf_, cand_old_, sep_mask_;

  mutable GvdTimings timings_;
  mutable bool graph_full_ = true;       // the next graph() extracts the whole graph
  mutable GvdGraphChange graph_change_;  // else: what changed since the last graph()
  mutable GvdGraph graph_;
  mutable GvdGraphBuilder graph_builder_;
  mutable std::optional<ChainGraph> chains_;  // of graph_ as it is; reset when it changes
};

}  // namespace gvdx
