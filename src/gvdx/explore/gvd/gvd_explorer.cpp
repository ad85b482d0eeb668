#include "gvdx/explore/gvd/gvd_explorer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "gvdx/explore/gvd/classic_frontiers.h"
#include "gvdx/explore/gvd/path_costs.h"
#include "gvdx/explore/gvd/policies/approach.h"
#include "gvdx/explore/gvd/policies/pockets.h"
#include "gvdx/explore/gvd/policies/team_partition.h"

namespace gvdx {

namespace s = gvd_strategy;

GvdExplorer::GvdExplorer(Footprint footprint, GvdExplorerOptions options, std::uint64_t seed,
                         std::string name, double information_radius_m)
    : name_(std::move(name)),
      information_radius_m_(information_radius_m),
      footprint_(footprint),
      options_(options),
      hf_{options.frontiers.delta, options.frontiers.disc_margin_cells},
      wavefront_source_(options.frontiers.source == "wavefront"),
      realtime_new_(options.sets.realtime == "new"),
      euclidean_cost_(options.cost.path == "euclidean"),
      fallback_tsp_(options.fallback.order == "tsp"),
      gvd_(options.gvd),
      classic_(footprint, options.classic),
      blocked_(options.blacklist.enabled, options.blacklist.radius_m, options.blacklist.strikes),
      memory_(options.frontiers.match_radius_m),
      global_tour_(options.global, options.cost.lambda_global_m, seed),
      fallback_(options),
      finish_(options.finish, options.last_look.min_new_cells, options.blacklist.radius_m) {}

EnclosedPockets GvdExplorer::enclosed(const OccupancyGrid& map) const {
  return {options_.classic.max_enclosed_unknown_m2, map.geometry().resolution(),
          options_.frontiers.disc_margin_cells};
}

// Each scan's change is recorded (the masks the observed-goal test reads take it at once), and
// the distances, the diagram and its graph are brought up to date where they are read first
// (refreshGvd: an extraction, a decision), not after every scan: the scans between two reads
// come to one update of the same GVD (Gvd::record) for a fraction of the work.
void GvdExplorer::syncGvd(const OccupancyGrid& map, const MapChange* change, Profiler* profiler) {
  ScopedStage stage(profiler, "gvd_update");
  if (!gvd_valid_ || gvd_.geometry() != map.geometry() || !change || change->geometry_changed) {
    gvd_.build(map);
    disc_counts_.clear();
    gvd_valid_ = true;
  } else if (!change->box.empty()) {
    gvd_.record(map, change->box);
    disc_counts_.changed(map.geometry(), change->box);
  }
}

void GvdExplorer::refreshGvd(Profiler* profiler) {
  if (gvd_.refreshed()) return;
  ScopedStage stage(profiler, "gvd_update");
  gvd_.refresh();
}

namespace {

// The classic frontiers' rule for enclosed unknown regions, applied to the GVD frontiers at the
// source: a frontier it rules out is no candidate of any set, is kept in no memory and preempts
// no goal (the classic frontiers: the detector applies it).
std::vector<HeuristicFrontier> withoutEnclosed(const GvdScene& scene,
                                               std::vector<HeuristicFrontier> fs) {
  if (scene.enclosed.enabled())
    std::erase_if(fs, [&](const HeuristicFrontier& f) {
      return scene.enclosed.contains(scene.map, scene.gvd, f);
    });
  return fs;
}

}  // namespace

std::vector<HeuristicFrontier> GvdExplorer::extractLocal(const GvdScene& scene) {
  const double window_m = options_.frontiers.window_m;
  if (!wavefront_source_)
    return withoutEnclosed(scene,
                           localHeuristicFrontiers(gvd_, scene.robot, window_m, hf_, disc_counts_));
  std::vector<HeuristicFrontier> out;
  const double h = 0.5 * window_m;
  for (const HeuristicFrontier& f : classicFrontiers(classic_, scene))
    if (std::abs(f.position.x - scene.robot.x) <= h && std::abs(f.position.y - scene.robot.y) <= h)
      out.push_back(f);
  return out;
}

std::vector<HeuristicFrontier> GvdExplorer::extractGlobal(const GvdScene& scene) {
  if (!wavefront_source_)
    return withoutEnclosed(scene, globalHeuristicFrontiers(gvd_, hf_, disc_counts_));
  return classicFrontiers(classic_, scene);
}

bool GvdExplorer::targetObservedNow() const {
  if (!target_ || gvd_.empty()) return false;
  const double margin_cells =
      std::max(options_.frontiers.disc_margin_cells,
               options_.observed_goal.margin_m / gvd_.geometry().resolution());
  return targetObserved(gvd_, *target_, margin_cells, options_.frontiers.delta);
}

bool GvdExplorer::observe(const OccupancyGrid& map, const MapChange& change, Pose2 robot,
                          double time_s, Profiler* profiler) {
  syncGvd(map, &change, profiler);
  if (!target_) return false;
  if (options_.observed_goal.enabled && targetObservedNow()) return true;
  if (!options_.preempt.enabled || !options_.sets.local_strategies ||
      target_->strategy == s::kRealtime)
    return false;
  if (time_s - last_observe_extract_s_ < options_.frontiers.observe_period_s) return false;
  last_observe_extract_s_ = time_s;
  ScopedStage stage(profiler, "observe_frontiers");
  const EnclosedPockets enclosed_rule = enclosed(map);
  const GvdScene scene{map, gvd_, robot.position(), footprint_, blocked_, enclosed_rule};
  const std::size_t before = memory_.size();
  refreshGvd(profiler);
  memory_.stamp(extractLocal(scene), time_s);
  // A new local frontier preempts the goal (the paper); one at the goal itself does not.
  bool ask = false;
  for (std::size_t i = before; i < memory_.size(); ++i) {
    if (distance(memory_.position(i), target_->goal) <= options_.frontiers.match_radius_m) continue;
    if (blocked_.contains(map, memory_.position(i))) continue;
    ask = true;
  }
  return ask;
}

void GvdExplorer::settleLastGoal(const DecisionContext& context) {
  // Failed, or reached while its frontier is still there (the goal cannot observe it): do not
  // come back until the map around it changed.
  const bool give_up =
      context.previous_goal &&
      (context.reason == DecisionReason::kGoalFailed ||
       (context.reason == DecisionReason::kGoalReached && target_ && !targetObservedNow()));
  if (give_up) {
    blocked_.add(context.map, *context.previous_goal);
    // Frontiers are checked by their position, and a goal moved by the approach policy stands
    // up to approach.max_m from it: with the goal alone the same frontier was chosen again and
    // failed at once, thousands of times. Where the goal's strike already covers the frontier,
    // a second add would count a second strike.
    if (target_ && !blocked_.contains(context.map, target_->frontier))
      blocked_.add(context.map, target_->frontier);
  }
  finish_.settle(context, target_ ? &*target_ : nullptr);
}

Heading GvdExplorer::headingFor(const DecisionContext& context) const {
  if (!options_.goal_keeping.enabled || context.reason != DecisionReason::kRequested || !target_)
    return {};
  return {target_->frontier, options_.frontiers.match_radius_m,
          options_.goal_keeping.switch_margin_m};
}

double GvdExplorer::costRadiusM(const DecisionContext& context) const {
  // With both path limits, a frontier farther than both from the robot can only be global, and
  // only the global strategy reads V_global: a search out to the limits serves the other
  // decisions (on a large map a small part of one over the whole graph, without the contracted
  // chains), and the global set is completed when the decision comes to it. A team compares
  // every candidate's cost.
  const PathLimitsPolicy& limits = options_.path_limits;
  const bool team = options_.team.enabled && !context.team.empty();
  if (!limits.enabled || limits.realtime_max_path_m <= 0.0 || limits.local_max_path_m <= 0.0 ||
      team)
    return std::numeric_limits<double>::infinity();
  return std::max(limits.realtime_max_path_m, limits.local_max_path_m);
}

void GvdExplorer::completeGlobalSet(const GvdScene& scene) {
  std::vector<HeuristicFrontier> fs;
  for (const GvdCandidate& c : sets_.global)
    if (c.cost_m == kFartherCost_m) fs.push_back(c.f);
  if (fs.empty()) return;
  gvdx::completeGlobalSet(scene, sets_.global, gvdPathCosts(gvd_, footprint_, scene.robot, fs),
                          setRules());
}

CandidateSetRules GvdExplorer::setRules() const {
  CandidateSetRules rules;
  rules.realtime_new = realtime_new_;
  rules.min_gain_cells = options_.sets.min_gain_cells;
  rules.info_radius_m = information_radius_m_;
  if (options_.standability.enabled) rules.min_node_radius_m = footprint_.inflation_m;
  if (options_.path_limits.enabled) {
    rules.realtime_max_path_m = options_.path_limits.realtime_max_path_m;
    rules.local_max_path_m = options_.path_limits.local_max_path_m;
  }
  return rules;
}

void GvdExplorer::buildSets(const GvdScene& scene, const std::vector<HeuristicFrontier>& local,
                            const std::vector<HeuristicFrontier>& global, double time_s,
                            double cost_radius_m) {
  const std::vector<ExtractedFrontier> frontiers = mergeExtractions(
      local, global, memory_, options_.frontiers.match_radius_m, options_.sets.local_strategies);
  std::vector<HeuristicFrontier> fs;
  for (const ExtractedFrontier& e : frontiers) fs.push_back(e.f);
  const std::vector<double> g =
      euclidean_cost_ ? straightLineCosts(scene.robot, fs)
                      : gvdPathCosts(gvd_, footprint_, scene.robot, fs, cost_radius_m);
  sets_ = candidateSets(scene, frontiers, g, memory_, last_decision_s_, setRules());
  last_decision_s_ = time_s;
}

Decision GvdExplorer::decide(const DecisionContext& context, Profiler* profiler) {
  if (!gvd_valid_ || gvd_.geometry() != context.map.geometry())
    syncGvd(context.map, nullptr, profiler);
  refreshGvd(profiler);
  settleLastGoal(context);
  const Heading heading = headingFor(context);
  const bool keep_global = heading.any() && options_.goal_keeping.keep_global_goal &&
                           target_->strategy == s::kGlobal && !targetObservedNow();
  target_.reset();
  const EnclosedPockets enclosed_rule = enclosed(context.map);
  const GvdScene scene{context.map, gvd_,     context.robot.position(),
                       footprint_,  blocked_, enclosed_rule};
  std::vector<HeuristicFrontier> local, global;
  {
    ScopedStage stage(profiler, "frontiers");
    if (options_.sets.local_strategies) local = extractLocal(scene);
    global = extractGlobal(scene);
    memory_.stamp(local, context.time_s);
  }
  ScopedStage stage(profiler, "assignment");
  buildSets(scene, local, global, context.time_s, costRadiusM(context));
  if (options_.team.enabled) partitionSets(sets_, scene, context.team, options_.team);
  const bool pockets_apply = !wavefront_source_;
  PocketSearch pockets(classic_, scene, options_.pockets.window_m);
  bool passing = false;
  if (pockets_apply && options_.passing_pockets.enabled)
    if (const GvdCandidate* p =
            passingPocket(pockets, sets_.current, options_.passing_pockets.radius_m,
                          options_.frontiers.match_radius_m, heading)) {
      sets_.current.push_back(*p);
      passing = true;
    }
  if (!sets_.current.empty()) return realtimeLocal(scene, heading, passing, pockets);
  if (pockets_apply && options_.pockets.enabled)
    if (const GvdCandidate* p = nearestPocket(pockets, scene.robot)) {
      tour_.clear();
      sets_.local.push_back(*p);
      return goTo(sets_.local.back(), s::kPocket);
    }
  const AssignmentCost cost(options_.cost, context.map.geometry().resolution());
  const auto bonus = [&](const GvdCandidate& c) { return heading.bonus(c); };
  if (!sets_.local.empty()) {
    tour_.clear();
    return leaveFor(pockets,
                    sets_.local[lowestCost(sets_.local, cost, options_.cost.lambda_local_m, bonus)],
                    s::kLocal);
  }
  {
    ScopedStage global_costs(profiler, "global_costs");
    completeGlobalSet(scene);
  }
  if (!sets_.global.empty())
    return globalStrategy(scene, keep_global ? heading : Heading{}, pockets, profiler);
  tour_.clear();
  if (options_.fallback.enabled) return fallback(context, scene);
  return Decision::finished();  // the paper: all three sets empty
}

Decision GvdExplorer::realtimeLocal(const GvdScene& scene, const Heading& heading, bool passing,
                                    PocketSearch& pockets) {
  tour_.clear();
  const AssignmentCost cost(options_.cost, scene.map.geometry().resolution());
  const std::size_t best = lowestCost(sets_.current, cost, options_.cost.lambda_realtime_m,
                                      [&](const GvdCandidate& c) { return heading.bonus(c); });
  const bool pocket = passing && best + 1 == sets_.current.size();
  if (pocket) return goTo(sets_.current[best], s::kPassing);
  return leaveFor(pockets, sets_.current[best], s::kRealtime);
}

Decision GvdExplorer::globalStrategy(const GvdScene& scene, const Heading& kept,
                                     PocketSearch& pockets, Profiler* profiler) {
  // A kept goal on its GVD frontier itself stays whatever classic frontiers join the set (none
  // lies nearer it): the whole-map search for them is left out.
  const GvdCandidate* kept_gvd = kept.keptAmong(sets_.global);
  if (kept_gvd && kept.isAt(*kept_gvd)) return keepGlobalGoal(scene, *kept_gvd, pockets);
  if (options_.global_pockets.enabled && !wavefront_source_) {
    // The classic frontiers no global GVD frontier shows join the tour.
    ScopedStage stage(profiler, "global_pockets");
    const std::size_t gvd_frontiers = sets_.global.size();
    for (const GvdCandidate& c : classicCandidates(classic_, scene, nullptr)) {
      if (c.cost_m >= kUnreachableCost_m) continue;
      bool shown = false;
      for (std::size_t k = 0; k < gvd_frontiers && !shown; ++k)
        shown = withinDistance(sets_.global[k].f.look_at, c.f.look_at,
                               options_.frontiers.match_radius_m);
      if (!shown) sets_.global.push_back(c);
    }
  }
  if (const GvdCandidate* goal = kept.keptAmong(sets_.global))
    return keepGlobalGoal(scene, *goal, pockets);
  ScopedStage stage(profiler, "global_tour");
  const AssignmentCost cost(options_.cost, scene.map.geometry().resolution());
  const std::size_t first = global_tour_.solve(
      sets_.global, scene.robot, cost, euclidean_cost_ ? nullptr : &gvd_, footprint_, tour_);
  return leaveFor(pockets, sets_.global[first], s::kGlobal);
}

Decision GvdExplorer::keepGlobalGoal(const GvdScene& scene, const GvdCandidate& goal,
                                     PocketSearch& pockets) {
  if (!tour_.empty()) tour_.front() = scene.robot;  // the rest of the tour solved before holds
  return leaveFor(pockets, goal, s::kGlobal);
}

Decision GvdExplorer::leaveFor(PocketSearch& pockets, const GvdCandidate& c,
                               std::string_view strategy) {
  const DeparturePocketsPolicy& p = options_.departure_pockets;
  if (p.enabled && !wavefront_source_) {
    const DepartureRule rule{p.leave_m, p.radius_m, options_.frontiers.match_radius_m};
    if (const GvdCandidate* pocket = departurePocket(pockets, sets_, c, rule))
      return goTo(*pocket, s::kDeparture);
  }
  return goTo(c, strategy);
}

Decision GvdExplorer::fallback(const DecisionContext& context, const GvdScene& scene) {
  FallbackCandidates found = fallback_.candidates(classic_, scene);
  sets_.global = std::move(found.candidates);
  if (sets_.global.empty()) return Decision::finished();
  if (finish_.idleSeriesEnded(context.map)) return Decision::finished();
  // The pockets left at the end lie scattered over the map: the nearest first, or ordered as
  // the global strategy orders clusters.
  Decision d;
  if (fallback_tsp_) {
    const AssignmentCost cost(options_.cost, context.map.geometry().resolution());
    const std::size_t first = global_tour_.solve(
        sets_.global, scene.robot, cost, euclidean_cost_ ? nullptr : &gvd_, footprint_, tour_);
    d = goTo(sets_.global[first], found.strategy);
  } else {
    std::size_t b = 0;
    for (std::size_t i = 1; i < sets_.global.size(); ++i)
      if (sets_.global[i].cost_m < sets_.global[b].cost_m) b = i;
    d = goTo(sets_.global[b], found.strategy);
  }
  if (finish_.goesBack(context, d)) return Decision::finished();
  fallback_.chosen(context.map.geometry(), d);
  return d;
}

Decision GvdExplorer::goTo(const GvdCandidate& c, std::string_view strategy) {
  const double res = gvd_.empty() ? 0.1 : gvd_.geometry().resolution();
  const Point2 goal = approachGoal(gvd_, footprint_, c.f,
                                   options_.approach.enabled ? options_.approach.max_m : 0.0);
  target_ = GvdTarget{goal,          c.f.position, c.f.cell, c.f.radius_m / res,
                      c.f.node >= 0, c.f.cells,    strategy};
  return Decision::goTo(goal, headingTowards(goal, c.f.look_at), strategy);
}

// The diagram as of the last decision or extraction (the scans since wait in the GVD's record),
// and the sets of the last decision: its far global candidates as extracted, unmeasured unless
// it came to the global strategy.
ExplorerPicture GvdExplorer::picture() const {
  ExplorerPicture p;
  if (!gvd_.empty()) {
    const auto& mask = gvd_.gvdMask();
    for (std::size_t i = 0; i < mask.size(); ++i)
      if (mask[i]) p.gvd_cells.push_back(gvd_.geometry().cellAt(i));
  }
  for (const GvdCandidate& c : sets_.current) p.local_frontiers.push_back(c.f.position);
  for (const GvdCandidate& c : sets_.local) p.local_frontiers.push_back(c.f.position);
  for (const GvdCandidate& c : sets_.global) p.global_frontiers.push_back(c.f.position);
  p.tour = tour_;
  return p;
}

}  // namespace gvdx
