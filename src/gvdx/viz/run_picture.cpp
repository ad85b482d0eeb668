#include "gvdx/viz/run_picture.h"

#include <algorithm>

#include "gvdx/viz/png.h"

namespace gvdx {
namespace {

constexpr Rgb kGvd{80, 160, 230};
constexpr Rgb kLocalFrontier{150, 50, 200};
constexpr Rgb kGlobalFrontier{220, 40, 40};
constexpr Rgb kTrajectory{20, 140, 60};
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
  std::vector<Point2> trajectory;
  trajectory.reserve(d.trajectory.size());
  for (const Pose2& p : d.trajectory) trajectory.push_back(p.position());
  canvas.polyline(trajectory, kTrajectory, 2.0);
  if (d.tour.size() > 1) canvas.polyline(d.tour, kTour, 1.0);
  for (Point2 g : d.goals) canvas.marker(g, 2.0, kGoal);
  for (Point2 f : d.global_frontiers) canvas.marker(f, 3.5, kGlobalFrontier);
  for (Point2 f : d.local_frontiers) canvas.marker(f, 3.5, kLocalFrontier);
  for (Point2 f : d.frontiers_left) canvas.marker(f, 6.0, kFrontierLeft);
  if (!d.trajectory.empty()) {
    canvas.pose(d.trajectory.front(), 4.0, colors::kBlack);
    canvas.pose(d.trajectory.back(), 4.0, kTrajectory);
  }
  return canvas.image();
}

void writeRunPicture(const std::string& path, const OccupancyGrid& map, const RunDrawing& drawing) {
  writePng(renderRunPicture(map, drawing), path);
}

}  // namespace gvdx
