#pragma once
// What the stages of the gvd explorer pass each other: candidate frontiers with their cost
// terms, the paper's three sets, the goal being driven to, and the scene of one decision.

#include <string_view>
#include <vector>

#include "gvdx/explore/gvd/policies/enclosed_pockets.h"
#include "gvdx/explore/heuristic_frontiers.h"
#include "gvdx/frontier/goal_blacklist.h"
#include "gvdx/frontier/standing.h"
#include "gvdx/gvd/gvd.h"

namespace gvdx {

/// The strategy names a Decision carries (result.json counts decisions and time per name).
namespace gvd_strategy {
inline constexpr std::string_view kRealtime = "realtime_local";  ///< the paper
inline constexpr std::string_view kLocal = "local";              ///< the paper
inline constexpr std::string_view kGlobal = "global";            ///< the paper
inline constexpr std::string_view kPocket = "pocket";            ///< pockets policy
inline constexpr std::string_view kPassing = "passing";          ///< passing_pockets policy
inline constexpr std::string_view kDeparture = "departure";      ///< departure_pockets policy
inline constexpr std::string_view kFallback = "fallback";        ///< fallback policy
inline constexpr std::string_view kLastLook = "last_look";       ///< last_look policy
inline constexpr std::string_view kView = "view";                ///< view_poses policy
}  // namespace gvd_strategy

/// A frontier an assignment strategy considers.
struct GvdCandidate {
  HeuristicFrontier f;
  /// G, the path distance from the robot; a global candidate of a decision that did not come to
  /// the global strategy may hold kFartherCost_m instead (path_costs.h: not within the path
  /// limits), and NaN as its gain (candidate_sets.h)
  double cost_m = 0.0;
  double gain_m2 = 0.0;  ///< I, as unknown area
  int record = -1;       ///< index of its frontier-memory record, -1 for a global frontier
};

/// The paper's V_current (real-time local), V_local (reserved local) and V_global.
struct GvdCandidateSets {
  std::vector<GvdCandidate> current, local, global;
};

/// The goal the robot drives to, and the frontier it was chosen for.
struct GvdTarget {
  Point2 goal;
  Point2 frontier;  ///< the frontier's position: what the blacklist is checked against
  Cell cell;
  double radius_cells = 0.0;
  bool gvd_node = true;     ///< its disc is free by construction
  std::vector<Cell> cells;  ///< a classic frontier's cells: observed when none is one any more
  std::string_view strategy;
};

/// Whether the target's frontier has been observed: a classic frontier when none of its cells
/// borders unknown space any more, a GVD frontier when its disc grown by margin_cells holds no
/// more than delta unknown boundary cells.
bool targetObserved(const Gvd& gvd, const GvdTarget& target, double margin_cells, int delta);

/// The blacklist policy: with it off, nothing is ever blocked.
class GoalBlock {
 public:
  GoalBlock(bool enabled, double radius_m, int strikes)
      : enabled_(enabled), list_(radius_m, strikes) {}
  bool contains(const OccupancyGrid& map, Point2 p) { return enabled_ && list_.contains(map, p); }
  bool givenUp(Point2 p) const { return enabled_ && list_.permanentlyContains(p); }
  void add(const OccupancyGrid& map, Point2 p) {
    if (enabled_) list_.add(map, p);
  }

 private:
  bool enabled_;
  GoalBlacklist list_;
};

/// What every stage of one decision reads.
struct GvdScene {
  const OccupancyGrid& map;
  const Gvd& gvd;
  Point2 robot;
  Footprint footprint;
  GoalBlock& blocked;
  const EnclosedPockets& enclosed;  ///< frontiers that are no goals (the policy off: none)
};

}  // namespace gvdx
