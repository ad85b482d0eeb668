#include "cli_common.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <string_view>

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

std::string ConfigArgs::commandArguments() const {
  std::string out;
  if (!config_file.empty()) out += " --config " + shellWord(config_file);
  for (const std::string& s : settings) out += " --set " + shellWord(s);
  return out;
}

std::string shellWord(const std::string& text) {
  const bool plain = !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) ||
           std::string_view("_-./=:,+@%").find(c) != std::string_view::npos;
  });
  if (plain) return text;
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

bool stderrIsTerminal() {
  return ::isatty(STDERR_FILENO) == 1;
}

}  // namespace gvdx::cli
