// gvdx soak: every method over random floor plans x seeds x sensor profiles
// (docs/reliability.md).

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <set>

#include "cli_common.h"
#include "commands.h"
#include "gvdx/bench/benchmark.h"
#include "gvdx/bench/run_record.h"
#include "gvdx/bench/soak.h"
#include "gvdx/bench/soak_shard.h"
#include "gvdx/common/error.h"
#include "gvdx/explore/registry.h"
#include "gvdx/io/cli_parse.h"
#include "gvdx/io/config.h"
#include "gvdx/io/map_io.h"
#include "gvdx/io/sensor_profiles.h"
#include "gvdx/io/text_file.h"

namespace gvdx::cli {
namespace {

struct SoakArgs {
  SoakOptions options;
  std::string methods = "all", sensors = "ideal,paper,turtlebot3-lds,rplidar-a1,worst", out, shard,
              robots;
  bool save_all_plans = false, quiet = false;
  ConfigArgs config;
};

// The plans of interesting runs as map files, with the command that reruns each run.
void savePlans(const SoakReport& report, const std::string& dir, bool all) {
  std::set<int> wanted;
  std::string commands;
  for (const SoakRun& r : report.runs) {
    const bool odd =
        r.termination != "finished" || r.collisions > 0 || (r.allows99 && r.completeness() < 0.99);
    if (!all && !odd) continue;
    wanted.insert(r.plan);
    if (!odd) continue;
    std::mt19937_64 rng(report.options.seed + std::uint64_t(r.plan));
    const FloorPlanOptions fo =
        randomFloorPlanOptions(rng, report.options.min_side_m, report.options.max_side_m);
    const FloorPlan plan = generateFloorPlan(fo, report.options.seed + std::uint64_t(r.plan));
    char comment[256];
    std::snprintf(comment, sizeof comment, "# %s: %s, coverage %.3f (bound %.3f)\n",
                  r.method.c_str(), r.termination.c_str(), r.coverage, r.bound);
    // Exact numbers (formatDouble): a start yaw, stuck time or cap rounded for print is another
    // run, and a chaotic one (noise) can end far from the soak's.
    commands += comment;
    const TeamMethod method = parseTeamMethod(r.method);
    commands += "gvdx explore --map plans/plan-" + std::to_string(r.plan) + ".yaml --method " +
                method.preset + " --robots " + std::to_string(method.robots) + " --start " +
                formatNumbers({plan.start.x, plan.start.y, plan.start.yaw}) + " --seed " +
                std::to_string(r.seed) + " --deterministic --sensor " + r.sensor +
                " --set sim.stuck_time_s=" + formatDouble(r.stuck_time_s) +
                " --set sim.stuck_transits=0 --max-time " + formatDouble(r.time_cap_s) +
                report.options.rerun_arguments + "\n";
  }
  if (wanted.empty()) return;
  std::filesystem::create_directories(dir + "/plans");
  for (int p : wanted) {
    std::mt19937_64 rng(report.options.seed + std::uint64_t(p));
    const FloorPlanOptions fo =
        randomFloorPlanOptions(rng, report.options.min_side_m, report.options.max_side_m);
    const FloorPlan plan = generateFloorPlan(fo, report.options.seed + std::uint64_t(p));
    saveMap(plan.grid, dir + "/plans/plan-" + std::to_string(p) + ".yaml");
  }
  if (!commands.empty()) writeTextFile(dir + "/rerun.sh", commands);
}

// The soak's options as the command line gave them; an InputError names the option.
void checkSoakOptions(const SoakOptions& opt) {
  if (opt.maps < 1 || opt.maps > 1000000) throw InputError("--maps must be in [1, 1000000]");
  if (opt.seeds < 1 || opt.seeds > 10000) throw InputError("--seeds must be in [1, 10000]");
  if (opt.jobs < 1 || opt.jobs > 256) throw InputError("--jobs must be in [1, 256]");
  if (!(opt.min_side_m >= 4.0 && opt.min_side_m <= opt.max_side_m && opt.max_side_m <= 500.0))
    throw InputError("--min-side/--max-side must satisfy 4 <= min <= max <= 500");
  if (!(opt.budget_s >= 0.0)) throw InputError("--budget must be >= 0");
  if (!(opt.time_cap_base_s >= 0.0 && opt.time_cap_per_m2_s >= 0.0))
    throw InputError("--time-cap-base and --time-cap-per-m2 must be >= 0");
  if (!(opt.time_cap_gvd_drives >= 0.0 && opt.time_cap_gvd_drives <= 1000.0))
    throw InputError("--time-cap-gvd-drives must be in [0, 1000]");
  if (!(opt.stuck_transits >= 0.0 && opt.stuck_transits <= 1000.0))
    throw InputError("--stuck-transits must be in [0, 1000]");
  for (const std::string& name : opt.sensors) {
    RunConfig probe;  // names the option if a profile is unknown
    try {
      applySensorProfile(probe, name);
    } catch (const InputError& e) {
      throw InputError(std::string("--sensors: ") + e.what());
    }
  }
}

// Writes a soak's reports into out: soak.json, soak.md and the plans of its odd runs.
void writeSoakReports(const SoakReport& report, const std::string& out, bool save_all_plans) {
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) throw InputError(out + ": cannot create the output folder: " + ec.message());
  writeTextFile(out + "/soak.json", soakJson(report).dump(1) + "\n");
  writeTextFile(out + "/soak.md", soakSummaryMarkdown(report));
  savePlans(report, out, save_all_plans);
}

// The table and every crash on stdout (unless quiet); 1 when a run crashed or collided.
int soakOutcome(const SoakReport& report, bool quiet) {
  if (!quiet) {
    std::printf("%d of %d planned runs in %.0f s%s\n\n%s", int(report.runs.size()),
                report.planned_runs, report.wall_s,
                report.budget_hit ? " (wall budget reached)" : "",
                soakSummaryMarkdown(report).c_str());
    for (const SoakRun& r : report.runs)
      if (r.termination == "crash")
        std::printf("crash: %s plan %d seed %llu: %s\n", r.method.c_str(), r.plan,
                    static_cast<unsigned long long>(r.seed), r.error.c_str());
  }
  bool bad = false;
  for (const SoakRun& r : report.runs) bad = bad || r.collisions > 0 || r.termination == "crash";
  return bad ? 1 : 0;
}

int runSoakCommand(const SoakArgs& args) {
  SoakOptions opt = args.options;
  opt.sensors = splitList(args.sensors);
  opt.rerun_arguments = args.config.commandArguments();
  checkSoakOptions(opt);
  if (!args.shard.empty()) opt.shard = parseShard(args.shard);
  if (opt.shard.on() && args.out.empty())
    throw InputError("--shard " + opt.shard.text() + ": needs --out (the merge reads it there)");
  if (args.methods != "all") opt.methods = splitList(args.methods);
  if (!args.robots.empty())
    opt.methods = teamMethods(opt.methods.empty() ? explorerNames() : opt.methods,
                              parseTeamSizes(args.robots));
  RunConfig config = args.config.load();
  const bool show = !args.quiet && stderrIsTerminal();
  SoakReport report = runSoak(opt, config, [&](int done, int total) {
    if (show) std::fprintf(stderr, "\r  %d / %d runs", done, total);
  });
  if (show) std::fprintf(stderr, "\r%40s\r", "");
  if (opt.shard.on()) {
    std::error_code ec;
    std::filesystem::create_directories(args.out, ec);
    if (ec) throw InputError(args.out + ": cannot create the output folder: " + ec.message());
    writeFileAtomically(args.out + "/soak-" + opt.shard.fileStem() + ".json",
                        soakShardJson(report, configHash(configToJson(config))).dump(1) + "\n");
  } else if (!args.out.empty()) {
    writeSoakReports(report, args.out, args.save_all_plans);
  }
  return soakOutcome(report, args.quiet);
}

struct SoakMergeArgs {
  std::string out;
  std::vector<std::string> shard_dirs;
  bool save_all_plans = false, quiet = false;
};

int mergeSoakCommand(const SoakMergeArgs& args) {
  if (args.out.empty()) throw InputError("soak merge: an empty OUT folder name");
  const SoakMerge merged = mergeSoakShards(args.shard_dirs);
  writeSoakReports(merged.report, args.out, args.save_all_plans);
  const int rc = soakOutcome(merged.report, args.quiet);
  for (const std::string& p : merged.problems) std::fprintf(stderr, "gvdx: %s\n", p.c_str());
  return merged.problems.empty() ? rc : 1;
}

void addSoakMergeCommand(CLI::App& soak, Action& action) {
  auto args = std::make_shared<SoakMergeArgs>();
  CLI::App* cmd = soak.add_subcommand(
      "merge", "merge the folders of a sharded soak (--shard K/N) into OUT's soak.json, soak.md");
  cmd->add_option("OUT", args->out, "output folder")->required();
  cmd->add_option("SHARD_DIR", args->shard_dirs, "folders holding soak-shard-K-of-N.json files")
      ->required();
  cmd->add_flag("--save-plans", args->save_all_plans, "save every plan, not only failed runs'");
  cmd->add_flag("--quiet", args->quiet, "print nothing but errors");
  cmd->callback([args, &action] { action = [args] { return mergeSoakCommand(*args); }; });
}

}  // namespace

