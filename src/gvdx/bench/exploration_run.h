#pragma once
// One exploration run from files to outputs: choose the ground truth (built-in environment or
// map file), simulate, and write result.json, curves.csv and trajectory.png. `gvdx explore` and
// `gvdx bench` both run exactly this.

#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "gvdx/config/run_config.h"
#include "gvdx/io/environments.h"
#include "gvdx/sim/simulation.h"

namespace gvdx {

struct ExplorationRequest {
  std::string env;       ///< built-in environment name, or empty
  std::string map_file;  ///< map_server YAML, or empty
  std::string method = "gvd";
  std::optional<Pose2> start;  ///< default: the environment's start or the largest clearance
  std::uint64_t seed = 1;
  bool deterministic = false;
  std::string out_dir;  ///< where to write the outputs; empty: nowhere
  /// Also write the robot's final map to out_dir as map.yaml + map.pgm (map_server files).
  /// Off for the bench, whose hundreds of trials would each write an image of the map.
  bool write_map = false;
  std::string gvdx_version;
  /// Called after every step of each robot (gvdx explore --record): the ground truth, the
  /// simulation, the team, the robot and whether it scanned.
  std::function<void(const OccupancyGrid&, const Simulation&, const SimulatedTeam&, int, bool)>
      on_step;
};

struct ExplorationOutcome {
  RunResult result;
  nlohmann::json record;  ///< result.json
  /// The share of the counted cells the map allows from the start (coverageBoundFor,
  /// coverage_bound.h; a pass over the whole map, 0.1-0.3 s on a building). A "finished" below
  /// it by more than its margin is reported as an early stop (CoverageBound::stoppedShort).
  double coverage_bound = std::numeric_limits<double>::quiet_NaN();
};

/// Chooses the map by request.env / request.map_file, then runs as below.
ExplorationOutcome runExploration(const ExplorationRequest& request, RunConfig config,
                                  const std::function<void(double)>& progress = {});

/// One run on a map already loaded (the bench loads each map once and shares it read-only
/// between threads). request.env and request.map_file are ignored. With request.out_dir set it
/// writes curves.csv, trajectory.csv (x,y,yaw), decisions.csv, trajectory.png, map.yaml and
/// map.pgm (with request.write_map) and, last and atomically (write then rename), result.json:
/// a result.json on disk always belongs to a complete run.
ExplorationOutcome runExplorationOn(const MapChoice& map, const ExplorationRequest& request,
                                    RunConfig config,
                                    const std::function<void(double)>& progress = {});

/// x,y,yaw: one row per trajectory sample.
std::string trajectoryCsv(const RunResult& result);

}  // namespace gvdx
