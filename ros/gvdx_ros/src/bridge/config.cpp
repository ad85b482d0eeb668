// Configuration keys of the core (C++20, no ROS headers).
#include "gvdx/io/config.h"

#include <nlohmann/json.hpp>

#include "gvdx/common/error.h"
#include "gvdx/common/options.h"
#include "gvdx_ros/bridge.h"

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

// The configuration tree of the whole system. Until the core has one root config (robot, laser,
// mapper, nav, sim, explorer), it is empty: no keys, every setting is unknown.
class RootConfig final : public gvdx::Configurable {
 public:
  void visit(gvdx::OptionVisitor&) override {}
};

}  // namespace

std::vector<std::string> configKeys() {
  RootConfig root;
  std::vector<std::string> keys;
  collect(gvdx::configToJson(root), "", keys);
  return keys;
}

}  // namespace gvdx_ros
