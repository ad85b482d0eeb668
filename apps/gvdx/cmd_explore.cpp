// gvdx explore: one exploration run in the built-in simulator.

#include <cstdio>
#include <iostream>
#include <optional>

#include "cli_common.h"
#include "commands.h"
#include "gvdx/bench/exploration_run.h"
#include "gvdx/common/error.h"
#include "gvdx/explore/registry.h"
#include "gvdx/ros2/run_recorder.h"

namespace gvdx::cli {
namespace {

struct ExploreArgs {
  std::string env, map, method = "gvd", start, out = "gvdx-out", record;
  std::uint64_t seed = 1;
  bool deterministic = false, quiet = false;
  double max_time_s = 0.0;
  std::optional<int> robots;
  ConfigArgs config;
};

void printSummary(const ExplorationOutcome& o, const ExplorationRequest& req) {
  const RunResult& r = o.result;
  std::printf(
      "%s on %s: %s after %.1f s (%.1f s moving), path %.1f m, coverage %.3f\n", req.method.c_str(),
      o.record["env"].is_null() ? req.map_file.c_str() : o.record["env"].get<std::string>().c_str(),
      r.termination.c_str(), r.time_s, r.motion_time_s, r.path_m, r.coverage);
  std::printf("  T90 %s  T99 %s  decisions %d  goals failed %d  collisions %d  speedup %.0fx\n",
              r.t90_s ? std::to_string(int(*r.t90_s)).c_str() : "-",
              r.t99_s ? std::to_string(int(*r.t99_s)).c_str() : "-", r.decisions, r.goals_failed,
              r.collisions, r.wall_s > 0 ? r.time_s / r.wall_s : 0.0);
  for (std::size_t i = 0; i < r.robots.size(); ++i)
    std::printf("  robot %zu: path %.1f m, swept %.3f, goals %d, waits %d\n", i + 1,
                r.robots[i].path_m, r.robots[i].swept_coverage, r.robots[i].goals_reached,
                r.robots[i].waits);
  if (!r.robots.empty()) std::printf("  robot-robot collisions %d\n", r.robot_collisions);
  // A stop well below the bound is the explorer's, one at it the map's.
  std::printf("  coverage bound %.3f: the share of the map any explorer can cover from the start\n",
              o.coverage_bound);
  if (!req.out_dir.empty()) std::printf("  outputs in %s/\n", req.out_dir.c_str());
}

}  // namespace

void addExploreCommand(CLI::App& root, Action& action) {
  auto args = std::make_shared<ExploreArgs>();
  CLI::App* cmd = root.add_subcommand("explore", "explore one map in the built-in simulator");
  cmd->add_option("--env", args->env, "built-in environment (see `gvdx envs`)");
  cmd->add_option("--map", args->map, "map_server YAML of the ground truth");
  cmd->add_option("--method", args->method, "exploration method");
  cmd->add_option("--start", args->start, "start pose in the map frame [m, m, rad]")
      ->type_name("X,Y,YAW");
  cmd->add_option("--seed", args->seed, "random seed (sensor noise, method randomness)");
  args->config.add(*cmd);
  cmd->add_option("--out", args->out,
                  "output folder (result.json, trajectory.png, curves.csv, map.yaml)");
  cmd->add_flag("--deterministic", args->deterministic,
                "charge no compute time to simulated time: reruns are identical");
  cmd->add_option("--max-time", args->max_time_s, "time cap [simulated s] (sim.max_time_s)");
  cmd->add_option("--robots", args->robots,
                  "robots sharing one map, 1 to 8 (sim.robots; docs/multi-robot.md)");
  cmd->add_flag("--quiet", args->quiet, "print nothing but errors");
  cmd->add_option("--record", args->record,
                  "also write the run as a ROS 2 recording (MCAP: maps, tf, scans, goals, "
                  "markers; docs/ros2.md)");
  cmd->callback([args, &action] {
    action = [args] {
      RunConfig config = args->config.load();
      if (args->max_time_s != 0.0) {
        if (!(args->max_time_s > 0.0)) throw InputError("--max-time must be > 0");
        config.sim.max_time_s = args->max_time_s;
      }
      if (args->robots) {
        if (*args->robots < 1 || *args->robots > 8)
          throw InputError("--robots must be 1 to 8, not " + std::to_string(*args->robots));
        config.sim.robots = *args->robots;
      }
      ExplorationRequest req;
      req.env = args->env;
      req.map_file = args->map;
      req.method = args->method;
      if (!args->start.empty()) {
        auto v = parseNumbers(args->start, 3, "--start", true);
        req.start = Pose2{v[0], v[1], v[2]};
      }
      req.seed = args->seed;
      req.deterministic = args->deterministic;
      req.out_dir = args->out;
      req.write_map = true;
      req.gvdx_version = GVDX_VERSION;
      makeExplorer(req.method, config.explorer, config.footprint(), req.seed);  // name check first
      const bool show = !args->quiet && stderrIsTerminal();
      auto progress = [&](double t) {
        if (show) std::fprintf(stderr, "\r  simulated %.0f s ...", t);
      };
      std::optional<RunRecorder> recorder;
      if (!args->record.empty()) {
        recorder.emplace(args->record);
        req.on_step = recorder->observer();
      }
      ExplorationOutcome o = runExploration(req, config, progress);
      if (recorder) recorder->close();
      if (show) std::fprintf(stderr, "\r%40s\r", "");
      if (!args->quiet) printSummary(o, req);
      return o.result.termination == "finished" ? 0 : 1;
    };
  });
}

}  // namespace gvdx::cli
