#pragma once
// GVD-Exploration (Chen et al., sections III-B and III-C) as a pipeline of the paper's stages,
// with every addition beyond the paper a named policy that its options switch on or off.
//
// decide(), in the paper's order:
//  0. settle the last goal: a failed goal, or one reached whose frontier stays, is blacklisted
//     [blacklist]; the finish rules count it [finish];
//  1. extract the local (M x M window) and global heuristic frontiers on the incrementally
//     updated GVD (Algorithm 1, heuristic_frontiers.h) and stamp the local ones in the frontier
//     memory (frontier_memory.h);
//  2. cost every frontier by GVD path distance G and gain I, and build V_current, V_local and
//     V_global (candidate_sets.h) [standability, blacklist, path_limits];
//  3. real-time local strategy: the lowest C over V_current, lambda large [passing_pockets
//     joins the set, goal_keeping favours the frontier the robot heads for; a goal of this or
//     the next two strategies that takes the robot away from a pocket waits for it:
//     departure_pockets];
//     [pockets: the pockets around the robot before it leaves the area];
//  4. local strategy: the lowest C over V_local, lambda = 0 [goal_keeping];
//  5. global strategy: clusters of V_global ordered by an ant-colony open tour from the robot
//     as the virtual start (strategies.h) [global_pockets join, goal_keeping keeps the goal];
//  6. all three empty: finished (the paper) [fallback, view_poses, last_look and finish run
//     first, policies/fallback.h].
// observe() keeps the GVD up to date after every scan and asks for a decision when new local
// frontiers appear (the paper's preemption) [or when the goal's frontier was observed on the
// way: observed_goal]. The goal is the frontier's node [moved towards its unknown cells:
// approach].
//
// Names in [brackets] are the policies of options.h, each in its own file under policies/ or a
// step of this facade; presets.h configures them (gvd-paper: all off; gvd: the default).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gvdx/explore/disc_count_cache.h"
#include "gvdx/explore/explorer.h"
#include "gvdx/explore/gvd/candidate.h"
#include "gvdx/explore/gvd/candidate_sets.h"
#include "gvdx/explore/gvd/frontier_memory.h"
#include "gvdx/explore/gvd/options.h"
#include "gvdx/explore/gvd/policies/fallback.h"
#include "gvdx/explore/gvd/policies/finish.h"
#include "gvdx/explore/gvd/policies/goal_keeping.h"
#include "gvdx/explore/gvd/strategies.h"
#include "gvdx/frontier/information_gain.h"

namespace gvdx {

class PocketSearch;

class GvdExplorer : public Explorer {
 public:
  /// name: the method name it reports (gvd, gvd-paper). information_radius_m: the radius of the
  /// information gain I (explorer.information_radius_m, the one every method uses).
  GvdExplorer(Footprint footprint, GvdExplorerOptions options, std::uint64_t seed,
              std::string name = "gvd", double information_radius_m = kDefaultInformationRadiusM);

  std::string_view name() const override { return name_; }
  /// The classic frontiers' rule (explorer.gvd.classic: min_size_m, max_enclosed_unknown_m2):
  /// the GVD frontiers have no length, and the classic ones are what the pockets and the
  /// fallback go to.
  FrontierRule frontierRule() const override {
    return {options_.classic.min_size_m, options_.classic.max_enclosed_unknown_m2};
  }
  bool observe(const OccupancyGrid& map, const MapChange& change, Pose2 robot, double time_s,
               Profiler* profiler) override;
  Decision decide(const DecisionContext& context, Profiler* profiler) override;
  ExplorerPicture picture() const override;

  using Candidate = GvdCandidate;
  using Sets = GvdCandidateSets;
  /// The sets as the last decision saw them (for pictures and tests); the global candidates'
  /// costs are measured only where that decision was the global strategy's (GvdCandidate).
  const Sets& lastSets() const { return sets_; }
  const Gvd& gvd() const { return gvd_; }

 private:
  void syncGvd(const OccupancyGrid& map, const MapChange* change, Profiler* profiler);
  /// Gvd::refresh(), where something recorded waits for it.
  void refreshGvd(Profiler* profiler);
  /// The enclosed-unknown rule of classic.max_enclosed_unknown_m2 at map's resolution.
  EnclosedPockets enclosed(const OccupancyGrid& map) const;
  std::vector<HeuristicFrontier> extractLocal(const GvdScene& scene);
  std::vector<HeuristicFrontier> extractGlobal(const GvdScene& scene);
  bool targetObservedNow() const;
  void settleLastGoal(const DecisionContext& context);
  Heading headingFor(const DecisionContext& context) const;
  /// How far along the GVD a decision's path costs are measured (+inf: all of them).
  double costRadiusM(const DecisionContext& context) const;
  void buildSets(const GvdScene& scene, const std::vector<HeuristicFrontier>& local,
                 const std::vector<HeuristicFrontier>& global, double time_s, double cost_radius_m);
  /// The rules candidateSets applies (the policies' settings).
  CandidateSetRules setRules() const;
  /// Measures the global candidates that buildSets left at kFartherCost_m (completeGlobalSet):
  /// before a strategy reads V_global.
  void completeGlobalSet(const GvdScene& scene);
  Decision realtimeLocal(const GvdScene& scene, const Heading& heading, bool passing,
                         PocketSearch& pockets);
  Decision globalStrategy(const GvdScene& scene, const Heading& kept, PocketSearch& pockets,
                          Profiler* profiler);
  Decision keepGlobalGoal(const GvdScene& scene, const GvdCandidate& goal, PocketSearch& pockets);
  Decision leaveFor(PocketSearch& pockets, const GvdCandidate& c, std::string_view strategy);
  Decision fallback(const DecisionContext& context, const GvdScene& scene);
  Decision goTo(const GvdCandidate& c, std::string_view strategy);

  std::string name_;
  double information_radius_m_;
  Footprint footprint_;
  GvdExplorerOptions options_;
  HeuristicFrontierOptions hf_;
  bool wavefront_source_;
  bool realtime_new_;
  bool euclidean_cost_;
  bool fallback_tsp_;
  Gvd gvd_;
  DiscCountCache disc_counts_;  // Algorithm 1's disc counts of gvd_, kept between decisions
  bool gvd_valid_ = false;
  WavefrontFrontierDetector classic_;
  GoalBlock blocked_;
  FrontierMemory memory_;
  GlobalTour global_tour_;
  Fallback fallback_;
  FinishRules finish_;
  double last_decision_s_ = -1.0;
  double last_observe_extract_s_ = -1e9;
  std::optional<GvdTarget> target_;
  Sets sets_;
  std::vector<Point2> tour_;
};

}  // namespace gvdx
