#pragma once
// PLACEHOLDER until the core simulator (src/gvdx/sim) lands: a walled rectangular room as ground
// truth, a grid ray-cast laser that writes what it sees straight into the map (no log-odds), and a
// turn-then-drive robot with no planner. It exists only so that the ROS plumbing (clock, tf,
// topics, the move_base action) can be built and tested now; sim_node.cpp talks to it through the
// same calls it will make on gvdx::sim.

#include <algorithm>
#include <cmath>
#include <vector>

#include "gvdx/grid/geometry.h"
#include "gvdx/grid/occupancy_grid.h"

namespace gvdx_ros::placeholder {

class World {
 public:
  World(double width_m, double height_m, double resolution_m, gvdx::Pose2 start)
      : truth_(gvdx::GridGeometry(int(std::lround(width_m / resolution_m)),
                                  int(std::lround(height_m / resolution_m)), resolution_m),
               gvdx::kFree),
        map_(truth_.geometry()),
        pose_(start) {
    for (int x = 0; x < truth_.width(); ++x) {
      truth_.at({x, 0}) = truth_.at({x, truth_.height() - 1}) = gvdx::kOccupied;
    }
    for (int y = 0; y < truth_.height(); ++y) {
      truth_.at({0, y}) = truth_.at({truth_.width() - 1, y}) = gvdx::kOccupied;
    }
  }

  const gvdx::OccupancyGrid& map() const { return map_; }
  gvdx::Pose2 pose() const { return pose_; }
  double pathLength() const { return path_m_; }

  /// Casts n rays over [angle_min, angle_min + (n - 1) * increment] and marks them in the map.
  std::vector<float> scan(double angle_min, double increment, int n, double range_max,
                          gvdx::CellBox& changed) {
    std::vector<float> ranges(static_cast<std::size_t>(n), static_cast<float>(range_max));
    const double step = truth_.geometry().resolution() / 2.0;
    for (int i = 0; i < n; ++i) {
      const double a = pose_.yaw + angle_min + i * increment;
      for (double r = 0.0; r <= range_max; r += step) {
        const gvdx::Point2 p{pose_.x + r * std::cos(a), pose_.y + r * std::sin(a)};
        const gvdx::Cell c = truth_.geometry().cellOf(p);
        if (!truth_.geometry().contains(c)) break;
        map_.at(c) = truth_.at(c);
        changed.extend(c);
        if (truth_.at(c) == gvdx::kOccupied) {
          ranges[std::size_t(i)] = float(r);
          break;
        }
      }
    }
    return ranges;
  }

  /// Moves toward goal for dt seconds; true once within tolerance.
  bool driveToward(gvdx::Point2 goal, double v_max, double w_max, double dt, double tolerance) {
    const gvdx::Point2 d = goal - pose_.position();
    if (gvdx::norm(d) <= tolerance) return true;
    const double err = gvdx::wrapAngle(std::atan2(d.y, d.x) - pose_.yaw);
    const double w = std::clamp(err / dt, -w_max, w_max);
    pose_.yaw = gvdx::wrapAngle(pose_.yaw + w * dt);
    if (std::abs(err) < 0.3) {
      const double s = std::min(v_max * dt, gvdx::norm(d));
      pose_.x += s * std::cos(pose_.yaw);
      pose_.y += s * std::sin(pose_.yaw);
      path_m_ += s;
      velocity_ = s / dt;
    } else {
      velocity_ = 0.0;
    }
    turn_rate_ = w;
    return false;
  }
  void stop() { velocity_ = turn_rate_ = 0.0; }
  double velocity() const { return velocity_; }
  double turnRate() const { return turn_rate_; }

  double coverage() const {
    std::size_t free_truth = 0, known = 0;
    for (std::size_t i = 0; i < truth_.data().size(); ++i) {
      if (truth_[i] != gvdx::kFree) continue;
      ++free_truth;
      if (map_[i] == gvdx::kFree) ++known;
    }
    return free_truth ? double(known) / double(free_truth) : 1.0;
  }

 private:
  gvdx::OccupancyGrid truth_;
  gvdx::OccupancyGrid map_;
  gvdx::Pose2 pose_;
  double path_m_ = 0.0, velocity_ = 0.0, turn_rate_ = 0.0;
};

}  // namespace gvdx_ros::placeholder
