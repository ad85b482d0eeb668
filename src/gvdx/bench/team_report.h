#pragma once
// The bench's team tables and figure (gvdx bench --robots 1,2,4; docs/multi-robot.md): for every
// map and preset run at several team sizes, the mean time to finish and to 99 % coverage over the
// finished runs, the speedup T(1)/T(k), the efficiency speedup/k, Explore-Bench's overlap rate,
// the robots' waits and any robot-robot collision.

#include <string>
#include <vector>

#include "gvdx/bench/benchmark.h"

namespace gvdx {

/// The markdown section ("## Teams"); empty when no method runs as a team.
std::string teamMarkdown(const BenchResults& results);

/// figures/speedup.{png,svg}: each preset's speedup against k (the geometric mean over maps),
/// with the ideal line k. Returns the files written (none without teams).
std::vector<std::string> writeTeamFigure(const BenchResults& results, const std::string& dir);

}  // namespace gvdx
