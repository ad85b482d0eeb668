#pragma once
// GVD-Exploration (Chen et al., sections III-B and III-C): heuristic frontiers fused on the
// incrementally updated GVD (Algorithm 1, see heuristic_frontiers.h) and the multi-strategy
// frontier assignment:
//
//  1. real-time local: V_current, the local frontiers of the current extraction (in the M x M
//     window around the robot; realtime_frontiers = new: only those extracted since the last
//     decision); cost C = G - t I with lambda large, i.e. the GVD path distance G alone; nearest
//     wins.
//     Pockets (not in the paper): classic frontiers the GVD does not show (too few unknown
//     cells for delta, no node with the inflation clearance beside them). The nearest within
//     pass_radius_m of free-space path joins V_current (the robot clears it as it passes); with
//     V_current empty, those in the pocket_window_m square around the robot are visited,
//     nearest first, before the robot leaves the area (otherwise they are left for the
//     fallback at the end of the run, with the robot far away).
//  2. local: the reserved local frontiers V_local (extracted at earlier timestamps and still
//     frontiers) within local_max_path_m of GVD path (not in the paper: a reserved frontier
//     further away is in another sub-area, and joins V_global); frontiers without information
//     gain are dropped first; lambda = 0, so C = G - gamma I for every frontier.
//  3. global: the global frontiers V_global (all GVD nodes, Algorithm 1) that are not local ones
//     (and the reserved ones beyond local_max_path_m);
//     those without gain are dropped, the rest clustered; an ant colony orders the clusters as
//     an open path from the robot (the paper's virtual start with zero return costs); the robot
//     goes to the first cluster of the best tour and keeps that goal until it is reached, fails,
//     its frontier is observed, or new real-time local frontiers preempt it. A decision asked
//     for on the way that takes no real-time, pocket or local frontier keeps it too, while its
//     frontier is still a global candidate (keep_global_goal; off, the tour is solved again from
//     where the robot stands). With global_pockets (not in the paper), the classic frontiers no
//     GVD frontier shows join the tour.
//  All three empty: finished, but only after the fallback below found nothing either.
//
// Timestamps. Every local extraction (at each decision and, throttled, after scans in observe())
// is matched against the remembered local frontiers by position; an unmatched one is new and
// stamped with the time it first appeared. V_current holds those first seen after the previous
// decision, V_local the older ones. A record lives while the current GVD still has a heuristic
// frontier (local or global extraction) within match_radius_m of it; the record then moves
// there, so every goal is a node of the current diagram.
//
// Preemption (the paper: "once the local frontiers extracted, the robot will immediately choose
// this strategy"): while a local, global or fallback goal is active, observe() asks for a
// decision when a new local frontier appears. Any goal is also given up, by asking for a
// decision, as soon as its own frontier has no unknown cells above delta left (it was observed
// on the way).
//
// Robustness:
//  - Goals are GVD nodes with radius (clearance to obstacles AND unknown cells) >= the footprint's
//    inflation radius: known free and standable, and reachable on the GVD from the robot
//    (finite GVD path distance). Nodes with less clearance are not goals.
//  - A failed goal, or a goal reached whose frontier is still unexplored, is blacklisted
//    (GoalBlacklist): not chosen again until the map around it changes, never more than
//    blacklist_strikes times at one place.
//  - Fallback: passages narrower than about 3 cells carry no diagram, and a frontier may lie
//    where no node with enough clearance exists. When all three sets are empty, the classic
//    wavefront frontiers (reachable through known free space, each with a standable goal) are
//    searched; the nearest by free-space path that is not blacklisted becomes the goal
//    (strategy "fallback"). When all are blacklisted, the nearest not given up for good is
//    retried (as Nearest does: an entry may block a frontier that its own goal could not see,
//    with nothing around it left to change).
//  - View poses (option view_poses, on): when the fallback has only blacklisted classic frontiers
//    left, or frontiers with nowhere to stand near them, each is looked at from the standing
//    cell that sees most of the unknown cells beyond it (view_pose.h), before the retries
//    (strategy "view"): a room seen through a door narrower than the robot.
//  - Last look (option last_look, on): with nothing left for the fallback, the classic
//    frontiers shorter than its minimum (from last_look_min_size_m) that open onto unknown space
//    (last_look_depth_m) are visited (strategy "last_look"): a door narrower than the robot
//    shows only such a frontier.
//    The run ends `finished` only when no frontier is left but those given up for good (and,
//    with the last look, short ones whose far side is mapped), or when fallback_idle_goals
//    fallback goals in a row ended idle (a classic fallback goal or a last look mapping no more
//    than fallback_min_new_cells or last_look_min_new_cells, a view pose mapping none: leftovers
//    it can neither reach nor see, which drift past the blacklist as the map around them fills
//    in), or when it would send the robot back where it was before its last goal while the map
//    gained no more than fallback_min_new_cells (fallback_finish_on_return).
//
// Ablations (config): path_cost euclidean (instead of GVD path distance), global_order greedy
// (nearest cluster instead of the TSP), local_strategies false (global strategy only), frontiers
// wavefront (classic frontiers, each standing goal as a node, instead of GVD frontiers).

