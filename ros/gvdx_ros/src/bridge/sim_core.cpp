// SimCore over the core's SimulatedTeam (C++20, no ROS headers): the very world, lasers, mapper,
// navigation and unicycles that gvdx::Simulation steps, stepped one dt at a time by the sim node,
// with goals from the move_base actions instead of explorers. A robot alone is a team of one, as
// gvdx::SimulatedRobot is.
#include <cmath>

#include "bridge_internal.h"
#include "gvdx/io/environments.h"
#include "gvdx/sim/simulated_team.h"
#include "gvdx/sim/team_starts.h"

namespace gvdx_ros {
namespace {

using detail::fromCore;
using detail::toCore;

class CoreSim final : public SimCore {
 public:
  CoreSim(const gvdx::OccupancyGrid& truth, const gvdx::RunConfig& config,
          const std::vector<gvdx::Pose2>& starts, std::uint64_t seed)
      : team_(truth, config, starts, seed) {
    const gvdx::LaserOptions& laser = config.laser;
    Scan scan;
    scan.angle_min = laser.angleMin();
    scan.angle_increment = laser.angleIncrement();
    scan.range_min = 0.0;
    scan.range_max = laser.range_max_m;
    scan.period = team_.scanPeriod_s();
    scans_.assign(starts.size(), scan);
    for (int i = 0; i < team_.size(); ++i) scans_[std::size_t(i)].ranges = team_.lastScan(i).ranges;
    // Every robot took its first scan; lastUpdate() tells only of the last one's.
    changed_ = gvdx::CellBox::of(team_.map().geometry());
  }

  int robots() const override { return team_.size(); }

  void setGoal(const Pose& goal, bool use_yaw, int robot) override {
    team_.navigation(robot).setGoal({goal.x, goal.y},
                                    use_yaw ? std::optional<double>(goal.yaw) : std::nullopt,
                                    team_.map(), team_.believedPose(robot), team_.time_s(robot));
  }
  void cancelGoal(int robot) override { team_.navigation(robot).cancel(); }

  Step step(int robot) override {
    Step s;
    s.scanned = team_.step(robot).scanned;
    if (s.scanned) takeScan(robot);
    gvdx::Navigator& nav = team_.navigation(robot);
    switch (nav.state()) {
      case gvdx::NavState::kActive:
        s.goal = GoalState::kActive;
        break;
      case gvdx::NavState::kReached:
        s.goal = GoalState::kSucceeded;
        nav.cancel();
        break;
      case gvdx::NavState::kFailed:
        s.goal = GoalState::kAborted;
        s.goal_message = "no path to the goal, or no progress towards it";
        nav.cancel();
        break;
      case gvdx::NavState::kIdle:
        break;
    }
    return s;
  }

  double dt() const override { return team_.dt_s(); }
  double time() const override { return team_.time_s(0); }
  Pose pose(int robot) const override { return fromCore(team_.believedPose(robot)); }
  double velocity(int robot) const override { return team_.velocity_mps(robot); }
  double turnRate(int robot) const override { return team_.turnRate_radps(robot); }
  const Scan& lastScan(int robot) const override { return scans_.at(std::size_t(robot)); }
  std::vector<Pose> path(int robot) const override {
    std::vector<Pose> out;
    for (const auto& p : team_.navigation(robot).path()) out.push_back({p.x, p.y, 0.0});
    return out;
  }
  void copyMap(Grid& out, bool probabilities) const override {
    const auto& m = team_.map();
    out.width = m.width();
    out.height = m.height();
    out.resolution = m.geometry().resolution();
    out.origin_x = m.geometry().origin().x;
    out.origin_y = m.geometry().origin().y;
    out.data = m.data();
    if (!probabilities) return;
    for (std::size_t i = 0; i < out.data.size(); ++i) {
      const double p = team_.mapper().probability(m.geometry().cellAt(i));
      out.data[i] = p == 0.5 ? gvdx::kUnknown : std::int8_t(std::lround(100.0 * p));
    }
  }
  Box takeChanged() override {
    const Box b{changed_.x0, changed_.y0, changed_.x1, changed_.y1};
    changed_ = {};
    return b;
  }
  Metrics metrics() const override {
    Metrics m;
    m.coverage = team_.coverage();
    for (int i = 0; i < team_.size(); ++i) {
      m.path_length += team_.path_m(i);
      m.collisions += unsigned(team_.collisions(i));
      m.robot_collisions += unsigned(team_.robotCollisions(i));
    }
    return m;
  }
  double robotRadius() const override { return team_.robot().radius_m; }

 private:
  // The scan message and the changed box follow the robot's latest scan.
  void takeScan(int robot) {
    scans_[std::size_t(robot)].ranges = team_.lastScan(robot).ranges;
    changed_.unite(team_.lastUpdate().box);
  }

  gvdx::SimulatedTeam team_;
  std::vector<Scan> scans_;
  gvdx::CellBox changed_;
};

}  // namespace

std::unique_ptr<SimCore> SimCore::create(const Options& o) {
  return detail::makeSimCore(detail::makeConfig(o.config), o);
}

std::unique_ptr<SimCore> detail::makeSimCore(const gvdx::RunConfig& config,
                                             const SimCore::Options& o) {
  return detail::translateErrors("sim", [&]() -> std::unique_ptr<SimCore> {
    gvdx::MapChoice map = gvdx::chooseMap(o.env, o.map_yaml);
    std::vector<gvdx::Pose2> starts{o.has_start ? toCore(o.start) : map.default_start};
    if (config.sim.robots > 1) {  // the others where gvdx explore --robots puts them
      const auto others =
          gvdx::teammateStarts(gvdx::World(map.grid), starts.front(), config.sim.robots,
                               config.sim.team_starts, config.robot, o.seed);
      starts.insert(starts.end(), others.begin(), others.end());
    }
    return std::make_unique<CoreSim>(map.grid, config, starts, o.seed);
  });
}

}  // namespace gvdx_ros
