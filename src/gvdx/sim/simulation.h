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
#include "gvdx/sim/simulated_robot.h"

namespace gvdx {

struct CurveSample {
  double t_s, coverage, entropy_bits, path_m;
};

struct RunResult {
  /// finished | early_stop (the explorer said finished with frontiers left, finish_check.h) |
  /// timeout | stuck | error
  std::string termination;
  double time_s = 0.0, motion_time_s = 0.0, path_m = 0.0, coverage = 0.0;
  double known_coverage = 0.0;  ///< SimulatedRobot::knownCoverage() at the end
  /// The reachable frontiers (centroids) left when the explorer said finished.
  std::vector<Point2> frontiers_left;
  std::optional<double> t90_s, t95_s, t99_s;
  int decisions = 0, goals_failed = 0, goals_reached = 0, collisions = 0, plans = 0;
  double wall_s = 0.0;
  std::map<std::string, int> strategies;  ///< decisions per strategy
  Profiler profile;
  std::vector<CurveSample> curves;
  std::vector<Pose2> trajectory;  ///< sampled every step the robot moved noticeably
  std::vector<Point2> goals;
  std::string error;
};

struct RunSpec {
  std::string method = "gvd";
  Pose2 start;
  std::uint64_t seed = 1;
  bool deterministic = false;
};

class Simulation {
 public:
  /// Runs the explorer spec.method names. Throws InputError if the start pose is outside the
  /// map, in or too close to an obstacle.
  Simulation(const OccupancyGrid& truth, const RunConfig& config, const RunSpec& spec);
  /// Runs the given explorer (spec.method is only recorded): an explorer from outside gvdx.
  Simulation(const OccupancyGrid& truth, const RunConfig& config, const RunSpec& spec,
             std::unique_ptr<Explorer> explorer);
  ~Simulation();

  /// Runs to termination. progress (optional) gets the simulated time now and then.
  RunResult run(const std::function<void(double)>& progress = {});

  /// Called with every decision and the context it was made in (tests check goals against
  /// the map the explorer saw).
  using DecisionObserver = std::function<void(const DecisionContext&, const Decision&)>;
  void setDecisionObserver(DecisionObserver observer) { loop_.setObserver(std::move(observer)); }
  /// Called after every step of the robot, with whether it scanned (recorders).
  using StepObserver = std::function<void(const SimulatedRobot&, bool scanned)>;
  void setStepObserver(StepObserver observer) { step_observer_ = std::move(observer); }

  const LogOddsMapper& mapper() const { return robot_.mapper(); }
  const Explorer& explorer() const { return *explorer_; }
  const World& world() const { return robot_.world(); }
  double knownCoverage() const { return robot_.knownCoverage(); }  ///< SimulatedRobot's

 private:
  void observeScan(RunResult& result);
  /// Asks the loop for a decision and acts on it; true when the explorer said finished.
  bool decide(RunResult& result);
  /// Reports the end of the navigation's goal, if it ended, to the loop.
  void reportGoalOutcome(RunResult& result);
  /// The explorer said finished: finished, or an early stop with the frontiers left.
  void checkFinish(RunResult& result) const;
  /// The end-of-run totals from the robot.
  void recordEnd(RunResult& result) const;

  RunConfig config_;
  RunSpec spec_;
  std::unique_ptr<Explorer> explorer_;
  SimulatedRobot robot_;
  DecisionLoop loop_;
  StepObserver step_observer_;
};

}  // namespace gvdx
