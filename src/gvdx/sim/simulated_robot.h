#pragma once
// One robot in its ground-truth world, stepped one dt at a time: the navigation's command, the
// unicycle, the exact collision test against the truth, the laser at its rate, the mapper, and
// coverage against the truth (docs/simulator.md). Simulation drives it with an Explorer; the
// ROS sim node drives it with move_base goals. Nothing here decides where to go.

#include <cstdint>
#include <random>

#include "gvdx/config/run_config.h"
#include "gvdx/grid/occupancy_grid.h"
#include "gvdx/sim/laser.h"
#include "gvdx/sim/localization.h"
#include "gvdx/sim/mapper.h"
#include "gvdx/sim/navigation.h"
#include "gvdx/sim/robot.h"
#include "gvdx/sim/world.h"

namespace gvdx {

class SimulatedRobot {
 public:
  /// Takes the first scan. Throws InputError if the start pose is not finite, lies outside the
  /// map, or puts the robot in or against an obstacle.
  SimulatedRobot(const OccupancyGrid& truth, const RunConfig& config, Pose2 start,
                 std::uint64_t seed);

  struct StepOutcome {
    bool collided = false;  ///< the move was refused: it would have entered a true obstacle
    bool scanned = false;   ///< a scan was taken and integrated (see lastUpdate())
  };
  /// Advances dt: drives the navigation's command (a refused move counts a collision, which is
  /// a bug: the navigation drove into something it should have seen), then scans when due.
  StepOutcome step();
  /// The robot stands still for duration_s (while an explorer thinks): no motion, no scan.
  void standStill(double duration_s) { time_s_ += duration_s; }

  Navigator& navigation() { return nav_; }
  const Navigator& navigation() const { return nav_; }
  const LogOddsMapper& mapper() const { return mapper_; }
  const OccupancyGrid& map() const { return mapper_.map(); }
  const World& world() const { return world_; }
  const LaserScan& lastScan() const { return scan_; }
  const MapUpdate& lastUpdate() const { return *last_update_; }

  const RobotOptions& robot() const { return robot_; }
  double dt_s() const { return dt_s_; }
  double scanPeriod_s() const { return scan_every_steps_ * dt_s_; }
  double time_s() const { return time_s_; }
  double motionTime_s() const { return motion_time_s_; }
  Pose2 pose() const { return pose_; }
  double velocity_mps() const { return velocity_mps_; }  ///< of the last step, signed
  double turnRate_radps() const { return turn_rate_radps_; }
  double path_m() const { return path_m_; }
  int collisions() const { return collisions_; }
  /// Known-free reachable true-free cells / all reachable true-free cells (1 if there are none).
  double coverage() const;
  /// Counted cells (those coverage divides by) the map knows, free or occupied, over all counted
  /// cells: under range noise the free cells in front of walls end up occupied, so this, not
  /// coverage, is what an explorer can bring to 1.
  double knownCoverage() const;
  std::size_t knownCells() const { return known_cells_; }  ///< cells the map knows

 private:
  void scanAndMap();

  RobotOptions robot_;
  double dt_s_;
  int scan_every_steps_;
  World world_;
  Laser laser_;
  LocalizationOptions localization_;
  LogOddsMapper mapper_;
  Navigator nav_;
  std::mt19937_64 rng_;       // the laser's noise and dropouts
  std::mt19937_64 pose_rng_;  // the mapper's pose jitter, a stream of its own
  Pose2 pose_;
  LaserScan scan_;
  ScanTrace trace_;  // the laser's walks of scan_, which the mapper replays
  const MapUpdate* last_update_ = nullptr;
  long steps_ = 0;
  double time_s_ = 0.0, motion_time_s_ = 0.0, path_m_ = 0.0;
  double velocity_mps_ = 0.0, turn_rate_radps_ = 0.0;
  int collisions_ = 0;
  std::size_t covered_cells_ = 0, known_cells_ = 0, known_counted_cells_ = 0;
};

}  // namespace gvdx
