// gvdx explorer node: drives any move_base robot to explore. Subscribes map (latched
// nav_msgs/OccupancyGrid) and map_updates (map_msgs/OccupancyGridUpdate), reads the robot pose
// from tf (map_frame -> base_frame), asks a gvdx Explorer (method by ~method) for goals and sends
// them to move_base. Publishes ~status (gvdx_ros/ExplorerStatus, latched) and ~markers
// (visualization_msgs/MarkerArray); services ~start, ~stop, ~resume (std_srvs/Trigger).
//
// When to decide is the core's decision loop (gvdx/explore/decision_loop.h), the one the simulator
// runs. move_base outcomes: SUCCEEDED -> goal reached; ABORTED or REJECTED -> goal failed (the
// explorer blacklists it); PREEMPTED or RECALLED by someone else -> a new decision, no blame; no
// progress for loop.stall_timeout_s -> the goal is cancelled and counts as failed.
//
// A team (~robots > 1, the rrt_exploration layout): this one central node reads the shared map
// once and drives every robot: robot i's pose from tf (map -> robot_<i>/base_link), its own
// explorer and decision loop (the others as its teammates), its goals to robot_<i>/move_base,
// its status on ~robot_<i>/status; ~status sums the team up. The team is finished when every
// robot's last decision was finished: one with nothing left waits and asks again, as
// gvdx::Simulation's robots do, since the others' scans may open new work.

#include <actionlib/client/simple_action_client.h>
#include <map_msgs/OccupancyGridUpdate.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gvdx_ros/ExplorerStatus.h"
#include "gvdx_ros/conversions.h"
#include "gvdx_ros/params.h"

namespace gvdx_ros {
namespace {

using MoveBaseClient = actionlib::SimpleActionClient<move_base_msgs::MoveBaseAction>;
using actionlib::SimpleClientGoalState;

// The node's own parameters (docs/ros.md); the configuration tree's keys come after them.
struct NodeOptions {
  std::string method, map_frame, base_frame, move_base_action;
  bool autostart = true, return_to_start = false;
  double tf_timeout_s = 2.0, rate_hz = 4.0;
  ExplorerCore::Options core;

  explicit NodeOptions(NodeParams params)
      : method(params.text("method", "gvd")),
        map_frame(params.text("map_frame", "map")),
        base_frame(params.text("base_frame", "base_link")),
        move_base_action(params.text("move_base_action", "move_base")),
        autostart(params.flag("autostart", true)),
        return_to_start(params.flag("return_to_start", false)),
        tf_timeout_s(params.number("tf_timeout", 2.0, 0.0, 1e9)),
        rate_hz(params.number("rate", 4.0, 0.1, 1000.0)) {
    core.method = method;
    core.seed = std::uint64_t(params.integer("seed", 1, 0, 2147483647));
    core.config = params.config();
  }
};

// One robot the explorer drives: its frames, move_base client, status and goal.
struct Robot {
  std::string name;  // robot_<i> in a team (for the log), empty alone
  std::string base_frame;
  std::unique_ptr<MoveBaseClient> move_base;
  ros::Publisher status_pub, markers_pub;
  ExplorerStatus status;
  bool goal_active = false, finished = false, returning = false;
  bool said_finished = false;  // its last decision was finished
  Pose pose, goal, start_pose;
  double next_markers = 0.0;
  std::string tf_error;
};

class ExplorerNode {
 public:
  ExplorerNode(ros::NodeHandle nh, ros::NodeHandle pnh, const NodeOptions& options)
      : nh_(nh),
        pnh_(pnh),
        options_(options),
        running_(options.autostart),
        core_(ExplorerCore::create(options.core)),
        tf_listener_(tf_) {
    const int k = core_->robots();
    for (int i = 0; i < k; ++i) addRobot(robotPrefix(k, i));
    if (k > 1) team_status_pub_ = pnh_.advertise<ExplorerStatus>("status", 1, /*latch=*/true);
    map_sub_ = nh_.subscribe("map", 1, &ExplorerNode::onMap, this);
    update_sub_ = nh_.subscribe("map_updates", 20, &ExplorerNode::onMapUpdate, this);
    services_.push_back(pnh_.advertiseService("start", &ExplorerNode::onStart, this));
    services_.push_back(pnh_.advertiseService("stop", &ExplorerNode::onStop, this));
    services_.push_back(pnh_.advertiseService("resume", &ExplorerNode::onResume, this));
    for (int i = 0; i < k; ++i)
      setState(i, ExplorerStatus::WAITING_FOR_MAP,
               "waiting for the first map on " + map_sub_.getTopic());
    publishStatus();
    timer_ = nh_.createTimer(ros::Duration(1.0 / options_.rate_hz),
                             [this](const ros::TimerEvent&) { tick(); });
    // Last: actionlib's client waits for a valid ROS time, which under simulated time comes
    // only once a clock runs (the sim starts its clock when the map above has a subscriber).
    for (int i = 0; i < k; ++i) {
      robots_[std::size_t(i)].move_base = std::make_unique<MoveBaseClient>(
          nh_, robotPrefix(k, i) + options_.move_base_action, false);
    }
    ROS_INFO("gvdx explorer: method %s, frames %s -> %s", options_.method.c_str(),
             options_.map_frame.c_str(), robots_[0].base_frame.c_str());
    if (k > 1) ROS_INFO("gvdx explorer: a team of %d robots, robot_1 ... robot_%d", k, k);
  }

