// The explorer over DDS: the ROS 1 node's loop (ros/gvdx_ros/src/explorer_node.cpp) with topics
// for everything. Maps, transforms and goal states from the network pass the checks of
// gvdx/ros2 first; what fails one is logged and dropped, never fatal.
#include "explorer.h"

#include <chrono>
#include <cmath>
#include <optional>
#include <thread>

#include "bridge_internal.h"
#include "dds.h"
#include "log.h"
#include "messages.h"

namespace gvdx_ros2 {
namespace {

using gvdx_ros::ExplorerCore;
using gvdx_ros::Pose;

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

// The heading from the robot to the goal: Nav2 needs an orientation (it has no "any").
Pose facing(const Pose& goal, const Pose& robot, bool has_yaw) {
  if (has_yaw) return goal;
  return {goal.x, goal.y, std::atan2(goal.y - robot.y, goal.x - robot.x)};
}

class Explorer {
 public:
  explicit Explorer(const ExploreRequest& r)
      : opt_(r.config.ros2),
        core_(gvdx_ros::detail::makeExplorerCore(r.config.run,
                                                 ExplorerCore::Options{r.method, r.seed, {}})),
        gate_(opt_.map_frame, std::size_t(opt_.max_map_cells)),
        participant_(makeParticipant(resolveDomain(opt_.domain_id))) {
    map_ =
        makeReader(participant_, nav_msgs_msg_dds__OccupancyGrid__desc, opt_.map_topic, qos::kMap);
    tf_ = makeReader(participant_, tf2_msgs_msg_dds__TFMessage__desc, opt_.tf_topic, qos::kTf);
    tf_static_ = makeReader(participant_, tf2_msgs_msg_dds__TFMessage__desc, opt_.tf_static_topic,
                            qos::kTfStaticReader);
    status_ = makeReader(participant_, action_msgs_msg_dds__GoalStatusArray__desc,
                         opt_.nav_status_topic, qos::kNavStatus);
    if (opt_.use_sim_time) {
      clock_ = makeReader(participant_, rosgraph_msgs_msg_dds__Clock__desc, opt_.clock_topic,
                          qos::kClock);
    }
    goal_pub_ = makeWriter(participant_, geometry_msgs_msg_dds__PoseStamped__desc, opt_.goal_topic,
                           qos::kGoal);
    markers_pub_ = makeWriter(participant_, visualization_msgs_msg_dds__MarkerArray__desc,
                              opt_.markers_topic, qos::kMarkers);
    plan_pub_ = makeWriter(participant_, nav_msgs_msg_dds__Path__desc, opt_.plan_topic, qos::kPlan);
    log_.info("method " + r.method + ", frames " + opt_.map_frame + " -> " + opt_.base_frame +
              ", map on " + opt_.map_topic + ", goals on " + opt_.goal_topic);
  }

  /// One look at the network and the loop; true once exploration finished.
  bool tick();
  nlohmann::json endpoints() const {
    const std::pair<const char*, const Entity*> all[] = {{"map", &map_},
                                                         {"tf", &tf_},
                                                         {"tf_static", &tf_static_},
                                                         {"nav_status", &status_},
                                                         {"clock", &clock_},
                                                         {"goal", &goal_pub_},
                                                         {"markers", &markers_pub_},
                                                         {"plan", &plan_pub_}};
    nlohmann::json out;
    for (const auto& [role, e] : all) {
      if (e->id() > 0) out[role] = describeEndpoint(*e);
    }
    return out;
  }

 private:
  void readClock();
  void readTransforms();
  void readMap();
  void readNavStatus();
  std::optional<Pose> robotPose();
  void watchGoal();
  void act(const ExplorerCore::Decision& d);
  void sendGoal(const Pose& goal);
  void endGoal(ExplorerCore::Outcome outcome);
  void publishPicture();
  void setState(const std::string& state, const std::string& message);

  const gvdx::Ros2Options& opt_;
  std::unique_ptr<ExplorerCore> core_;
  gvdx::FrameTree frames_;
  gvdx::MapGate gate_;
  gvdx::NavGoalTracker tracker_;
  Log log_{"gvdx-ros2 explore"};
  // The participant goes last: its readers and writers are deleted before it.
  Entity participant_;
  Entity map_, tf_, tf_static_, status_, clock_, goal_pub_, markers_pub_, plan_pub_;

