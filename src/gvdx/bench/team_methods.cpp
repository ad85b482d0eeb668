#include "gvdx/bench/team_methods.h"

#include <cstdlib>

#include "gvdx/common/error.h"

namespace gvdx {

TeamMethod parseTeamMethod(const std::string& label) {
  const std::size_t at = label.find('@');
  if (at == std::string::npos) return {label, 1};
  const std::string size = label.substr(at + 1);
  char* end = nullptr;
  const long k = std::strtol(size.c_str(), &end, 10);
  if (size.empty() || *end != '\0' || k < 1 || k > 8)
    throw InputError("method '" + label + "': a team size after @ must be 1 to 8");
  return {label.substr(0, at), int(k)};
}

std::string teamMethodLabel(const std::string& preset, int robots) {
  return robots == 1 ? preset : preset + "@" + std::to_string(robots);
}

std::vector<std::string> teamMethods(const std::vector<std::string>& methods,
                                     const std::vector<int>& robots) {
  if (robots.empty()) return methods;
  std::vector<std::string> out;
  for (int k : robots) {
    if (k < 1 || k > 8) throw InputError("--robots: " + std::to_string(k) + " is not 1 to 8");
    for (const std::string& m : methods) out.push_back(teamMethodLabel(m, k));
  }
  return out;
}

}  // namespace gvdx
