#pragma once
// The one decision loop every front end drives an Explorer through (the simulator, the ROS
// explorer node): when to ask the explorer, with which reason and previous goal, and what a goal's
// end means. The front end feeds it map changes and the navigation's goal outcomes, polls it as
// often as it likes, and acts on the decisions it returns (docs/architecture.md).
//
// Rules:
//  - start(t) makes a decision due, reason start; nothing is decided before t + warmup_s (a map of
//    one or two scans may show no free space yet: deciding on it could end the run at once).
//  - A goal the navigation reached or failed makes a decision due with that reason and the goal as
//    previous goal; a goal pre-empted by someone else, reason requested and the goal.
//  - An explorer that asked for a decision in observe() (or a request()) gets one, reason
//    requested, with the active goal, if any, as previous goal.
//  - keepGoal with no active goal means wait: the explorer is asked again idle_retry_s later,
//    reason requested, no previous goal. With a goal active it keeps driving to it.
//  - finished ends the loop: nothing more is decided until the next start().

#include <functional>
#include <optional>

#include "gvdx/common/options.h"
#include "gvdx/explore/explorer.h"

namespace gvdx {

struct DecisionLoopOptions {
  double warmup_s = 0.5;      ///< the robot stands and scans this long before the first decision
  double idle_retry_s = 0.5;  ///< an explorer that waits with no goal is asked again after this
  /// GoalProgressWatch, for front ends whose navigation never gives a goal up (the ROS node over
  /// move_base): fail a goal the robot came no closer to, in a straight line, by
  /// stall_progress_m for stall_timeout_s (explore_lite's progress_timeout, 30 s). A straight
  /// line knows no detours, so this is longer than the simulator navigation's own, path-based
  /// nav.progress_timeout_s.
  double stall_timeout_s = 30.0;
  double stall_progress_m = 0.1;
  void visit(OptionVisitor& v);
};

/// How the navigation ended the goal the loop handed out.
enum class GoalOutcome {
  kReached,
  kFailed,     ///< no path, no progress, or the navigation gave up: the explorer is told
  kPreempted,  ///< cancelled by someone else: a new decision, no blame
};

class DecisionLoop {
 public:
  /// The explorer must outlive the loop.
  DecisionLoop(Explorer& explorer, DecisionLoopOptions options);

  /// (Re)starts exploring at time_s; any goal handed out before is forgotten.
  void start(double time_s);
  /// Passes one map update to the explorer (Explorer::observe); a decision is due when it asks.
  void observe(const OccupancyGrid& map, const MapChange& change, Pose2 robot, double time_s,
               Profiler* profiler);
  /// Makes a decision due, as if the explorer had asked for one.
  void request() { requested_ = true; }
  /// The navigation ended the active goal. Ignored when there is none.
  void goalEnded(GoalOutcome outcome);

  struct Polled {
    Decision decision;
    double wall_ms = 0.0;  ///< the explorer's compute time
  };
  /// Asks the explorer when a decision is due at time_s and returns what it decided: a goal the
  /// front end now drives to (it replaces any active one), keepGoal, or finished. Nothing when no
  /// decision is due.
  /// team: the other robots sharing the map (DecisionContext::team).
  std::optional<Polled> poll(const OccupancyGrid& map, Pose2 robot, double time_s,
                             Profiler* profiler, std::span<const Teammate> team = {});

  bool started() const { return started_; }
  bool finished() const { return finished_; }
  /// Before the first decision: started and still inside the warm-up.
  bool warmingUp(double time_s) const {
    return started_ && !decided_ && time_s < start_s_ + options_.warmup_s;
  }
  /// The goal handed out and not ended yet.
  const std::optional<Point2>& goal() const { return goal_; }

  /// Called with every decision and the context it was made in (tests compare front ends).
  using Observer = std::function<void(const DecisionContext&, const Decision&)>;
  void setObserver(Observer observer) { observer_ = std::move(observer); }

 private:
  void makeDue(DecisionReason reason, std::optional<Point2> previous_goal);

  Explorer& explorer_;
  DecisionLoopOptions options_;
  Observer observer_;
  bool started_ = false, decided_ = false, finished_ = false;
  bool due_ = false, requested_ = false;
  DecisionReason reason_ = DecisionReason::kStart;
  std::optional<Point2> previous_goal_, goal_;
  double start_s_ = 0.0;
  double retry_at_s_ = 0.0;  // when a waiting explorer is asked again; infinity: not waiting
};

/// For navigation stacks that do not give up a goal they make no progress towards (move_base
/// retries its recoveries indefinitely): a goal is stalled once the straight-line distance to it
/// has not shrunk by loop.stall_progress_m for loop.stall_timeout_s. The simulator's Navigator
/// has its own check, along its path (nav.progress_timeout_s).
class GoalProgressWatch {
 public:
  GoalProgressWatch(double timeout_s, double min_progress_m)
      : timeout_s_(timeout_s), min_progress_m_(min_progress_m) {}
  explicit GoalProgressWatch(const DecisionLoopOptions& o)
      : GoalProgressWatch(o.stall_timeout_s, o.stall_progress_m) {}
  /// A new goal, from where the robot is now.
  void start(Point2 goal, Point2 robot, double time_s);
  /// Restarts the clock without moving the goal (time without a pose does not count).
  void restartClock(double time_s) { last_progress_s_ = time_s; }
  /// True once there was no progress for the timeout.
  bool stalled(Point2 robot, double time_s);
  double timeout_s() const { return timeout_s_; }

 private:
  double timeout_s_, min_progress_m_;
  Point2 goal_{};
  double best_distance_m_ = 0.0, last_progress_s_ = 0.0;
};

}  // namespace gvdx
