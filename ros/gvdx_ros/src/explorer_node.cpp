// gvdx explorer node: drives any move_base robot to explore. Subscribes map (latched
// nav_msgs/OccupancyGrid) and map_updates (map_msgs/OccupancyGridUpdate), reads the robot pose
// from tf (map_frame -> base_frame), asks a gvdx Explorer (method by ~method) for goals and sends
// them to move_base. Publishes ~status (gvdx_ros/ExplorerStatus, latched) and ~markers
// (visualization_msgs/MarkerArray); services ~start, ~stop, ~resume (std_srvs/Trigger).
//
// move_base outcomes: SUCCEEDED -> goal reached; ABORTED or REJECTED -> goal failed (the
// explorer blacklists it); PREEMPTED or RECALLED by someone else -> a new decision, no blame;
// no progress for ~progress_timeout -> the goal is cancelled and counts as failed.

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

template <class T>
T param(const ros::NodeHandle& nh, const std::string& name, T fallback) {
  T value;
  return nh.getParam(name, value) ? value : fallback;
}

ExplorerCore::Options coreOptions(const ros::NodeHandle& pnh) {
  ExplorerCore::Options o;
  o.method = param<std::string>(pnh, "method", "gvd");
  o.seed = std::uint64_t(std::max(0, param(pnh, "seed", 1)));
  o.config = configFromParams(pnh);
  return o;
}

class ExplorerNode {
 public:
  ExplorerNode(ros::NodeHandle nh, ros::NodeHandle pnh)
      : nh_(nh),
        pnh_(pnh),
        method_(param<std::string>(pnh, "method", "gvd")),
        map_frame_(param<std::string>(pnh, "map_frame", "map")),
        base_frame_(param<std::string>(pnh, "base_frame", "base_link")),
        running_(param(pnh, "autostart", true)),
        return_to_start_(param(pnh, "return_to_start", false)),
        progress_timeout_(param(pnh, "progress_timeout", 30.0)),
        progress_min_(param(pnh, "progress_min", 0.1)),
        tf_timeout_(param(pnh, "tf_timeout", 2.0)),
        warmup_(param(pnh, "warmup", 1.5)),
        core_(ExplorerCore::create(coreOptions(pnh))),
        tf_listener_(tf_) {
    status_.method = method_;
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
    timer_ = nh_.createTimer(ros::Duration(1.0 / param(pnh, "rate", 4.0)),
                             [this](const ros::TimerEvent&) { tick(); });
    // Last: actionlib's client waits for a valid ROS time, which under simulated time comes
    // only once a clock runs (the sim starts its clock when the map above has a subscriber).
    move_base_ = std::make_unique<MoveBaseClient>(
        nh_, param<std::string>(pnh, "move_base_action", "move_base"), false);
    ROS_INFO("gvdx explorer: method %s, frames %s -> %s", method_.c_str(), map_frame_.c_str(),
             base_frame_.c_str());
  }

 private:
  double now() const { return ros::Time::now().toSec(); }

