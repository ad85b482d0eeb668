#include "gvdx/sim/simulation.h"

#include <chrono>

#include "gvdx/sim/finish_check.h"

namespace gvdx {
namespace {

double wallMsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace

Simulation::Simulation(const OccupancyGrid& truth, const RunConfig& config, const RunSpec& spec)
    : Simulation(truth, config, spec,
                 makeExplorer(spec.method, config.explorer, config.footprint(), spec.seed)) {}

Simulation::Simulation(const OccupancyGrid& truth, const RunConfig& config, const RunSpec& spec,
                       std::unique_ptr<Explorer> explorer)
    : config_(config),
      spec_(spec),
      explorer_(std::move(explorer)),
      robot_(truth, config, spec.start, spec.seed),
      loop_(*explorer_, config.loop) {}

Simulation::~Simulation() = default;

void Simulation::observeScan(RunResult& result) {
  const MapUpdate& update = robot_.lastUpdate();
  MapChange change{update.box, &update.changed, false};
  const double t = robot_.time_s();
  loop_.observe(robot_.map(), change, robot_.pose(), t, &result.profile);
  const double c = robot_.coverage();
  if (!result.t90_s && c >= 0.90) result.t90_s = t;
  if (!result.t95_s && c >= 0.95) result.t95_s = t;
  if (!result.t99_s && c >= 0.99) result.t99_s = t;
}

bool Simulation::decide(RunResult& result) {
  const auto polled = loop_.poll(robot_.map(), robot_.pose(), robot_.time_s(), &result.profile);
  if (!polled) return false;
  const Decision& d = polled->decision;
  result.profile.add("decision", polled->wall_ms);
  ++result.decisions;
  if (!spec_.deterministic) robot_.standStill(polled->wall_ms / 1000.0);  // it stands, thinking
  if (!d.strategy.empty()) ++result.strategies[std::string(d.strategy)];
  if (d.kind == Decision::Kind::kFinished) return true;
  if (d.kind == Decision::Kind::kGoal) {
    result.goals.push_back(d.goal);
    robot_.navigation().setGoal(d.goal, d.goal_yaw, robot_.map(), robot_.pose(), robot_.time_s());
  }
  return false;
}

void Simulation::reportGoalOutcome(RunResult& result) {
  Navigator& nav = robot_.navigation();
  const NavState outcome = nav.state();
  if (outcome != NavState::kReached && outcome != NavState::kFailed) return;
  const bool reached = outcome == NavState::kReached;
  ++(reached ? result.goals_reached : result.goals_failed);
  loop_.goalEnded(reached ? GoalOutcome::kReached : GoalOutcome::kFailed);
  nav.cancel();
}

RunResult Simulation::run(const std::function<void(double)>& progress) {
  const auto wall_start = std::chrono::steady_clock::now();
  const SimOptions& opt = config_.sim;
  RunResult result;
  double next_curve = 0.0, next_progress = 0.0;
  double last_new_knowledge_t = 0.0;
  std::size_t known_before = 0;
  Pose2 last_traj = robot_.pose();
  result.trajectory.push_back(last_traj);
  loop_.start(robot_.time_s());
  observeScan(result);  // the scan the robot took where it stands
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
    if (decide(result)) {
      checkFinish(result);
      break;
    }
    const bool scanned = robot_.step().scanned;
    if (scanned) observeScan(result);
    if (step_observer_) step_observer_(robot_, scanned);
    if (distance(last_traj.position(), robot_.pose().position()) > 0.05) {
      last_traj = robot_.pose();
      result.trajectory.push_back(last_traj);
    }
    reportGoalOutcome(result);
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
