#pragma once
// Pieces several subcommands share: the configuration options, map/environment selection and
// strict number parsing. Every problem is an InputError naming the option.

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "gvdx/grid/occupancy_grid.h"
#include "gvdx/sim/simulation.h"

namespace gvdx::cli {

/// --config FILE and --set KEY=VALUE, applied in that order on top of the defaults.
struct ConfigArgs {
  std::string config_file;
  std::vector<std::string> settings;
  void add(CLI::App& app);
  RunConfig load() const;
};

/// Parses "a,b[,c...]" into exactly `count` finite numbers (or count - 1 when the last one may
/// be omitted and defaults to 0). `what` names the option in errors.
std::vector<double> parseNumbers(const std::string& text, std::size_t count, const char* what,
                                 bool last_optional = false);

/// True when stderr is a terminal (progress lines are shown only there).
bool stderrIsTerminal();

}  // namespace gvdx::cli
