#include "cli_common.h"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>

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

std::vector<double> parseNumbers(const std::string& text, std::size_t count, const char* what,
                                 bool last_optional) {
  std::vector<double> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string part = text.substr(start, comma - start);
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(part.c_str(), &end);
    if (part.empty() || end != part.c_str() + part.size() || errno == ERANGE || !std::isfinite(v))
      throw InputError(std::string(what) + " '" + text + "': '" + part +
                       "' is not a finite number");
    out.push_back(v);
    start = comma + 1;
  }
  if (last_optional && out.size() + 1 == count) out.push_back(0.0);
  if (out.size() != count)
    throw InputError(std::string(what) + " '" + text + "': expected " + std::to_string(count) +
                     " comma-separated numbers");
  return out;
}

bool stderrIsTerminal() { return ::isatty(STDERR_FILENO) == 1; }

}  // namespace gvdx::cli
