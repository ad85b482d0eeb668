#pragma once
// The paper's candidate sets (section III-C), built once per decision from the local and global
// extractions:
//  - V_current: the local frontiers of the current extraction ("window" reading), or only those
//    first extracted since the previous decision ("new", the timestamp reading); no pruning;
//  - V_local: the reserved local frontiers (extracted at earlier timestamps, still frontiers)
//    with information gain;
//  - V_global: the global frontiers that are not local ones, with information gain.
// Every frontier is a candidate only when the GVD reaches it (finite path cost) and no policy
// rules it out (standability, blacklist, path limits: each optional, see options.h).

#include <vector>

#include "gvdx/explore/gvd/candidate.h"
#include "gvdx/explore/gvd/frontier_memory.h"

namespace gvdx {

/// One frontier of this decision: from the local extraction (in the window) or a global one
/// that no local one already shows, with its memory record (-1: none).
struct ExtractedFrontier {
  HeuristicFrontier f;
  int record = -1;
  bool in_window = false;
};

/// Every frontier once: the local ones, then the global ones not within match_radius_m of a
/// local one. A global frontier near a reserved record is that local frontier (with
/// local_strategies). Records that no frontier matches are forgotten (explored).
std::vector<ExtractedFrontier> mergeExtractions(const std::vector<HeuristicFrontier>& local,
                                                const std::vector<HeuristicFrontier>& global,
                                                FrontierMemory& memory, double match_radius_m,
                                                bool local_strategies);

struct CandidateSetRules {
  bool realtime_new = false;         ///< V_current: only frontiers first seen since last decision
  int min_gain_cells = 4;            ///< I <= this: no gain (pruned before V_local, V_global)
  double info_radius_m = 1.0;        ///< the radius of I
  double min_node_radius_m = 0.0;    ///< standability: a node needs this radius (0: any)
  double realtime_max_path_m = 0.0;  ///< path limits (0: none)
  double local_max_path_m = 0.0;
};

/// The three sets; path_costs_m[i] is G for frontiers[i]. A frontier whose cost is
/// kFartherCost_m (path_costs.h: not within the path limits) can only be global: it joins
/// V_global as it is, its gain not counted (NaN), its reachability not known, for
/// completeGlobalSet to settle if a strategy reads V_global.
GvdCandidateSets candidateSets(const GvdScene& scene,
                               const std::vector<ExtractedFrontier>& frontiers,
                               const std::vector<double>& path_costs_m,
                               const FrontierMemory& memory, double last_decision_s,
                               const CandidateSetRules& rules);

/// Settles the global candidates candidateSets left at kFartherCost_m, given their path costs
/// in the set's order: each takes its cost and gain, and the ones the GVD does not reach or
/// without gain leave the set, as candidateSets would have left them out. The rest keep their
/// order: the set is the one candidateSets gives with every cost measured.
void completeGlobalSet(const GvdScene& scene, std::vector<GvdCandidate>& global,
                       const std::vector<double>& deferred_costs_m, const CandidateSetRules& rules);

}  // namespace gvdx
