#pragma once
// The checks a map from the network passes before the explorer sees it (nav_msgs/OccupancyGrid
// from slam_toolbox, map_server or anyone on the robot's DDS domain). A map that fails one is
// dropped with the reason; the explorer keeps the last good one.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace gvdx {

/// The fields of an OccupancyGrid a check needs (data as received).
struct MapHeader {
  std::uint32_t width = 0, height = 0;
  double resolution_m = 0.0;
  double origin_x_m = 0.0, origin_y_m = 0.0, origin_z_m = 0.0;
  double qx = 0.0, qy = 0.0, qz = 0.0, qw = 1.0;  ///< origin orientation
  std::string frame_id;
};

class MapGate {
 public:
  MapGate(std::string frame_id, std::size_t max_cells)
      : frame_id_(std::move(frame_id)), max_cells_(max_cells) {}

  /// Nothing when the map may be used (and it becomes the one the next is compared with), else
  /// why not: a frame other than the map frame; zero, absurd (over max_cells) or inconsistent
  /// (data size != width * height) sizes; a resolution or origin that is not finite or out of
  /// range; a rotated origin (gvdx grids are axis-aligned); cell values outside -1..100; or,
  /// against the last accepted map, another resolution, an origin moved by a fraction of a
  /// cell, or an extent that no longer covers the last one (SLAM maps grow, never shrink).
  std::optional<std::string> check(const MapHeader& m, const std::vector<std::int8_t>& data);

 private:
  std::optional<std::string> checkAlone(const MapHeader& m, std::size_t data_size) const;
  std::optional<std::string> checkAgainstLast(const MapHeader& m) const;

  std::string frame_id_;
  std::size_t max_cells_;
  std::optional<MapHeader> last_;
};

}  // namespace gvdx
