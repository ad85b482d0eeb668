// Configuration keys of the core (C++20, no ROS headers).
#include "gvdx/io/config.h"

#include <nlohmann/json.hpp>

#include "bridge_internal.h"
#include "gvdx/io/sensor_profiles.h"

namespace gvdx_ros {
namespace {

void collect(const nlohmann::json& j, const std::string& prefix, std::vector<std::string>& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it->is_object()) {
      collect(*it, key, out);
    } else {
      out.push_back(key);
    }
  }
}

}  // namespace

std::vector<std::string> configKeys() {
  gvdx::RunConfig root;
  std::vector<std::string> keys;
  collect(gvdx::configToJson(root), "", keys);
  return keys;
}

namespace detail {

gvdx::RunConfig makeConfig(const ConfigRequest& request) {
  return translateErrors("configuration", [&] {
    gvdx::RunConfig config;
    if (!request.file.empty()) gvdx::applyConfigFile(config, request.file);
    if (!request.sensor.empty()) gvdx::applySensorProfile(config, request.sensor);
    for (const auto& s : request.settings) gvdx::applyConfigSetting(config, s);
    return config;
  });
}

}  // namespace detail
}  // namespace gvdx_ros
