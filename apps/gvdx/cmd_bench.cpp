// gvdx bench: environments x methods x trials in parallel, with runs.csv, summary.json,
// table.md, figures and one result.json per run (docs/bench.md). A thin front end over
// gvdx/bench/benchmark.h and bench_report.h.

#include <sys/resource.h>

#include <cstdio>
#include <iostream>
#include <memory>

#include "cli_common.h"
#include "commands.h"
#include "gvdx/bench/bench_report.h"
#include "gvdx/bench/bench_shard.h"
#include "gvdx/bench/benchmark.h"
#include "gvdx/common/error.h"
#include "gvdx_git_revision.h"  // generated at every build: apps/gvdx/CMakeLists.txt

namespace gvdx::cli {
namespace {

struct BenchArgs {
  std::string envs, maps, methods, out = "gvdx-bench", results_md, shard, robots;
  int trials = 5, jobs = 0, planning_pairs = PlanningOptions{}.pairs;
  bool jobs_given = false;
  std::uint64_t seed = 1;
  bool deterministic = false, fresh = false, no_reference = false, quiet = false, record = false;
  ConfigArgs config;
};

std::string duration(double s) {
  char buf[32];
  const int t = int(s + 0.5);
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%dh%02dm", t / 3600, t / 60 % 60);
  else
    std::snprintf(buf, sizeof buf, "%dm%02ds", t / 60, t % 60);
  return buf;
}

std::string commandLine(const BenchArgs& a) {
  std::string c = "gvdx bench";
  if (!a.maps.empty()) c += " --maps " + a.maps;
  if (!a.envs.empty()) c += " --envs " + a.envs;
  if (!a.methods.empty()) c += " --methods " + a.methods;
  if (!a.robots.empty()) c += " --robots " + a.robots;
  c += " --trials " + std::to_string(a.trials);
  if (a.jobs_given) c += " --jobs " + std::to_string(a.jobs);
  c += " --seed " + std::to_string(a.seed);
  if (a.deterministic) c += " --deterministic";
  c += a.config.commandArguments();
  if (a.no_reference) c += " --no-reference";
  if (a.record) c += " --record";
  c += " --planning-pairs " + std::to_string(a.planning_pairs);
  if (!a.shard.empty()) c += " --shard " + a.shard;
  c += " --out " + a.out;
  return c;
}

struct MergeArgs {
  std::string out, results_md;
  std::vector<std::string> shard_dirs;
  bool quiet = false;
};

double cpuSeconds() {
  rusage u{};
  if (::getrusage(RUSAGE_SELF, &u) != 0) return 0.0;
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         double(u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e6;
}

double peakRssMb() {
  rusage u{};
  if (::getrusage(RUSAGE_SELF, &u) != 0) return 0.0;
  return double(u.ru_maxrss) / 1024.0;  // kilobytes on Linux
}

BenchOptions benchOptions(const BenchArgs& a) {
  if (a.jobs_given && a.jobs < 1)
    throw InputError("--jobs " + std::to_string(a.jobs) + ": must be at least 1");
  BenchOptions o;
  o.envs = splitList(a.envs);
  o.maps_dir = a.maps;
  if (!a.maps.empty() && a.maps.find_first_not_of(' ') == std::string::npos)
    throw InputError("--maps: an empty folder or file name");
  o.methods = splitList(a.methods);
  if (!a.robots.empty()) o.robots = parseTeamSizes(a.robots);
  o.trials = a.trials;
  o.jobs = a.jobs_given ? a.jobs : 0;
  o.seed = a.seed;
  o.deterministic = a.deterministic;
  o.out_dir = a.out;
  if (o.out_dir.empty()) throw InputError("--out: an empty folder name");
  o.resume = !a.fresh;
  o.record = a.record;
  o.reference_tour = !a.no_reference;
  o.planning.pairs = a.planning_pairs;
  if (!a.shard.empty()) o.shard = parseShard(a.shard);
  if (o.shard.on() && !a.results_md.empty())
    throw InputError("--results-md: a shard has no results page; give it to gvdx bench merge");
  o.gvdx_version = GVDX_VERSION;
  o.git_revision = GVDX_GIT_REVISION;
  o.command_line = commandLine(a);
  return o;
}

// Errors on stderr: every failed run, one line per map whose planning failed (its queries share
// the cause) and what a merge found missing. Returns how many there are.
int reportErrors(const BenchResults& results) {
  for (const auto& r : results.runs)
    if (!r.ok())
      std::fprintf(stderr, "gvdx: %s %s trial %d failed: %s\n", r.map.c_str(), r.method.c_str(),
                   r.trial, r.error.c_str());
  for (const auto& m : results.maps) {
    int failed = 0;
    for (const auto& r : m.planning.rows) failed += !r.ok();
    for (const auto& r : m.planning.rows)
      if (!r.ok()) {
        std::fprintf(stderr, "gvdx: %s planning: %d queries failed: %s\n", m.name.c_str(), failed,
                     r.error.c_str());
        break;
      }
  }
  for (const std::string& p : results.merge_problems) std::fprintf(stderr, "gvdx: %s\n", p.c_str());
  return results.errors() + results.planningErrors() + int(results.merge_problems.size());
}

void printOutputs(const BenchResults& results, const std::string& results_md, int errors) {
  int resumed = 0;
  for (const auto& r : results.runs) resumed += r.resumed;
  std::printf("%zu runs (%d resumed, %d errors) in %.1f s (%.1f s CPU), peak memory %.0f MB\n",
              results.runs.size(), resumed, errors, results.wall_s,
              results.header.value("cpu_s", cpuSeconds()),
              results.header.value("peak_rss_mb", peakRssMb()));
  const BenchOptions& o = results.options;
  if (o.shard.on())
    std::printf("  shard %s in %s/: %s.json bench-%s.log runs/ (merge: gvdx bench merge)\n",
                o.shard.text().c_str(), o.out_dir.c_str(), o.shard.fileStem().c_str(),
                o.shard.fileStem().c_str());
  else
    std::printf("  outputs in %s/: runs.csv%s summary.json table.md bench.log figures/ runs/\n",
                o.out_dir.c_str(), o.planning.pairs > 0 ? " planning.csv" : "");
  if (!results_md.empty()) std::printf("  results page %s\n", results_md.c_str());
}

int runBench(const BenchArgs& args) {
  const BenchOptions o = benchOptions(args);
  const RunConfig config = args.config.load();
  Benchmark bench(o, config);
  const bool show = !args.quiet && stderrIsTerminal();
  std::string last;  // the run that ended last
  auto progress = [&](const BenchProgress& p) {
    if (!show) return;
    const int pct = p.total ? 100 * p.done / p.total : 100;
    if (p.last) last = p.last->map + " " + p.last->method + " #" + std::to_string(p.last->trial);
    std::fprintf(stderr, "\r  [%d/%d] %3d%%  %s elapsed  ETA %s  %-32s", p.done, p.total, pct,
                 duration(p.elapsed_s).c_str(),
                 p.done > p.resumed ? duration(p.eta_s).c_str() : "--", last.c_str());
    std::fflush(stderr);
  };
  BenchResults results = bench.run(progress);
  if (show) std::fprintf(stderr, "\r%100s\r", "");
  const nlohmann::json extra = {{"peak_rss_mb", peakRssMb()}, {"cpu_s", cpuSeconds()}};
  if (o.shard.on()) {
    writeBenchShard(results, config, extra);
  } else {
    writeBenchReports(results, extra);
    if (!args.results_md.empty()) writeResultsMarkdown(results, args.results_md, extra);
  }
  const int errors = reportErrors(results);
  if (!args.quiet) printOutputs(results, args.results_md, errors);
  return errors ? 1 : 0;
}

int mergeBench(const MergeArgs& args, const std::string& command_line) {
  BenchShardSet set = readBenchShards(args.shard_dirs);
  BenchOptions o = set.options;
  if (args.out.empty()) throw InputError("bench merge: an empty OUT folder name");
  o.out_dir = args.out;
  o.command_line = command_line;
  Benchmark bench(o, set.config);
  BenchResults results = bench.merge(set.shards);
  const nlohmann::json extra = mergedShardHeader(set);
  for (const auto& [k, v] : extra.items()) results.header[k] = v;
  writeBenchReports(results);
  if (!args.results_md.empty()) writeResultsMarkdown(results, args.results_md);
  const int errors = reportErrors(results);
  if (!args.quiet) printOutputs(results, args.results_md, errors);
  return errors ? 1 : 0;
}

void addMergeCommand(CLI::App& bench, Action& action) {
  auto args = std::make_shared<MergeArgs>();
  CLI::App* cmd = bench.add_subcommand(
      "merge", "merge the folders of a sharded bench (--shard K/N) into OUT's reports");
  cmd->add_option("OUT", args->out, "output folder: runs.csv, summary.json, table.md, figures/")
      ->required();
  cmd->add_option("SHARD_DIR", args->shard_dirs, "folders holding shard-K-of-N.json files")
      ->required();
  cmd->add_option("--results-md", args->results_md,
                  "also write this results page (docs/results.md) with its figures");
  cmd->add_flag("--quiet", args->quiet, "print nothing but errors");
  cmd->callback([args, &action] {
    std::string c = "gvdx bench merge " + args->out;
    for (const auto& d : args->shard_dirs) c += " " + d;
    action = [args, c] { return mergeBench(*args, c); };
  });
}

}  // namespace

void addBenchCommand(CLI::App& root, Action& action) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* cmd = root.add_subcommand(
      "bench", "benchmark: environments x methods x trials, with tables and figures");
  cmd->add_option("--envs", args->envs, "built-in environments: all or NAME,... (default all)");
  cmd->add_option("--maps", args->maps,
                  "run every *.yaml map of this folder instead, or the maps of a list file "
                  "(FILE.yaml: name, map, start, config each)");
  cmd->add_option("--methods", args->methods,
                  "methods NAME,... (default: gvd,rrt,nearest,greedy,mexplore, those registered)");
  cmd->add_option("--robots", args->robots,
                  "team sizes K,... (every method at each; docs/multi-robot.md)");
  cmd->add_option("--trials", args->trials, "trials per map and method (seeded starts, seeds)");
  cmd->add_option("--jobs", args->jobs, "parallel runs (default: the number of cores)");
  cmd->add_option("--out", args->out, "output folder (default gvdx-bench)");
  cmd->add_option("--seed", args->seed, "base seed: trial k runs with seed + k");
  cmd->add_flag("--deterministic", args->deterministic,
                "charge no compute time to simulated time: reruns give identical rows");
  args->config.add(*cmd);
  cmd->add_flag("--fresh", args->fresh, "rerun everything, even runs already in --out");
  cmd->add_flag("--record", args->record,
                "also write each run as a ROS 2 recording (run.mcap in its folder, docs/ros2.md)");
  cmd->add_flag("--no-reference", args->no_reference, "skip the full-knowledge reference tours");
  cmd->add_option("--planning-pairs", args->planning_pairs,
                  "start/goal pairs per map for the path-planning experiment (Fig. 6; default " +
                      std::to_string(args->planning_pairs) + ", 0: skip it)");
  cmd->add_option("--results-md", args->results_md,
                  "also write this results page (docs/results.md) with its figures");
  cmd->add_option("--shard", args->shard,
                  "run only shard K of N (0 <= K < N: run i of the plan is shard i mod N's); "
                  "gvdx bench merge makes the reports");
  cmd->add_flag("--quiet", args->quiet, "print nothing but errors");
  addMergeCommand(*cmd, action);
  CLI::App* merge = cmd->get_subcommand("merge");
  cmd->callback([args, cmd, merge, &action] {
    if (merge->parsed()) return;  // `gvdx bench merge`: its own callback set the action
    args->jobs_given = cmd->count("--jobs") > 0;
    action = [args] { return runBench(*args); };
  });
}

}  // namespace gvdx::cli
