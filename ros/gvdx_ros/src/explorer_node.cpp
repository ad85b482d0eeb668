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

class ExplorerNode {
 public:
  ExplorerNode(ros::NodeHandle nh, ros::NodeHandle pnh, const NodeOptions& options)
      : nh_(nh),
        pnh_(pnh),
        options_(options),
        running_(options.autostart),
        core_(ExplorerCore::create(options.core)),
        tf_listener_(tf_) {
    status_.method = options_.method;
    status_pub_ = pnh_.advertise<ExplorerStatus>("status", 1, /*latch=*/true);
    markers_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("markers", 1, /*latch=*/true);
    map_sub_ = nh_.subscribe("map", 1, &ExplorerNode::onMap, this);
    update_sub_ = nh_.subscribe("map_updates", 20, &ExplorerNode::onMapUpdate, this);
    services_.push_back(pnh_.advertiseService("start", &ExplorerNode::onStart, this));
    services_.push_back(pnh_.advertiseService("stop", &ExplorerNode::onStop, this));
    services_.push_back(pnh_.advertiseService("resume", &ExplorerNode::onResume, this));
    setState(ExplorerStatus::WAITING_FOR_MAP,
             "waiting for the first map on " + map_sub_.getTopic());
    publishStatus();
    timer_ = nh_.createTimer(ros::Duration(1.0 / options_.rate_hz),
                             [this](const ros::TimerEvent&) { tick(); });
    // Last: actionlib's client waits for a valid ROS time, which under simulated time comes
    // only once a clock runs (the sim starts its clock when the map above has a subscriber).
    move_base_ = std::make_unique<MoveBaseClient>(nh_, options_.move_base_action, false);
    ROS_INFO("gvdx explorer: method %s, frames %s -> %s", options_.method.c_str(),
             options_.map_frame.c_str(), options_.base_frame.c_str());
  }

 private:
  double now() const { return ros::Time::now().toSec(); }

