#pragma once
// Small constructed ground-truth maps for simulator and explorer tests.

#include <string>
#include <vector>

#include "gvdx/grid/occupancy_grid.h"

namespace gvdx::testing {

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

/// A partly explored map (60 x 60 cells at 0.1 m): the robot's room, known, above a wall 2 cells
/// thick (rows 30 and 31) with a slot 2 cells wide (x = 29 and 30, the 0.2 m door of soak plan
/// 462); below it unknown space, but for the strip straight below the slot, 1 m deep, that a look
/// down through the slot mapped. slot_open false closes the slot.
inline OccupancyGrid roomAboveASlot(bool slot_open = true) {
  OccupancyGrid map(GridGeometry(60, 60, 0.1), kUnknown);
  for (int y = 30; y < 60; ++y)
    for (int x = 0; x < 60; ++x) {
      const bool border = x == 0 || x == 59 || y == 59;
      const bool wall = y <= 31 && !(slot_open && (x == 29 || x == 30));
      map.at({x, y}) = border || wall ? kOccupied : kFree;
    }
  for (int y = 20; y < 30; ++y)
    for (int x = 29; x <= 30; ++x) map.at({x, y}) = kFree;
  return map;
}

}  // namespace gvdx::testing
