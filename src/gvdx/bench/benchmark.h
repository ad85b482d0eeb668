#pragma once
// The benchmark harness behind `gvdx bench`: maps x methods x trials, run in parallel threads,
// every run written as runs/MAP/METHOD/trial-K/result.json the moment it ends, and a
// machine-readable log (runs.csv, summary.json, bench.log) whose header names the version, git
// revision, compiler, host, date, seeds and configuration, as OMPL's Benchmark does.
//
// Protocol (docs/bench.md):
//  - Trial 0 starts at the map's default start (the environment's, or the free cell of largest
//    clearance for a plain map). Trial k > 0 starts at a seeded random ground-truth free cell with
//    at least `start_clearance_m` clearance that the robot can drive to from the default start
//    (moving as the planner does, coverage_bound.h), with a seeded random heading. The start of
//    trial k depends only on (seed, map name, k) and is the same for every method.
//  - The run's seed (sensor noise, method randomness) is seed + k.
//  - A run that throws is an error row (termination "error", the message in `error`); a map that
//    fails to load gives one error row per run it would have had. The bench goes on.
//  - Resume: a run whose result.json exists, parses, and matches the run (schema, map, method,
//    seed, start, deterministic flag and the configuration's hash) is read back, not rerun; so is
//    a map's planning experiment whose planning/MAP.json matches (planning.h).
//
// Threads share only read-only data (the loaded maps, the configuration); each run owns its
// Simulation. Results land by index, so every output is in plan order whatever the timing.

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "gvdx/bench/exploration_run.h"
#include "gvdx/bench/planning.h"
#include "gvdx/bench/reference_tour.h"
#include "gvdx/bench/shard.h"
#include "gvdx/bench/team_methods.h"
#include "gvdx/sim/simulation.h"

namespace gvdx {

struct BenchOptions {
  /// Built-in environment names; empty (and no maps_dir): every built-in environment.
  std::vector<std::string> envs;
  /// Instead of the built-in environments: a folder whose *.yaml maps are run, or a list of
  /// maps (a .yaml file in envs.yaml's format, loadMapList) giving each map's start and
  /// configuration.
  std::string maps_dir;
  /// Method names; empty: the paper's methods plus mexplore, those that are registered.
  std::vector<std::string> methods;
  /// Team sizes (--robots 1,2,4): every method runs at each, as the method label
  /// teamMethodLabel() (team_methods.h) gives; empty: robots alone.
  std::vector<int> robots;
  int trials = 5;
  /// Worker threads; 0: the number of cores.
  int jobs = 0;
  std::uint64_t seed = 1;
  bool deterministic = false;
  /// Where everything goes; empty: nowhere (tests).
  std::string out_dir;
  /// Read back finished runs found in out_dir instead of rerunning them.
  bool resume = true;
  /// Also write each run as a ROS 2 recording, run.mcap in its folder (needs out_dir; runs read
  /// back instead of rerun get none).
  bool record = false;
  /// Compute the full-knowledge reference tour of every map.
  bool reference_tour = true;
  double start_clearance_m = 0.5;
  ReferenceTourOptions reference;
  /// The path-planning experiment (Fig. 6); pairs 0 turns it off.
  PlanningOptions planning;
  /// Run only this shard's share (shard.h): its runs, and the reference tour and planning
  /// experiment of the maps it owns (map i: shard i mod N). A shard writes its run folders,
  /// planning/ and reference/ records, bench-shard-K-of-N.log and shard-K-of-N.json, and none of
  /// the whole bench's reports: `gvdx bench merge` writes those.
  Shard shard;