 private:
  double now() const { return ros::Time::now().toSec(); }
  int robots() const { return int(robots_.size()); }

  // A robot alone has today's names; robot i of a team robot_<i>/base_link and ~robot_<i>/status.
  void addRobot(const std::string& prefix) {
    Robot r;
    r.name = prefix.empty() ? "" : prefix.substr(0, prefix.size() - 1);
    r.base_frame = prefix + options_.base_frame;
    r.status.method = options_.method;
    r.status_pub = pnh_.advertise<ExplorerStatus>(prefix + "status", 1, /*latch=*/true);
    r.markers_pub =
        pnh_.advertise<visualization_msgs::MarkerArray>(prefix + "markers", 1, /*latch=*/true);
    robots_.push_back(std::move(r));
  }

  // Every robot's latest pose, as the core takes them.
  std::vector<Pose> poses() const {
    std::vector<Pose> out;
    for (const Robot& r : robots_) out.push_back(r.pose);
    return out;
  }

  void onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
    try {
      core_->setMap(fromMsg(*msg), poses(), now());
    } catch (const BridgeInputError& e) {
      ROS_ERROR_THROTTLE(5.0, "gvdx explorer: ignoring map: %s", e.what());
    }
  }

  void onMapUpdate(const map_msgs::OccupancyGridUpdate::ConstPtr& u) {
    if (!core_->hasMap()) return;  // a full map is needed first; the latched map will come
    try {
      const Box box{u->x, u->y, u->x + int(u->width), u->y + int(u->height)};
      core_->updateMap(box, u->data, poses(), now());
    } catch (const BridgeInputError& e) {
      ROS_ERROR_THROTTLE(5.0, "gvdx explorer: ignoring map update: %s", e.what());
    }
  }

  bool onStart(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    for (int i = 0; i < robots(); ++i) {
      cancelGoal(i);
      Robot& r = robots_[std::size_t(i)];
      r.finished = r.returning = r.said_finished = false;
    }
    running_ = true;
    started_ = false;  // the next tick starts the decision loops afresh
    res.success = true;
    res.message = "exploration started";
    return true;
  }
  bool onStop(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    running_ = false;
    for (int i = 0; i < robots(); ++i) {
      cancelGoal(i);
      setState(i, ExplorerStatus::STOPPED, "stopped by ~stop");
    }
    publishStatus();
    res.success = true;
    res.message = "exploration stopped";
    return true;
  }
  bool onResume(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    running_ = true;
    for (int i = 0; i < robots(); ++i)
      if (!robots_[std::size_t(i)].finished) core_->request(i);
    res.success = true;
    res.message = allFinished() ? "exploration already finished (call ~start to explore again)"
                                : "exploration resumed";
    return true;
  }

  bool allFinished() const {
    return std::all_of(robots_.begin(), robots_.end(), [](const Robot& r) { return r.finished; });
  }

  // The latest robot pose; nothing when tf has none or only one older than ~tf_timeout (tf
  // keeps old transforms for seconds: without the age check a lost localisation would go
  // unnoticed and the explorer would plan from a stale pose).
  std::optional<Pose> robotPose(Robot& r) {
    try {
      const auto t = tf_.lookupTransform(options_.map_frame, r.base_frame, ros::Time(0));
      const double age = (ros::Time::now() - t.header.stamp).toSec();
      if (!t.header.stamp.isZero() && age > options_.tf_timeout_s) {
        r.tf_error = "the latest transform is " + fmt(age) + " s old";
        return std::nullopt;
      }
      return toPose(t.transform);
    } catch (const tf2::TransformException& e) {
      r.tf_error = e.what();
      return std::nullopt;
    }
  }

