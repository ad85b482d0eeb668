#include "gvdx/bench/exploration_run.h"

#include <filesystem>

#include "gvdx/common/error.h"
#include "gvdx/io/config.h"
#include "gvdx/io/environments.h"
#include "gvdx/io/map_io.h"
#include "gvdx/io/run_record.h"
#include "gvdx/sim/world.h"
#include "gvdx/viz/run_picture.h"

namespace gvdx {

MapChoice chooseMap(const std::string& env, const std::string& map_file, std::size_t max_cells) {
  MapLoadLimits limits;
  limits.max_cells = max_cells;
  if (!env.empty() && !map_file.empty()) throw InputError("--env and --map exclude each other");
  MapChoice choice;
  if (!map_file.empty()) {
    choice.grid = loadMap(map_file, limits).grid;
    choice.map_file = map_file;
    choice.default_start = largestClearancePose(choice.grid);
    return choice;
  }
  const auto envs = loadEnvironmentList(defaultMapsDirectory());
  const EnvironmentInfo& info = env.empty() ? envs.front() : findEnvironment(envs, env);
  choice.grid = loadMap(info.map_file, limits).grid;
  choice.map_file = info.map_file;
  choice.env = info.name;
  choice.default_start = info.start;
  return choice;
}

ExplorationOutcome runExploration(const ExplorationRequest& request, RunConfig config,
                                  const std::function<void(double)>& progress) {
  MapChoice map = chooseMap(request.env, request.map_file, std::size_t(config.sim.max_map_cells));
  RunSpec spec{request.method, request.start.value_or(map.default_start), request.seed,
               request.deterministic};
  Simulation sim(map.grid, config, spec);
  ExplorationOutcome out;
  out.result = sim.run(progress);
  RunIdentity id{request.gvdx_version, map.map_file, map.env, spec, configToJson(config)};
  out.record = runRecordJson(id, out.result);
  if (!request.out_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(request.out_dir, ec);
    if (ec) throw InputError(request.out_dir + ": cannot create the output folder: " + ec.message());
    const std::string dir = request.out_dir + "/";
    writeTextFile(dir + "result.json", out.record.dump(2) + "\n");
    writeTextFile(dir + "curves.csv", curvesCsv(out.result));
    writeRunPicture(dir + "trajectory.png", sim.mapper().map(), out.result, sim.explorer().picture());
  }
  return out;
}

}  // namespace gvdx
