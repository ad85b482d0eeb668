#include "gvdx/explore/decision_loop.h"

#include <chrono>
#include <limits>

namespace gvdx {
namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();

}  // namespace

void DecisionLoopOptions::visit(OptionVisitor& v) {
  v.field("warmup_s", warmup_s, "the robot stands and scans this long before the first decision",
          kNonNegative);
  v.field("idle_retry_s", idle_retry_s,
          "an explorer that keeps no goal while idle is asked again after this [s]", kPositive);
  v.field("stall_timeout_s", stall_timeout_s,
          "ROS node: fail a move_base goal the robot came no closer to for this long [s]",
          kPositive);
  v.field("stall_progress_m", stall_progress_m,
          "ROS node: coming this much closer to the goal, in a straight line, is progress [m]",
          kNonNegative);
}

DecisionLoop::DecisionLoop(Explorer& explorer, DecisionLoopOptions options)
    : explorer_(explorer), options_(options) {}

void DecisionLoop::start(double time_s) {
  started_ = true;
  decided_ = finished_ = requested_ = false;
  goal_.reset();
  start_s_ = time_s;
  retry_at_s_ = kNever;
  makeDue(DecisionReason::kStart, std::nullopt);
}

void DecisionLoop::observe(const OccupancyGrid& map, const MapChange& change, Pose2 robot,
                           double time_s, Profiler* profiler) {
  if (explorer_.observe(map, change, robot, time_s, profiler)) requested_ = true;
}

void DecisionLoop::goalEnded(GoalOutcome outcome) {
  if (!goal_) return;
  const DecisionReason reason = outcome == GoalOutcome::kReached  ? DecisionReason::kGoalReached
                                : outcome == GoalOutcome::kFailed ? DecisionReason::kGoalFailed
                                                                  : DecisionReason::kRequested;
  makeDue(reason, goal_);
  goal_.reset();
}

void DecisionLoop::makeDue(DecisionReason reason, std::optional<Point2> previous_goal) {
  due_ = true;
  reason_ = reason;
  previous_goal_ = previous_goal;
}

std::optional<DecisionLoop::Polled> DecisionLoop::poll(const OccupancyGrid& map, Pose2 robot,
                                                       double time_s, Profiler* profiler,
                                                       std::span<const Teammate> team) {
  if (!started_ || finished_) return std::nullopt;
  if (!due_ && time_s >= retry_at_s_) makeDue(DecisionReason::kRequested, std::nullopt);
  if (requested_ && !due_) makeDue(DecisionReason::kRequested, goal_);
  requested_ = false;
  if (!due_ || time_s < start_s_ + options_.warmup_s) return std::nullopt;

  due_ = false;
  decided_ = true;
  retry_at_s_ = kNever;
  const DecisionContext context{map, robot, time_s, reason_, previous_goal_, team};
  const auto wall_start = std::chrono::steady_clock::now();
  Polled out{explorer_.decide(context, profiler), 0.0};
  out.wall_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall_start)
          .count();
  if (observer_) observer_(context, out.decision);
  switch (out.decision.kind) {
    case Decision::Kind::kGoal:
      goal_ = out.decision.goal;
      break;
    case Decision::Kind::kFinished:
      finished_ = true;
      goal_.reset();
      break;
    case Decision::Kind::kKeepGoal:
      if (!goal_) retry_at_s_ = time_s + options_.idle_retry_s;  // nothing to do yet: ask later
      break;
  }
  return out;
}

void GoalProgressWatch::start(Point2 goal, Point2 robot, double time_s) {
  goal_ = goal;
  best_distance_m_ = distance(goal, robot);
  last_progress_s_ = time_s;
}

bool GoalProgressWatch::stalled(Point2 robot, double time_s) {
  const double d = distance(goal_, robot);
  if (d < best_distance_m_ - min_progress_m_) {
    best_distance_m_ = d;
    last_progress_s_ = time_s;
  }
  return time_s - last_progress_s_ > timeout_s_;
}

}  // namespace gvdx
