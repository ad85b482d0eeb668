#pragma once
// ROS 2 messages (the C types idlc generates from ros2/idl) to and from gvdx's types. Incoming
// messages are read field by field into plain values that the checks in gvdx/ros2 judge;
// outgoing ones are built in owners that keep every string and buffer the C message points to.

#include <deque>
#include <string>
#include <variant>
#include <vector>

#include "action_msgs.h"
#include "geometry_msgs.h"
#include "gvdx/ros2/frames.h"
#include "gvdx/ros2/goal_tracker.h"
#include "gvdx/ros2/map_gate.h"
#include "gvdx/ros2/messages.h"
#include "gvdx_ros/bridge.h"
#include "nav_msgs.h"
#include "rosgraph_msgs.h"
#include "sensor_msgs.h"
#include "tf2_msgs.h"
#include "visualization_msgs.h"

namespace gvdx_ros2 {

using TimeMsg = builtin_interfaces_msg_dds__Time_;
TimeMsg timeOf(double seconds);
double secondsOf(const TimeMsg& t);

gvdx::MapHeader mapHeaderOf(const nav_msgs_msg_dds__OccupancyGrid_& m);
/// The grid of a map that passed the MapGate.
gvdx_ros::Grid gridOf(const nav_msgs_msg_dds__OccupancyGrid_& m);
std::vector<std::int8_t> cellsOf(const nav_msgs_msg_dds__OccupancyGrid_& m);
std::vector<gvdx::FrameTransform> transformsOf(const tf2_msgs_msg_dds__TFMessage_& m);
std::vector<gvdx::GoalStatusEntry> goalStatusOf(const action_msgs_msg_dds__GoalStatusArray_& m);

/// A PoseStamped read: its frame and planar pose; an error for a non-finite or non-unit pose.
struct StampedPose {
  std::string frame;
  gvdx_ros::Pose pose;
};
std::variant<StampedPose, std::string> stampedPoseOf(const geometry_msgs_msg_dds__PoseStamped_& m);

geometry_msgs_msg_dds__Pose_ poseMsg(const gvdx_ros::Pose& p);

/// Keeps the strings an outgoing message points to (stable addresses).
class Strings {
 public:
  Strings() = default;
  Strings(Strings&&) = default;
  Strings(const Strings&) = delete;  // a copy's messages would point into the original
  char* keep(std::string s) { return strings_.emplace_back(std::move(s)).data(); }

 private:
  std::deque<std::string> strings_;
};

class PoseStampedOut {
 public:
  PoseStampedOut(const std::string& frame, double stamp_s, const gvdx_ros::Pose& pose);
  const geometry_msgs_msg_dds__PoseStamped_& msg() const { return msg_; }

 private:
  Strings strings_;
  geometry_msgs_msg_dds__PoseStamped_ msg_{};
};

class PathOut {
 public:
  PathOut(const std::string& frame, double stamp_s, const std::vector<gvdx_ros::Pose>& poses);
  const nav_msgs_msg_dds__Path_& msg() const { return msg_; }

 private:
  Strings strings_;
  std::vector<geometry_msgs_msg_dds__PoseStamped_> poses_;
  nav_msgs_msg_dds__Path_ msg_{};
};

/// visualization_msgs/MarkerArray, one marker per add().
class MarkerArrayOut {
 public:
  MarkerArrayOut(std::string frame, double stamp_s) : frame_(std::move(frame)), stamp_s_(stamp_s) {}
  void add(const gvdx::MarkerSpec& spec);
  /// The message (valid until the next add()).
  const visualization_msgs_msg_dds__MarkerArray_& msg();

 private:
  std::string frame_;
  double stamp_s_;
  Strings strings_;
  std::deque<std::vector<geometry_msgs_msg_dds__Point_>> points_;
  std::vector<visualization_msgs_msg_dds__Marker_> markers_;
  visualization_msgs_msg_dds__MarkerArray_ msg_{};
};

class OccupancyGridOut {
 public:
  OccupancyGridOut(const std::string& frame, double stamp_s, const gvdx_ros::Grid& grid);
  const nav_msgs_msg_dds__OccupancyGrid_& msg() const { return msg_; }

 private:
  Strings strings_;
  std::vector<std::int8_t> data_;
  nav_msgs_msg_dds__OccupancyGrid_ msg_{};
};

class TfOut {
 public:
  void add(const std::string& parent, const std::string& child, double stamp_s,
           const gvdx_ros::Pose& pose);
  const tf2_msgs_msg_dds__TFMessage_& msg();

 private:
  Strings strings_;
  std::vector<geometry_msgs_msg_dds__TransformStamped_> transforms_;
  tf2_msgs_msg_dds__TFMessage_ msg_{};
};

class GoalStatusArrayOut {
 public:
  explicit GoalStatusArrayOut(const std::vector<gvdx::GoalStatusEntry>& entries);
  const action_msgs_msg_dds__GoalStatusArray_& msg() const { return msg_; }

 private:
  std::vector<action_msgs_msg_dds__GoalStatus_> status_;
  action_msgs_msg_dds__GoalStatusArray_ msg_{};
};

}  // namespace gvdx_ros2