#include <cstdint>
#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

#include "gvdx/explore/explorer.h"
#include "gvdx/explore/heuristic_frontiers.h"
#include "gvdx/frontier/goal_blacklist.h"
#include "gvdx/frontier/view_pose.h"
#include "gvdx/frontier/wavefront.h"
#include "gvdx/gvd/gvd.h"
#include "gvdx/gvd/planner.h"
#include "gvdx/tour/ant_colony.h"

namespace gvdx {

struct GvdExplorerOptions {
  int delta = 8;                   ///< Algorithm 1: a frontier node needs > delta unknown cells
  double disc_margin_cells = 2.0;  ///< disc boundary: unknown cells within r_i + this count
  double window_m = 8.0;           ///< M: side of the local window centred on the robot
  double info_radius_m = 1.0;      ///< I(x): unknown cells within this radius of the frontier's
                                   ///< unknown boundary (the mean of the cells Algorithm 1 counted)
  double gamma = 0.5;              ///< weight of I (per m^2 of unknown area) in C = G - t I
  double lambda_realtime_m = 1e9;  ///< real-time local strategy: t = 0 while G < lambda
  double lambda_local_m = 0.0;     ///< local strategy (paper: 0, gain always counts)
  double lambda_global_m = 1e9;    ///< cluster representatives ranked by C with this lambda
  int min_gain_cells = 4;          ///< frontiers with I <= this have no information gain
  double match_radius_m = 1.0;     ///< a local frontier within this of a record is that record
  double cluster_radius_m = 3.0;   ///< global frontiers within this of a seed form one cluster
  int max_clusters = 40;           ///< the TSP sees at most this many clusters (by gain)
  /// V_current, the real-time local frontiers: "window" = the whole current local extraction
  /// (every frontier in the M x M window at this timestamp), "new" = only those first extracted
  /// since the previous decision. See docs/method.md.
  std::string realtime_frontiers = "window";
  /// A window frontier whose GVD path is longer than this is not real-time local but reserved
  /// (V_local): it lies beyond a wall, and the robot would leave the window to reach it. Without
  /// it, soak plan 65 drove 110 m to a frontier 3 m away, preempting everything on the way
  /// (0: no limit, the paper's rule). Sweep in docs/method.md.
  double realtime_max_path_m = 16.0;
  /// A reserved frontier (V_local) whose GVD path is longer than this is left to the global
  /// strategy: it is in another part of the map, and the local strategy, nearest first, drove
  /// the robot back and forth between far reserved frontiers in mazes and large plans (0: no
  /// limit, the paper's rule). Sweep in docs/method.md (fourth pass).
  double local_max_path_m = 12.0;
  bool preempt = true;            ///< new real-time local frontiers preempt local/global goals
  double observe_period_s = 0.3;  ///< local extraction in observe() at most this often
  bool replan_on_target_explored = true;  ///< re-decide when the goal's frontier was observed
  /// The goal's frontier counts as observed when its disc grown by this margin holds no more than
  /// delta unknown cells bordering free space (wider than the extraction margin, so a boundary
  /// that merely moved a little is not taken for an explored one).
  double explored_margin_m = 0.5;
  /// The goal is the node moved towards the mean of its unknown cells by up to this distance,
  /// over known free cells with no occupied cell within the inflation radius (+1 cell): the
  /// robot looks through a doorway from the doorway, not from the corridor's centre line.
  double approach_max_m = 1.0;
  double blacklist_radius_m = 1.0;    ///< a failed goal blocks goals this close to it (frontier
                                      ///< nodes shift by about a node spacing as the map grows)
  int blacklist_strikes = 3;          ///< failures at one place before it is given up for good
  bool fallback_to_wavefront = true;  ///< classic frontiers when the GVD shows none (see header)
  /// Pockets: when V_current is empty, the classic frontiers (wavefront.min_size_m and up) in
  /// a pocket_window_m square around the robot, which the GVD does not show, are visited (the
  /// nearest first) before the robot leaves for a reserved or global frontier; 0: off (then they
  /// wait for the fallback, at the end of the run).
  double pocket_window_m = 8.0;
  /// Passing pockets: the nearest classic frontier of the pocket window within this free-space
  /// path (8-connected steps) of the robot that no real-time GVD frontier shows joins V_current,
  /// so that a pocket the robot drives past is cleared then, not at the end of the run; 0: off.
  /// Sweep 1.5, 2.5, 4 m in docs/method.md.
  double pass_radius_m = 2.5;
  /// Asked again on the way (a new frontier, DecisionReason::kRequested), the real-time or
  /// local frontier the robot heads for is kept unless another costs this much less: without
  /// it two pockets on either side swapped places as the robot turned (a stuck run, soak plan 29:
  /// 0.2 m apart in cost each time). The passing pocket it heads for therefore stays a candidate
  /// even when a GVD frontier now shows it (soak plan 47). Sweep 0, 0.3, 1 m in docs/method.md.
  double switch_margin_m = 0.3;
  /// Asked again on the way to a global goal (a new local frontier the decision does not take,
  /// say), the robot keeps the goal while its frontier is still a global candidate (within
  /// match_radius_m), unexplored, instead of solving the tour again from where it stands. An
  /// open tour solved mid-way can start at the other end of the map: noisy soak plan 108 swung
  /// between a room behind a door the noise narrows and a goal 25 m away, 170 s a swing, each
  /// swing striking a frontier of the room 1 m from the last, until the stuck rule ended the run
  /// at known coverage 0.983. docs/method.md, tenth pass.
  bool keep_global_goal = true;
  /// The global strategy also orders the classic frontiers (wavefront.min_size_m and up) that
  /// no global GVD frontier shows, beside the GVD frontiers: the pockets the robot left behind
  /// are cleared when the tour passes their area, not by the fallback at the end, crossing the
  /// map for each (a 28 x 41 m soak plan spent 900 s after 99 % coverage on them). Generated
  /// plans -4 to -6 % summed time; see docs/method.md (fourth pass).
  bool global_pockets = true;
  /// Fallback order: "tsp" (clusters ordered as by the global strategy) or "nearest" (the
  /// nearest by free-space step count).
  std::string fallback_order = "nearest";
  /// The fallback finishes once this many of its goals in a row ended (reached or failed)
  /// without a cell of the map becoming known; 0: never. Leftovers the robot can neither reach
  /// nor see drift by more than the blacklist radius as the map around them fills in, so the
  /// blacklist alone let it cross the map between two of them until the stuck rule ended the run
  /// (soak plan 238 with noise: known coverage 0.998, 620 s of fallback goals, none mapping a
  /// cell). Applies to the last look too.
  int fallback_idle_goals = 3;
  /// A fallback goal (a classic frontier, or a retry) that maps no more cells than this counts
  /// as idle too. Willow's last 1100 s were retries across the building, each mapping a few
  /// cells outside it through a gap of the outer wall, so three idle goals in a row never came
  /// (one run at the sweep's 7200 s cap); with 24, willow -13 % mean time at the
  /// same coverage (docs/method.md, eleventh pass). View poses are not counted so: a look into a
  /// room's corner beside a narrow door maps a few dozen cells, and those are what is left.
  int fallback_min_new_cells = 24;
  /// The fallback finishes when it would send the robot back where it was before its last goal
  /// while the map has gained no more than fallback_min_new_cells: within twice blacklist_radius_m
  /// (a leftover's goal moves about that far per failure) of a goal chosen since then, the last one
  /// aside (view poses within twice the same radius of the robot aside too: each is tried once, and
  /// the robot shuffles between poses beside a door). Going back can only end as it did: soak plan
  /// 112 with noise visited two leftovers 30 m apart in turn for 410 s at known coverage 0.996,
  /// each trip too long for fallback_idle_goals to end it before the stuck rule did.
  bool fallback_finish_on_return = true;
  /// Last look: when the fallback has nothing left, the classic frontiers from
  /// last_look_min_size_m up (shorter than wavefront.min_size_m) that open onto unknown space (a
  /// ray from the goal through one of their unknown cells runs last_look_depth_m through unknown
  /// cells of the map) are visited, the nearest first, before the run finishes (blacklisted as
  /// any goal reached whose frontier stays). A door narrower than the robot shows only such a
  /// frontier (soak plans 41, 177 and 362), while a wall corner the laser missed has the wall's
  /// far side, mapped, behind it. On a scanned building the unknown outside is behind every
  /// short gap of an outer wall, and one look through a gap maps a few cells: a last-look goal
  /// that maps no more than last_look_min_new_cells counts as idle for fallback_idle_goals, so
  /// three such looks in a row end the run (without that, willow timed out in four of five
  /// starts; with it, the shared real maps cost +1.4 % summed time; docs/method.md, eighth pass).
  bool last_look = true;
  double last_look_min_size_m = 0.3;
  double last_look_depth_m = 2.0;
  int last_look_min_new_cells = 24;
  /// View poses (not in the paper): when the fallback has no classic frontier left but blacklisted
  /// ones, each blacklisted classic frontier (its goal could not see it) and each one the
  /// wavefront gives no goal (nowhere to stand within wavefront.goal_search_radius_m of it) is
  /// looked at from the standing cell that sees most of the unknown cells beyond it
  /// (view_pose.h), the nearest by free-space steps first (strategy "view"), before the retries.
  /// A room seen through a door narrower than the robot is mapped only in the cone of the first
  /// look; its corners on either side are seen through the door at a slant. Each pose is tried
  /// once; the idle rule above ends a series that maps nothing.
  bool view_poses = true;
  /// A view pose nearer the robot than this is not a goal: the navigator counts it reached where
  /// the robot stands (set it to the navigator's goal tolerance; the simulator's is 0.3 m), so
  /// the look maps nothing and counts as idle. On a lattice of every cell, two such poses beside
  /// the robot in a row ended turtlebot3_house early (docs/method.md, eleventh pass).
  double view_min_distance_m = 0.3;
  ViewPoseOptions view;
  // Ablations.
  std::string path_cost = "gvd";     ///< gvd | euclidean
  std::string global_order = "tsp";  ///< tsp | greedy
  bool local_strategies = true;      ///< false: the global strategy only
  std::string frontiers = "gvd";     ///< gvd | wavefront
  GvdOptions gvd;
  AntColonyOptions ant_colony;
  /// Classic frontiers (fallback and the wavefront ablation). min_size_m 0.5 (Nearest: 0.3): a
  /// frontier shorter than the robot's inflated width (2 x 0.28 m) cannot lead it anywhere, and
  /// chasing 3-4 cell pockets in wall corners at the end of a run cost env-3 23 s (111 -> 88 s)
  /// and env-6 93 s at no coverage (1.0000 either way); 0.7 lost 0.1 % coverage.
  FrontierOptions wavefront{0.5, 1.0};
  void visit(OptionVisitor& v);
};

class GvdExplorer : public Explorer {
 public:
  GvdExplorer(Footprint footprint, GvdExplorerOptions options, std::uint64_t seed);

