#include "gvdx/sim/simulation.h"

#include <chrono>
#include <cmath>
#include <sstream>

#include "gvdx/common/error.h"

namespace gvdx {

void SimOptions::visit(OptionVisitor& v) {
  v.field("dt_s", dt_s, "integration step [s]", {1e-4, 1.0});
  v.field("max_time_s", max_time_s, "time cap [simulated s]", kPositive);
  v.field("stuck_time_s", stuck_time_s, "stuck when nothing new was mapped for this long [s]",
          kPositive);
  v.field("curve_period_s", curve_period_s, "curves.csv sampling period [s]", kPositive);
  v.field("max_map_cells", max_map_cells, "refuse ground-truth maps with more cells than this",
          {1, 2'000'000'000});
  v.field("idle_retry_s", idle_retry_s,
          "an explorer that keeps no goal while idle is asked again after this [s]", kPositive);
  v.field("warmup_s", warmup_s, "the robot stands and scans this long before the first decision",
          kNonNegative);
}

void RunConfig::visit(OptionVisitor& v) {
  v.section("robot", robot, "the robot: a disc on a unicycle");
  v.section("laser", laser, "the simulated laser scanner");
  v.section("mapper", mapper, "log-odds occupancy mapping");
  v.section("nav", nav, "navigation (the move_base stand-in)");
  v.section("sim", sim, "the simulation loop");
  v.section("explorer", explorer, "exploration methods");
}

namespace {

double wallMsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

std::string describe(Pose2 p) {
  std::ostringstream s;
  s << "(" << p.x << ", " << p.y << ")";
  return s.str();
}

}  // namespace

Simulation::Simulation(const OccupancyGrid& truth, const RunConfig& config, const RunSpec& spec)
    : config_(config),
      spec_(spec),
      world_(truth),
      laser_(config.laser),
      mapper_(truth.geometry(), config.mapper),
      nav_(config.nav, config.robot),
      explorer_(makeExplorer(spec.method, config.explorer, config.footprint(), spec.seed)),
      rng_(spec.seed),
      pose_(spec.start) {
  const GridGeometry& g = truth.geometry();
  if (!std::isfinite(spec.start.x) || !std::isfinite(spec.start.y) ||
      !std::isfinite(spec.start.yaw))
    throw InputError("start pose must be finite numbers");
  if (!g.contains(spec.start.position()))
    throw InputError("start pose " + describe(spec.start) + " is outside the map");
  if (world_.discCollides(spec.start.position(), config.robot.radius_m))
    throw InputError("start pose " + describe(spec.start) +
                     " puts the robot in or against an obstacle");
  world_.setCoverageStart(spec.start.position());
}

Simulation::~Simulation() = default;

double Simulation::coverage() const {
  return world_.coverageCells() ? double(covered_) / double(world_.coverageCells()) : 1.0;
}

void Simulation::scanAndMap(double time_s, RunResult& result) {
  laser_.scan(world_, pose_, rng_, scan_);
  const MapUpdate& update = mapper_.integrate(pose_, scan_);
  for (std::size_t k = 0; k < update.changed.size(); ++k) {
    const std::size_t i = update.changed[k];
    const bool was_known = update.previous[k] >= 0, known = mapper_.map()[i] >= 0;
    known_ += std::size_t(known && !was_known);
    known_ -= std::size_t(was_known && !known);
    if (world_.countsForCoverage(i)) {
      const bool was_free = update.previous[k] == kFree, free = mapper_.map()[i] == kFree;
      covered_ += std::size_t(free && !was_free);
      covered_ -= std::size_t(was_free && !free);
    }
  }
  nav_.onMapUpdate(update);
  MapChange change{update.box, &update.changed, false};
  if (explorer_->observe(mapper_.map(), change, pose_, time_s, &result.profile))
    explorer_asked_ = true;
  const double c = coverage();
  if (!result.t90_s && c >= 0.90) result.t90_s = time_s;
  if (!result.t95_s && c >= 0.95) result.t95_s = time_s;
  if (!result.t99_s && c >= 0.99) result.t99_s = time_s;
}

RunResult Simulation::run(const std::function<void(double)>& progress) {
  const auto wall_start = std::chrono::steady_clock::now();
  const SimOptions& opt = config_.sim;
  const double dt = opt.dt_s;
  const int scan_every = std::max(1, int(std::lround(1.0 / (config_.laser.rate_hz * dt))));
  RunResult result;
  double t = 0.0, motion_t = 0.0, next_curve = 0.0, next_progress = 0.0;
  double last_new_knowledge_t = 0.0;
  std::size_t known_before = 0;
  bool pending = true;  // a decision is due, for `reason`
  DecisionReason reason = DecisionReason::kStart;
  std::optional<Point2> previous_goal;
  std::optional<double> retry_at;  // when an explorer that chose to wait is asked again
  Pose2 last_traj = pose_;
  result.trajectory.push_back(pose_);
  scanAndMap(t, result);
  explorer_asked_ = false;

  for (long step = 1;; ++step) {
    if (known_ != known_before) {
      known_before = known_;
      last_new_knowledge_t = t;
    }
    if (t >= next_curve) {
      result.curves.push_back({t, coverage(), mapper_.entropyBits(), result.path_m});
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
    if (!pending && retry_at && t >= *retry_at) {
      pending = true;
      reason = DecisionReason::kRequested;
      previous_goal.reset();
    }
    if (explorer_asked_ && !pending) {
      pending = true;
      reason = DecisionReason::kRequested;
      previous_goal = nav_.goal();
    }
    explorer_asked_ = false;
    if (pending && t >= opt.warmup_s) {
      retry_at.reset();
      DecisionContext ctx{mapper_.map(), pose_, t, reason, previous_goal};
      const auto start = std::chrono::steady_clock::now();
      const Decision d = explorer_->decide(ctx, &result.profile);
      const double ms = wallMsSince(start);
      if (decision_observer_) decision_observer_(ctx, d);
      result.profile.add("decision", ms);
      ++result.decisions;
      if (!spec_.deterministic) t += ms / 1000.0;  // the robot stands still while it thinks
      if (!d.strategy.empty()) ++result.strategies[std::string(d.strategy)];
      pending = false;
      if (d.kind == Decision::Kind::kFinished) {
        result.termination = "finished";
        break;
      }
      if (d.kind == Decision::Kind::kGoal) {
        result.goals.push_back(d.goal);
        nav_.setGoal(d.goal, d.goal_yaw, mapper_.map(), pose_, t);
      } else if (nav_.state() != NavState::kActive) {
        retry_at = t + opt.idle_retry_s;  // nothing to do yet: stand and ask again later
      }
    }
    const Twist cmd = nav_.step(mapper_.map(), pose_, t, dt);
    const Pose2 next = integrateUnicycle(pose_, cmd, dt, config_.robot);
    if (world_.discCollides(next.position(), config_.robot.radius_m)) {
      ++result.collisions;  // a bug: navigation drove into something it should have seen
    } else {
      result.path_m += distance(pose_.position(), next.position());
      pose_ = next;
    }
    t += dt;
    motion_t += dt;
    if (distance(last_traj.position(), pose_.position()) > 0.05) {
      result.trajectory.push_back(pose_);
      last_traj = pose_;
    }
    if (step % scan_every == 0) scanAndMap(t, result);
    if (!pending && nav_.state() == NavState::kReached) {
      ++result.goals_reached;
      pending = true;
      reason = DecisionReason::kGoalReached;
      previous_goal = nav_.goal();
      nav_.cancel();
    } else if (!pending && nav_.state() == NavState::kFailed) {
      ++result.goals_failed;
      pending = true;
      reason = DecisionReason::kGoalFailed;
      previous_goal = nav_.goal();
      nav_.cancel();
    }
  }
  result.trajectory.push_back(pose_);
  result.curves.push_back({t, coverage(), mapper_.entropyBits(), result.path_m});
  result.time_s = t;
  result.motion_time_s = std::min(motion_t, t);
  result.coverage = coverage();
  result.plans = nav_.plans();
  result.wall_s = wallMsSince(wall_start) / 1000.0;
  return result;
}

}  // namespace gvdx