  void onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
    try {
      core_->setMap(fromMsg(*msg), pose_, now());
    } catch (const BridgeInputError& e) {
      ROS_ERROR_THROTTLE(5.0, "gvdx explorer: ignoring map: %s", e.what());
    }
  }

  void onMapUpdate(const map_msgs::OccupancyGridUpdate::ConstPtr& u) {
    if (!core_->hasMap()) return;  // a full map is needed first; the latched map will come
    try {
      const Box box{u->x, u->y, u->x + int(u->width), u->y + int(u->height)};
      core_->updateMap(box, u->data, pose_, now());
    } catch (const BridgeInputError& e) {
      ROS_ERROR_THROTTLE(5.0, "gvdx explorer: ignoring map update: %s", e.what());
    }
  }

  bool onStart(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    cancelGoal();
    running_ = true;
    finished_ = returning_ = false;
    started_ = false;  // the next tick starts the decision loop afresh
    res.success = true;
    res.message = "exploration started";
    return true;
  }
  bool onStop(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    running_ = false;
    cancelGoal();
    setState(ExplorerStatus::STOPPED, "stopped by ~stop");
    publishStatus();
    res.success = true;
    res.message = "exploration stopped";
    return true;
  }
  bool onResume(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    running_ = true;
    if (!finished_) core_->request();
    res.success = true;
    res.message = finished_ ? "exploration already finished (call ~start to explore again)"
                            : "exploration resumed";
    return true;
  }

  // The latest robot pose; nothing when tf has none or only one older than ~tf_timeout (tf
  // keeps old transforms for seconds: without the age check a lost localisation would go
  // unnoticed and the explorer would plan from a stale pose).
  std::optional<Pose> robotPose() {
    try {
      const auto t = tf_.lookupTransform(options_.map_frame, options_.base_frame, ros::Time(0));
      const double age = (ros::Time::now() - t.header.stamp).toSec();
      if (!t.header.stamp.isZero() && age > options_.tf_timeout_s) {
        tf_error_ = "the latest transform is " + fmt(age) + " s old";
        return std::nullopt;
      }
      return toPose(t.transform);
    } catch (const tf2::TransformException& e) {
      tf_error_ = e.what();
      return std::nullopt;
    }
  }

  // Cancels the goal at move_base; the decision loop takes it as pre-empted.
  void cancelGoal() {
    if (goal_active_) {
      move_base_->cancelGoal();
      core_->goalEnded(ExplorerCore::Outcome::kPreempted);
    }
    goal_active_ = false;
    status_.has_goal = false;
  }

  void sendGoal(const Pose& goal, bool has_yaw) {
    if (goal_active_) ++status_.goals_preempted;
    move_base_msgs::MoveBaseGoal g;
    g.target_pose.header.frame_id = options_.map_frame;
    g.target_pose.header.stamp = ros::Time::now();
    g.target_pose.pose = toPoseMsg(has_yaw ? goal : Pose{goal.x, goal.y, 0.0});
    if (!has_yaw) g.target_pose.pose.orientation = geometry_msgs::Quaternion();  // all zero: any
    move_base_->sendGoal(g);
    goal_ = goal;
    goal_active_ = true;
    status_.has_goal = true;
    status_.goal = toPoseMsg(goal);
    ++status_.goals_sent;
    core_->watchProgress(goal, pose_, now());
  }

  // Watches the active goal and reports its end to the decision loop.
  void watchGoal() {
    if (!goal_active_) return;
    const auto state = move_base_->getState();
    if (state == SimpleClientGoalState::SUCCEEDED) {
      ++status_.goals_succeeded;
      endGoal(ExplorerCore::Outcome::kReached);
    } else if (state == SimpleClientGoalState::ABORTED ||
               state == SimpleClientGoalState::REJECTED || state == SimpleClientGoalState::LOST) {
      ++status_.goals_aborted;
      ROS_INFO("gvdx explorer: move_base %s goal (%.2f, %.2f): %s", state.toString().c_str(),
               goal_.x, goal_.y, state.getText().c_str());
      endGoal(ExplorerCore::Outcome::kFailed);
    } else if (state == SimpleClientGoalState::PREEMPTED ||
               state == SimpleClientGoalState::RECALLED) {
      ++status_.goals_preempted;
      endGoal(ExplorerCore::Outcome::kPreempted);
    } else if (core_->progressStalled(pose_, now())) {
      ROS_INFO("gvdx explorer: no progress towards (%.2f, %.2f) for %.0f s: giving it up", goal_.x,
               goal_.y, core_->progressTimeout());
      move_base_->cancelGoal();
      ++status_.goals_no_progress;
      endGoal(ExplorerCore::Outcome::kFailed);
    }
  }

  void endGoal(ExplorerCore::Outcome outcome) {
    goal_active_ = false;
    status_.has_goal = false;
    core_->goalEnded(outcome);
  }

  void tick() {
    if (!move_base_) return;
    if (!core_->hasMap()) {
      setState(ExplorerStatus::WAITING_FOR_MAP,
               "waiting for the first map on " + map_sub_.getTopic());
      return publishStatus();
    }
    const auto pose = robotPose();
    if (!pose) {
      setState(ExplorerStatus::WAITING_FOR_TF, "waiting for tf " + options_.map_frame + " -> " +
                                                   options_.base_frame + ": " + tf_error_);
      return publishStatus();
    }
    pose_ = *pose;
    if (status_.state == ExplorerStatus::WAITING_FOR_TF) {
      core_->restartProgressClock(now());  // the time without a pose does not count
    }
    if (!move_base_->isServerConnected()) {
      setState(ExplorerStatus::WAITING_FOR_MOVE_BASE, "waiting for the move_base action server");
      return publishStatus();
    }
    if (!running_) {
      setState(ExplorerStatus::STOPPED, "stopped (call ~resume or ~start)");
      return publishAll();
    }
    if (!started_) {
      started_ = true;
      start_time_ = now();
      start_pose_ = pose_;
      core_->start(now());
    }
    if (core_->warmingUp(now())) {
      setState(ExplorerStatus::WAITING_FOR_MAP, "warming up: letting the map fill in");
      return publishAll();
    }
    if (finished_) return publishAll();
    status_.elapsed = now() - start_time_;
    watchGoal();
    if (returning_) {
      if (!goal_active_) {
        returning_ = false;
        finished_ = true;
        setState(ExplorerStatus::FINISHED, "exploration finished, back at the start");
      }
      return publishAll();
    }
    if (const auto d = core_->poll(pose_, now())) act(*d);
    publishAll();
  }

  void act(const ExplorerCore::Decision& d) {
    using Kind = ExplorerCore::Decision::Kind;
    if (d.kind == Kind::kGoal) {
      sendGoal(d.goal, d.has_yaw);
      setState(ExplorerStatus::EXPLORING, "goal (" + fmt(d.goal.x) + ", " + fmt(d.goal.y) + ")" +
                                              (d.strategy.empty() ? "" : " by " + d.strategy));
    } else if (d.kind == Kind::kFinished) {
      cancelGoal();
      if (options_.return_to_start) {
        returning_ = true;
        sendGoal(start_pose_, true);
        setState(ExplorerStatus::RETURNING, "exploration finished, returning to the start");
      } else {
        finished_ = true;
        setState(ExplorerStatus::FINISHED, "exploration finished: nothing reachable is left");
      }
    }
    // kKeepGoal: the active goal stays; without one, the loop asks again after loop.idle_retry_s.
  }

  static std::string fmt(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", v);
    return buf;
  }

  void setState(const std::string& state, const std::string& message) {
    if (state != status_.state) ROS_INFO("gvdx explorer: %s: %s", state.c_str(), message.c_str());
    status_.state = state;
    status_.message = message;
  }

  void publishAll() {
    publishStatus();
    if (now() >= next_markers_) {
      next_markers_ = now() + 1.0;
      publishMarkers();
    }
  }

  void publishStatus() {
    status_.header.stamp = ros::Time::now();
    status_.header.frame_id = options_.map_frame;
    status_.known_fraction = core_->knownFraction();
    status_pub_.publish(status_);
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

  void publishMarkers() {
    using visualization_msgs::Marker;
    const auto picture = core_->picture();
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
    goal.pose = toPoseMsg(goal_);
    if (!status_.has_goal) goal.action = Marker::DELETE;
    auto robot = marker("robot", Marker::ARROW, 0.1f, 0.4f, 1.0f, 0.08);
    robot.pose = toPoseMsg(pose_);
    robot.scale.x = 0.4;
    for (auto* m : {&gvd, &local, &global, &tour, &goal, &robot}) array.markers.push_back(*m);
    markers_pub_.publish(array);
  }

  ros::NodeHandle nh_, pnh_;
  NodeOptions options_;
  bool running_ = true;
  std::unique_ptr<ExplorerCore> core_;
  tf2_ros::Buffer tf_;
  tf2_ros::TransformListener tf_listener_;
  std::unique_ptr<MoveBaseClient> move_base_;
  ros::Publisher status_pub_, markers_pub_;
  ros::Subscriber map_sub_, update_sub_;
  std::vector<ros::ServiceServer> services_;
  ros::Timer timer_;

  bool started_ = false, finished_ = false, returning_ = false, goal_active_ = false;
  Pose pose_, goal_, start_pose_;
  double start_time_ = 0.0, next_markers_ = 0.0;
  std::string tf_error_;
  ExplorerStatus status_;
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
