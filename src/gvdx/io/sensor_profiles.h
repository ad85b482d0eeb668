#pragma once
// Named sensor profiles: the configurations in config/sensors/*.yaml (laser and localization
// keys for a real sensor and its SLAM), built into the binary. `gvdx explore --sensor NAME`, the
// bench and the soak apply one on top of a run's configuration.

#include <string>
#include <string_view>
#include <vector>

#include "gvdx/common/options.h"

namespace gvdx {

struct SensorProfile {
  std::string_view name;  ///< the file name without .yaml, e.g. "turtlebot3-lds"
  std::string_view yaml;  ///< the file's text
};

/// Every profile, by name.
const std::vector<SensorProfile>& sensorProfiles();
/// The profiles' names, comma-separated (for help texts and error messages).
std::string sensorProfileNames();
/// Applies profile `name` onto root. Throws InputError naming the profile if there is none.
void applySensorProfile(Configurable& root, std::string_view name);

}  // namespace gvdx
