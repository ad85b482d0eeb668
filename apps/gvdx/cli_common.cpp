#include "cli_common.h"

#include <unistd.h>

#include "gvdx/common/error.h"
#include "gvdx/io/config.h"

namespace gvdx::cli {

void ConfigArgs::add(CLI::App& app) {
  app.add_option("--config", config_file, "YAML configuration file (see `gvdx config`)");
  app.add_option("--set", settings, "override one key, e.g. --set robot.radius_m=0.2")
      ->type_name("KEY=VALUE");
}

RunConfig ConfigArgs::load() const {
  RunConfig config;
  if (!config_file.empty()) applyConfigFile(config, config_file);
  for (const auto& s : settings) applyConfigSetting(config, s);
  return config;
}

bool stderrIsTerminal() { return ::isatty(STDERR_FILENO) == 1; }

}  // namespace gvdx::cli
