#include "gvdx/ros2/map_gate.h"

#include <algorithm>
#include <cmath>

#include "gvdx/ros2/frames.h"

namespace gvdx {
namespace {

// Resolutions a robot map has (1 mm to 10 m cells); origins within 1000 km of the map frame.
constexpr double kMinResolution_m = 1e-3, kMaxResolution_m = 10.0, kMaxOrigin_m = 1e6;
// How far off a whole number of cells a grown map's origin may be (float resolution rounding).
constexpr double kCellAlignment = 1e-3;

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

std::optional<std::string> MapGate::checkAlone(const MapHeader& m, std::size_t data_size) const {
  if (m.frame_id != frame_id_)
    return "frame '" + m.frame_id + "', not the map frame '" + frame_id_ + "'";
  if (m.width == 0 || m.height == 0)
    return "empty map (" + num(m.width) + " x " + num(m.height) + " cells)";
  const std::uint64_t cells = std::uint64_t(m.width) * m.height;
  if (cells > max_cells_) {
    return num(double(cells)) + " cells, over ros2.max_map_cells (" + num(double(max_cells_)) + ")";
  }
  if (cells != data_size) {
    return "data has " + num(double(data_size)) + " cells, width * height = " + num(double(cells));
  }
  if (!(m.resolution_m >= kMinResolution_m && m.resolution_m <= kMaxResolution_m)) {
    return "resolution " + num(m.resolution_m) + " m outside [0.001, 10] m";
  }
  for (double v : {m.origin_x_m, m.origin_y_m, m.origin_z_m}) {
    if (!(std::abs(v) <= kMaxOrigin_m))
      return "origin coordinate " + num(v) + " m is not finite or absurd";
  }
  const double yaw = yawOfQuaternion(m.qx, m.qy, m.qz, m.qw);
  if (!std::isfinite(yaw) || std::abs(m.qx) + std::abs(m.qy) > 1e-6 || std::abs(yaw) > 1e-6) {
    return "rotated origin (gvdx maps are axis-aligned)";
  }
  return std::nullopt;
}

std::optional<std::string> MapGate::checkAgainstLast(const MapHeader& m) const {
  const MapHeader& l = *last_;
  if (std::abs(m.resolution_m - l.resolution_m) > 1e-6 * l.resolution_m) {
    return "resolution changed from " + num(l.resolution_m) + " to " + num(m.resolution_m) + " m";
  }
  const double dx = (l.origin_x_m - m.origin_x_m) / m.resolution_m;
  const double dy = (l.origin_y_m - m.origin_y_m) / m.resolution_m;
  if (std::abs(dx - std::round(dx)) > kCellAlignment ||
      std::abs(dy - std::round(dy)) > kCellAlignment) {
    return "origin moved by a fraction of a cell (" + num(dx) + ", " + num(dy) + " cells)";
  }
  // The last map's cells [dx, dx + width) x [dy, dy + height) in the new one's.
  const double x0 = std::round(dx), y0 = std::round(dy);
  if (x0 < 0 || y0 < 0 || x0 + l.width > m.width || y0 + l.height > m.height) {
    return "the map shrank or moved: " + num(m.width) + " x " + num(m.height) +
           " cells no longer cover the last map (" + num(l.width) + " x " + num(l.height) +
           " cells at offset " + num(x0) + ", " + num(y0) + ")";
  }
  return std::nullopt;
}

std::optional<std::string> MapGate::check(const MapHeader& m,
                                          const std::vector<std::int8_t>& data) {
  if (auto why = checkAlone(m, data.size())) return why;
  const auto bad =
      std::find_if(data.begin(), data.end(), [](std::int8_t v) { return v < -1 || v > 100; });
  if (bad != data.end()) return "cell value " + num(*bad) + " outside -1..100";
  if (last_) {
    if (auto why = checkAgainstLast(m)) return why;
  }
  last_ = m;
  return std::nullopt;
}

}  // namespace gvdx
