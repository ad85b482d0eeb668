#pragma once
// One exploration run from files to outputs: choose the ground truth (built-in environment or
// map file), simulate, and write result.json, curves.csv and trajectory.png. `gvdx explore` and
// `gvdx bench` both run exactly this.

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "gvdx/sim/simulation.h"

namespace gvdx {

/// The ground truth chosen by environment name or map file, with its default start pose.
struct MapChoice {
  OccupancyGrid grid;
  std::string map_file;
  std::optional<std::string> env;
  Pose2 default_start;
};

/// Exactly one of env and map_file may be non-empty; both empty: the default environment.
/// Maps with more than max_cells cells are refused (InputError) before they are read.
MapChoice chooseMap(const std::string& env, const std::string& map_file,
                    std::size_t max_cells = 100'000'000);

struct ExplorationRequest {
  std::string env;       ///< built-in environment name, or empty
  std::string map_file;  ///< map_server YAML, or empty
  std::string method = "gvd";
  std::optional<Pose2> start;  ///< default: the environment's start or the largest clearance
  std::uint64_t seed = 1;
  bool deterministic = false;
  std::string out_dir;  ///< where to write the outputs; empty: nowhere
  std::string gvdx_version;
};

struct ExplorationOutcome {
  RunResult result;
  nlohmann::json record;  ///< result.json
};

ExplorationOutcome runExploration(const ExplorationRequest& request, RunConfig config,
                                  const std::function<void(double)>& progress = {});

}  // namespace gvdx
