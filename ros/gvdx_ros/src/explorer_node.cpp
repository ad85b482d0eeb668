// gvdx explorer node: drives any move_base robot to explore. Subscribes map (latched
// nav_msgs/OccupancyGrid) and map_updates (map_msgs/OccupancyGridUpdate), reads the robot pose
// from tf (map_frame -> base_frame), asks a gvdx Explorer (method by ~method) for goals and sends
// them to move_base. Publishes ~status (gvdx_ros/ExplorerStatus, latched) and ~markers
// (visualization_msgs/MarkerArray); services ~start, ~stop, ~resume (std_srvs/Trigger).

#include <actionlib/client/simple_action_client.h>
#include <map_msgs/OccupancyGridUpdate.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <memory>
#include <optional>
#include <string>

#include "gvdx_ros/ExplorerStatus.h"
#include "gvdx_ros/conversions.h"

namespace gvdx_ros {
namespace {

using MoveBaseClient = actionlib::SimpleActionClient<move_base_msgs::MoveBaseAction>;

template <class T>
T param(const ros::NodeHandle& nh, const std::string& name, T fallback) {
  T value;
  return nh.getParam(name, value) ? value : fallback;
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
        tf_listener_(tf_),
        move_base_(nh_, param<std::string>(pnh, "move_base_action", "move_base"), false) {
    status_.method = method_;
    status_pub_ = pnh_.advertise<ExplorerStatus>("status", 1, /*latch=*/true);
    markers_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("markers", 1, /*latch=*/true);
    map_sub_ = nh_.subscribe("map", 1, &ExplorerNode::onMap, this);
    update_sub_ = nh_.subscribe("map_updates", 10, &ExplorerNode::onMapUpdate, this);
    services_.push_back(pnh_.advertiseService("start", &ExplorerNode::onStart, this));
    services_.push_back(pnh_.advertiseService("stop", &ExplorerNode::onStop, this));
    services_.push_back(pnh_.advertiseService("resume", &ExplorerNode::onResume, this));
    setState(ExplorerStatus::WAITING_FOR_MAP,
             "waiting for the first map on " + map_sub_.getTopic());
    timer_ = nh_.createTimer(ros::Duration(1.0 / param(pnh, "rate", 2.0)),
                             [this](const ros::TimerEvent&) { tick(); });
    ROS_INFO("gvdx explorer: method %s, frames %s -> %s", method_.c_str(), map_frame_.c_str(),
             base_frame_.c_str());
  }

 private:
  void onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
    try {
      grid_ = fromMsg(*msg);
      map_stamp_ = msg->header.stamp;
    } catch (const BridgeInputError& e) {
      ROS_ERROR_THROTTLE(5.0, "gvdx explorer: ignoring map: %s", e.what());
    }
  }

  void onMapUpdate(const map_msgs::OccupancyGridUpdate::ConstPtr& msg) {
    if (!grid_) return;  // a full map is needed first; the latched map will come
    try {
      applyUpdate(*msg, *grid_);
      map_stamp_ = msg->header.stamp;
    } catch (const BridgeInputError& e) {
      ROS_ERROR_THROTTLE(5.0, "gvdx explorer: ignoring map update: %s", e.what());
    }
  }

  bool onStart(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    running_ = true;
    started_ = false;  // a fresh exploration: clears the explorer's memory
    res.success = true;
    res.message = "exploration started";
    return true;
  }
  bool onStop(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    running_ = false;
    if (status_.has_goal) move_base_.cancelGoal();
    status_.has_goal = false;
    setState(ExplorerStatus::STOPPED, "stopped by ~stop");
    res.success = true;
    res.message = "exploration stopped";
    return true;
  }
  bool onResume(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    running_ = true;
    res.success = true;
    res.message = "exploration resumed";
    return true;
  }

  std::optional<Pose> robotPose() {
    try {
      const auto t = tf_.lookupTransform(map_frame_, base_frame_, ros::Time(0));
      return toPose(t.transform);
    } catch (const tf2::TransformException& e) {
      tf_error_ = e.what();
      return std::nullopt;
    }
  }

  void tick() {
    if (!grid_) {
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
    if (!move_base_.isServerConnected()) {
      setState(ExplorerStatus::WAITING_FOR_MOVE_BASE, "waiting for the move_base action server");
      return publishStatus();
    }
    if (!running_) {
      setState(ExplorerStatus::STOPPED, status_.message);
      return publishStatus();
    }
    if (!started_) {
      started_ = true;
      start_time_ = ros::Time::now();
    }
    status_.elapsed = (ros::Time::now() - start_time_).toSec();
    // The core Explorer (src/gvdx/explore) is not wired yet: the node idles with its plumbing up.
    setState(ExplorerStatus::IDLE, "method '" + method_ + "' not available yet in this build");
    publishStatus();
    publishMarkers();
  }

  void setState(const std::string& state, const std::string& message) {
    if (state != status_.state) {
      ROS_INFO("gvdx explorer: %s (%s)", state.c_str(), message.c_str());
    }
    status_.state = state;
    status_.message = message;
  }

  void publishStatus() {
    status_.header.stamp = ros::Time::now();
    status_.header.frame_id = map_frame_;
    if (grid_ && !grid_->data.empty()) {
      std::size_t known = 0;
      for (auto v : grid_->data) known += v >= 0;
      status_.known_fraction = double(known) / double(grid_->data.size());
    }
    status_pub_.publish(status_);
  }

  void publishMarkers() {
    visualization_msgs::MarkerArray array;
    visualization_msgs::Marker robot;
    robot.header.frame_id = map_frame_;
    robot.header.stamp = ros::Time::now();
    robot.ns = "robot";
    robot.id = 0;
    robot.type = visualization_msgs::Marker::ARROW;
    robot.action = visualization_msgs::Marker::ADD;
    robot.pose = toPoseMsg(pose_);
    robot.scale.x = 0.4;
    robot.scale.y = robot.scale.z = 0.08;
    robot.color.r = 0.1f;
    robot.color.g = 0.4f;
    robot.color.b = 1.0f;
    robot.color.a = 1.0f;
    array.markers.push_back(robot);
    markers_pub_.publish(array);
  }

  ros::NodeHandle nh_, pnh_;
  std::string method_, map_frame_, base_frame_;
  bool running_ = true, started_ = false;
  tf2_ros::Buffer tf_;
  tf2_ros::TransformListener tf_listener_;
  MoveBaseClient move_base_;
  ros::Publisher status_pub_, markers_pub_;
  ros::Subscriber map_sub_, update_sub_;
  std::vector<ros::ServiceServer> services_;
  ros::Timer timer_;
  std::optional<Grid> grid_;
  ros::Time map_stamp_, start_time_;
  Pose pose_;
  std::string tf_error_;
  ExplorerStatus status_;
};

}  // namespace
}  // namespace gvdx_ros

int main(int argc, char** argv) {
  ros::init(argc, argv, "explorer");
  try {
    gvdx_ros::ExplorerNode node(ros::NodeHandle(), ros::NodeHandle("~"));
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("gvdx explorer: %s", e.what());
    return 2;
  }
  return 0;
}
