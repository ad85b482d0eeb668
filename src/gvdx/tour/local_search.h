#pragma once
// Local search for the open path from node 0 (see tour.h for the problem and its contract).
// Every function takes any valid order (a permutation of 0..n-1 starting with 0), improves it in
// place and returns its new pathCost. None ever increases the cost: each applied move is checked
// against an exact recomputation of the path cost and undone if it does not strictly decrease it
// (infinite edges count as a penalty larger than any finite path, as in tour.h).
// Throws std::invalid_argument if order fails checkOrder.

#include <vector>

#include "gvdx/common/options.h"
#include "gvdx/tour/tour.h"

namespace gvdx {

struct LocalSearchOptions {
  /// 2-opt: reverse a contiguous stretch of the path (including the open tail). O(n^2) a sweep.
  bool two_opt = true;
  /// Or-opt: move a stretch of 1..or_opt_max_segment nodes elsewhere, forwards or reversed.
  bool or_opt = true;
  /// 3 is the classic Or-opt segment length; longer segments are mostly covered by 2-opt.
  int or_opt_max_segment = 3;
  /// Or-opt only tries destinations where the moved segment's new first node follows one of its
  /// or_opt_neighbours cheapest predecessors, or its new last node precedes one of its cheapest
  /// successors (plus the open end). 0: every destination. 8 cut the ant colony's time at 30
  /// nodes by half with no loss on the test instances (docs/tour.md).
  int or_opt_neighbours = 8;
  /// Upper bound on alternations of the two neighbourhoods (each run to a local optimum); it
  /// is a safety net, local optima are reached in a handful of rounds.
  int max_rounds = 50;

  void visit(OptionVisitor& v) {
    v.field("two_opt", two_opt, "apply 2-opt (segment reversal) moves");
    v.field("or_opt", or_opt, "apply Or-opt (segment relocation) moves");
    v.field("or_opt_max_segment", or_opt_max_segment, "longest segment Or-opt moves", {1, 16});
    v.field("or_opt_neighbours", or_opt_neighbours, "Or-opt destinations per segment end (0: all)",
            {0, 1000});
    v.field("max_rounds", max_rounds, "most alternations of 2-opt and Or-opt", {1, 100000});
  }
};

/// 2-opt with best-improvement sweeps until no reversal helps.
double twoOpt(const CostMatrix& costs, std::vector<int>& order);

/// Or-opt with first-improvement until no segment move of length <= max_segment helps;
/// neighbours as LocalSearchOptions::or_opt_neighbours (0: every destination).
/// Throws std::invalid_argument if max_segment < 1 or neighbours < 0.
double orOpt(const CostMatrix& costs, std::vector<int>& order, int max_segment = 3,
             int neighbours = 0);

/// Alternates 2-opt and Or-opt (as enabled) until neither improves or max_rounds is reached.
double localSearch(const CostMatrix& costs, std::vector<int>& order,
                   const LocalSearchOptions& options = {});

}  // namespace gvdx
