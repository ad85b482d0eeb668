#include "gvdx/sim/simulation.h"

#include <chrono>
#include <limits>

#include "gvdx/sim/finish_check.h"

namespace gvdx {
namespace {

double wallMsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace

Simulation::Simulation(const OccupancyGrid& truth, const RunConfig& config, const RunSpec& spec)
    : config_(config),
      spec_(spec),
      explorer_(makeExplorer(spec.method, config.explorer, config.footprint(), spec.seed)),
      robot_(truth, config, spec.start, spec.seed) {}

Simulation::~Simulation() = default;

void Simulation::observeScan(RunResult& result) {
  const MapUpdate& update = robot_.lastUpdate();
  MapChange change{update.box, &update.changed, false};
  const double t = robot_.time_s();
  if (explorer_->observe(robot_.map(), change, robot_.pose(), t, &result.profile))
    explorer_asked_ = true;
  const double c = robot_.coverage();
  if (!result.t90_s && c >= 0.90) result.t90_s = t;
  if (!result.t95_s && c >= 0.95) result.t95_s = t;
  if (!result.t99_s && c >= 0.99) result.t99_s = t;
}

RunResult Simulation::run(const std::function<void(double)>& progress) {
  const auto wall_start = std::chrono::steady_clock::now();
  const SimOptions& opt = config_.sim;
  Navigator& nav = robot_.navigation();
  RunResult result;
  double next_curve = 0.0, next_progress = 0.0;
  double last_new_knowledge_t = 0.0;
  std::size_t known_before = 0;
  bool pending = true;  // a decision is due, for `reason`
  DecisionReason reason = DecisionReason::kStart;
  std::optional<Point2> previous_goal;
  // When an explorer that chose to wait is asked again (infinity: it is not waiting).
  constexpr double kNever = std::numeric_limits<double>::infinity();
  double retry_at_s = kNever;
  Pose2 last_traj = robot_.pose();
  result.trajectory.push_back(last_traj);
  observeScan(result);  // the scan the robot took where it stands
  explorer_asked_ = false;
  auto sampleCurves = [&] {
    result.curves.push_back(
        {robot_.time_s(), robot_.coverage(), robot_.mapper().entropyBits(), robot_.path_m()});
  };

  for (;;) {
    const double t = robot_.time_s();
    if (robot_.knownCells() != known_before) {
      known_before = robot_.knownCells();
      last_new_knowledge_t = t;
    }
    if (t >= next_curve) {
      sampleCurves();
      next_curve += opt.curve_period_s;
    }
    if (progress && t >= next_progress) {
      progress(t);
      next_progress += 10.0;
    }
    if (t >= opt.max_time_s) {
      result.termination = "timeout";
      break;
    }
    if (t - last_new_knowledge_t > opt.stuck_time_s) {
      result.termination = "stuck";
      break;
    }
    if (!pending && t >= retry_at_s) {
      pending = true;
      reason = DecisionReason::kRequested;
      previous_goal.reset();
    }
    if (explorer_asked_ && !pending) {
      pending = true;
      reason = DecisionReason::kRequested;
      previous_goal = nav.goal();
    }
    explorer_asked_ = false;
    if (pending && t >= opt.warmup_s) {
      retry_at_s = kNever;
      DecisionContext ctx{robot_.map(), robot_.pose(), t, reason, previous_goal};
      const auto start = std::chrono::steady_clock::now();
      const Decision d = explorer_->decide(ctx, &result.profile);
      const double ms = wallMsSince(start);
      if (decision_observer_) decision_observer_(ctx, d);
      result.profile.add("decision", ms);
      ++result.decisions;
      if (!spec_.deterministic) robot_.standStill(ms / 1000.0);  // it stands while it thinks
      if (!d.strategy.empty()) ++result.strategies[std::string(d.strategy)];
      pending = false;
      if (d.kind == Decision::Kind::kFinished) {
        checkFinish(result);
        break;
      }
      if (d.kind == Decision::Kind::kGoal) {
        result.goals.push_back(d.goal);
        nav.setGoal(d.goal, d.goal_yaw, robot_.map(), robot_.pose(), robot_.time_s());
      } else if (nav.state() != NavState::kActive) {
        retry_at_s = robot_.time_s() + opt.idle_retry_s;  // nothing to do yet: ask again later
      }
    }
    if (robot_.step().scanned) observeScan(result);
    if (distance(last_traj.position(), robot_.pose().position()) > 0.05) {
      last_traj = robot_.pose();
      result.trajectory.push_back(last_traj);
    }
    const NavState outcome = nav.state();
    if (!pending && (outcome == NavState::kReached || outcome == NavState::kFailed)) {
      const bool reached = outcome == NavState::kReached;
      ++(reached ? result.goals_reached : result.goals_failed);
      pending = true;
      reason = reached ? DecisionReason::kGoalReached : DecisionReason::kGoalFailed;
      previous_goal = nav.goal();
      nav.cancel();
    }
  }
  result.trajectory.push_back(robot_.pose());
  sampleCurves();
  recordEnd(result);
  result.wall_s = wallMsSince(wall_start) / 1000.0;
  return result;
}

void Simulation::checkFinish(RunResult& result) const {
  for (const Frontier& f : frontiersLeft(robot_.map(), config_.footprint(),
                                         robot_.pose().position(), explorer_->minFrontierSize_m()))
    result.frontiers_left.push_back(f.centroid_m);
  result.termination = result.frontiers_left.empty() ? "finished" : "early_stop";
}

void Simulation::recordEnd(RunResult& result) const {
  result.time_s = robot_.time_s();
  result.motion_time_s = std::min(robot_.motionTime_s(), robot_.time_s());
  result.path_m = robot_.path_m();
  result.collisions = robot_.collisions();
  result.coverage = robot_.coverage();
  result.known_coverage = robot_.knownCoverage();
  result.plans = robot_.navigation().plans();
}

}  // namespace gvdx