  std::string_view name() const override { return "gvd"; }
  bool observe(const OccupancyGrid& map, const MapChange& change, Pose2 robot, double time_s,
               Profiler* profiler) override;
  Decision decide(const DecisionContext& context, Profiler* profiler) override;
  ExplorerPicture picture() const override;

  /// A frontier the assignment considered (for tests and pictures).
  struct Candidate {
    HeuristicFrontier f;
    double cost_m = 0.0;   ///< G, the path distance from the robot
    double gain_m2 = 0.0;  ///< I, as unknown area
    int record = -1;       ///< index of its local record, -1 for a global frontier
  };
  struct Sets {
    std::vector<Candidate> current, local, global;
  };
  /// The sets as the last decision saw them (after pruning).
  const Sets& lastSets() const { return sets_; }
  const Gvd& gvd() const { return gvd_; }

 private:
  struct Record {
    Point2 position;
    double first_seen = 0.0;
    bool preempted = false;  // it already asked for one decision
  };
  struct Target {
    Point2 goal;
    Point2 frontier;  // the frontier's position: what the blacklist is checked against
    Cell cell;
    double radius_cells = 0.0;
    bool gvd_node = true;     // its disc is free by construction
    std::vector<Cell> cells;  // a classic frontier's cells: explored when none is one any more
    std::string_view strategy;
  };