  std::optional<double> now_s_;
  std::optional<ExplorerCore::Outcome> nav_end_;  // the status topic ended the goal
  bool started_ = false, goal_active_ = false;
  Pose pose_, goal_;
  double next_picture_s_ = 0.0;
  std::string state_;
  int goals_sent_ = 0, goals_reached_ = 0, goals_failed_ = 0;
};

void Explorer::readClock() {
  if (!opt_.use_sim_time) {
    now_s_ = wallSeconds();
    return;
  }
  takeAll<rosgraph_msgs_msg_dds__Clock_>(clock_, [&](const auto& c) {
    const double t = secondsOf(c.clock);
    if (now_s_ && t < *now_s_)
      log_.warnThrottled("ignoring a clock that went back");
    else
      now_s_ = t;
  });
}

void Explorer::readTransforms() {
  for (const Entity* reader : {&tf_static_, &tf_}) {
    const bool is_static = reader == &tf_static_;
    takeAll<tf2_msgs_msg_dds__TFMessage_>(*reader, [&](const auto& m) {
      for (const auto& t : transformsOf(m)) {
        if (const auto why = frames_.set(t, is_static))
          log_.warnThrottled("ignoring a transform: " + *why);
      }
    });
  }
}

void Explorer::readMap() {
  takeAll<nav_msgs_msg_dds__OccupancyGrid_>(map_, [&](const auto& m) {
    if (const auto why = gate_.check(mapHeaderOf(m), cellsOf(m))) {
      log_.warnThrottled("ignoring a map: " + *why);
      return;
    }
    try {
      core_->setMap(gridOf(m), pose_, *now_s_);
    } catch (const gvdx_ros::BridgeInputError& e) {
      log_.warnThrottled(std::string("ignoring a map: ") + e.what());
    }
  });
}

void Explorer::readNavStatus() {
  using End = gvdx::NavGoalTracker::End;
  takeAll<action_msgs_msg_dds__GoalStatusArray_>(status_, [&](const auto& m) {
    const auto end = tracker_.update(goalStatusOf(m));
    if (!end || !goal_active_) return;
    if (*end == End::kSucceeded) nav_end_ = ExplorerCore::Outcome::kReached;
    if (*end == End::kAborted) nav_end_ = ExplorerCore::Outcome::kFailed;
    if (*end == End::kCanceled || *end == End::kPreempted)
      nav_end_ = ExplorerCore::Outcome::kPreempted;
  });
}

// The latest map -> base pose; nothing while tf has none or only an old one (a lost
// localisation would otherwise go unnoticed).
std::optional<Pose> Explorer::robotPose() {
  const auto found = frames_.lookup(opt_.map_frame, opt_.base_frame);
  if (const auto* why = std::get_if<std::string>(&found)) {
    setState("waiting for tf", "tf " + opt_.map_frame + " -> " + opt_.base_frame + ": " + *why);
    return std::nullopt;
  }
  const auto& l = std::get<gvdx::FrameTree::Lookup>(found);
  if (l.oldest_stamp_s && *now_s_ - *l.oldest_stamp_s > opt_.tf_timeout_s) {
    setState("waiting for tf", "the latest transform " + opt_.map_frame + " -> " + opt_.base_frame +
                                   " is " + fmt(*now_s_ - *l.oldest_stamp_s) + " s old");
    return std::nullopt;
  }
  return Pose{l.pose.x, l.pose.y, l.pose.yaw};
}

void Explorer::endGoal(ExplorerCore::Outcome outcome) {
  static const char* const kNames[] = {"reached", "failed", "pre-empted"};
  log_.info("goal (" + fmt(goal_.x) + ", " + fmt(goal_.y) + ") " + kNames[int(outcome)]);
  goal_active_ = false;
  nav_end_.reset();
  tracker_.clear();
  if (outcome == ExplorerCore::Outcome::kReached) ++goals_reached_;
  if (outcome == ExplorerCore::Outcome::kFailed) ++goals_failed_;
  core_->goalEnded(outcome);
}

void Explorer::watchGoal() {
  if (!goal_active_) return;
  if (nav_end_) return endGoal(*nav_end_);
  if (core_->progressStalled(pose_, *now_s_)) {
    // Topics cannot cancel a NavigateToPose goal: the next goal pre-empts it.
    log_.info("no progress towards (" + fmt(goal_.x) + ", " + fmt(goal_.y) + ") for " +
              fmt(core_->progressTimeout()) + " s: giving it up");
    endGoal(ExplorerCore::Outcome::kFailed);
  }
}

void Explorer::sendGoal(const Pose& goal) {
  const PoseStampedOut out(opt_.map_frame, *now_s_, goal);
  write(goal_pub_, &out.msg(), opt_.goal_topic);
  tracker_.sent();
  nav_end_.reset();
  goal_ = goal;
  goal_active_ = true;
  ++goals_sent_;
  core_->watchProgress(goal, pose_, *now_s_);
}

void Explorer::act(const ExplorerCore::Decision& d) {
  using Kind = ExplorerCore::Decision::Kind;
  if (d.kind == Kind::kGoal) {
    sendGoal(facing(d.goal, pose_, d.has_yaw));
    const std::string what = "goal (" + fmt(d.goal.x) + ", " + fmt(d.goal.y) + ")" +
                             (d.strategy.empty() ? "" : " by " + d.strategy);
    setState("exploring", what);
    log_.info("sent " + what);
  } else if (d.kind == Kind::kFinished) {
    goal_active_ = false;
    setState("finished", "exploration finished: nothing reachable is left (" +
                             std::to_string(goals_sent_) + " goals sent, " +
                             std::to_string(goals_reached_) + " reached, " +
                             std::to_string(goals_failed_) + " failed; known fraction " +
                             fmt(core_->knownFraction()) + ")");
  }
  // kKeepGoal: the active goal stays; without one, the loop asks again after loop.idle_retry_s.
}

bool Explorer::tick() {
  readClock();
  if (!now_s_) {
    setState("waiting for clock", "no message on " + opt_.clock_topic + " yet (use_sim_time)");
    return false;
  }
  readTransforms();
  readMap();
  readNavStatus();
  if (!core_->hasMap()) {
    setState("waiting for map", "no valid map on " + opt_.map_topic + " yet");
    return false;
  }
  const auto pose = robotPose();
  if (!pose) return false;
  if (state_ == "waiting for tf") core_->restartProgressClock(*now_s_);
  pose_ = *pose;
  if (!started_) {
    started_ = true;
    core_->start(*now_s_);
    setState("warming up", "letting the map fill in");
  }
  if (!core_->warmingUp(*now_s_)) {
    watchGoal();
    if (const auto d = core_->poll(pose_, *now_s_)) act(*d);
  }
  publishPicture();
  return state_ == "finished";
}

void Explorer::publishPicture() {
  if (*now_s_ < next_picture_s_) return;
  next_picture_s_ = *now_s_ + opt_.markers_period_s;
  const auto picture = core_->picture();
  const auto points = [](const std::vector<ExplorerCore::Point>& ps) {
    std::vector<gvdx::Point2> out;
    for (const auto& p : ps) out.push_back({p.x, p.y});
    return out;
  };
  const gvdx::ExplorationPicture world{points(picture.gvd), points(picture.local_frontiers),
                                       points(picture.global_frontiers), points(picture.tour)};
  const auto goal =
      goal_active_ ? std::optional<gvdx::Pose2>({goal_.x, goal_.y, goal_.yaw}) : std::nullopt;
  MarkerArrayOut markers(opt_.map_frame, *now_s_);
  for (const auto& m : gvdx::explorationMarkers(world, goal, {pose_.x, pose_.y, pose_.yaw}))
    markers.add(m);
  write(markers_pub_, &markers.msg(), opt_.markers_topic);
  std::vector<Pose> tour;
  for (const auto& p : picture.tour) tour.push_back({p.x, p.y, 0.0});
  const PathOut plan(opt_.map_frame, *now_s_, tour);
  write(plan_pub_, &plan.msg(), opt_.plan_topic);
}

void Explorer::setState(const std::string& state, const std::string& message) {
  if (state != state_) log_.info(state + ": " + message);
  state_ = state;
}

}  // namespace

nlohmann::json explorerEndpoints(const ExploreRequest& request) {
  return Explorer(request).endpoints();
}

int explore(const ExploreRequest& request) {
  Explorer explorer(request);
  const auto period = std::chrono::duration<double>(1.0 / request.config.ros2.rate_hz);
  const auto start = std::chrono::steady_clock::now();
  while (!stopRequested()) {
    if (explorer.tick()) return 0;
    if (request.max_wall_s > 0 && std::chrono::steady_clock::now() - start >
                                      std::chrono::duration<double>(request.max_wall_s)) {
      Log("gvdx-ros2 explore").info("gave up after --max-wall-s " + fmt(request.max_wall_s) + " s");
      return 1;
    }
    std::this_thread::sleep_for(period);
  }
  return 0;
}

}  // namespace gvdx_ros2