  // The log header.
  std::string gvdx_version;
  std::string git_revision;
  std::string command_line;
};

/// The methods run when none are given: gvd, rrt, nearest, greedy, mexplore, those registered.
std::vector<std::string> defaultBenchMethods();

/// One map of the bench, loaded once.
struct BenchMap {
  std::string name;  ///< environment name or the map file's stem
  std::string map_file;
  std::optional<std::string> env;
  std::string load_error;  ///< non-empty: the map could not be loaded, its runs are error rows
  MapChoice choice;        ///< the ground truth and default start
  /// A map list's configuration file for this map (empty: none) and the configuration its runs,
  /// planning and reference tour use: the bench's, with that file applied on top.
  std::string config_file;
  RunConfig config;
  std::string config_hash;  ///< of config
  double width_m = 0.0, height_m = 0.0;
  std::vector<Pose2> starts;  ///< one per trial
  std::optional<ReferenceTour> reference;
  PlanningMapResult planning;  ///< empty when the experiment is off
};

/// One row of runs.csv.
struct BenchRun {
  std::string map;  ///< BenchMap::name
  std::string method;
  int trial = 0;
  std::uint64_t seed = 0;
  std::optional<Pose2> start;
  std::string termination;  ///< finished | early_stop | timeout | stuck | error
  double time_s = 0.0, path_m = 0.0, coverage = 0.0;
  double known_coverage = 0.0;  ///< what completeness is judged on (RunResult::known_coverage)
  std::optional<double> t90_s, t95_s, t99_s;
  int decisions = 0, goals_failed = 0, collisions = 0;
  int robot_collisions = 0;
  /// Teams: Explore-Bench's overlap rate, the robots' swept coverage summed minus the team's.
  std::optional<double> overlap;
  double wall_s = 0.0;
  /// Wall clock: the run's median compute time per decision (result.json's
  /// profile_ms.decision.median); nullopt when it made none.
  std::optional<double> decision_median_ms;
  std::string error;
  bool resumed = false;
  std::vector<CurveSample> curves;  ///< for the figures
  std::vector<Pose2> trajectory;
  bool ok() const { return error.empty(); }
};

struct BenchProgress {
  int done = 0, total = 0;
  int resumed = 0, errors = 0;
  double elapsed_s = 0.0;
  double eta_s = 0.0;  ///< estimated seconds left (0 when unknown or done)
  const BenchRun* last = nullptr;
};

struct BenchResults {
  BenchOptions options;
  std::vector<std::string> methods;
  std::vector<BenchMap> maps;
  std::vector<BenchRun> runs;  ///< plan order: map, method, trial
  nlohmann::json header;       ///< the log header (summary.json "header")
  double wall_s = 0.0;
  /// A merge's missing pieces (a shard, a reference tour) beside the error rows, one line each.
  std::vector<std::string> merge_problems;
  int errors() const;
  /// planning.csv's rows, in map order, and how many of them errored.
  std::vector<PlanningRow> planningRows() const;
  int planningErrors() const;
};

/// One shard's folder and its shard-K-of-N.json, as a merge reads them (bench_shard.h).
struct BenchShardFolder {
  std::string dir;
  Shard shard;
  nlohmann::json manifest;
};

class Benchmark {
 public:
  /// Checks the options and loads the maps. Throws InputError (naming the option) for an unknown
  /// environment or method, trials < 1, jobs < 0, planning pairs < 0, a missing, unreadable or
  /// map-less maps folder, or an output folder that cannot be created. A map that fails to load is
  /// no error here.
  Benchmark(BenchOptions options, RunConfig config);

  const std::vector<BenchMap>& maps() const { return maps_; }
  const std::vector<std::string>& methods() const { return methods_; }
  int totalRuns() const;
  /// The configuration hash result.json files are matched against on resume.
  const std::string& configHash() const { return config_hash_; }

  /// Runs everything (reference tours first, then the runs, biggest maps first, with the maps'
  /// planning experiments spread among them) on `jobs` worker threads, writing each run's
  /// outputs as it ends. progress is called one call at a time: after each run (from its worker,
  /// with `last` set) and once a second from the calling thread (`last` null); planning tasks
  /// are not counted in it.
  BenchResults run(const std::function<void(const BenchProgress&)>& progress = {});

  /// The whole bench read back from shards' folders instead of run (bench_shard.h): a run is
  /// read from the folder of its shard's shard-K-of-N.json, a map's reference tour and planning
  /// experiment from its owner's. Whatever is missing or failed is an error row (named in
  /// merge_problems too) and the rest is there. Copies what it reads into out_dir unless it is
  /// that folder.
  BenchResults merge(const std::vector<BenchShardFolder>& shards);