  // Cancels the goal at move_base; the decision loop takes it as pre-empted.
  void cancelGoal(int i) {
    Robot& r = robots_[std::size_t(i)];
    if (r.goal_active) {
      r.move_base->cancelGoal();
      core_->goalEnded(ExplorerCore::Outcome::kPreempted, i);
    }
    r.goal_active = false;
    r.status.has_goal = false;
  }

  void sendGoal(int i, const Pose& goal, bool has_yaw) {
    Robot& r = robots_[std::size_t(i)];
    if (r.goal_active) ++r.status.goals_preempted;
    move_base_msgs::MoveBaseGoal g;
    g.target_pose.header.frame_id = options_.map_frame;
    g.target_pose.header.stamp = ros::Time::now();
    g.target_pose.pose = toPoseMsg(has_yaw ? goal : Pose{goal.x, goal.y, 0.0});
    if (!has_yaw) g.target_pose.pose.orientation = geometry_msgs::Quaternion();  // all zero: any
    r.move_base->sendGoal(g);
    r.goal = goal;
    r.goal_active = true;
    r.status.has_goal = true;
    r.status.goal = toPoseMsg(goal);
    ++r.status.goals_sent;
    core_->watchProgress(goal, r.pose, now(), i);
  }

  // Watches the robot's active goal and reports its end to its decision loop.
  void watchGoal(int i) {
    Robot& r = robots_[std::size_t(i)];
    if (!r.goal_active) return;
    const auto state = r.move_base->getState();
    if (state == SimpleClientGoalState::SUCCEEDED) {
      ++r.status.goals_succeeded;
      endGoal(i, ExplorerCore::Outcome::kReached);
    } else if (state == SimpleClientGoalState::ABORTED ||
               state == SimpleClientGoalState::REJECTED || state == SimpleClientGoalState::LOST) {
      ++r.status.goals_aborted;
      ROS_INFO("gvdx explorer: %smove_base %s goal (%.2f, %.2f): %s", label(r).c_str(),
               state.toString().c_str(), r.goal.x, r.goal.y, state.getText().c_str());
      endGoal(i, ExplorerCore::Outcome::kFailed);
    } else if (state == SimpleClientGoalState::PREEMPTED ||
               state == SimpleClientGoalState::RECALLED) {
      ++r.status.goals_preempted;
      endGoal(i, ExplorerCore::Outcome::kPreempted);
    } else if (core_->progressStalled(r.pose, now(), i)) {
      ROS_INFO("gvdx explorer: %sno progress towards (%.2f, %.2f) for %.0f s: giving it up",
               label(r).c_str(), r.goal.x, r.goal.y, core_->progressTimeout());
      r.move_base->cancelGoal();
      ++r.status.goals_no_progress;
      endGoal(i, ExplorerCore::Outcome::kFailed);
    }
  }

  void endGoal(int i, ExplorerCore::Outcome outcome) {
    Robot& r = robots_[std::size_t(i)];
    r.goal_active = false;
    r.status.has_goal = false;
    core_->goalEnded(outcome, i);
  }

  // The robot's pose and move_base are there; otherwise its state says what it waits for.
  bool ready(int i) {
    Robot& r = robots_[std::size_t(i)];
    const auto pose = robotPose(r);
    if (!pose) {
      setState(i, ExplorerStatus::WAITING_FOR_TF,
               "waiting for tf " + options_.map_frame + " -> " + r.base_frame + ": " + r.tf_error);
      return false;
    }
    r.pose = *pose;
    if (r.status.state == ExplorerStatus::WAITING_FOR_TF) {
      core_->restartProgressClock(now(), i);  // the time without a pose does not count
    }
    if (!r.move_base->isServerConnected()) {
      setState(i, ExplorerStatus::WAITING_FOR_MOVE_BASE, "waiting for the move_base action server");
      return false;
    }
    return true;
  }

  // The team starts once every robot is ready; later, a robot that is not waits alone.
  void tick() {
    if (!robots_.back().move_base) return;
    if (!core_->hasMap()) {
      for (int i = 0; i < robots(); ++i)
        setState(i, ExplorerStatus::WAITING_FOR_MAP,
                 "waiting for the first map on " + map_sub_.getTopic());
      return publishStatus();
    }
    std::vector<bool> ready_now;
    for (int i = 0; i < robots(); ++i) ready_now.push_back(ready(i));
    const bool all_ready = std::find(ready_now.begin(), ready_now.end(), false) == ready_now.end();
    if (!started_ && !all_ready) return publishStatus();
    if (!running_) {
      for (int i = 0; i < robots(); ++i)
        if (ready_now[std::size_t(i)])
          setState(i, ExplorerStatus::STOPPED, "stopped (call ~resume or ~start)");
      return publishAll(ready_now);
    }
    if (!started_) {
      started_ = true;
      start_time_ = now();
      for (int i = 0; i < robots(); ++i) {
        robots_[std::size_t(i)].start_pose = robots_[std::size_t(i)].pose;
        core_->start(now(), i);
      }
    }
    for (int i = 0; i < robots(); ++i)
      if (ready_now[std::size_t(i)]) tickRobot(i);
    publishAll(ready_now);
  }

