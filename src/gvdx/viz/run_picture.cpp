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

Image renderRunPicture(const OccupancyGrid& map, const RunResult& result,
                       const ExplorerPicture& picture) {
  // About 800 pixels on the long side, at least one pixel a cell.
  const int longest = std::max(map.width(), map.height());
  const int scale = std::clamp(800 / std::max(longest, 1), 1, 8);
  MapCanvas canvas(map, scale);
  for (Cell c : picture.gvd_cells) canvas.fillCell(c, kGvd);
  std::vector<Point2> trajectory;
  trajectory.reserve(result.trajectory.size());
  for (const Pose2& p : result.trajectory) trajectory.push_back(p.position());
  canvas.polyline(trajectory, kTrajectory, 2.0);
  if (picture.tour.size() > 1) canvas.polyline(picture.tour, kTour, 1.0);
  for (Point2 g : result.goals) canvas.marker(g, 2.0, kGoal);
  for (Point2 f : picture.global_frontiers) canvas.marker(f, 3.5, kGlobalFrontier);
  for (Point2 f : picture.local_frontiers) canvas.marker(f, 3.5, kLocalFrontier);
  for (Point2 f : result.frontiers_left) canvas.marker(f, 6.0, kFrontierLeft);
  if (!result.trajectory.empty()) {
    canvas.pose(result.trajectory.front(), 4.0, colors::kBlack);
    canvas.pose(result.trajectory.back(), 4.0, kTrajectory);
  }
  return canvas.image();
}

void writeRunPicture(const std::string& path, const OccupancyGrid& map, const RunResult& result,
                     const ExplorerPicture& picture) {
  writePng(renderRunPicture(map, result, picture), path);
}

}  // namespace gvdx