 private:
  struct RunState;
  struct Task {
    int map;
    int run;  ///< index into the results' runs; kReferenceTask or kPlanningTask for map tasks
    std::size_t cells;
  };
  static constexpr int kReferenceTask = -1, kPlanningTask = -2;

  BenchResults startResults();
  bool ownsMap(std::size_t map) const { return options_.shard.owns(map); }
  void openLog(RunState& s) const;
  std::vector<Task> schedule(RunState& s) const;
  void runOne(RunState& s, const Task& task);
  void planOne(RunState& s, const Task& task);
  void referenceOne(RunState& s, const Task& task);
  void work(RunState& s);
  void report(RunState& s, const BenchRun& run, bool ran);
  void mergeRun(BenchRun& run, const BenchMap& map, const BenchShardFolder* owner,
                std::size_t shard, int count) const;
  void mergeMap(BenchMap& map, const BenchShardFolder* owner, const std::string& missing,
                std::vector<std::string>& problems) const;
  void copyFromShard(const BenchResults& results,
                     const std::vector<BenchShardFolder>& shards) const;

  BenchOptions options_;
  RunConfig config_;
  /// The configuration hash a run of this method label records (its team size in sim.robots).
  std::string runConfigHash(const BenchMap& map, const std::string& label) const;
  std::string config_hash_;
  std::vector<std::string> methods_;
  std::vector<BenchMap> maps_;
};

/// A start pose as runs.csv prints it, "x y yaw" (mm, 1e-4 rad). Random trial starts are rounded
/// to exactly this, so the printed pose passed to `gvdx explore --start` reruns the very run.
std::string benchStartText(Pose2 start);

/// Seeded start poses for trials 0..trials-1 (see the protocol above); nav and robot decide
/// which cells the robot can drive to from the default start.
std::vector<Pose2> trialStarts(const OccupancyGrid& truth, Pose2 default_start,
                               const std::string& map_name, std::uint64_t seed, int trials,
                               double clearance_m, const NavOptions& nav,
                               const RobotOptions& robot);

/// FNV-1a 64 of the configuration's JSON text, as 16 hex digits.
std::string configHash(const nlohmann::json& config);

/// The "gvdx.bench/1" log header: version, revision, compiler, host, date, seeds, configuration.
nlohmann::json benchHeader(const BenchOptions& options, const std::vector<std::string>& methods,
                           const std::vector<BenchMap>& maps, const nlohmann::json& config,
                           const std::string& config_hash);

/// name with every character but letters, digits, '-', '_' and '.' replaced by '_'.
std::string safeFileName(std::string name);

/// Where run (map, method, trial) writes its outputs, relative to the bench folder.
std::string benchRunDir(const std::string& map, const std::string& method, int trial);

/// Reads a finished run's result.json, curves.csv and trajectory.csv from dir into run (whose
/// map, method, seed and start are set); false when the record is missing, broken or belongs to
/// another run, configuration or --deterministic setting.
bool readBenchRun(const std::string& dir, const BenchMap& map, BenchRun& run,
                  const std::string& config_hash, bool deterministic);

/// A run's line in bench.log.
std::string benchRunLogLine(const BenchRun& run);

/// What a map's planning/MAP.json must match to be read back.
nlohmann::json benchPlanningKey(const BenchOptions& options, const BenchMap& map,
                                const std::string& config_hash);

/// What a map's reference/MAP.json must match to be read back.
nlohmann::json benchReferenceKey(const BenchOptions& options, const BenchMap& map,
                                 const std::string& config_hash);

/// A map's reference tour as reference/MAP.json holds it: the tour, or why it failed.
struct ReferenceRecord {
  std::optional<ReferenceTour> tour;
  std::string error;
};
nlohmann::json referenceRecordJson(const nlohmann::json& key, const ReferenceRecord& record);
/// nullopt when the record is not JSON, not a reference record or not for this key.
std::optional<ReferenceRecord> referenceFromRecord(const nlohmann::json& record,
                                                   const nlohmann::json& key);

}  // namespace gvdx
