#pragma once
// An exploration run as a ROS 2 recording (MCAP, docs/ros2.md): the ground-truth map, the
// growing map, the robots' transforms, the scans, goals and markers of the first robot, on the
// topics and in the frames a ROS 2 robot would use, stamped with simulated time.

#include <optional>
#include <string>

#include "gvdx/explore/explorer.h"
#include "gvdx/ros2/mcap_writer.h"
#include "gvdx/sim/simulation.h"

namespace gvdx {

class RunRecorder {
 public:
  /// Opens path (InputError when it cannot). period_s: simulated seconds between maps and
  /// between markers; transforms are recorded every step, scans as taken.
  explicit RunRecorder(const std::string& path, double period_s = 1.0);
  /// After robot's step (the first one also records the ground truth). Robot 0 is base_link;
  /// teammates are robot<i>/base_link, with their transforms only.
  void step(const OccupancyGrid& truth, const SimulatedTeam& team, int robot,
            const Explorer& explorer, bool scanned);
  /// The step observer (ExplorationRequest::on_step) that feeds this recorder.
  auto observer() {
    return
        [this](const OccupancyGrid& truth, const Simulation& sim, const SimulatedTeam& team,
               int robot, bool scanned) { step(truth, team, robot, sim.explorer(robot), scanned); };
  }
  /// Finishes the file; InputError when it could not be written.
  void close() { mcap_.close(); }

 private:
  void recordGoal(const SimulatedTeam& team, std::uint64_t t_ns);
  void recordMarkers(const SimulatedTeam& team, const Explorer& explorer, std::uint64_t t_ns);

  McapWriter mcap_;
  double period_s_;
  std::uint16_t truth_, map_, tf_, scan_, goal_, markers_;
  bool truth_written_ = false;
  double next_map_s_ = 0.0, next_markers_s_ = 0.0;
  std::optional<Pose2> goal_pose_;
};

}  // namespace gvdx
