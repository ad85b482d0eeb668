#pragma once
// The exploration loop (docs/simulator.md): drive, sense, map, let the explorer decide (through
// the DecisionLoop every front end shares), until it says finished (an early stop if reachable
// frontiers are left: finish_check.h), the time cap, or no progress for too long (stuck). Fixed
// dt, seeded noise.
// Coverage is measured against the ground truth, whatever the explorer believes.

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gvdx/common/profiler.h"
#include "gvdx/config/run_config.h"
#include "gvdx/explore/decision_loop.h"
#include "gvdx/explore/explorer.h"
#include "gvdx/sim/simulated_team.h"

namespace gvdx {

struct CurveSample {
  double t_s, coverage, entropy_bits, path_m;
};

/// One robot of a team (RunResult::robots).
struct RobotResult {
  Pose2 start;
  double path_m = 0.0;
  double swept_coverage = 0.0;  ///< SimulatedTeam::sweptCoverage: what its own laser swept
  int decisions = 0, goals_reached = 0, goals_failed = 0, collisions = 0;
  int waits = 0, yields = 0;  ///< Navigator::waits() and yields(): stops for other robots
  std::vector<Pose2> trajectory;
};

struct RunResult {
  /// finished | early_stop (the explorer said finished with frontiers left, finish_check.h, or
  /// below the map's coverage bound, stopped_below_bound) | timeout | stuck | error
  std::string termination;
  double time_s = 0.0, motion_time_s = 0.0, path_m = 0.0, coverage = 0.0;
  double known_coverage = 0.0;  ///< SimulatedRobot::knownCoverage() at the end
  /// The reachable frontiers (centroids) left when the explorer said finished.
  std::vector<Point2> frontiers_left;
  /// An early stop because known coverage ended below the map's coverage bound (the bench, the
  /// soak and `gvdx explore` judge it: judgeAgainstBound), not because frontiers were left.
  bool stopped_below_bound = false;
  std::optional<double> t90_s, t95_s, t99_s;
  int decisions = 0, goals_failed = 0, goals_reached = 0, collisions = 0, plans = 0;
  double wall_s = 0.0;
  std::map<std::string, int> strategies;  ///< decisions per strategy
  Profiler profile;
  std::vector<CurveSample> curves;
  std::vector<Pose2> trajectory;  ///< sampled every step the robot moved noticeably
  std::vector<Point2> goals;
  /// Teams only (sim.robots > 1; empty for a robot alone): each robot, in order. The keys above
  /// are the team's: path_m, decisions, goals and collisions summed, coverage of the shared map;
  /// trajectory stays empty.
  std::vector<RobotResult> robots;
  int robot_collisions = 0;  ///< moves refused because they would overlap another robot
  int map_corrections = 0;   ///< loop closures that corrected the map (PoseDrift)
  std::string error;
};

struct RunSpec {
  std::string method = "gvd";
  Pose2 start;
  std::uint64_t seed = 1;
  bool deterministic = false;
  /// Where robots 2..k of a team start (sim.robots - 1 poses: team_starts.h draws them).
  std::vector<Pose2> teammate_starts;
};

class Simulation {
 public:
  /// Runs the explorer spec.method names, one per robot (1 + spec.teammate_starts, which must
  /// number sim.robots - 1). Throws InputError if a start pose is outside the map, in or too
  /// close to an obstacle or another robot.
  Simulation(const OccupancyGrid& truth, const RunConfig& config, const RunSpec& spec);
  /// Runs the given explorer for one robot (spec.method is only recorded): an explorer from
  /// outside gvdx. Throws InputError for a team.
  Simulation(const OccupancyGrid& truth, const RunConfig& config, const RunSpec& spec,
             std::unique_ptr<Explorer> explorer);
  ~Simulation();

  /// Runs to termination. progress (optional) gets the simulated time now and then.
  RunResult run(const std::function<void(double)>& progress = {});

  /// Called with every decision and the context it was made in (tests check goals against
  /// the map the explorer saw).
  using DecisionObserver = std::function<void(const DecisionContext&, const Decision&)>;
  void setDecisionObserver(DecisionObserver observer);
  /// Called after every step of each robot, with the team, the robot and whether it scanned
  /// (recorders).
  using StepObserver = std::function<void(const SimulatedTeam&, int robot, bool scanned)>;
  void setStepObserver(StepObserver observer) { step_observer_ = std::move(observer); }

  const LogOddsMapper& mapper() const { return team_.mapper(); }
  const Explorer& explorer(int robot = 0) const { return *members_[robot].explorer; }
  const World& world() const { return team_.world(); }
  double knownCoverage() const { return team_.knownCoverage(); }  ///< SimulatedTeam's

 private:
  struct Member {
    std::unique_ptr<Explorer> explorer;
    std::unique_ptr<DecisionLoop> loop;
    bool said_finished = false;  // its last decision was finished
    Pose2 last_trajectory_pose;
  };
  Simulation(const OccupancyGrid& truth, const RunConfig& config, const RunSpec& spec,
             std::vector<std::unique_ptr<Explorer>> explorers);
  /// Hands the scan robot i just took to every robot's loop.
  void observeScan(int i, RunResult& result);
  /// Asks robot i's loop for a decision and acts on it.
  void decide(int i, RunResult& result);
  /// True when every robot's last decision was finished.
  bool allFinished() const;
  /// Robot i's last move, sampled into its trajectory.
  void sampleTrajectory(int i, RunResult& result);
  /// Reports the end of robot i's navigation goal, if it ended, to its loop.
  void reportGoalOutcome(int i, RunResult& result);
  /// The explorers said finished: finished, or an early stop with the frontiers left.
  void checkFinish(RunResult& result) const;
  /// The end-of-run totals from the robots.
  void recordEnd(RunResult& result) const;

  RunConfig config_;
  RunSpec spec_;
  SimulatedTeam team_;
  std::vector<Member> members_;
  std::vector<Teammate> teammates_;  // scratch: robot i's view of the others
  StepObserver step_observer_;
};

}  // namespace gvdx
