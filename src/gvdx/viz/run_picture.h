#pragma once
// trajectory.png: the final map with the explorer's GVD and frontiers (local purple, global
// red, as the paper's Fig. 3), the goals, the current tour, the robot's trajectory, and the
// frontiers an early stop left (large magenta dots).

#include <string>
#include <vector>

#include "gvdx/grid/occupancy_grid.h"
#include "gvdx/viz/image.h"

namespace gvdx {

/// What the picture shows, as plain data: the explorer's state at the end and the run's path.
struct RunDrawing {
  std::vector<Cell> gvd_cells;
  std::vector<Point2> local_frontiers, global_frontiers, tour;
  /// One per robot (a team draws each in its own colour), start first.
  std::vector<std::vector<Pose2>> trajectories;
  std::vector<Point2> goals;
  std::vector<Point2> frontiers_left;
};

Image renderRunPicture(const OccupancyGrid& map, const RunDrawing& drawing);
void writeRunPicture(const std::string& path, const OccupancyGrid& map, const RunDrawing& drawing);

}  // namespace gvdx
