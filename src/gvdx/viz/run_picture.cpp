#include "gvdx/viz/run_picture.h"

#include <algorithm>

#include "gvdx/viz/png.h"

namespace gvdx {
namespace {

constexpr Rgb kGvd{80, 160, 230};
constexpr Rgb kLocalFrontier{150, 50, 200};
constexpr Rgb kGlobalFrontier{220, 40, 40};
constexpr Rgb kTrajectory{20, 140, 60};
// Robots 2..8 of a team, after kTrajectory: apart from each other and from the markers.
constexpr Rgb kTeamTrajectories[] = {{30, 90, 200},  {200, 60, 140}, {120, 80, 30}, {0, 160, 170},
                                     {110, 60, 190}, {90, 120, 0},   {230, 110, 90}};

Rgb trajectoryColour(std::size_t robot) {
  constexpr std::size_t kTeamColours = std::size(kTeamTrajectories);
  return robot == 0 ? kTrajectory : kTeamTrajectories[(robot - 1) % kTeamColours];
}
constexpr Rgb kGoal{240, 150, 20};
constexpr Rgb kTour{240, 150, 20};
constexpr Rgb kFrontierLeft{255, 0, 255};  // an early stop's frontiers: stands out on any map

}  // namespace

Image renderRunPicture(const OccupancyGrid& map, const RunDrawing& d) {
  // About 800 pixels on the long side, at least one pixel a cell.
  const int longest = std::max(map.width(), map.height());
  const int scale = std::clamp(800 / std::max(longest, 1), 1, 8);
  MapCanvas canvas(map, scale);
  for (Cell c : d.gvd_cells) canvas.fillCell(c, kGvd);
  for (std::size_t r = 0; r < d.trajectories.size(); ++r) {
    std::vector<Point2> trajectory;
    trajectory.reserve(d.trajectories[r].size());
    for (const Pose2& p : d.trajectories[r]) trajectory.push_back(p.position());
    canvas.polyline(trajectory, trajectoryColour(r), 2.0);
  }
  if (d.tour.size() > 1) canvas.polyline(d.tour, kTour, 1.0);
  for (Point2 g : d.goals) canvas.marker(g, 2.0, kGoal);
  for (Point2 f : d.global_frontiers) canvas.marker(f, 3.5, kGlobalFrontier);
  for (Point2 f : d.local_frontiers) canvas.marker(f, 3.5, kLocalFrontier);
  for (Point2 f : d.frontiers_left) canvas.marker(f, 6.0, kFrontierLeft);
  for (std::size_t r = 0; r < d.trajectories.size(); ++r) {
    if (d.trajectories[r].empty()) continue;
    canvas.pose(d.trajectories[r].front(), 4.0, colors::kBlack);
    canvas.pose(d.trajectories[r].back(), 4.0, trajectoryColour(r));
  }
  return canvas.image();
}

void writeRunPicture(const std::string& path, const OccupancyGrid& map, const RunDrawing& drawing) {
  writePng(renderRunPicture(map, drawing), path);
}

}  // namespace gvdx
