#pragma once
// trajectory.png: the final map with the explorer's GVD and frontiers (local purple, global
// red, as the paper's Fig. 3), the goals, the current tour, the robot's trajectory, and the
// frontiers an early stop left (large magenta dots).

#include <string>

#include "gvdx/explore/explorer.h"
#include "gvdx/sim/simulation.h"
#include "gvdx/viz/image.h"

namespace gvdx {

Image renderRunPicture(const OccupancyGrid& map, const RunResult& result,
                       const ExplorerPicture& picture);
void writeRunPicture(const std::string& path, const OccupancyGrid& map, const RunResult& result,
                     const ExplorerPicture& picture);

}  // namespace gvdx
