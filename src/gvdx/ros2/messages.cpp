#include "gvdx/ros2/messages.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "gvdx/common/error.h"
#include "gvdx/ros2/cdr.h"

namespace gvdx {
namespace {

// The .msg definitions (ROS 2 Humble and Jazzy agree on every field; Jazzy's Marker adds the
// constant ARROW_STRIP, left out here as gvdx never sends it), with package-qualified types.
const std::map<std::string, std::string>& definitions() {
  static const std::map<std::string, std::string> defs = {
      {"builtin_interfaces/msg/Time", "int32 sec\nuint32 nanosec\n"},
      {"builtin_interfaces/msg/Duration", "int32 sec\nuint32 nanosec\n"},
      {"std_msgs/msg/Header", "builtin_interfaces/msg/Time stamp\nstring frame_id\n"},
      {"std_msgs/msg/ColorRGBA", "float32 r\nfloat32 g\nfloat32 b\nfloat32 a\n"},
      {"geometry_msgs/msg/Point", "float64 x\nfloat64 y\nfloat64 z\n"},
      {"geometry_msgs/msg/Vector3", "float64 x\nfloat64 y\nfloat64 z\n"},
      {"geometry_msgs/msg/Quaternion", "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n"},
      {"geometry_msgs/msg/Pose",
       "geometry_msgs/msg/Point position\ngeometry_msgs/msg/Quaternion orientation\n"},
      {"geometry_msgs/msg/PoseStamped",
       "std_msgs/msg/Header header\ngeometry_msgs/msg/Pose pose\n"},
      {"geometry_msgs/msg/Transform",
       "geometry_msgs/msg/Vector3 translation\ngeometry_msgs/msg/Quaternion rotation\n"},
      {"geometry_msgs/msg/TransformStamped",
       "std_msgs/msg/Header header\nstring child_frame_id\ngeometry_msgs/msg/Transform "
       "transform\n"},
      {"tf2_msgs/msg/TFMessage", "geometry_msgs/msg/TransformStamped[] transforms\n"},
      {"nav_msgs/msg/MapMetaData",
       "builtin_interfaces/msg/Time map_load_time\nfloat32 resolution\nuint32 width\n"
       "uint32 height\ngeometry_msgs/msg/Pose origin\n"},
      {"nav_msgs/msg/OccupancyGrid",
       "std_msgs/msg/Header header\nnav_msgs/msg/MapMetaData info\nint8[] data\n"},
      {"sensor_msgs/msg/LaserScan",
       "std_msgs/msg/Header header\nfloat32 angle_min\nfloat32 angle_max\nfloat32 angle_increment\n"
       "float32 time_increment\nfloat32 scan_time\nfloat32 range_min\nfloat32 range_max\n"
       "float32[] ranges\nfloat32[] intensities\n"},
      {"sensor_msgs/msg/CompressedImage",
       "std_msgs/msg/Header header\nstring format\nuint8[] data\n"},
      {"visualization_msgs/msg/UVCoordinate", "float32 u\nfloat32 v\n"},
      {"visualization_msgs/msg/MeshFile", "string filename\nuint8[] data\n"},
      {"visualization_msgs/msg/Marker",
       "int32 ARROW=0\nint32 CUBE=1\nint32 SPHERE=2\nint32 CYLINDER=3\nint32 LINE_STRIP=4\n"
       "int32 LINE_LIST=5\nint32 CUBE_LIST=6\nint32 SPHERE_LIST=7\nint32 POINTS=8\n"
       "int32 TEXT_VIEW_FACING=9\nint32 MESH_RESOURCE=10\nint32 TRIANGLE_LIST=11\nint32 ADD=0\n"
       "int32 MODIFY=0\nint32 DELETE=2\nint32 DELETEALL=3\nstd_msgs/msg/Header header\nstring ns\n"
       "int32 id\nint32 type\nint32 action\ngeometry_msgs/msg/Pose pose\n"
       "geometry_msgs/msg/Vector3 scale\nstd_msgs/msg/ColorRGBA color\n"
       "builtin_interfaces/msg/Duration lifetime\nbool frame_locked\ngeometry_msgs/msg/Point[] "
       "points\n"
       "std_msgs/msg/ColorRGBA[] colors\nstring texture_resource\n"
       "sensor_msgs/msg/CompressedImage texture\nvisualization_msgs/msg/UVCoordinate[] "
       "uv_coordinates\n"
       "string text\nstring mesh_resource\nvisualization_msgs/msg/MeshFile mesh_file\n"
       "bool mesh_use_embedded_materials\n"},
      {"visualization_msgs/msg/MarkerArray", "visualization_msgs/msg/Marker[] markers\n"},
  };
  return defs;
}

// The message types a definition's fields use (their type token names a package).
std::vector<std::string> usedTypes(const std::string& text) {
  std::vector<std::string> out;
  for (std::size_t begin = 0; begin < text.size();) {
    const std::size_t end = text.find('\n', begin);
    std::string type = text.substr(begin, text.find(' ', begin) - begin);
    if (const auto bracket = type.find('['); bracket != std::string::npos) type.resize(bracket);
    if (type.find('/') != std::string::npos) out.push_back(type);
    begin = end + 1;
  }
  return out;
}

void time(CdrWriter& w, double stamp_s) {
  const double sec = std::floor(stamp_s);
  w.i32(std::int32_t(sec));
  w.u32(std::uint32_t(std::min(std::llround((stamp_s - sec) * 1e9), 999'999'999LL)));
}

void header(CdrWriter& w, const std::string& frame, double stamp_s) {
  time(w, stamp_s);
  w.string(frame);
}

void xyz(CdrWriter& w, double x, double y, double z) {
  w.f64(x);
  w.f64(y);
  w.f64(z);
}

// A planar pose: position, then the quaternion of a rotation by yaw about z.
void pose(CdrWriter& w, Pose2 p) {
  xyz(w, p.x, p.y, 0.0);
  xyz(w, 0.0, 0.0, std::sin(p.yaw / 2.0));
  w.f64(std::cos(p.yaw / 2.0));
}

void marker(CdrWriter& w, const std::string& frame, double stamp_s, const MarkerSpec& m) {
  header(w, frame, stamp_s);
  w.string(m.ns);
  w.i32(0);  // id
  w.i32(m.type);
  w.i32(m.remove ? 2 : 0);  // DELETE or ADD
  pose(w, m.pose);
  xyz(w, m.scale, m.scale, m.scale);
  for (float c : {m.r, m.g, m.b, 1.0f}) w.f32(c);
  w.i32(0);  // lifetime 0: forever
  w.u32(0);
  w.boolean(false);  // frame_locked
  w.sequenceLength(m.points.size());
  for (const auto& p : m.points) xyz(w, p.x, p.y, 0.0);
  w.sequenceLength(0);  // colors
  w.string("");         // texture_resource
  header(w, "", 0.0);   // texture: an empty CompressedImage
  w.string("");
  w.sequenceLength(0);
  w.sequenceLength(0);  // uv_coordinates
  w.string("");         // text
  w.string("");         // mesh_resource
  w.string("");         // mesh_file: filename, data
  w.sequenceLength(0);
  w.boolean(false);  // mesh_use_embedded_materials
}

}  // namespace

std::vector<MarkerSpec> explorationMarkers(const ExplorationPicture& p,
                                           const std::optional<Pose2>& goal, Pose2 robot) {
  return {
      {"gvd", 8, 0.2f, 0.4f, 1.0f, 0.05, p.gvd, {}, false},
      {"frontiers_local", 7, 0.1f, 0.8f, 0.1f, 0.25, p.local_frontiers, {}, false},
      {"frontiers_global", 7, 1.0f, 0.6f, 0.0f, 0.25, p.global_frontiers, {}, false},
      {"tour", 4, 0.8f, 0.2f, 0.8f, 0.04, p.tour, {}, false},
      {"goal", 2, 1.0f, 0.1f, 0.1f, 0.35, {}, goal.value_or(Pose2{}), !goal},
      {"robot", 0, 0.1f, 0.4f, 1.0f, 0.4, {}, robot, false},
  };
}

CdrBytes occupancyGridCdr(const OccupancyGrid& map, const std::string& frame, double stamp_s) {
  CdrWriter w;
  header(w, frame, stamp_s);
  time(w, stamp_s);  // map_load_time
  const GridGeometry& g = map.geometry();
  w.f32(float(g.resolution()));
  w.u32(std::uint32_t(map.width()));
  w.u32(std::uint32_t(map.height()));
  pose(w, {g.origin().x, g.origin().y, 0.0});
  w.sequenceLength(map.data().size());
  w.bytes(map.data().data(), map.data().size());
  return w.data();
}

CdrBytes transformCdr(const std::string& parent, const std::string& child, double stamp_s,
                      Pose2 p) {
  CdrWriter w;
  w.sequenceLength(1);
  header(w, parent, stamp_s);
  w.string(child);
  pose(w, p);  // translation and rotation have the layout of a Pose
  return w.data();
}

CdrBytes laserScanCdr(const LaserScan& scan, const std::string& frame, double stamp_s,
                      double scan_time_s) {
  CdrWriter w;
  header(w, frame, stamp_s);
  const double n = double(scan.ranges.size());
  const double angle_max = scan.angle_min + (n - 1.0) * scan.angle_increment;
  for (double v : {scan.angle_min, angle_max, scan.angle_increment, 0.0, scan_time_s,
                   scan.range_min, scan.range_max}) {
    w.f32(float(v));
  }
  w.sequenceLength(scan.ranges.size());
  for (float r : scan.ranges) w.f32(r);
  w.sequenceLength(0);  // intensities
  return w.data();
}

CdrBytes poseStampedCdr(const std::string& frame, double stamp_s, Pose2 p) {
  CdrWriter w;
  header(w, frame, stamp_s);
  pose(w, p);
  return w.data();
}

CdrBytes markerArrayCdr(const std::string& frame, double stamp_s,
                        const std::vector<MarkerSpec>& markers) {
  CdrWriter w;
  w.sequenceLength(markers.size());
  for (const auto& m : markers) marker(w, frame, stamp_s, m);
  return w.data();
}

std::string messageDefinition(const std::string& ros_type) {
  const auto& defs = definitions();
  if (!defs.count(ros_type)) throw InputError("no message definition of '" + ros_type + "'");
  std::string out = defs.at(ros_type);
  std::vector<std::string> done{ros_type}, todo = usedTypes(defs.at(ros_type));
  while (!todo.empty()) {
    const std::string t = todo.front();
    todo.erase(todo.begin());
    if (std::find(done.begin(), done.end(), t) != done.end()) continue;
    done.push_back(t);
    out += std::string(80, '=') + "\nMSG: " + t + "\n" + defs.at(t);
    for (auto& u : usedTypes(defs.at(t))) todo.push_back(u);
  }
  return out;
}

}  // namespace gvdx
