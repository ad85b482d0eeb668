#pragma once
// The soak: every method over N random floor plans x seeds x sensor profiles, in parallel,
// each run in-process with exceptions caught, and a per-method summary of how the runs ended.
// `gvdx soak` runs it; tests/reliability runs a short version.

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "gvdx/bench/shard.h"
#include "gvdx/sim/coverage_bound.h"
#include "gvdx/sim/floor_plan.h"
#include "gvdx/sim/simulation.h"

namespace gvdx {

struct SoakOptions {
  int maps = 10;  ///< random floor plans
  int seeds = 1;  ///< runs per plan, method and sensor profile
  /// Sensor profiles (gvdx/io/sensor_profiles.h), each applied on top of the base configuration.
  std::vector<std::string> sensors{"ideal", "paper", "turtlebot3-lds", "rplidar-a1", "worst"};
  /// Method labels (team_methods.h: "gvd@2" is gvd by a team of two); empty: all of
  /// explorerNames(), alone.
  std::vector<std::string> methods;
  double min_side_m = 10.0, max_side_m = 60.0;
  std::uint64_t seed = 1;  ///< plan i uses seed + i
  int jobs = 1;            ///< worker threads
  /// Time cap per run: base + per_m2 x plan area (0 base: the configuration's sim.max_time_s).
  double time_cap_base_s = 600.0, time_cap_per_m2_s = 1.5;
  /// When > 0, the cap is at least base + this many drives at full speed of the ground
  /// truth's GVD (the sum of its graph's edge lengths): a depth-first exploration drives every
  /// corridor of a maze out and back, which an area rule undercounts (0: the area rule alone).
  double time_cap_gvd_drives = 0.0;
  /// The stuck rule (sim.stuck_time_s, nothing new mapped for that long) allows at least this
  /// many drives at full speed of the plan's half perimeter (width + height) or, if longer, of
  /// its longest transit (CoverageBound::longest_transit_m): on a large plan, or in a maze, a
  /// transit through known space to a far frontier takes longer than the default 300 s
  /// (0: the configuration's sim.stuck_time_s alone).
  double stuck_transits = 2.0;
  /// Wall-clock budget: no run starts after this many seconds (0: none). Runs are ordered
  /// plan by plan, method by method, so a cut leaves every method with about as many runs.
  double budget_s = 0.0;
  /// Run only this shard's runs (shard.h): run i of the plan (plan, seed, sensor, method order)
  /// is shard i mod N's. `gvdx soak merge` puts the shards' reports together (soak_shard.h).
  Shard shard;
  /// The command line's --config and --set arguments as shell words, each with a leading space: the
  /// odd runs' rerun commands (rerun.sh) carry them, so they run the soak's configuration.
  std::string rerun_arguments;
};

struct SoakRun {
  int index = 0;  ///< the run's place in the plan (plan, seed, sensor, method order), from 0
  std::string method;
  int plan = 0;
  std::string style;
  double width_m = 0, height_m = 0;
  std::uint64_t seed = 0;
  std::string sensor;       ///< the sensor profile
  bool noisy = false;       ///< the profile has range noise, dropouts or pose jitter
  std::string termination;  ///< finished | early_stop | timeout | stuck | crash (an exception)
  /// An early stop by the bound rule (judgeAgainstBound): the explorer said finished more than
  /// 0.02 below the plan's bound.
  bool below_bound = false;
  std::string error;
  double coverage = 0;
  /// The plan's coverage bound (coverage_bound.h) at the profile's laser range.
  double bound = 0;
  /// Counted cells the final map knows (free or occupied) / counted cells. Under range noise
  /// the free cells in front of walls end up occupied (docs/simulator.md), so coverage, which
  /// counts cells mapped free, cannot reach 0.99 there; this is what the explorer controls.
  double known_coverage = 0;
  bool allows99 = false;  ///< the plan allows coverage >= 0.99 (coverage_bound.h)
  /// What "reached 0.99" is judged on: the share of the map the explorer knows.
  double completeness() const { return known_coverage; }
  int collisions = 0;  ///< with walls and, for teams, between robots
  int goals_failed = 0, decisions = 0;
  double time_s = 0, time_cap_s = 0, stuck_time_s = 0, wall_s = 0, max_decision_ms = 0,
         p95_decision_ms = 0;
};

struct SoakReport {
  SoakOptions options;
  std::vector<SoakRun> runs;
  int planned_runs = 0;  ///< runs the options asked for (of this shard, when sharded)
  bool budget_hit = false;
  double wall_s = 0;
};

/// A run's time cap on a plan of area_m2 whose ground truth's GVD is gvd_length_m long:
/// base + max(per_m2 x area, gvd_drives x gvd_length / max_speed) [simulated s].
double soakTimeCap(const SoakOptions& options, double area_m2, double gvd_length_m,
                   double max_speed_mps);

/// A run's stuck time on a plan of width_m x height_m whose longest transit is
/// longest_transit_m: max(stuck_time_s, stuck_transits x max(width + height, longest transit) /
/// max_speed) [simulated s].
double soakStuckTime(const SoakOptions& options, double stuck_time_s, double width_m,
                     double height_m, double longest_transit_m, double max_speed_mps);

/// Runs the soak. progress (optional) is called after each run with runs done and planned;
/// it may be called from any worker thread, one call at a time.
SoakReport runSoak(const SoakOptions& options, const RunConfig& base,
                   const std::function<void(int, int)>& progress = {});

/// The per-method table (Markdown): runs, finished, coverage quantiles, runs whose plan allows
/// 0.99 and how many of them reached it, collisions, timeouts, stuck, crashes, decision times.
std::string soakSummaryMarkdown(const SoakReport& report);
/// soak.json: options, planned runs, the summary and every run.
nlohmann::json soakJson(const SoakReport& report);
/// soak.json read back (its summary is recomputed from the runs); throws on a broken record.
SoakReport soakReportFromJson(const nlohmann::json& j);

}  // namespace gvdx
