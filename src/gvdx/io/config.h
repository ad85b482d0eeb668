#pragma once
// Configuration I/O: one YAML tree, a section per component, every key documented and checked.
// Unknown keys, wrong types and out-of-range values are InputErrors naming the key.

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "gvdx/common/options.h"

namespace gvdx {

/// Applies a YAML document (text) onto root. source names the input in error messages.
void applyConfigYaml(Configurable& root, const std::string& yaml_text, std::string_view source);
/// Reads and applies a YAML file.
void applyConfigFile(Configurable& root, const std::string& path);
/// Applies one "section.key=value" override (the value is parsed as a YAML scalar).
void applyConfigSetting(Configurable& root, std::string_view setting);

/// The configuration as commented YAML, loadable by applyConfigYaml.
std::string configToYaml(Configurable& root);
nlohmann::json configToJson(Configurable& root);

}  // namespace gvdx
