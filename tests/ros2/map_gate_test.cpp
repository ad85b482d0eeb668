#include "gvdx/ros2/map_gate.h"

#include <gtest/gtest.h>

#include <limits>

namespace gvdx {
namespace {

MapHeader header(std::uint32_t w, std::uint32_t h, double ox = 0.0, double oy = 0.0,
                 double res = 0.05) {
  MapHeader m;
  m.width = w;
  m.height = h;
  m.resolution_m = res;
  m.origin_x_m = ox;
  m.origin_y_m = oy;
  m.frame_id = "map";
  return m;
}

std::vector<std::int8_t> cells(const MapHeader& m) {
  return std::vector<std::int8_t>(std::size_t(m.width) * m.height, -1);
}

// The reason gate gives for m with data, or "" when it takes the map.
std::string verdict(MapGate& gate, const MapHeader& m, const std::vector<std::int8_t>& data) {
  return gate.check(m, data).value_or("");
}

TEST(MapGate, TakesAMapThatGrowsByWholeCells) {
  MapGate gate("map", 1000);
  EXPECT_EQ(verdict(gate, header(10, 10), cells(header(10, 10))), "");
  const MapHeader grown = header(14, 12, -0.2, -0.05);  // 4 cells left, 1 down
  EXPECT_EQ(verdict(gate, grown, cells(grown)), "");
}

TEST(MapGate, RejectsInconsistentAndAbsurdMaps) {
  MapGate gate("map", 1000);
  const MapHeader ok = header(10, 10);
  EXPECT_NE(verdict(gate, ok, std::vector<std::int8_t>(99, 0)).find("width * height"),
            std::string::npos);
  EXPECT_NE(verdict(gate, header(0, 10), {}).find("empty map"), std::string::npos);
  EXPECT_NE(verdict(gate, header(100000, 100000), {}).find("max_map_cells"), std::string::npos);
  EXPECT_NE(verdict(gate, header(10, 10, 0.0, 0.0, 0.0), cells(ok)).find("resolution"),
            std::string::npos);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(verdict(gate, header(10, 10, nan), cells(ok)).find("origin"), std::string::npos);
  MapHeader rotated = ok;
  rotated.qz = 0.5;
  rotated.qw = 0.8660254;
  EXPECT_NE(verdict(gate, rotated, cells(ok)).find("rotated"), std::string::npos);
  MapHeader other_frame = ok;
  other_frame.frame_id = "odom";
  EXPECT_NE(verdict(gate, other_frame, cells(ok)).find("not the map frame"), std::string::npos);
  auto bad_cells = cells(ok);
  bad_cells[5] = 101;
  EXPECT_NE(verdict(gate, ok, bad_cells).find("cell value 101"), std::string::npos);
}

TEST(MapGate, RejectsAMapThatShrinksMovesOrChangesResolution) {
  MapGate gate("map", 1000);
  ASSERT_EQ(verdict(gate, header(10, 10), cells(header(10, 10))), "");
  const MapHeader smaller = header(9, 10);
  EXPECT_NE(verdict(gate, smaller, cells(smaller)).find("shrank"), std::string::npos);
  const MapHeader moved =
      header(10, 10, 0.1, 0.0);  // two cells right: the last map's left column is cut off
  EXPECT_NE(verdict(gate, moved, cells(moved)).find("shrank or moved"), std::string::npos);
  const MapHeader fraction = header(12, 12, -0.02, 0.0);
  EXPECT_NE(verdict(gate, fraction, cells(fraction)).find("fraction of a cell"), std::string::npos);
  const MapHeader finer = header(20, 20, 0.0, 0.0, 0.025);
  EXPECT_NE(verdict(gate, finer, cells(finer)).find("resolution changed"), std::string::npos);
  // The rejected maps left the last good one in place: the same map again is fine.
  EXPECT_EQ(verdict(gate, header(10, 10), cells(header(10, 10))), "");
}

}  // namespace
}  // namespace gvdx
