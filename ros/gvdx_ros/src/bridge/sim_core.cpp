// SimCore over the gvdx simulator pieces (C++20, no ROS headers): the same world, laser, mapper,
// navigation and unicycle as gvdx::Simulation, stepped one dt at a time by the sim node, with
// goals from the move_base action instead of an explorer.
#include <algorithm>
#include <cmath>
#include <random>

#include "bridge_internal.h"
#include "gvdx/bench/exploration_run.h"

namespace gvdx_ros {
namespace {

using detail::fromCore;
using detail::toCore;

class CoreSim final : public SimCore {
 public:
  CoreSim(const gvdx::OccupancyGrid& truth, const gvdx::RunConfig& config, gvdx::Pose2 start,
          std::uint64_t seed)
      : config_(config),
        world_(truth),
        laser_(config.laser),
        mapper_(truth.geometry(), config.mapper),
        nav_(config.nav, config.robot),
        rng_(seed),
        pose_(start) {
    if (!std::isfinite(start.x) || !std::isfinite(start.y) || !std::isfinite(start.yaw))
      throw gvdx::InputError("the start pose must be finite numbers");
    if (!truth.geometry().contains(start.position()))
      throw gvdx::InputError("the start pose is outside the map");
    if (world_.discCollides(start.position(), config.robot.radius_m))
      throw gvdx::InputError("the start pose puts the robot in or against an obstacle");
    world_.setCoverageStart(start.position());
    scan_every_ = std::max(1, int(std::lround(1.0 / (config.laser.rate_hz * config.sim.dt_s))));
    scan_.angle_min = config.laser.angleMin();
    scan_.angle_increment = config.laser.angleIncrement();
    scan_.range_min = 0.0;
    scan_.range_max = config.laser.range_max_m;
    scan_.period = scan_every_ * config.sim.dt_s;
    scanAndMap();
  }

  void setGoal(const Pose& goal, bool use_yaw) override {
    nav_.setGoal({goal.x, goal.y}, use_yaw ? std::optional<double>(goal.yaw) : std::nullopt,
                 mapper_.map(), pose_, time_);
  }
  void cancelGoal() override { nav_.cancel(); }

  Step step() override {
    Step s;
    const double dt = config_.sim.dt_s;
    gvdx::Twist cmd;
    if (nav_.state() == gvdx::NavState::kActive) cmd = nav_.step(mapper_.map(), pose_, time_, dt);
    const gvdx::Pose2 next = gvdx::integrateUnicycle(pose_, cmd, dt, config_.robot);
    velocity_ = turn_rate_ = 0.0;
    if (world_.discCollides(next.position(), config_.robot.radius_m)) {
      ++collisions_;  // a bug: the navigation drove into something it should have seen
    } else {
      const double d = gvdx::distance(pose_.position(), next.position());
      path_m_ += d;
      velocity_ = d / dt * (cmd.linear_mps < 0.0 ? -1.0 : 1.0);
      turn_rate_ = gvdx::wrapAngle(next.yaw - pose_.yaw) / dt;
      pose_ = next;
    }
    time_ += dt;
    if (++steps_ % scan_every_ == 0) {
      scanAndMap();
      s.scanned = true;
    }
    switch (nav_.state()) {
      case gvdx::NavState::kActive:
        s.goal = GoalState::kActive;
        break;
      case gvdx::NavState::kReached:
        s.goal = GoalState::kSucceeded;
        nav_.cancel();
        break;
      case gvdx::NavState::kFailed:
        s.goal = GoalState::kAborted;
        s.goal_message = "no path to the goal, or no progress towards it";
        nav_.cancel();
        break;
      case gvdx::NavState::kIdle:
        break;
    }
    return s;
  }

  double dt() const override { return config_.sim.dt_s; }
  double time() const override { return time_; }
  Pose pose() const override { return fromCore(pose_); }
  double velocity() const override { return velocity_; }
  double turnRate() const override { return turn_rate_; }
  const Scan& lastScan() const override { return scan_; }
  std::vector<Pose> path() const override {
    std::vector<Pose> out;
    for (const auto& p : nav_.path()) out.push_back({p.x, p.y, 0.0});
    return out;
  }
  void copyMap(Grid& out, bool probabilities) const override {
    const auto& m = mapper_.map();
    out.width = m.width();
    out.height = m.height();
    out.resolution = m.geometry().resolution();
    out.origin_x = m.geometry().origin().x;
    out.origin_y = m.geometry().origin().y;
    out.data = m.data();
    if (!probabilities) return;
    for (std::size_t i = 0; i < out.data.size(); ++i) {
      const double p = mapper_.probability(m.geometry().cellAt(i));
      out.data[i] = p == 0.5 ? gvdx::kUnknown : std::int8_t(std::lround(100.0 * p));
    }
  }
  Box takeChanged() override {
    const Box b{changed_.x0, changed_.y0, changed_.x1, changed_.y1};
    changed_ = {};
    return b;
  }
  Metrics metrics() const override {
    const double c =
        world_.coverageCells() ? double(covered_) / double(world_.coverageCells()) : 1.0;
    return {c, path_m_, collisions_};
  }
  double robotRadius() const override { return config_.robot.radius_m; }

 private:
  void scanAndMap() {
    laser_.scan(world_, pose_, rng_, laser_scan_);
    scan_.ranges = laser_scan_.ranges;
    const gvdx::MapUpdate& update = mapper_.integrate(pose_, laser_scan_);
    for (std::size_t k = 0; k < update.changed.size(); ++k) {
      const std::size_t i = update.changed[k];
      if (!world_.countsForCoverage(i)) continue;
      const bool was_free = update.previous[k] == gvdx::kFree;
      const bool free = mapper_.map()[i] == gvdx::kFree;
      covered_ += std::size_t(free && !was_free);
      covered_ -= std::size_t(was_free && !free);
    }
    nav_.onMapUpdate(update);
    changed_.unite(update.box);
  }

  gvdx::RunConfig config_;
  gvdx::World world_;
  gvdx::Laser laser_;
  gvdx::LogOddsMapper mapper_;
  gvdx::Navigator nav_;
  std::mt19937_64 rng_;
  gvdx::Pose2 pose_;
  gvdx::LaserScan laser_scan_;
  Scan scan_;
  gvdx::CellBox changed_;
  int scan_every_ = 1;
  long steps_ = 0;
  double time_ = 0.0, path_m_ = 0.0, velocity_ = 0.0, turn_rate_ = 0.0;
  std::size_t covered_ = 0;
  unsigned collisions_ = 0;
};

}  // namespace

std::unique_ptr<SimCore> SimCore::create(const Options& o) {
  const gvdx::RunConfig config = detail::makeConfig(o.config);
  return detail::translateErrors("sim", [&]() -> std::unique_ptr<SimCore> {
    gvdx::MapChoice map = gvdx::chooseMap(o.env, o.map_yaml);
    const gvdx::Pose2 start = o.has_start ? toCore(o.start) : map.default_start;
    return std::make_unique<CoreSim>(map.grid, config, start, o.seed);
  });
}

}  // namespace gvdx_ros
