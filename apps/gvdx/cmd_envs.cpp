// gvdx envs: the built-in environments.

#include <cstdio>

#include "commands.h"
#include "gvdx/io/environments.h"

namespace gvdx::cli {

void addEnvsCommand(CLI::App& root, Action& action) {
  CLI::App* cmd = root.add_subcommand("envs", "list the built-in environments");
  cmd->callback([&action] {
    action = [] {
      const auto envs = loadEnvironmentList(defaultMapsDirectory());
      for (const auto& e : envs)
        std::printf("%-6s %5.1f x %4.1f m  start %.2f,%.2f,%.3f  %s\n", e.name.c_str(), e.width_m,
                    e.height_m, e.start.x, e.start.y, e.start.yaw, e.description.c_str());
      return 0;
    };
  });
}

}  // namespace gvdx::cli
