#pragma once
// Each subcommand lives in its own cmd_*.cpp and registers itself on the root CLI::App.
// A command's action returns the process exit code: 0 success, 1 the run failed, 2 bad input.

#include <CLI/CLI.hpp>
#include <functional>

namespace gvdx::cli {

using Action = std::function<int()>;

/// Each adds its subcommand to root; when the subcommand is chosen, action is set to its body.
void addEnvsCommand(CLI::App& root, Action& action);
void addConfigCommand(CLI::App& root, Action& action);
void addExploreCommand(CLI::App& root, Action& action);
void addBenchCommand(CLI::App& root, Action& action);
void addGvdCommand(CLI::App& root, Action& action);
void addPlanCommand(CLI::App& root, Action& action);
void addSoakCommand(CLI::App& root, Action& action);
void addFloorPlanCommand(CLI::App& root, Action& action);

}  // namespace gvdx::cli