  void syncGvd(const OccupancyGrid& map, const MapChange* change, Profiler* profiler);
  std::vector<HeuristicFrontier> extractLocal(const OccupancyGrid& map, Point2 robot);
  std::vector<HeuristicFrontier> extractGlobal(const OccupancyGrid& map, Point2 robot);
  /// Classic frontiers reachable from robot, over the whole map or (window_m > 0) over the
  /// window_m x window_m square around it only. path_m (optional) receives, for each, the
  /// 8-connected step count from the robot to its goal through known free space of the searched
  /// area, in metres (+inf where there is none); steps_out (optional, with path_m) the step
  /// counts themselves, per cell of the searched area.
  std::vector<HeuristicFrontier> wavefrontFrontiers(WavefrontFrontierDetector& detector,
                                                    const OccupancyGrid& map, Point2 robot,
                                                    double window_m = 0.0,
                                                    std::vector<double>* path_m = nullptr,
                                                    std::vector<float>* steps_out = nullptr);
  /// Matches local frontiers to records; returns how many records it created.
  int stampLocal(const std::vector<HeuristicFrontier>& local, double time_s);
  /// GVD paths for the path costs and the tour matrix: they keep the robot's radius of
  /// clearance. Not the navigation's inflation radius: the GVD's distances count unknown cells
  /// as obstacles and the navigation does not, so that cut off frontiers navigation reaches
  /// (tried: 5 to 10 % more time on env-5, env-6 and env-b over 5 trials, docs/method.md). A
  /// frontier behind a gap only the GVD passes fails and is blacklisted instead.
  GvdPlanner pathPlanner() const;
  std::vector<double> pathCosts(Point2 robot, const std::vector<HeuristicFrontier>& fs) const;
  bool targetExplored() const;
  Decision goTo(const Candidate& c, std::string_view strategy);
  bool standable(Cell c) const;
  Point2 approach(const HeuristicFrontier& f) const;
  /// Appends to sets_.global the reachable classic frontiers, not blacklisted, that no GVD
  /// frontier already there shows (global_pockets).
  void addClassicFrontiers(const OccupancyGrid& map, Point2 robot);
  /// What the fallback's search over the whole map found besides its candidates.
  struct Leftovers {
    std::vector<Candidate> retry;     ///< blacklisted, but not given up for good
    std::vector<Candidate> given_up;  ///< blacklisted for good: their goals cannot see them
    std::vector<float> steps;         ///< 8-connected free-space steps from the robot, per cell
  };
  /// The fallback's candidates: the classic frontiers, costed by the free-space path; the
  /// blacklisted ones go to leftovers (when given) instead.
  std::vector<Candidate> classicCandidates(WavefrontFrontierDetector& detector,
                                           const OccupancyGrid& map, Point2 robot,
                                           Leftovers* leftovers);
  /// The view poses (view_poses) of the blacklisted classic frontiers and of those the
  /// classicCandidates() call that filled leftovers found no goal for, costed by its free-space
  /// steps; poses tried before are passed over.
  std::vector<Candidate> viewCandidates(const OccupancyGrid& map, Point2 robot,
                                        const Leftovers& leftovers);
  Decision globalStrategy(const std::vector<Candidate>& candidates, Point2 robot,
                          std::string_view strategy);
  /// Counts the fallback goals in a row that ended without mapping a cell (fallback_idle_goals).
  void countIdleFallbackGoals(const DecisionContext& context);
  /// Whether the fallback's decision d sends the robot back near a fallback goal chosen before
  /// the last one since the map last gained a known cell (fallback_finish_on_return); records
  /// d's goal otherwise.
  bool fallbackGoesBack(const DecisionContext& context, const Decision& d);

  Footprint footprint_;
  GvdExplorerOptions options_;
  HeuristicFrontierOptions hf_;
  Gvd gvd_;
  bool gvd_valid_ = false;
  WavefrontFrontierDetector detector_;
  WavefrontFrontierDetector last_look_detector_;  // last_look_min_size_m and up
  GoalBlacklist blacklist_;
  AntColonySolver colony_;
  std::vector<Record> records_;
  double last_decision_s_ = -1.0;
  double last_observe_extract_s_ = -1e9;
  std::optional<Target> target_;
  int idle_fallback_goals_ = 0;
  std::optional<std::size_t> fallback_known_cells_;    // known cells when the goal was chosen
  std::vector<Point2> fallback_goals_unchanged_;       // chosen while the map gained no cell
  std::size_t fallback_goals_known_cells_ = 0;         // known cells while they were chosen
  std::unordered_set<std::int64_t> tried_view_poses_;  // world cell keys: each is tried once
  Sets sets_;
  std::vector<Point2> tour_;
};

}  // namespace gvdx
