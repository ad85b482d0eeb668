#pragma once
// Small constructed ground-truth maps for simulator and explorer tests.

#include <random>
#include <string>
#include <vector>

#include "gvdx/frontier/wavefront.h"
#include "gvdx/grid/occupancy_grid.h"

namespace gvdx::testing {

/// A gtest parameter name for a method name: "gvd-paper" becomes "gvd_paper".
struct MethodTestName {
  template <class ParamInfo>
  std::string operator()(const ParamInfo& info) const {
    std::string name = info.param;
    for (char& ch : name)
      if (ch == '-') ch = '_';
    return name;
  }
};

/// A map from rows of text, top row first (as an image): '#' occupied, '.' free, '?' unknown.
inline OccupancyGrid mapFromText(const std::vector<std::string>& rows, double resolution = 0.1) {
  const int h = int(rows.size()), w = int(rows.front().size());
  OccupancyGrid map(GridGeometry(w, h, resolution));
  for (int r = 0; r < h; ++r)
    for (int x = 0; x < w; ++x) {
      const char ch = rows[std::size_t(r)][std::size_t(x)];
      map.at({x, h - 1 - r}) = ch == '#' ? kOccupied : (ch == '.' ? kFree : kUnknown);
    }
  return map;
}

/// A closed rectangle of free space with walls of one cell, plus optional interior walls given
/// as boxes of cells (x0, y0, x1, y1 half-open).
inline OccupancyGrid boxWorld(int w, int h, const std::vector<CellBox>& walls = {},
                              double resolution = 0.1) {
  OccupancyGrid map(GridGeometry(w, h, resolution), kFree);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (x == 0 || y == 0 || x == w - 1 || y == h - 1) map.at({x, y}) = kOccupied;
  for (const CellBox& b : walls)
    for (int y = b.y0; y < b.y1; ++y)
      for (int x = b.x0; x < b.x1; ++x) map.at({x, y}) = kOccupied;
  return map;
}

/// Two 5 x 10 m rooms side by side joined by a 1 m door: 100 x 100 cells at 0.1 m.
inline OccupancyGrid twoRooms() {
  return boxWorld(100, 100, {{49, 0, 51, 45}, {49, 55, 51, 100}});
}

/// Three 3 x 3 m rooms in a row, each wall (0.2 m thick) pierced by one 1 m door, the doors at
/// opposite ends so the robot must zig-zag: 92 x 32 cells at 0.1 m.
inline OccupancyGrid roomsWithDoors() {
  return boxWorld(92, 32, {{30, 0, 32, 20}, {60, 11, 62, 32}});
}

/// A 4 x 3 m room opening into a 1.2 m corridor that runs 5 m east and ends blind, with a 1.5 m
/// dead-end spur going north half way: 92 x 50 cells at 0.1 m.
inline OccupancyGrid corridorWithDeadEnd() {
  return boxWorld(92, 50,
                  {
                      {40, 0, 42, 14},   // room's east wall, below the corridor mouth
                      {40, 26, 42, 50},  // room's east wall, above it
                      {42, 0, 92, 14},   // solid below the corridor
                      {42, 26, 62, 50},  // solid above the corridor, west of the spur
                      {74, 26, 92, 50},  // solid above the corridor, east of the spur
                      {62, 41, 74, 50},  // the spur's blind end
                  });
}

/// A 6 x 5 m hall with six 0.4 m square pillars in two rows: 62 x 52 cells at 0.1 m.
inline OccupancyGrid hallWithPillars() {
  std::vector<CellBox> pillars;
  for (int row : {16, 32})
    for (int col : {14, 29, 44}) pillars.push_back({col, row, col + 4, row + 4});
  return boxWorld(62, 52, pillars);
}

/// A partly explored map (width_cells x 60 cells at 0.1 m): the robot's room, known, above a
/// wall 2 cells thick (rows 30 and 31) with a slot 2 cells wide at each x of slot_x (x and x + 1,
/// the 0.2 m door of soak plan 462); below it unknown space, but for what a look down through
/// each slot mapped: seen_rows rows below the wall, the slot's width (a strip) or, with cone,
/// one cell wider on each side every 4 rows. slots_open false closes the slots.
inline OccupancyGrid roomAboveSlots(int width_cells, const std::vector<int>& slot_x,
                                    bool slots_open = true, int seen_rows = 10, bool cone = false) {
  OccupancyGrid map(GridGeometry(width_cells, 60, 0.1), kUnknown);
  const auto inSlot = [&](int x) {
    for (int s : slot_x)
      if (x == s || x == s + 1) return true;
    return false;
  };
  for (int y = 30; y < 60; ++y)
    for (int x = 0; x < width_cells; ++x) {
      const bool border = x == 0 || x == width_cells - 1 || y == 59;
      const bool wall = y <= 31 && !(slots_open && inSlot(x));
      map.at({x, y}) = border || wall ? kOccupied : kFree;
    }
  for (int s : slot_x)
    for (int y = 30 - seen_rows; y < 30; ++y) {
      const int widen = cone ? (30 - y) / 4 : 0;
      for (int x = s - widen; x <= s + 1 + widen; ++x) map.at({x, y}) = kFree;
    }
  return map;
}

/// roomAboveSlots for a 6 m wide room with one slot at x = 2.9 m.
inline OccupancyGrid roomAboveASlot(bool slot_open = true) {
  return roomAboveSlots(60, {29}, slot_open);
}

/// A w x h map (0.1 m cells) of cells drawn at random (seeded): free with probability
/// free_share, occupied with occupied_share, else unknown.
inline OccupancyGrid scatteredCells(int w, int h, unsigned seed, double free_share,
                                    double occupied_share) {
  OccupancyGrid map(GridGeometry(w, h, 0.1));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::int8_t& v : map.data()) {
    const double r = u(rng);
    v = r < free_share ? kFree : (r < free_share + occupied_share ? kOccupied : kUnknown);
  }
  return map;
}

/// Every frontier cell of map (WavefrontFrontierDetector::isFrontierCell), in index order.
inline std::vector<Cell> frontierCells(const OccupancyGrid& map) {
  std::vector<Cell> cells;
  const GridGeometry& g = map.geometry();
  for (std::size_t i = 0; i < g.cellCount(); ++i)
    if (WavefrontFrontierDetector::isFrontierCell(map, g.cellAt(i))) cells.push_back(g.cellAt(i));
  return cells;
}

}  // namespace gvdx::testing