  void tickRobot(int i) {
    Robot& r = robots_[std::size_t(i)];
    // A team's robot that waits for the others restarted its loop: no new warm-up to show.
    if (!r.said_finished && core_->warmingUp(now(), i)) {
      return setState(i, ExplorerStatus::WAITING_FOR_MAP, "warming up: letting the map fill in");
    }
    if (r.finished) return;
    r.status.elapsed = now() - start_time_;
    watchGoal(i);
    if (r.returning) {
      if (!r.goal_active) {
        r.returning = false;
        r.finished = true;
        setState(i, ExplorerStatus::FINISHED, "exploration finished, back at the start");
      }
      return;
    }
    if (const auto d = core_->poll(poses(), now(), i)) act(i, *d);
  }

  void act(int i, const ExplorerCore::Decision& d) {
    using Kind = ExplorerCore::Decision::Kind;
    Robot& r = robots_[std::size_t(i)];
    r.said_finished = d.kind == Kind::kFinished;
    if (d.kind == Kind::kGoal) {
      sendGoal(i, d.goal, d.has_yaw);
      setState(i, ExplorerStatus::EXPLORING,
               "goal (" + fmt(d.goal.x) + ", " + fmt(d.goal.y) + ")" +
                   (d.strategy.empty() ? "" : " by " + d.strategy));
    } else if (d.kind == Kind::kFinished) {
      if (std::all_of(robots_.begin(), robots_.end(),
                      [](const Robot& q) { return q.said_finished; })) {
        for (int j = 0; j < robots(); ++j) finish(j);
      } else {  // the others' scans may open new work: it asks again after loop.warmup_s
        cancelGoal(i);
        core_->start(now(), i);
        setState(i, ExplorerStatus::IDLE, "nothing left for this robot: waiting for the others");
      }
    }
    // kKeepGoal: the active goal stays; without one, the loop asks again after loop.idle_retry_s.
  }

  void finish(int i) {
    Robot& r = robots_[std::size_t(i)];
    cancelGoal(i);
    if (options_.return_to_start) {
      r.returning = true;
      sendGoal(i, r.start_pose, true);
      setState(i, ExplorerStatus::RETURNING, "exploration finished, returning to the start");
    } else {
      r.finished = true;
      setState(i, ExplorerStatus::FINISHED, "exploration finished: nothing reachable is left");
    }
  }

  static std::string fmt(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", v);
    return buf;
  }
  static std::string label(const Robot& r) { return r.name.empty() ? "" : r.name + ": "; }

  void setState(int i, const std::string& state, const std::string& message) {
    Robot& r = robots_[std::size_t(i)];
    if (state != r.status.state) {
      ROS_INFO("gvdx explorer: %s%s: %s", label(r).c_str(), state.c_str(), message.c_str());
    }
    r.status.state = state;
    r.status.message = message;
  }

  // Statuses of all, markers of the robots with a pose (each about once a second).
  void publishAll(const std::vector<bool>& ready_now) {
    publishStatus();
    for (int i = 0; i < robots(); ++i) {
      Robot& r = robots_[std::size_t(i)];
      if (!ready_now[std::size_t(i)] || now() < r.next_markers) continue;
      r.next_markers = now() + 1.0;
      publishMarkers(i);
    }
  }

  void publishStatus() {
    for (Robot& r : robots_) {
      r.status.header.stamp = ros::Time::now();
      r.status.header.frame_id = options_.map_frame;
      r.status.known_fraction = core_->knownFraction();
      r.status_pub.publish(r.status);
    }
    if (robots() > 1) publishTeamStatus();
  }

