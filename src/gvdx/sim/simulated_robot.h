#pragma once
// One robot in its ground-truth world (a SimulatedTeam of one), stepped one dt at a time: the
// navigation's command, the unicycle, the exact collision test against the truth, the laser at its
// rate, the mapper, and coverage against the truth (docs/simulator.md). Simulation drives it with
// an Explorer; the ROS sim node drives it with move_base goals. Nothing here decides where to go.

#include <cstdint>

#include "gvdx/sim/simulated_team.h"

namespace gvdx {

class SimulatedRobot {
 public:
  /// Takes the first scan. Throws InputError if the start pose is not finite, lies outside the
  /// map, or puts the robot in or against an obstacle.
  SimulatedRobot(const OccupancyGrid& truth, const RunConfig& config, Pose2 start,
                 std::uint64_t seed)
      : team_(truth, config, {start}, seed) {}

  using StepOutcome = SimulatedTeam::StepOutcome;
  /// Advances dt: drives the navigation's command (a refused move counts a collision, which is
  /// a bug: the navigation drove into something it should have seen), then scans when due.
  StepOutcome step() { return team_.step(0); }
  /// The robot stands still for duration_s (while an explorer thinks): no motion, no scan.
  void standStill(double duration_s) { team_.standStill(0, duration_s); }

  Navigator& navigation() { return team_.navigation(0); }
  const Navigator& navigation() const { return team_.navigation(0); }
  const LogOddsMapper& mapper() const { return team_.mapper(); }
  const OccupancyGrid& map() const { return team_.map(); }
  const World& world() const { return team_.world(); }
  const LaserScan& lastScan() const { return team_.lastScan(0); }
  const MapUpdate& lastUpdate() const { return team_.lastUpdate(); }

  const RobotOptions& robot() const { return team_.robot(); }
  double dt_s() const { return team_.dt_s(); }
  double scanPeriod_s() const { return team_.scanPeriod_s(); }
  double time_s() const { return team_.time_s(0); }
  double motionTime_s() const { return team_.motionTime_s(0); }
  Pose2 pose() const { return team_.pose(0); }  ///< the true pose
  /// Where the robot believes it is (SimulatedTeam::believedPose): what navigation uses.
  Pose2 believedPose() const { return team_.believedPose(0); }
  double velocity_mps() const { return team_.velocity_mps(0); }  ///< of the last step, signed
  double turnRate_radps() const { return team_.turnRate_radps(0); }
  double path_m() const { return team_.path_m(0); }
  int collisions() const { return team_.collisions(0); }
  /// SimulatedTeam's coverage(), knownCoverage() and knownCells().
  double coverage() const { return team_.coverage(); }
  double knownCoverage() const { return team_.knownCoverage(); }
  std::size_t knownCells() const { return team_.knownCells(); }

 private:
  SimulatedTeam team_;
};

}  // namespace gvdx
