#include "gvdx/bench/exploration_run.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "gvdx/bench/run_record.h"
#include "gvdx/common/error.h"
#include "gvdx/io/config.h"
#include "gvdx/io/environments.h"
#include "gvdx/io/map_io.h"
#include "gvdx/io/text_file.h"
#include "gvdx/sim/coverage_bound.h"
#include "gvdx/sim/team_starts.h"
#include "gvdx/sim/world.h"
#include "gvdx/viz/run_picture.h"

namespace gvdx {

ExplorationOutcome runExploration(const ExplorationRequest& request, RunConfig config,
                                  const std::function<void(double)>& progress) {
  const MapChoice map =
      chooseMap(request.env, request.map_file, std::size_t(config.sim.max_map_cells));
  return runExplorationOn(map, request, std::move(config), progress);
}

namespace {

RunDrawing runDrawing(const RunResult& result, const ExplorerPicture& picture) {
  std::vector<std::vector<Pose2>> trajectories;
  if (result.robots.empty()) trajectories.push_back(result.trajectory);
  for (const RobotResult& r : result.robots) trajectories.push_back(r.trajectory);
  return {picture.gvd_cells,    picture.local_frontiers, picture.global_frontiers,
          picture.tour,         std::move(trajectories), result.goals,
          result.frontiers_left};
}

// The map's coverage bound from the start into out, and a "finished" that stopped short of it
// turned into an early stop.
void judgeAgainstBound(ExplorationOutcome& out, const OccupancyGrid& truth, Point2 start,
                       const RunConfig& config) {
  const CoverageBound bound = coverageBoundFor(truth, start, config);
  out.coverage_bound = bound.bound;
  judgeAgainstBound(out.result, bound);
}

}  // namespace

std::string trajectoryCsv(const RunResult& result) {
  char line[112];
  if (result.robots.empty()) {
    std::string out = "x,y,yaw\n";
    for (const Pose2& p : result.trajectory) {
      std::snprintf(line, sizeof line, "%.3f,%.3f,%.4f\n", p.x, p.y, p.yaw);
      out += line;
    }
    return out;
  }
  std::string out = "robot,x,y,yaw\n";  // a team: robot 1 first, then 2, ...
  for (std::size_t r = 0; r < result.robots.size(); ++r)
    for (const Pose2& p : result.robots[r].trajectory) {
      std::snprintf(line, sizeof line, "%zu,%.3f,%.3f,%.4f\n", r + 1, p.x, p.y, p.yaw);
      out += line;
    }
  return out;
}

ExplorationOutcome runExplorationOn(const MapChoice& map, const ExplorationRequest& request,
                                    RunConfig config, const std::function<void(double)>& progress) {
  RunSpec spec{request.method,
               request.start.value_or(map.default_start),
               request.seed,
               request.deterministic,
               {}};
  if (config.sim.robots > 1)
    spec.teammate_starts = teammateStarts(World(map.grid), spec.start, config.sim.robots,
                                          config.sim.team_starts, config.robot, request.seed);
  Simulation sim(map.grid, config, spec);
  if (request.on_step) {
    sim.setStepObserver([&](const SimulatedTeam& team, int robot, bool scanned) {
      request.on_step(map.grid, sim, team, robot, scanned);
    });
  }
  // Every decision with its context: why it was asked, where the robot stood, what it chose.
  std::string decisions = "time_s,reason,robot_x,robot_y,kind,goal_x,goal_y,strategy\n";
  if (!request.out_dir.empty())
    sim.setDecisionObserver([&decisions](const DecisionContext& ctx, const Decision& d) {
      static constexpr const char* kReasons[] = {"start", "reached", "failed", "requested"};
      static constexpr const char* kKinds[] = {"goal", "finished", "keep"};
      char line[192];
      std::snprintf(line, sizeof line, "%.2f,%s,%.3f,%.3f,%s,%.3f,%.3f,%.*s\n", ctx.time_s,
                    kReasons[int(ctx.reason)], ctx.robot.x, ctx.robot.y, kKinds[int(d.kind)],
                    d.goal.x, d.goal.y, int(d.strategy.size()), d.strategy.data());
      decisions += line;
    });
  ExplorationOutcome out;
  out.result = sim.run(progress);
  judgeAgainstBound(out, map.grid, spec.start.position(), config);
  RunIdentity id{request.gvdx_version, map.map_file, map.env, spec, configToJson(config)};
  out.record = runRecordJson(id, out.result);
  out.record["coverage_bound"] = out.coverage_bound;
  if (!request.out_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(request.out_dir, ec);
    if (ec)
      throw InputError(request.out_dir + ": cannot create the output folder: " + ec.message());
    const std::string dir = request.out_dir + "/";
    writeTextFile(dir + "curves.csv", curvesCsv(out.result));
    writeTextFile(dir + "trajectory.csv", trajectoryCsv(out.result));
    writeTextFile(dir + "decisions.csv", decisions);
    writeRunPicture(dir + "trajectory.png", sim.mapper().map(),
                    runDrawing(out.result, sim.explorer().picture()));
    // The robot's final map as map_server files: what a robot team would save with map_saver.
    if (request.write_map) saveMap(sim.mapper().map(), dir + "map.yaml");
    // Last and atomic: a result.json on disk means the whole run's outputs are there.
    writeTextFile(dir + "result.json.tmp", out.record.dump(2) + "\n");
    std::filesystem::rename(dir + "result.json.tmp", dir + "result.json", ec);
    if (ec) throw std::runtime_error(dir + "result.json: cannot write the file: " + ec.message());
  }
  return out;
}

}  // namespace gvdx
