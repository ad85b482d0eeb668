// SimCore over the core (C++20, no ROS headers). Until src/gvdx/sim lands it runs the placeholder
// world; the interface is the one the real simulator will implement.
#include <exception>
#include <optional>
#include <stdexcept>

#include "gvdx/common/error.h"
#include "gvdx_ros/bridge.h"
#include "placeholder_world.h"

namespace gvdx_ros {
namespace {

class PlaceholderSim final : public SimCore {
 public:
  explicit PlaceholderSim(const Options& o)
      : o_(o), world_(o.room_width, o.room_height, o.resolution, start(o)) {
    scan_.angle_min = -o.laser_fov / 2.0;
    scan_.angle_increment = o.laser_fov / std::max(1, o.laser_rays - 1);
    scan_.range_min = o.laser_range_min;
    scan_.range_max = o.laser_range;
  }

  void setGoal(const Pose& goal) override { goal_ = goal; }
  void cancelGoal() override {
    goal_.reset();
    world_.stop();
  }

  Step step() override {
    Step s;
    time_ += o_.dt;
    if (goal_) {
      s.goal = GoalState::kActive;
      if (world_.driveToward({goal_->x, goal_->y}, o_.max_speed, o_.max_turn_rate, o_.dt,
                             o_.goal_tolerance)) {
        goal_.reset();
        world_.stop();
        s.goal = GoalState::kSucceeded;
      }
    } else {
      world_.stop();
    }
    if (time_ + 1e-9 >= last_scan_ + o_.scan_period) {
      last_scan_ = time_;
      gvdx::CellBox box;
      scan_.ranges =
          world_.scan(scan_.angle_min, scan_.angle_increment, o_.laser_rays, o_.laser_range, box);
      changed_.unite(box);
      s.scanned = true;
    }
    return s;
  }

  double time() const override { return time_; }
  Pose pose() const override {
    const auto p = world_.pose();
    return {p.x, p.y, p.yaw};
  }
  double velocity() const override { return world_.velocity(); }
  double turnRate() const override { return world_.turnRate(); }
  const Scan& lastScan() const override { return scan_; }
  void copyMap(Grid& out) const override {
    const auto& m = world_.map();
    out.width = m.width();
    out.height = m.height();
    out.resolution = m.geometry().resolution();
    out.origin_x = m.geometry().origin().x;
    out.origin_y = m.geometry().origin().y;
    out.data = m.data();
  }
  Box takeChanged(bool& geometry_changed) override {
    geometry_changed = false;
    const Box b{changed_.x0, changed_.y0, changed_.x1, changed_.y1};
    changed_ = {};
    return b;
  }
  Metrics metrics() const override { return {world_.coverage(), world_.pathLength(), 0}; }

 private:
  static gvdx::Pose2 start(const Options& o) {
    return o.has_start ? gvdx::Pose2{o.start.x, o.start.y, o.start.yaw}
                       : gvdx::Pose2{1.0, 1.0, 0.0};
  }
  Options o_;
  placeholder::World world_;
  std::optional<Pose> goal_;
  Scan scan_;
  gvdx::CellBox changed_;
  double time_ = 0.0, last_scan_ = -1e9;
};

}  // namespace

std::unique_ptr<SimCore> SimCore::create(const Options& options) {
  try {
    if (!options.map_yaml.empty()) {
      throw gvdx::InputError("sim: ~map (" + options.map_yaml +
                             "): map files need the core simulator, not in this build yet");
    }
    if (!(options.dt > 0.0)) throw gvdx::InputError("sim: ~dt must be > 0");
    return std::make_unique<PlaceholderSim>(options);
  } catch (const gvdx::InputError& e) {
    throw BridgeInputError(e.what());
  } catch (const std::invalid_argument& e) {
    throw BridgeInputError(std::string("sim: ") + e.what());
  }
}

}  // namespace gvdx_ros
