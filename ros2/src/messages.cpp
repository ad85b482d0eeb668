#include "messages.h"

#include <cmath>

namespace gvdx_ros2 {
namespace {

// Sequences of outgoing messages point into vectors their owner keeps (never released by DDS).
template <class Seq, class T>
void point(Seq& seq, std::vector<T>& v) {
  seq._maximum = seq._length = std::uint32_t(v.size());
  seq._buffer = v.empty() ? nullptr : v.data();
  seq._release = false;
}

geometry_msgs_msg_dds__Quaternion_ quaternionOfYaw(double yaw) {
  return {0.0, 0.0, std::sin(yaw / 2.0), std::cos(yaw / 2.0)};
}

std::string textOf(const char* s) {
  return s == nullptr ? std::string() : std::string(s);
}

std_msgs_msg_dds__Header_ header(Strings& strings, const std::string& frame, double stamp_s) {
  return {timeOf(stamp_s), strings.keep(frame)};
}

}  // namespace

TimeMsg timeOf(double seconds) {
  const double whole = std::floor(seconds);
  std::uint32_t ns = std::uint32_t(std::llround((seconds - whole) * 1e9));
  std::int32_t sec = std::int32_t(whole);
  if (ns >= 1'000'000'000u) ns -= 1'000'000'000u, ++sec;
  return {sec, ns};
}

double secondsOf(const TimeMsg& t) {
  return double(t.sec) + double(t.nanosec) * 1e-9;
}

gvdx::MapHeader mapHeaderOf(const nav_msgs_msg_dds__OccupancyGrid_& m) {
  const auto& i = m.info;
  const auto& o = i.origin;
  return {i.width,         i.height,        double(i.resolution),     o.position.x,
          o.position.y,    o.position.z,    o.orientation.x,          o.orientation.y,
          o.orientation.z, o.orientation.w, textOf(m.header.frame_id)};
}

std::vector<std::int8_t> cellsOf(const nav_msgs_msg_dds__OccupancyGrid_& m) {
  return std::vector<std::int8_t>(m.data._buffer, m.data._buffer + m.data._length);
}

gvdx_ros::Grid gridOf(const nav_msgs_msg_dds__OccupancyGrid_& m) {
  gvdx_ros::Grid g;
  g.width = int(m.info.width);
  g.height = int(m.info.height);
  g.resolution = double(m.info.resolution);
  g.origin_x = m.info.origin.position.x;
  g.origin_y = m.info.origin.position.y;
  g.data = cellsOf(m);
  return g;
}

std::vector<gvdx::FrameTransform> transformsOf(const tf2_msgs_msg_dds__TFMessage_& m) {
  std::vector<gvdx::FrameTransform> out;
  for (std::uint32_t k = 0; k < m.transforms._length; ++k) {
    const auto& t = m.transforms._buffer[k];
    const auto& tr = t.transform.translation;
    const auto& q = t.transform.rotation;
    out.push_back({textOf(t.header.frame_id), textOf(t.child_frame_id), secondsOf(t.header.stamp),
                   tr.x, tr.y, tr.z, q.x, q.y, q.z, q.w});
  }
  return out;
}

std::vector<gvdx::GoalStatusEntry> goalStatusOf(const action_msgs_msg_dds__GoalStatusArray_& m) {
  std::vector<gvdx::GoalStatusEntry> out;
  for (std::uint32_t k = 0; k < m.status_list._length; ++k) {
    const auto& s = m.status_list._buffer[k];
    gvdx::GoalStatusEntry e;
    std::copy(std::begin(s.goal_info.goal_id.uuid), std::end(s.goal_info.goal_id.uuid),
              e.id.begin());
    e.stamp_s = secondsOf(s.goal_info.stamp);
    e.status = s.status;
    out.push_back(e);
  }
  return out;
}

std::variant<StampedPose, std::string> stampedPoseOf(const geometry_msgs_msg_dds__PoseStamped_& m) {
  const auto& p = m.pose.position;
  const auto& q = m.pose.orientation;
  for (double v : {p.x, p.y, p.z, q.x, q.y, q.z, q.w}) {
    if (!std::isfinite(v)) return std::string("a pose value is not finite");
  }
  const double norm = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  if (std::abs(norm - 1.0) > 0.01)
    return "orientation quaternion of length " + std::to_string(norm);
  return StampedPose{textOf(m.header.frame_id),
                     {p.x, p.y, gvdx::yawOfQuaternion(q.x, q.y, q.z, q.w)}};
}

geometry_msgs_msg_dds__Pose_ poseMsg(const gvdx_ros::Pose& p) {
  return {{p.x, p.y, 0.0}, quaternionOfYaw(p.yaw)};
}

PoseStampedOut::PoseStampedOut(const std::string& frame, double stamp_s,
                               const gvdx_ros::Pose& pose) {
  msg_.header = header(strings_, frame, stamp_s);
  msg_.pose = poseMsg(pose);
}

PathOut::PathOut(const std::string& frame, double stamp_s,
                 const std::vector<gvdx_ros::Pose>& poses) {
  msg_.header = header(strings_, frame, stamp_s);
  for (const auto& p : poses) poses_.push_back({msg_.header, poseMsg(p)});
  point(msg_.poses, poses_);
}

void MarkerArrayOut::add(const gvdx::MarkerSpec& spec) {
  visualization_msgs_msg_dds__Marker_ m{};
  m.header = header(strings_, frame_, stamp_s_);
  m.ns = strings_.keep(spec.ns);
  m.type = spec.type;
  m.action = spec.remove ? 2 : 0;  // DELETE or ADD
  m.pose = poseMsg({spec.pose.x, spec.pose.y, spec.pose.yaw});
  m.scale = {spec.scale, spec.scale, spec.scale};
  m.color = {spec.r, spec.g, spec.b, 1.0f};
  auto& pts = points_.emplace_back();
  for (const auto& p : spec.points) pts.push_back({p.x, p.y, 0.0});
  point(m.points, pts);
  char* empty = strings_.keep("");
  m.texture_resource = m.text = m.mesh_resource = m.mesh_file.filename = empty;
  m.texture.header = header(strings_, "", 0.0);
  m.texture.format = empty;
  markers_.push_back(m);
}

const visualization_msgs_msg_dds__MarkerArray_& MarkerArrayOut::msg() {
  point(msg_.markers, markers_);
  return msg_;
}

OccupancyGridOut::OccupancyGridOut(const std::string& frame, double stamp_s,
                                   const gvdx_ros::Grid& grid)
    : data_(grid.data) {
  msg_.header = header(strings_, frame, stamp_s);
  msg_.info.map_load_time = timeOf(stamp_s);
  msg_.info.resolution = float(grid.resolution);
  msg_.info.width = std::uint32_t(grid.width);
  msg_.info.height = std::uint32_t(grid.height);
  msg_.info.origin = poseMsg({grid.origin_x, grid.origin_y, 0.0});
  point(msg_.data, data_);
}

void TfOut::add(const std::string& parent, const std::string& child, double stamp_s,
                const gvdx_ros::Pose& pose) {
  geometry_msgs_msg_dds__TransformStamped_ t{};
  t.header = header(strings_, parent, stamp_s);
  t.child_frame_id = strings_.keep(child);
  t.transform.translation = {pose.x, pose.y, 0.0};
  t.transform.rotation = quaternionOfYaw(pose.yaw);
  transforms_.push_back(t);
}

const tf2_msgs_msg_dds__TFMessage_& TfOut::msg() {
  point(msg_.transforms, transforms_);
  return msg_;
}

GoalStatusArrayOut::GoalStatusArrayOut(const std::vector<gvdx::GoalStatusEntry>& entries) {
  for (const auto& e : entries) {
    action_msgs_msg_dds__GoalStatus_ s{};
    std::copy(e.id.begin(), e.id.end(), s.goal_info.goal_id.uuid);
    s.goal_info.stamp = timeOf(e.stamp_s);
    s.status = e.status;
    status_.push_back(s);
  }
  point(msg_.status_list, status_);
}

}  // namespace gvdx_ros2
