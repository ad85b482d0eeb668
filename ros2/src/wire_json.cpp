#include "wire_json.h"

namespace gvdx_ros2::wire {
namespace {

using nlohmann::json;

template <class Seq, class F>
json array(const Seq& s, F&& f) {
  json a = json::array();
  for (std::uint32_t i = 0; i < s._length; ++i) a.push_back(f(s._buffer[i]));
  return a;
}
template <class Seq>
json numbers(const Seq& s) {
  return array(s, [](auto v) { return v; });
}
json text(const char* s) {
  return s == nullptr ? "" : s;
}
json time(const TimeMsg& t) {
  return {{"sec", t.sec}, {"nanosec", t.nanosec}};
}
json header(const std_msgs_msg_dds__Header_& h) {
  return {{"stamp", time(h.stamp)}, {"frame_id", text(h.frame_id)}};
}
json xyz(const geometry_msgs_msg_dds__Point_& p) {
  return {{"x", p.x}, {"y", p.y}, {"z", p.z}};
}
json xyz(const geometry_msgs_msg_dds__Vector3_& p) {
  return {{"x", p.x}, {"y", p.y}, {"z", p.z}};
}
json quaternion(const geometry_msgs_msg_dds__Quaternion_& q) {
  return {{"x", q.x}, {"y", q.y}, {"z", q.z}, {"w", q.w}};
}
json pose(const geometry_msgs_msg_dds__Pose_& p) {
  return {{"position", xyz(p.position)}, {"orientation", quaternion(p.orientation)}};
}
json color(const std_msgs_msg_dds__ColorRGBA_& c) {
  return {{"r", c.r}, {"g", c.g}, {"b", c.b}, {"a", c.a}};
}

json marker(const visualization_msgs_msg_dds__Marker_& m) {
  return {{"header", header(m.header)},
          {"ns", text(m.ns)},
          {"id", m.id},
          {"type", m.type},
          {"action", m.action},
          {"pose", pose(m.pose)},
          {"scale", xyz(m.scale)},
          {"color", color(m.color)},
          {"lifetime", {{"sec", m.lifetime.sec}, {"nanosec", m.lifetime.nanosec}}},
          {"frame_locked", m.frame_locked},
          {"points", array(m.points, [](const auto& p) { return xyz(p); })},
          {"colors", array(m.colors, [](const auto& c) { return color(c); })},
          {"texture_resource", text(m.texture_resource)},
          {"texture",
           {{"header", header(m.texture.header)},
            {"format", text(m.texture.format)},
            {"data", numbers(m.texture.data)}}},
          {"uv_coordinates", array(m.uv_coordinates,
                                   [](const auto& uv) {
                                     return json{{"u", uv.u}, {"v", uv.v}};
                                   })},
          {"text", text(m.text)},
          {"mesh_resource", text(m.mesh_resource)},
          {"mesh_file",
           {{"filename", text(m.mesh_file.filename)}, {"data", numbers(m.mesh_file.data)}}},
          {"mesh_use_embedded_materials", m.mesh_use_embedded_materials}};
}

}  // namespace

json toJson(const geometry_msgs_msg_dds__PoseStamped_& m) {
  return {{"header", header(m.header)}, {"pose", pose(m.pose)}};
}

json toJson(const nav_msgs_msg_dds__Path_& m) {
  return {{"header", header(m.header)},
          {"poses", array(m.poses, [](const auto& p) { return toJson(p); })}};
}

json toJson(const nav_msgs_msg_dds__OccupancyGrid_& m) {
  const auto& i = m.info;
  return {{"header", header(m.header)},
          {"info",
           {{"map_load_time", time(i.map_load_time)},
            {"resolution", i.resolution},
            {"width", i.width},
            {"height", i.height},
            {"origin", pose(i.origin)}}},
          {"data", numbers(m.data)}};
}

json toJson(const tf2_msgs_msg_dds__TFMessage_& m) {
  return {{"transforms", array(m.transforms, [](const auto& t) {
             return json{{"header", header(t.header)},
                         {"child_frame_id", text(t.child_frame_id)},
                         {"transform",
                          {{"translation", xyz(t.transform.translation)},
                           {"rotation", quaternion(t.transform.rotation)}}}};
           })}};
}

json toJson(const action_msgs_msg_dds__GoalStatusArray_& m) {
  return {{"status_list", array(m.status_list, [](const auto& s) {
             json uuid = json::array();
             for (auto b : s.goal_info.goal_id.uuid) uuid.push_back(b);
             return json{
                 {"goal_info", {{"goal_id", {{"uuid", uuid}}}, {"stamp", time(s.goal_info.stamp)}}},
                 {"status", s.status}};
           })}};
}

json toJson(const visualization_msgs_msg_dds__MarkerArray_& m) {
  return {{"markers", array(m.markers, [](const auto& k) { return marker(k); })}};
}

json toJson(const rosgraph_msgs_msg_dds__Clock_& m) {
  return {{"clock", time(m.clock)}};
}

}  // namespace gvdx_ros2::wire
