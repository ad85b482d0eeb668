#pragma once
// Method labels of sweeps with teams (bench and soak --robots; docs/multi-robot.md): a preset
// alone ("gvd") or a preset run by a team of k robots ("gvd@2").

#include <string>
#include <vector>

namespace gvdx {

struct TeamMethod {
  std::string preset;
  int robots = 1;
};

/// "gvd@2" -> {gvd, 2}; "gvd" -> {gvd, 1}. Throws InputError for a team size not 1 to 8.
TeamMethod parseTeamMethod(const std::string& label);
/// The label of preset run by robots (the plain preset for one).
std::string teamMethodLabel(const std::string& preset, int robots);
/// Each method at each team size, sizes outermost; methods themselves when robots is empty.
/// Throws InputError for a size not 1 to 8.
std::vector<std::string> teamMethods(const std::vector<std::string>& methods,
                                     const std::vector<int>& robots);

}  // namespace gvdx
