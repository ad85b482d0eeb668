// The gvdx command line: a thin front end over the gvdx libraries.

#include <exception>
#include <iostream>

#include "commands.h"
#include "gvdx/common/error.h"

int main(int argc, char** argv) {
  CLI::App app{"gvdx: GVD-based autonomous exploration, simulator and benchmarks"};
  app.require_subcommand(1);
  gvdx::cli::Action action;
  gvdx::cli::addExploreCommand(app, action);
  gvdx::cli::addBenchCommand(app, action);
  gvdx::cli::addEnvsCommand(app, action);
  gvdx::cli::addConfigCommand(app, action);
  gvdx::cli::addGvdCommand(app, action);
  gvdx::cli::addPlanCommand(app, action);
  gvdx::cli::addSoakCommand(app, action);
  gvdx::cli::addFloorPlanCommand(app, action);
  // CLI11 answers `gvdx nosuch --help` with the root help and exit 0; an unknown command is
  // a usage error.
  const auto known = [&](const char* name) {
    for (const CLI::App* sub : app.get_subcommands({}))
      if (sub->get_name() == name) return true;
    return false;
  };
  if (argc > 1 && argv[1][0] != '-' && !known(argv[1])) {
    std::cerr << "gvdx: unknown command '" << argv[1] << "' (see gvdx --help)\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;  // usage errors are bad input
  }
  try {
    return action ? action() : 2;
  } catch (const gvdx::InputError& e) {
    std::cerr << "gvdx: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "gvdx: internal error: " << e.what() << "\n";
    return 1;
  }
}
