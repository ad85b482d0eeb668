// gvdx config: the effective configuration as YAML.

#include <cstdio>

#include "cli_common.h"
#include "commands.h"
#include "gvdx/io/config.h"

namespace gvdx::cli {

void addConfigCommand(CLI::App& root, Action& action) {
  auto args = std::make_shared<ConfigArgs>();
  CLI::App* cmd = root.add_subcommand(
      "config", "print the effective configuration (defaults plus --config and --set) as YAML");
  args->add(*cmd);
  cmd->callback([args, &action] {
    action = [args] {
      RunConfig config = args->load();
      std::fputs(configToYaml(config).c_str(), stdout);
      return 0;
    };
  });
}

}  // namespace gvdx::cli
