// The ROS 2 test world: SimCore (the simulator the ROS 1 sim node runs) behind the topics of a
// SLAM + Nav2 robot. Time is simulated and published on /clock; everything is stamped with it.
#include "sim.h"

#include <chrono>
#include <cstdio>
#include <deque>
#include <nlohmann/json.hpp>
#include <thread>

#include "bridge_internal.h"
#include "dds.h"
#include "log.h"
#include "messages.h"

namespace gvdx_ros2 {
namespace {

using gvdx::GoalStatusCode;
using gvdx_ros::SimCore;

// Finished goals kept in the status array (rclcpp_action keeps them until result_timeout).
constexpr std::size_t kKeptGoals = 20;

class World {
 public:
  explicit World(const SimRequest& r)
      : r_(r),
        opt_(r.config.ros2),
        core_(gvdx_ros::detail::makeSimCore(
            r.config.run, SimCore::Options{r.env, r.map_yaml, false, {}, r.seed, {}})),
        participant_(makeParticipant(resolveDomain(opt_.domain_id))) {
    map_pub_ =
        makeWriter(participant_, nav_msgs_msg_dds__OccupancyGrid__desc, opt_.map_topic, qos::kMap);
    tf_pub_ = makeWriter(participant_, tf2_msgs_msg_dds__TFMessage__desc, opt_.tf_topic, qos::kTf);
    tf_static_pub_ = makeWriter(participant_, tf2_msgs_msg_dds__TFMessage__desc,
                                opt_.tf_static_topic, qos::kTfStatic);
    status_pub_ = makeWriter(participant_, action_msgs_msg_dds__GoalStatusArray__desc,
                             opt_.nav_status_topic, qos::kNavStatus);
    clock_pub_ =
        makeWriter(participant_, rosgraph_msgs_msg_dds__Clock__desc, opt_.clock_topic, qos::kClock);
    goal_sub_ = makeReader(participant_, geometry_msgs_msg_dds__PoseStamped__desc, opt_.goal_topic,
                           Qos{true, false, 10});
    // Perfect localisation: map -> odom is the identity, for good.
    TfOut fixed;
    fixed.add(opt_.map_frame, r_.odom_frame, core_->time(), {});
    write(tf_static_pub_, &fixed.msg(), opt_.tf_static_topic);
    log_.info("dt " + std::to_string(core_->dt()) + " s, real-time factor " +
              std::to_string(r.real_time_factor));
  }

  void step();
  nlohmann::json metrics() const;
  double dt_s() const { return core_->dt(); }

 private:
  void readGoals();
  void setStatus(GoalStatusCode code);
  void publishStatus();
  void publishState();

  const SimRequest& r_;
  const gvdx::Ros2Options& opt_;
  std::unique_ptr<SimCore> core_;
  Log log_{"gvdx-ros2 sim"};
  Entity participant_;
  Entity map_pub_, tf_pub_, tf_static_pub_, status_pub_, clock_pub_, goal_sub_;
  std::deque<gvdx::GoalStatusEntry> goals_;  // the newest last; its status is the live one
  std::uint64_t next_goal_id_ = 1;
  double next_map_s_ = 0.0;
  int goals_received_ = 0;
};

void World::readGoals() {
  takeAll<geometry_msgs_msg_dds__PoseStamped_>(goal_sub_, [&](const auto& m) {
    const auto read = stampedPoseOf(m);
    if (const auto* why = std::get_if<std::string>(&read))
      return log_.warnThrottled("ignoring a goal: " + *why);
    const auto& goal = std::get<StampedPose>(read);
    if (goal.frame != opt_.map_frame)
      return log_.warnThrottled("ignoring a goal in frame '" + goal.frame + "'");
    // As bt_navigator: a new goal pre-empts the running one, which ends aborted.
    setStatus(GoalStatusCode::kAborted);
    gvdx::GoalStatusEntry e;
    for (int k = 0; k < 8; ++k) e.id[std::size_t(k)] = std::uint8_t(next_goal_id_ >> (8 * k));
    for (int k = 0; k < 8; ++k) e.id[std::size_t(8 + k)] = std::uint8_t(r_.seed >> (8 * k));
    ++next_goal_id_;
    e.stamp_s = core_->time();
    e.status = std::int8_t(GoalStatusCode::kExecuting);
    goals_.push_back(e);
    if (goals_.size() > kKeptGoals) goals_.pop_front();
    ++goals_received_;
    core_->setGoal(goal.pose, false);  // arrive without turning: faster test runs
    publishStatus();
  });
}

// Ends the live goal, if it is still running.
void World::setStatus(GoalStatusCode code) {
  if (goals_.empty() || goals_.back().status != std::int8_t(GoalStatusCode::kExecuting)) return;
  goals_.back().status = std::int8_t(code);
  publishStatus();
}

void World::publishStatus() {
  const GoalStatusArrayOut out({goals_.begin(), goals_.end()});
  write(status_pub_, &out.msg(), opt_.nav_status_topic);
}

void World::publishState() {
  const double t = core_->time();
  const rosgraph_msgs_msg_dds__Clock_ clock{timeOf(t)};
  write(clock_pub_, &clock, opt_.clock_topic);
  TfOut tf;
  tf.add(r_.odom_frame, opt_.base_frame, t, core_->pose());
  write(tf_pub_, &tf.msg(), opt_.tf_topic);
  if (t < next_map_s_) return;
  next_map_s_ = t + r_.map_period_s;
  if (core_->takeChanged().empty() && t > 0.0) return;
  gvdx_ros::Grid grid;
  core_->copyMap(grid);
  const OccupancyGridOut map(opt_.map_frame, t, grid);
  write(map_pub_, &map.msg(), opt_.map_topic);
}

void World::step() {
  readGoals();
  const SimCore::Step s = core_->step();
  if (s.goal == SimCore::GoalState::kSucceeded) setStatus(GoalStatusCode::kSucceeded);
  if (s.goal == SimCore::GoalState::kAborted) setStatus(GoalStatusCode::kAborted);
  publishState();
}

nlohmann::json World::metrics() const {
  const auto m = core_->metrics();
  return {{"coverage", m.coverage},
          {"path_length_m", m.path_length},
          {"collisions", m.collisions},
          {"sim_time_s", core_->time()},
          {"goals_received", goals_received_}};
}

}  // namespace

int simulate(const SimRequest& request) {
  World world(request);
  const auto start = std::chrono::steady_clock::now();
  const double dt_s = world.dt_s();
  for (long k = 1; !stopRequested(); ++k) {
    world.step();
    // Paced against the start, so slow steps are caught up and the factor holds on average.
    std::this_thread::sleep_until(
        start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                    std::chrono::duration<double>(double(k) * dt_s / request.real_time_factor)));
  }
  std::printf("%s\n", world.metrics().dump().c_str());
  return 0;
}

}  // namespace gvdx_ros2
