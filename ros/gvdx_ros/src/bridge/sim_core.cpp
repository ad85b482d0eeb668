// SimCore over the core's SimulatedRobot (C++20, no ROS headers): the very world, laser, mapper,
// navigation and unicycle that gvdx::Simulation steps, stepped one dt at a time by the sim node,
// with goals from the move_base action instead of an explorer.
#include <cmath>

#include "bridge_internal.h"
#include "gvdx/io/environments.h"
#include "gvdx/sim/simulated_robot.h"

namespace gvdx_ros {
namespace {

using detail::fromCore;
using detail::toCore;

class CoreSim final : public SimCore {
 public:
  CoreSim(const gvdx::OccupancyGrid& truth, const gvdx::RunConfig& config, gvdx::Pose2 start,
          std::uint64_t seed)
      : robot_(truth, config, start, seed) {
    const gvdx::LaserOptions& laser = config.laser;
    scan_.angle_min = laser.angleMin();
    scan_.angle_increment = laser.angleIncrement();
    scan_.range_min = 0.0;
    scan_.range_max = laser.range_max_m;
    scan_.period = robot_.scanPeriod_s();
    takeScan();
  }

  void setGoal(const Pose& goal, bool use_yaw) override {
    robot_.navigation().setGoal({goal.x, goal.y},
                                use_yaw ? std::optional<double>(goal.yaw) : std::nullopt,
                                robot_.map(), robot_.pose(), robot_.time_s());
  }
  void cancelGoal() override { robot_.navigation().cancel(); }

  Step step() override {
    Step s;
    s.scanned = robot_.step().scanned;
    if (s.scanned) takeScan();
    gvdx::Navigator& nav = robot_.navigation();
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

  double dt() const override { return robot_.dt_s(); }
  double time() const override { return robot_.time_s(); }
  Pose pose() const override { return fromCore(robot_.pose()); }
  double velocity() const override { return robot_.velocity_mps(); }
  double turnRate() const override { return robot_.turnRate_radps(); }
  const Scan& lastScan() const override { return scan_; }
  std::vector<Pose> path() const override {
    std::vector<Pose> out;
    for (const auto& p : robot_.navigation().path()) out.push_back({p.x, p.y, 0.0});
    return out;
  }
  void copyMap(Grid& out, bool probabilities) const override {
    const auto& m = robot_.map();
    out.width = m.width();
    out.height = m.height();
    out.resolution = m.geometry().resolution();
    out.origin_x = m.geometry().origin().x;
    out.origin_y = m.geometry().origin().y;
    out.data = m.data();
    if (!probabilities) return;
    for (std::size_t i = 0; i < out.data.size(); ++i) {
      const double p = robot_.mapper().probability(m.geometry().cellAt(i));
      out.data[i] = p == 0.5 ? gvdx::kUnknown : std::int8_t(std::lround(100.0 * p));
    }
  }
  Box takeChanged() override {
    const Box b{changed_.x0, changed_.y0, changed_.x1, changed_.y1};
    changed_ = {};
    return b;
  }
  Metrics metrics() const override {
    return {robot_.coverage(), robot_.path_m(), unsigned(robot_.collisions())};
  }
  double robotRadius() const override { return robot_.robot().radius_m; }

 private:
  // The scan message and the changed box follow the robot's latest scan.
  void takeScan() {
    scan_.ranges = robot_.lastScan().ranges;
    changed_.unite(robot_.lastUpdate().box);
  }

  gvdx::SimulatedRobot robot_;
  Scan scan_;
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
    const gvdx::Pose2 start = o.has_start ? toCore(o.start) : map.default_start;
    return std::make_unique<CoreSim>(map.grid, config, start, o.seed);
  });
}

}  // namespace gvdx_ros
