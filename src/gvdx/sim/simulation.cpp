#include "gvdx/sim/simulation.h"

#include <algorithm>
#include <chrono>

#include "gvdx/common/error.h"
#include "gvdx/sim/finish_check.h"

namespace gvdx {
namespace {

double wallMsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

std::vector<Pose2> teamStarts(const RunConfig& config, const RunSpec& spec) {
  if (spec.teammate_starts.size() + 1 != std::size_t(config.sim.robots))
    throw InputError("sim.robots is " + std::to_string(config.sim.robots) + " but " +
                     std::to_string(spec.teammate_starts.size() + 1) + " start poses are given");
  std::vector<Pose2> starts{spec.start};
  starts.insert(starts.end(), spec.teammate_starts.begin(), spec.teammate_starts.end());
  return starts;
}

// Robot 0 keeps the run's seed, so that a team of one is the robot alone.
std::vector<std::unique_ptr<Explorer>> explorersFor(const RunConfig& config, const RunSpec& spec) {
  std::vector<std::unique_ptr<Explorer>> out;
  for (int i = 0; i < config.sim.robots; ++i)
    out.push_back(makeExplorer(spec.method, config.explorer, config.footprint(),
                               spec.seed + std::uint64_t(i) * 7919u));
  return out;
}

std::vector<std::unique_ptr<Explorer>> alone(std::unique_ptr<Explorer> explorer,
                                             const RunConfig& config) {
  if (config.sim.robots != 1)
    throw InputError("an explorer from outside gvdx drives one robot (sim.robots is " +
                     std::to_string(config.sim.robots) + ")");
  std::vector<std::unique_ptr<Explorer>> out;
  out.push_back(std::move(explorer));
  return out;
}

}  // namespace

Simulation::Simulation(const OccupancyGrid& truth, const RunConfig& config, const RunSpec& spec)
    : Simulation(truth, config, spec, explorersFor(config, spec)) {}

Simulation::Simulation(const OccupancyGrid& truth, const RunConfig& config, const RunSpec& spec,
                       std::unique_ptr<Explorer> explorer)
    : Simulation(truth, config, spec, alone(std::move(explorer), config)) {}

Simulation::Simulation(const OccupancyGrid& truth, const RunConfig& config, const RunSpec& spec,
                       std::vector<std::unique_ptr<Explorer>> explorers)
    : config_(config), spec_(spec), team_(truth, config, teamStarts(config, spec), spec.seed) {
  for (auto& explorer : explorers) {
    Member m;
    m.loop = std::make_unique<DecisionLoop>(*explorer, config.loop);
    m.explorer = std::move(explorer);
    members_.push_back(std::move(m));
  }
}

Simulation::~Simulation() = default;

void Simulation::setDecisionObserver(DecisionObserver observer) {
  for (Member& m : members_) m.loop->setObserver(observer);
}

void Simulation::observeScan(int i, RunResult& result) {
  const MapUpdate& update = team_.lastUpdate();
  MapChange change{update.box, &update.changed, false};
  for (int j = 0; j < team_.size(); ++j)
    members_[j].loop->observe(team_.map(), change, team_.believedPose(j), team_.time_s(i),
                              &result.profile);
  const double t = team_.time_s(i);
  const double c = team_.coverage();
  if (!result.t90_s && c >= 0.90) result.t90_s = t;
  if (!result.t95_s && c >= 0.95) result.t95_s = t;
  if (!result.t99_s && c >= 0.99) result.t99_s = t;
}

void Simulation::decide(int i, RunResult& result) {
  teammates_.clear();
  for (int j = 0; j < team_.size(); ++j)
    if (j != i) teammates_.push_back({team_.believedPose(j).position(), members_[j].loop->goal()});
  Member& m = members_[i];
  const double t = team_.time_s(i);
  const auto polled =
      m.loop->poll(team_.map(), team_.believedPose(i), t, &result.profile, teammates_);
  if (!polled) return;
  const Decision& d = polled->decision;
  result.profile.add("decision", polled->wall_ms);
  ++result.decisions;
  if (!result.robots.empty()) ++result.robots[i].decisions;
  if (!spec_.deterministic) {  // it stands, thinking; the others go on meanwhile
    if (team_.size() == 1)
      team_.standStill(i, polled->wall_ms / 1000.0);
    else
      team_.holdUntil(i, t + polled->wall_ms / 1000.0);
  }
  if (!d.strategy.empty()) ++result.strategies[std::string(d.strategy)];
  m.said_finished = d.kind == Decision::Kind::kFinished;
  // A robot of a team with nothing left waits for the others: their scans may open new work.
  if (m.said_finished && !allFinished()) m.loop->start(t);
  if (d.kind == Decision::Kind::kGoal) {
    result.goals.push_back(d.goal);
    team_.navigation(i).setGoal(d.goal, d.goal_yaw, team_.map(), team_.believedPose(i), t);
  }
}

bool Simulation::allFinished() const {
  return std::all_of(members_.begin(), members_.end(),
                     [](const Member& m) { return m.said_finished; });
}

void Simulation::sampleTrajectory(int i, RunResult& result) {
  Member& m = members_[i];
  const Pose2 now = team_.pose(i);
  if (distance(m.last_trajectory_pose.position(), now.position()) <= 0.05) return;
  m.last_trajectory_pose = now;
  (result.robots.empty() ? result.trajectory : result.robots[i].trajectory).push_back(now);
}

void Simulation::reportGoalOutcome(int i, RunResult& result) {
  Navigator& nav = team_.navigation(i);
  const NavState outcome = nav.state();
  if (outcome != NavState::kReached && outcome != NavState::kFailed) return;
  const bool reached = outcome == NavState::kReached;
  ++(reached ? result.goals_reached : result.goals_failed);
  if (!result.robots.empty())
    ++(reached ? result.robots[i].goals_reached : result.robots[i].goals_failed);
  members_[i].loop->goalEnded(reached ? GoalOutcome::kReached : GoalOutcome::kFailed);
  nav.cancel();
}

RunResult Simulation::run(const std::function<void(double)>& progress) {
  const auto wall_start = std::chrono::steady_clock::now();
  const SimOptions& opt = config_.sim;
  const GridGeometry& geometry = team_.world().geometry();
  const double stuck_limit_s =
      stuckLimitS(opt.stuck_time_s, opt.stuck_transits,
                  geometry.widthMetres() + geometry.heightMetres(), config_.robot.max_linear_mps);
  RunResult result;
  if (team_.size() > 1) result.robots.resize(std::size_t(team_.size()));
  double next_curve = 0.0, next_progress = 0.0;
  double last_new_knowledge_t = 0.0;
  std::size_t known_before = 0;
  for (int i = 0; i < team_.size(); ++i) {
    members_[i].last_trajectory_pose = team_.pose(i);
    (result.robots.empty() ? result.trajectory : result.robots[i].trajectory)
        .push_back(team_.pose(i));
    members_[i].loop->start(team_.time_s(i));
  }
  // The scans the robots took where they stand.
  for (int i = 0; i < team_.size(); ++i) observeScan(i, result);
  auto sampleCurves = [&] {
    double path_m = 0.0;
    for (int i = 0; i < team_.size(); ++i) path_m += team_.path_m(i);
    result.curves.push_back(
        {team_.time_s(0), team_.coverage(), team_.mapper().entropyBits(), path_m});
  };

  for (;;) {
    const double t = team_.time_s(0);
    if (team_.knownCells() != known_before) {
      known_before = team_.knownCells();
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
    if (t - last_new_knowledge_t > stuck_limit_s) {
      result.termination = "stuck";
      break;
    }
    for (int i = 0; i < team_.size(); ++i) decide(i, result);
    if (allFinished()) {
      checkFinish(result);
      break;
    }
    for (int i = 0; i < team_.size(); ++i) {
      const bool scanned = team_.step(i).scanned;
      if (scanned) observeScan(i, result);
      if (step_observer_) step_observer_(team_, i, scanned);
      sampleTrajectory(i, result);
    }
    for (int i = 0; i < team_.size(); ++i) reportGoalOutcome(i, result);
  }
  for (int i = 0; i < team_.size(); ++i)
    (result.robots.empty() ? result.trajectory : result.robots[i].trajectory)
        .push_back(team_.pose(i));
  sampleCurves();
  recordEnd(result);
  result.wall_s = wallMsSince(wall_start) / 1000.0;
  return result;
}

void Simulation::checkFinish(RunResult& result) const {
  // A team's finish is checked against its strictest member's rule.
  FrontierRule rule = members_.front().explorer->frontierRule();
  for (const Member& m : members_) {
    const FrontierRule r = m.explorer->frontierRule();
    rule.min_size_m = std::min(rule.min_size_m, r.min_size_m);
    rule.max_enclosed_unknown_m2 =
        std::min(rule.max_enclosed_unknown_m2, r.max_enclosed_unknown_m2);
  }
  for (const Frontier& f :
       frontiersLeft(team_.map(), config_.footprint(), team_.believedPose(0).position(), rule))
    result.frontiers_left.push_back(f.centroid_m);
  result.termination = result.frontiers_left.empty() ? "finished" : "early_stop";
}

void Simulation::recordEnd(RunResult& result) const {
  result.time_s = team_.time_s(0);
  result.motion_time_s = std::min(team_.motionTime_s(0), team_.time_s(0));
  result.coverage = team_.coverage();
  result.known_coverage = team_.knownCoverage();
  for (int i = 0; i < team_.size(); ++i) {
    result.path_m += team_.path_m(i);
    result.collisions += team_.collisions(i);
    result.robot_collisions += team_.robotCollisions(i);
    result.map_corrections += team_.mapCorrections(i);
    result.plans += team_.navigation(i).plans();
  }
  for (std::size_t i = 0; i < result.robots.size(); ++i) {
    RobotResult& r = result.robots[i];
    const int k = int(i);
    r.start = team_.start(k);
    r.path_m = team_.path_m(k);
    r.swept_coverage = team_.sweptCoverage(k);
    r.collisions = team_.collisions(k);
    r.waits = team_.navigation(k).waits();
    r.yields = team_.navigation(k).yields();
  }
}

}  // namespace gvdx