void addSoakCommand(CLI::App& root, Action& action) {
  auto args = std::make_shared<SoakArgs>();
  SoakOptions& o = args->options;
  CLI::App* cmd = root.add_subcommand(
      "soak", "run every method over random floor plans x seeds x sensor profiles");
  cmd->add_option("--maps", o.maps, "number of random floor plans")->capture_default_str();
  cmd->add_option("--seeds", o.seeds, "runs per plan, method and sensor profile")
      ->capture_default_str();
  cmd->add_option("--sensors", args->sensors,
                  "sensor profiles, comma-separated (" + sensorProfileNames() + ")")
      ->capture_default_str();
  cmd->add_option("--methods", args->methods, "all, or a comma-separated list")
      ->capture_default_str();
  cmd->add_option("--robots", args->robots,
                  "team sizes K,...: every method at each (docs/multi-robot.md)");
  cmd->add_option("--min-side", o.min_side_m, "smallest plan side [m]")->capture_default_str();
  cmd->add_option("--max-side", o.max_side_m, "largest plan side [m]")->capture_default_str();
  cmd->add_option("--seed", o.seed, "plan i is generated from seed + i")->capture_default_str();
  cmd->add_option("--jobs", o.jobs, "parallel runs")->capture_default_str();
  cmd->add_option("--time-cap-base", o.time_cap_base_s,
                  "time cap per run: this + per-m2 x plan area [simulated s]")
      ->capture_default_str();
  cmd->add_option("--time-cap-per-m2", o.time_cap_per_m2_s, "see --time-cap-base")
      ->capture_default_str();
  cmd->add_option("--time-cap-gvd-drives", o.time_cap_gvd_drives,
                  "the cap is at least --time-cap-base + this many drives of the plan's GVD "
                  "at full speed (0: off)")
      ->capture_default_str();
  cmd->add_option("--stuck-transits", o.stuck_transits,
                  "stuck only after nothing new was mapped for this many drives of the plan's "
                  "width + height, or of its longest transit if longer, at full speed (or "
                  "sim.stuck_time_s, if longer)")
      ->capture_default_str();
  cmd->add_option("--budget", o.budget_s, "start no run after this many wall seconds (0: none)")
      ->capture_default_str();
  args->config.add(*cmd, false);
  cmd->add_option("--out", args->out,
                  "folder for soak.json, soak.md, and the plans of failed runs with rerun.sh");
  cmd->add_flag("--save-plans", args->save_all_plans, "save every plan, not only failed runs'");
  cmd->add_flag("--quiet", args->quiet, "print nothing but errors");
  cmd->add_option("--shard", args->shard,
                  "run only shard K of N (0 <= K < N: run i of the plan is shard i mod N's) into "
                  "--out; gvdx soak merge makes the reports");
  addSoakMergeCommand(*cmd, action);
  CLI::App* merge = cmd->get_subcommand("merge");
  cmd->callback([args, merge, &action] {
    if (merge->parsed()) return;  // `gvdx soak merge`: its own callback set the action
    action = [args] { return runSoakCommand(*args); };
  });
}

}  // namespace gvdx::cli
