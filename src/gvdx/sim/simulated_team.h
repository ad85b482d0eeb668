#pragma once
// Robots in one ground-truth world, mapping into one shared log-odds map (docs/multi-robot.md):
// each robot has its own laser, pose jitter, navigation and unicycle, stepped one dt at a time;
// every scan goes into the shared map at once (perfect communication, known start poses, as
// map_merge with known initial poses). Robots are obstacles to each other: each navigation knows
// where the others stand, and a move that would overlap another robot is refused and counted (a
// bug of the navigation, as a collision with a wall is). Coverage is counted against the truth.
// A team of one is the single robot (SimulatedRobot). Nothing here decides where to go.

#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "gvdx/config/run_config.h"
#include "gvdx/grid/occupancy_grid.h"
#include "gvdx/sim/laser.h"
#include "gvdx/sim/localization.h"
#include "gvdx/sim/mapper.h"
#include "gvdx/sim/navigation.h"
#include "gvdx/sim/robot.h"
#include "gvdx/sim/world.h"

namespace gvdx {

class SimulatedTeam {
 public:
  /// One robot per start; each takes its first scan. Throws InputError if a start pose is not
  /// finite, lies outside the map, puts the robot in or against an obstacle, or overlaps another
  /// robot. Robot 0 draws its noise from seed as a robot alone does.
  SimulatedTeam(const OccupancyGrid& truth, const RunConfig& config,
                const std::vector<Pose2>& starts, std::uint64_t seed);

  struct StepOutcome {
    bool collided = false;        ///< refused: it would have entered a true obstacle
    bool robot_collided = false;  ///< refused: it would have overlapped another robot
    bool scanned = false;         ///< a scan was taken and integrated (see lastUpdate())
  };
  /// Advances robot i by dt: its navigation computes a command from the believed pose (the
  /// others where they believe they stand), which the robot executes as a motion relative to its
  /// true pose, as a base executes move_base's cmd_vel; then it scans when due. Every robot's
  /// navigation hears of the scan's map changes, and of a loop closure's correction.
  StepOutcome step(int i);
  /// Robot i stands still for duration_s: no motion, no scan, its clock runs on (a robot alone
  /// while its explorer thinks).
  void standStill(int i, double duration_s) { robots_[i].time_s += duration_s; }
  /// Robot i ignores its navigation's commands until time_s (it thinks while the others move).
  void holdUntil(int i, double time_s) { robots_[i].hold_until_s = time_s; }

  int size() const { return int(robots_.size()); }
  Navigator& navigation(int i) { return robots_[i].nav; }
  const Navigator& navigation(int i) const { return robots_[i].nav; }
  const LogOddsMapper& mapper() const { return mapper_; }
  const OccupancyGrid& map() const { return mapper_.map(); }
  const World& world() const { return world_; }
  const LaserScan& lastScan(int i) const { return robots_[i].scan; }
  /// The map changes of the last scan of any robot.
  const MapUpdate& lastUpdate() const { return *last_update_; }

  const RobotOptions& robot() const { return robot_; }
  double dt_s() const { return dt_s_; }
  double scanPeriod_s() const { return scan_every_steps_ * dt_s_; }
  double time_s(int i) const { return robots_[i].time_s; }
  double motionTime_s(int i) const { return robots_[i].motion_time_s; }
  /// Robot i's true pose: the collision check, the laser and the motion use it.
  Pose2 pose(int i) const { return robots_[i].pose; }
  /// Where robot i believes it is, in its map's frame: the true pose plus its SLAM drift
  /// (PoseDrift::believed; the per-scan jitter stays the mapper's alone). Its navigation and
  /// explorer work with this pose, as a real robot plans and follows its path in its SLAM frame.
  Pose2 believedPose(int i) const;
  Pose2 start(int i) const { return robots_[i].start; }
  double velocity_mps(int i) const { return robots_[i].velocity_mps; }  ///< last step, signed
  double turnRate_radps(int i) const { return robots_[i].turn_rate_radps; }
  double path_m(int i) const { return robots_[i].path_m; }
  int collisions(int i) const { return robots_[i].collisions; }
  int robotCollisions(int i) const { return robots_[i].robot_collisions; }
  /// Loop closures of robot i's drift that corrected the map (LocalizationOptions).
  int mapCorrections(int i) const { return robots_[i].drift.corrections(); }
  /// Counted cells robot i's own laser swept (free in the truth and reachable), over all
  /// counted cells; kept for teams only (0 for a robot alone: the team's coverage is its own).
  double sweptCoverage(int i) const;

  /// Known-free reachable true-free cells / all reachable true-free cells (1 if there are none).
  double coverage() const;
  /// Counted cells (those coverage divides by) the map knows, free or occupied, over all counted
  /// cells: under range noise the free cells in front of walls end up occupied, so this, not
  /// coverage, is what an explorer can bring to 1.
  double knownCoverage() const;
  std::size_t knownCells() const { return known_cells_; }  ///< cells the map knows

 private:
  struct Member {
    Member(const RunConfig& config, Pose2 start_pose, std::uint64_t seed, int rank);
    Laser laser;
    Navigator nav;
    std::mt19937_64 rng;       // the laser's noise and dropouts
    std::mt19937_64 pose_rng;  // the mapper's pose jitter, a stream of its own
    PoseDrift drift;           // the mapper's drift and loop closures, another stream
    Pose2 start, pose;
    LaserScan scan;
    ScanTrace trace;  // the laser's walks of scan, which the mapper replays
    long steps = 0;
    double time_s = 0.0, motion_time_s = 0.0, path_m = 0.0, hold_until_s = 0.0;
    double velocity_mps = 0.0, turn_rate_radps = 0.0;
    int collisions = 0, robot_collisions = 0;
    std::size_t swept_cells = 0;
  };
  void scanAndMap(int i);
  void countChanges(const MapUpdate& update);
  /// Marks the counted cells robot i's last scan walked through as swept by it.
  void markSwept(int i);
  bool overlapsTeammate(int i, Point2 centre) const;

  RobotOptions robot_;
  double dt_s_;
  int scan_every_steps_;
  World world_;
  LocalizationOptions localization_;
  LogOddsMapper mapper_;
  // Under drift: the map of every scan at its true pose with its jitter, what the pose graph's
  // optimisation makes of the map at a loop closure, which then publishes it (mapper_.adopt).
  std::optional<LogOddsMapper> optimised_;
  std::vector<Member> robots_;
  std::vector<std::uint8_t> swept_by_;  // bit i: robot i's laser swept the cell (teams only)
  std::vector<Point2> others_;          // scratch: the teammates' positions for one step
  const MapUpdate* last_update_ = nullptr;
  std::size_t covered_cells_ = 0, known_cells_ = 0, known_counted_cells_ = 0;
};

}  // namespace gvdx
