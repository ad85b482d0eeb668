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
  /// " --config FILE" and " --set KEY=VALUE" each, as a shell reads them back (shellWord): the
  /// part of a command line that reruns this configuration. No --sensor.
  std::string commandArguments() const;
};

/// text as one word of a POSIX shell: as it is when it holds only letters, digits and
/// _-./=:,+@%, else in single quotes (a quote inside becomes '\'').
std::string shellWord(const std::string& text);

/// Strict "a,b[,c]" number lists (gvdx/io/cli_parse.h, where fuzz/ reaches it too).
using gvdx::parseNumbers;
using gvdx::parseTeamSizes;

/// A comma-separated list option: its entries, none for an empty text.
inline std::vector<std::string> splitList(const std::string& text) {
  return text.empty() ? std::vector<std::string>{} : splitCommas(text);
}

/// True when stderr is a terminal (progress lines are shown only there).
bool stderrIsTerminal();

}  // namespace gvdx::cli
