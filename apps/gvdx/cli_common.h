#pragma once
// Pieces several subcommands share: the configuration options, map/environment selection and
// strict number parsing. Every problem is an InputError naming the option.

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "gvdx/grid/occupancy_grid.h"
#include "gvdx/io/cli_parse.h"
#include "gvdx/sim/simulation.h"

namespace gvdx::cli {

/// --config FILE, --sensor NAME (gvdx/io/sensor_profiles.h) and --set KEY=VALUE, applied in
/// that order on top of the defaults.
struct ConfigArgs {
  std::string config_file, sensor;
  std::vector<std::string> settings;
  /// with_sensor false: no --sensor (the soak sweeps its own list of profiles).
  void add(CLI::App& app, bool with_sensor = true);
  RunConfig load() const;
};

/// Strict "a,b[,c]" number lists (gvdx/io/cli_parse.h, where fuzz/ reaches it too).
using gvdx::parseNumbers;

/// --robots K,...: team sizes 1 to 8 (an InputError names the bad entry).
std::vector<int> parseTeamSizes(const std::string& text);

/// True when stderr is a terminal (progress lines are shown only there).
bool stderrIsTerminal();

}  // namespace gvdx::cli
