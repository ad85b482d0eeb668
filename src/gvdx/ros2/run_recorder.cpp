#include "gvdx/ros2/run_recorder.h"

#include <cmath>

#include "gvdx/ros2/messages.h"

namespace gvdx {
namespace {

// Frames and topics as on a ROS 2 robot with SLAM (the simulated laser sits at the robot's
// centre, so scans are in the base frame).
constexpr const char* kMapFrame = "map";
constexpr const char* kBaseFrame = "base_link";

// A picture's GVD cells at their centres, frontiers and tour as they are.
ExplorationPicture worldPicture(const ExplorerPicture& e, const GridGeometry& g) {
  ExplorationPicture p{{}, e.local_frontiers, e.global_frontiers, e.tour};
  p.gvd.reserve(e.gvd_cells.size());
  for (const Cell& c : e.gvd_cells) p.gvd.push_back(g.centerOf(c));
  return p;
}

}  // namespace

RunRecorder::RunRecorder(const std::string& path, double period_s)
    : mcap_(path),
      period_s_(period_s),
      truth_(mcap_.addChannel("/ground_truth_map", "nav_msgs/msg/OccupancyGrid", {true, true, 1})),
      map_(mcap_.addChannel("/map", "nav_msgs/msg/OccupancyGrid", {true, true, 1})),
      tf_(mcap_.addChannel("/tf", "tf2_msgs/msg/TFMessage", {true, false, 100})),
      scan_(mcap_.addChannel("/scan", "sensor_msgs/msg/LaserScan", {false, false, 5})),
      goal_(mcap_.addChannel("/goal_pose", "geometry_msgs/msg/PoseStamped", {true, false, 1})),
      markers_(mcap_.addChannel("/gvdx/markers", "visualization_msgs/msg/MarkerArray",
                                {true, true, 1})) {}

void RunRecorder::step(const OccupancyGrid& truth, const SimulatedTeam& team, int robot,
                       const Explorer& explorer, bool scanned) {
  const double t = team.time_s(robot);
  const auto t_ns = std::uint64_t(std::llround(t * 1e9));
  if (!truth_written_) {
    mcap_.write(truth_, t_ns, occupancyGridCdr(truth, kMapFrame, t));
    truth_written_ = true;
  }
  const std::string base =
      robot == 0 ? kBaseFrame : "robot" + std::to_string(robot) + "/" + kBaseFrame;
  mcap_.write(tf_, t_ns, transformCdr(kMapFrame, base, t, team.believedPose(robot)));
  if (robot != 0) return;
  if (scanned) {
    mcap_.write(scan_, t_ns, laserScanCdr(team.lastScan(0), kBaseFrame, t, team.scanPeriod_s()));
  }
  recordGoal(team, t_ns);
  if (t >= next_map_s_) {
    mcap_.write(map_, t_ns, occupancyGridCdr(team.map(), kMapFrame, t));
    next_map_s_ = t + period_s_;
  }
  if (t >= next_markers_s_) {
    recordMarkers(team, explorer, t_ns);
    next_markers_s_ = t + period_s_;
  }
}

// A goal of robot 0, once, when its navigation takes it: facing it from where the robot stands.
void RunRecorder::recordGoal(const SimulatedTeam& team, std::uint64_t t_ns) {
  const std::optional<Point2> g = team.navigation(0).goal();
  if (!g) {
    goal_pose_.reset();
    return;
  }
  if (goal_pose_ && goal_pose_->position() == *g) return;
  const Pose2 r = team.believedPose(0);
  goal_pose_ = Pose2{g->x, g->y, std::atan2(g->y - r.y, g->x - r.x)};
  mcap_.write(goal_, t_ns, poseStampedCdr(kMapFrame, team.time_s(0), *goal_pose_));
}

void RunRecorder::recordMarkers(const SimulatedTeam& team, const Explorer& explorer,
                                std::uint64_t t_ns) {
  const ExplorationPicture p = worldPicture(explorer.picture(), team.map().geometry());
  mcap_.write(markers_, t_ns,
              markerArrayCdr(kMapFrame, team.time_s(0),
                             explorationMarkers(p, goal_pose_, team.believedPose(0))));
}

}  // namespace gvdx