  void onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
    try {
      if (core_->setMap(fromMsg(*msg), pose_, now())) requested_ = true;
      if (maps_++ == 0) first_map_time_ = now();
    } catch (const BridgeInputError& e) {
      ROS_ERROR_THROTTLE(5.0, "gvdx explorer: ignoring map: %s", e.what());
    }
  }

  void onMapUpdate(const map_msgs::OccupancyGridUpdate::ConstPtr& u) {
    if (!core_->hasMap()) return;  // a full map is needed first; the latched map will come
    try {
      const Box box{u->x, u->y, u->x + int(u->width), u->y + int(u->height)};
      if (core_->updateMap(box, u->data, pose_, now())) requested_ = true;
    } catch (const BridgeInputError& e) {
      ROS_ERROR_THROTTLE(5.0, "gvdx explorer: ignoring map update: %s", e.what());
    }
  }

  bool onStart(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    cancelGoal();
    running_ = true;
    finished_ = returning_ = false;
    started_ = false;
    pending_ = ExplorerCore::Reason::kStart;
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
    if (!finished_) pending_ = ExplorerCore::Reason::kRequested;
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
      const auto t = tf_.lookupTransform(map_frame_, base_frame_, ros::Time(0));
      const double age = (ros::Time::now() - t.header.stamp).toSec();
      if (!t.header.stamp.isZero() && age > tf_timeout_) {
        tf_error_ = "the latest transform is " + fmt(age) + " s old";
        return std::nullopt;
      }
      return toPose(t.transform);
    } catch (const tf2::TransformException& e) {
      tf_error_ = e.what();
      return std::nullopt;
    }
  }

  void cancelGoal() {
    if (goal_active_) move_base_->cancelGoal();
    goal_active_ = false;
    status_.has_goal = false;
  }

  void sendGoal(const Pose& goal, bool has_yaw) {
    if (goal_active_) ++status_.goals_preempted;
    move_base_msgs::MoveBaseGoal g;
    g.target_pose.header.frame_id = map_frame_;
    g.target_pose.header.stamp = ros::Time::now();
    g.target_pose.pose = toPoseMsg(has_yaw ? goal : Pose{goal.x, goal.y, 0.0});
    if (!has_yaw) g.target_pose.pose.orientation = geometry_msgs::Quaternion();  // all zero: any
    move_base_->sendGoal(g);
    goal_ = goal;
    goal_active_ = true;
    has_previous_ = true;
    status_.has_goal = true;
    status_.goal = toPoseMsg(goal);
    ++status_.goals_sent;
    best_distance_ = std::hypot(goal.x - pose_.x, goal.y - pose_.y);
    last_progress_ = now();
  }

  // Watches the active goal; sets pending_ when it ended.
  void watchGoal() {
    if (!goal_active_) return;
    const auto state = move_base_->getState();
    if (state == SimpleClientGoalState::SUCCEEDED) {
      goal_active_ = false;
      ++status_.goals_succeeded;
      pending_ = ExplorerCore::Reason::kGoalReached;
    } else if (state == SimpleClientGoalState::ABORTED ||
               state == SimpleClientGoalState::REJECTED || state == SimpleClientGoalState::LOST) {
      goal_active_ = false;
      ++status_.goals_aborted;
      pending_ = ExplorerCore::Reason::kGoalFailed;
      ROS_INFO("gvdx explorer: move_base %s goal (%.2f, %.2f): %s", state.toString().c_str(),
               goal_.x, goal_.y, state.getText().c_str());
    } else if (state == SimpleClientGoalState::PREEMPTED ||
               state == SimpleClientGoalState::RECALLED) {
      goal_active_ = false;
      ++status_.goals_preempted;
      pending_ = ExplorerCore::Reason::kRequested;
    } else {
      const double d = std::hypot(goal_.x - pose_.x, goal_.y - pose_.y);
      if (d < best_distance_ - progress_min_) {
        best_distance_ = d;
        last_progress_ = now();
      } else if (now() - last_progress_ > progress_timeout_) {
        ROS_INFO("gvdx explorer: no progress towards (%.2f, %.2f) for %.0f s: giving it up",
                 goal_.x, goal_.y, progress_timeout_);
        cancelGoal();
        ++status_.goals_no_progress;
        pending_ = ExplorerCore::Reason::kGoalFailed;
      }
    }
    if (!goal_active_) status_.has_goal = false;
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
      setState(ExplorerStatus::WAITING_FOR_TF,
               "waiting for tf " + map_frame_ + " -> " + base_frame_ + ": " + tf_error_);
      return publishStatus();
    }
    pose_ = *pose;
    if (status_.state == ExplorerStatus::WAITING_FOR_TF) {
      last_progress_ = now();  // the time without a pose does not count against the goal
    }
    if (!move_base_->isServerConnected()) {
      setState(ExplorerStatus::WAITING_FOR_MOVE_BASE, "waiting for the move_base action server");
      return publishStatus();
    }
    if (!running_) {
      setState(ExplorerStatus::STOPPED, "stopped (call ~resume or ~start)");
      return publishAll();
    }
    if (!started_ && now() - first_map_time_ < warmup_) {
      // A map of one or two scans may not show free space yet (log-odds need several hits):
      // deciding on it could end the exploration before it began.
      setState(ExplorerStatus::WAITING_FOR_MAP, "warming up: letting the map fill in");
      return publishAll();
    }
    if (!started_) {
      started_ = true;
      start_time_ = now();
      start_pose_ = pose_;
      pending_ = ExplorerCore::Reason::kStart;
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
    if (requested_ && !pending_) pending_ = ExplorerCore::Reason::kRequested;
    requested_ = false;
    if (!pending_ && !goal_active_) pending_ = ExplorerCore::Reason::kGoalReached;
    if (pending_) decide(*pending_);
    publishAll();
  }

  void decide(ExplorerCore::Reason reason) {
    pending_.reset();
    const auto d = core_->decide(pose_, now(), reason, has_previous_, goal_);
    ++decisions_;
    using Kind = ExplorerCore::Decision::Kind;
    if (d.kind == Kind::kGoal) {
      sendGoal(d.goal, d.has_yaw);
      setState(ExplorerStatus::EXPLORING, "goal (" + fmt(d.goal.x) + ", " + fmt(d.goal.y) + ")" +
                                              (d.strategy.empty() ? "" : " by " + d.strategy));
    } else if (d.kind == Kind::kFinished) {
      cancelGoal();
      if (return_to_start_) {
        returning_ = true;
        sendGoal(start_pose_, true);
        setState(ExplorerStatus::RETURNING, "exploration finished, returning to the start");
      } else {
        finished_ = true;
        setState(ExplorerStatus::FINISHED, "exploration finished: nothing reachable is left");
      }
    }
    // kKeepGoal: the active goal stays; without one, the next tick asks again.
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
    status_.header.frame_id = map_frame_;
    status_.known_fraction = core_->knownFraction();
    status_pub_.publish(status_);
  }

  visualization_msgs::Marker marker(const std::string& ns, int type, float r, float g, float b,
                                    double scale) const {
    visualization_msgs::Marker m;
    m.header.frame_id = map_frame_;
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
  std::string method_, map_frame_, base_frame_;
  bool running_ = true, return_to_start_ = false;
  double progress_timeout_, progress_min_, tf_timeout_, warmup_;
  std::unique_ptr<ExplorerCore> core_;
  tf2_ros::Buffer tf_;
  tf2_ros::TransformListener tf_listener_;
  std::unique_ptr<MoveBaseClient> move_base_;
  ros::Publisher status_pub_, markers_pub_;
  ros::Subscriber map_sub_, update_sub_;
  std::vector<ros::ServiceServer> services_;
  ros::Timer timer_;

  bool started_ = false, finished_ = false, returning_ = false, requested_ = false;
  bool goal_active_ = false, has_previous_ = false;
  std::optional<ExplorerCore::Reason> pending_;
  Pose pose_, goal_, start_pose_;
  double first_map_time_ = 0.0, start_time_ = 0.0, best_distance_ = 0.0, last_progress_ = 0.0,
         next_markers_ = 0.0;
  long decisions_ = 0, maps_ = 0;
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
    gvdx_ros::ExplorerNode node(nh, pnh);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("gvdx explorer: %s", e.what());
    return 2;
  }
  return 0;
}
