#include "gvdx/io/sensor_profiles.h"

#include "gvdx/common/error.h"
#include "gvdx/io/config.h"

namespace gvdx {

std::string sensorProfileNames() {
  std::string names;
  for (const SensorProfile& p : sensorProfiles())
    names += (names.empty() ? "" : ", ") + std::string(p.name);
  return names;
}

void applySensorProfile(Configurable& root, std::string_view name) {
  for (const SensorProfile& p : sensorProfiles())
    if (p.name == name) {
      applyConfigYaml(root, std::string(p.yaml), "sensor profile " + std::string(name));
      return;
    }
  throw InputError("unknown sensor profile '" + std::string(name) +
                   "' (known: " + sensorProfileNames() + ")");
}

}  // namespace gvdx
