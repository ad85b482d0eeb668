#include "cli_common.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>

#include "gvdx/common/error.h"
#include "gvdx/io/config.h"
#include "gvdx/io/sensor_profiles.h"

namespace gvdx::cli {

void ConfigArgs::add(CLI::App& app, bool with_sensor) {
  app.add_option("--config", config_file, "YAML configuration file (see `gvdx config`)");
  if (with_sensor)
    app.add_option("--sensor", sensor,
                   "sensor profile applied after --config (" + sensorProfileNames() + ")")
        ->type_name("NAME");
  app.add_option("--set", settings, "override one key, e.g. --set robot.radius_m=0.2")
      ->type_name("KEY=VALUE");
}

RunConfig ConfigArgs::load() const {
  RunConfig config;
  if (!config_file.empty()) applyConfigFile(config, config_file);
  if (!sensor.empty()) applySensorProfile(config, sensor);
  for (const auto& s : settings) applyConfigSetting(config, s);
  return config;
}

std::vector<int> parseTeamSizes(const std::string& text) {
  std::vector<int> sizes;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t comma = std::min(text.find(',', begin), text.size());
    const std::string k = text.substr(begin, comma - begin);
    char* end = nullptr;
    const long v = std::strtol(k.c_str(), &end, 10);
    if (k.empty() || *end != '\0' || v < 1 || v > 8)
      throw InputError("--robots: '" + k + "' is not a team size from 1 to 8");
    sizes.push_back(int(v));
    begin = comma + 1;
  }
  return sizes;
}

bool stderrIsTerminal() {
  return ::isatty(STDERR_FILENO) == 1;
}

}  // namespace gvdx::cli