  // A team's ~status: the state of the robot least far along (with its message), counts summed.
  void publishTeamStatus() {
    static const std::array<std::string, 8> kOrder = {ExplorerStatus::WAITING_FOR_MAP,
                                                      ExplorerStatus::WAITING_FOR_TF,
                                                      ExplorerStatus::WAITING_FOR_MOVE_BASE,
                                                      ExplorerStatus::STOPPED,
                                                      ExplorerStatus::EXPLORING,
                                                      ExplorerStatus::IDLE,
                                                      ExplorerStatus::RETURNING,
                                                      ExplorerStatus::FINISHED};
    const auto rank = [](const Robot& r) {
      return std::find(kOrder.begin(), kOrder.end(), r.status.state) - kOrder.begin();
    };
    const Robot& behind =
        *std::min_element(robots_.begin(), robots_.end(),
                          [&](const Robot& a, const Robot& b) { return rank(a) < rank(b); });
    ExplorerStatus team = robots_[0].status;
    team.state = behind.status.state;
    team.message = behind.name + ": " + behind.status.message;
    team.has_goal = false;
    team.goals_sent = team.goals_succeeded = team.goals_aborted = team.goals_preempted =
        team.goals_no_progress = 0;
    for (const Robot& r : robots_) {
      team.goals_sent += r.status.goals_sent;
      team.goals_succeeded += r.status.goals_succeeded;
      team.goals_aborted += r.status.goals_aborted;
      team.goals_preempted += r.status.goals_preempted;
      team.goals_no_progress += r.status.goals_no_progress;
      team.elapsed = std::max(team.elapsed, r.status.elapsed);
    }
    team_status_pub_.publish(team);
  }

  visualization_msgs::Marker marker(const std::string& ns, int type, float r, float g, float b,
                                    double scale) const {
    visualization_msgs::Marker m;
    m.header.frame_id = options_.map_frame;
    m.header.stamp = ros::Time::now();
    m.ns = ns;
    m.id = 0;
    m.type = type;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.orientation.w = 1.0;
    m.scale.x = m.scale.y = m.scale.z = scale;
    m.color.r = r;
    m.color.g = g;
    m.color.b = b;
    m.color.a = 1.0f;
    return m;
  }

  static void addPoints(visualization_msgs::Marker& m,
                        const std::vector<ExplorerCore::Point>& points) {
    for (const auto& p : points) {
      geometry_msgs::Point q;
      q.x = p.x;
      q.y = p.y;
      m.points.push_back(q);
    }
  }

  void publishMarkers(int i) {
    using visualization_msgs::Marker;
    const Robot& r = robots_[std::size_t(i)];
    const auto picture = core_->picture(i);
    visualization_msgs::MarkerArray array;
    auto gvd = marker("gvd", Marker::POINTS, 0.2f, 0.4f, 1.0f, 0.05);
    addPoints(gvd, picture.gvd);
    auto local = marker("frontiers_local", Marker::SPHERE_LIST, 0.1f, 0.8f, 0.1f, 0.25);
    addPoints(local, picture.local_frontiers);
    auto global = marker("frontiers_global", Marker::SPHERE_LIST, 1.0f, 0.6f, 0.0f, 0.25);
    addPoints(global, picture.global_frontiers);
    auto tour = marker("tour", Marker::LINE_STRIP, 0.8f, 0.2f, 0.8f, 0.04);
    addPoints(tour, picture.tour);
    auto goal = marker("goal", Marker::SPHERE, 1.0f, 0.1f, 0.1f, 0.35);
    goal.pose = toPoseMsg(r.goal);
    if (!r.status.has_goal) goal.action = Marker::DELETE;
    auto robot = marker("robot", Marker::ARROW, 0.1f, 0.4f, 1.0f, 0.08);
    robot.pose = toPoseMsg(r.pose);
    robot.scale.x = 0.4;
    for (auto* m : {&gvd, &local, &global, &tour, &goal, &robot}) array.markers.push_back(*m);
    r.markers_pub.publish(array);
  }

  ros::NodeHandle nh_, pnh_;
  NodeOptions options_;
  bool running_ = true;
  std::unique_ptr<ExplorerCore> core_;
  tf2_ros::Buffer tf_;
  tf2_ros::TransformListener tf_listener_;
  std::vector<Robot> robots_;
  ros::Publisher team_status_pub_;
  ros::Subscriber map_sub_, update_sub_;
  std::vector<ros::ServiceServer> services_;
  ros::Timer timer_;

  bool started_ = false;
  double start_time_ = 0.0;
};

}  // namespace
}  // namespace gvdx_ros

int main(int argc, char** argv) {
  ros::init(argc, argv, "explorer");
  // The handles outlive the node: when the last one goes, ROS shuts down, and with it the
  // logging that has to report why the node could not start.
  ros::NodeHandle nh, pnh("~");
  try {
    gvdx_ros::ExplorerNode node(nh, pnh, gvdx_ros::NodeOptions(gvdx_ros::NodeParams(pnh)));
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("gvdx explorer: %s", e.what());
    return 2;
  }
  return 0;
}
