#pragma once
// The options of the gvd explorer: one nested section per stage of the paper's pipeline
// (frontiers, sets, cost, global) and one per addition beyond the paper (each with `enabled`).
// The presets (presets.h) are configurations of this one struct: `gvd-paper` switches every
// addition off, `gvd` is the default below.

#include <string>

#include "gvdx/common/options.h"
#include "gvdx/frontier/view_pose.h"
#include "gvdx/frontier/wavefront.h"
#include "gvdx/gvd/gvd.h"
#include "gvdx/tour/ant_colony.h"

namespace gvdx {

/// Heuristic frontier extraction (paper, Algorithm 1) and the frontier memory.
struct GvdFrontierStageOptions {
  /// gvd: the paper's heuristic frontiers on GVD nodes; wavefront (ablation): classic frontiers,
  /// each standing goal taken as a node.
  std::string source = "gvd";
  int delta = 8;                   ///< a frontier node needs more than delta unknown cells
  double disc_margin_cells = 2.0;  ///< the disc boundary: unknown cells within r_i + this count
  double window_m = 8.0;           ///< M: side of the local window centred on the robot
  double match_radius_m = 1.0;     ///< a local frontier this close to a record is that record
  double observe_period_s = 0.3;   ///< local extraction after scans at most this often [s]
  void visit(OptionVisitor& v);
};

/// The candidate sets V_current, V_local and V_global (paper, section III-C).
struct GvdSetsOptions {
  /// V_current: "window" = every local frontier of the current extraction (the M x M window at
  /// this timestamp); "new" = only those first extracted since the previous decision (the
  /// timestamp reading of the paper's Fig. 5).
  std::string realtime = "window";
  int min_gain_cells = 4;        ///< frontiers with I <= this have no information gain
  bool local_strategies = true;  ///< false (ablation): the global strategy only
  void visit(OptionVisitor& v);
};

/// The cost C = G - t I of the paper's Eq. 1 and 2 (t = 0 while G < lambda, else gamma).
struct GvdCostOptions {
  std::string path = "gvd";  ///< G: GVD path distance (gvd) or the straight line (euclidean)
  /// Units of C: "metres" (G in m, I in m^2 of unknown area) or "cells" (G in cells, I in
  /// unknown cells: the paper's grid reading, where it asks for gamma > 1).
  std::string units = "metres";
  double gamma = 0.5;              ///< weight of I (per unit of I in `units`)
  double lambda_realtime_m = 1e9;  ///< real-time local strategy: gain ignored while G < this
  double lambda_local_m = 0.0;     ///< local strategy (paper: 0, gain always counts)
  double lambda_global_m = 1e9;    ///< greedy global order (ablation): gain ignored below this
  void visit(OptionVisitor& v);
};

/// The global strategy: clusters of global frontiers ordered by an ant-colony open tour.
struct GvdGlobalOptions {
  std::string order = "tsp";      ///< tsp, or greedy (ablation: the lowest-cost cluster)
  double cluster_radius_m = 3.0;  ///< global frontiers within this of a seed form one cluster
  int max_clusters = 40;          ///< the tour sees at most this many clusters (by gain)
  /// The paper's "cost function to reward each frontier": an arc into a cluster costs its path
  /// length less gamma times its gain (plus one shift that keeps every arc positive).
  bool frontier_reward = false;
  /// Threads the matrix of GVD path lengths between the clusters is searched on, the deciding
  /// one among them: the same matrix, and so the same tour, on any number; on a large map it is
  /// most of a global decision's time.
  int matrix_threads = 2;
  AntColonyOptions ant_colony;
  void visit(OptionVisitor& v);
};

/// Preemption, as the paper has it: new real-time local frontiers take over from any goal.
struct GvdPreemptOptions {
  bool enabled = true;
  void visit(OptionVisitor& v);
};

// The additions beyond the paper, each a policy with its own file under policies/ or a named
// step of the facade.

/// A goal is given up as soon as its frontier was observed on the way (the paper keeps a global
/// goal until it is reached).
struct ObservedGoalPolicy {
  bool enabled = true;
  /// The frontier counts as observed when its disc grown by this holds no more than delta
  /// unknown boundary cells (wider than the extraction margin: a boundary that merely moved a
  /// little is not taken for an explored one).
  double margin_m = 0.5;
  void visit(OptionVisitor& v);
};

/// Goals are GVD nodes with a radius of at least the footprint's inflation: known free and
/// standable.
struct StandabilityPolicy {
  bool enabled = true;
  void visit(OptionVisitor& v);
};

/// The goal moves from the node towards its unknown cells: the robot looks through a doorway
/// from the doorway, not from the corridor's centre line.
struct ApproachPolicy {
  bool enabled = true;
  double max_m = 1.0;  ///< by up to this, over standable known free cells
  void visit(OptionVisitor& v);
};

/// A failed goal, or one reached whose frontier stays, is not chosen again until the map around
/// it changes (GoalBlacklist).
struct BlacklistPolicy {
  bool enabled = true;
  double radius_m = 1.0;  ///< blocks goals this close (nodes shift by about a node spacing)
  int strikes = 3;        ///< failures at one place before it is given up for good
  void visit(OptionVisitor& v);
};

/// Frontiers far away by GVD path are not the local strategies' (the paper has no limit).
struct PathLimitsPolicy {
  bool enabled = true;
  /// A window frontier with a longer GVD path is reserved, not real-time local: it lies beyond
  /// a wall, and the robot would leave the window to reach it.
  double realtime_max_path_m = 16.0;
  /// A reserved frontier with a longer GVD path is left to the global strategy: it lies in
  /// another part of the map.
  double local_max_path_m = 12.0;
  void visit(OptionVisitor& v);
};

/// Classic frontiers the GVD does not show around the robot are visited before it leaves.
struct PocketsPolicy {
  bool enabled = true;
  double window_m = 8.0;  ///< the square around the robot searched (also by passing_pockets)
  void visit(OptionVisitor& v);
};

/// The nearest pocket the robot drives past joins V_current.
struct PassingPocketsPolicy {
  bool enabled = true;
  double radius_m = 2.5;  ///< within this free-space path of the robot
  void visit(OptionVisitor& v);
};

/// Before a goal takes the robot away from a pocket (the goal leave_m or more from it), the
/// nearest pocket no candidate shows, nearer than the goal and within radius_m of path, is
/// cleared first: left behind, it is a trip across the map at the end of the run.
struct DeparturePocketsPolicy {
  bool enabled = false;
  double leave_m = 4.0;   ///< a goal this far from a pocket (straight line) leaves it behind
  double radius_m = 5.0;  ///< pockets within this free-space path of the robot
  void visit(OptionVisitor& v);
};

/// Asked again on the way, the robot keeps heading for its frontier unless another is clearly
/// better.
struct GoalKeepingPolicy {
  bool enabled = true;
  /// Another real-time or local frontier takes over only when it costs this much less.
  double switch_margin_m = 0.3;
  /// A global goal is kept while its frontier is still a global candidate, instead of solving
  /// the tour again from where the robot stands (an open tour solved mid-way can start at the
  /// other end of the map).
  bool keep_global_goal = true;
  void visit(OptionVisitor& v);
};

/// The global strategy also orders the classic frontiers no global GVD frontier shows.
struct GlobalPocketsPolicy {
  bool enabled = true;
  void visit(OptionVisitor& v);
};

/// With all three sets empty: the classic frontiers the GVD cannot show (narrow passages, low
/// clearance), then retries of blacklisted ones, before finishing.
struct FallbackPolicy {
  bool enabled = true;
  std::string order = "nearest";  ///< nearest (free-space steps) or tsp (as the global tour)
  void visit(OptionVisitor& v);
};

/// Within the fallback: frontiers whose goal could not see them, or with nowhere to stand, are
/// looked at from the standing cell that sees most of what lies beyond them.
struct ViewPosesPolicy {
  bool enabled = true;
  double min_distance_m = 0.3;  ///< a pose nearer the robot (the goal tolerance) is no goal
  ViewPoseOptions search;
  void visit(OptionVisitor& v);
};

/// With nothing left for the fallback: short classic frontiers that open onto unknown space
/// (a door narrower than the robot shows only such a frontier).
struct LastLookPolicy {
  bool enabled = true;
  double min_size_m = 0.3;  ///< the shortest frontier looked at
  double depth_m = 2.0;     ///< a ray through it must run this far through unknown cells
  int min_new_cells = 24;   ///< a look that maps no more counts as idle
  void visit(OptionVisitor& v);
};

/// When the fallback's series of goals ends: leftovers it can neither reach nor see.
struct FinishPolicy {
  bool enabled = true;
  int idle_goals = 3;      ///< finish after this many idle fallback goals in a row
  int min_new_cells = 24;  ///< a classic fallback goal that maps no more counts as idle
  /// Finish rather than send the robot back where it was before its last fallback goal while
  /// the map gained no more than min_new_cells.
  bool on_return = true;
  void visit(OptionVisitor& v);
};

/// Teams (docs/multi-robot.md): each robot explores the frontiers of its own region of the GVD
/// (policies/team_partition.h).
struct TeamPartitionPolicy {
  bool enabled = true;
  /// A frontier this close to a teammate's goal is that teammate's [m].
  double goal_radius_m = 1.0;
  void visit(OptionVisitor& v);
};

struct GvdExplorerOptions {
  GvdFrontierStageOptions frontiers;
  GvdSetsOptions sets;
  GvdCostOptions cost;
  GvdGlobalOptions global;
  GvdPreemptOptions preempt;
  ObservedGoalPolicy observed_goal;
  StandabilityPolicy standability;
  ApproachPolicy approach;
  BlacklistPolicy blacklist;
  PathLimitsPolicy path_limits;
  PocketsPolicy pockets;
  PassingPocketsPolicy passing_pockets;
  DeparturePocketsPolicy departure_pockets;
  GoalKeepingPolicy goal_keeping;
  GlobalPocketsPolicy global_pockets;
  FallbackPolicy fallback;
  ViewPosesPolicy view_poses;
  LastLookPolicy last_look;
  FinishPolicy finish;
  TeamPartitionPolicy team;
  GvdOptions gvd;
  /// Classic frontiers (pockets, fallback, the wavefront source). min_size_m 0.5: a frontier
  /// shorter than the robot's inflated width (2 x 0.28 m) cannot lead it anywhere.
  FrontierOptions classic{0.5, 1.0};
  void visit(OptionVisitor& v);
};

}  // namespace gvdx
