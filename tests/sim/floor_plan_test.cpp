// The cave, lab and grid floor-plan styles: seeded, one free region around a clear start, and the
// shapes each claims (tests/reliability/soak_test.cpp covers the older styles).

#include "gvdx/sim/floor_plan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "gvdx/common/error.h"
#include "gvdx/grid/cell_loops.h"
#include "gvdx/sim/world.h"

namespace gvdx {
namespace {

constexpr FloorPlanStyle kNewStyles[] = {FloorPlanStyle::kCave, FloorPlanStyle::kLab,
                                         FloorPlanStyle::kGrid};

FloorPlanOptions optionsFor(FloorPlanStyle style, double width_m, double height_m) {
  FloorPlanOptions o;
  o.style = style;
  o.width_m = width_m;
  o.height_m = height_m;
  return o;
}

// Free cells 4-connected to the start cell.
std::size_t freeCellsReachedFromStart(const FloorPlan& plan) {
  const GridGeometry& g = plan.grid.geometry();
  std::vector<std::uint8_t> seen(g.cellCount(), 0);
  std::vector<Cell> stack{g.cellOf(plan.start.position())};
  std::size_t reached = 0;
  if (plan.grid.at(stack.back()) != kFree) return 0;
  seen[g.index(stack.back())] = 1;
  while (!stack.empty()) {
    const Cell c = stack.back();
    stack.pop_back();
    ++reached;
    for (Cell d : {Cell{1, 0}, Cell{-1, 0}, Cell{0, 1}, Cell{0, -1}}) {
      const Cell n = c + d;
      if (!g.contains(n) || seen[g.index(n)] || plan.grid.at(n) != kFree) continue;
      seen[g.index(n)] = 1;
      stack.push_back(n);
    }
  }
  return reached;
}

std::size_t freeCells(const OccupancyGrid& grid) {
  return std::size_t(std::count(grid.data().begin(), grid.data().end(), kFree));
}

// The longest straight run of wall, in cells: free cells in a row (or column) each with rock on
// the same side, away from the outer wall's band.
int longestStraightWallCells(const OccupancyGrid& grid, int band_cells) {
  const int w = grid.width(), h = grid.height();
  auto wallAt = [&](Cell c, Cell side) {
    return grid.at(c) == kFree && grid.at(c + side) == kOccupied;
  };
  int longest = 0;
  for (Cell side : {Cell{0, 1}, Cell{0, -1}, Cell{1, 0}, Cell{-1, 0}}) {
    const bool along_x = side.x == 0;
    const int lines = along_x ? h : w, length = along_x ? w : h;
    for (int i = band_cells; i < lines - band_cells; ++i)
      for (int j = band_cells, run = 0; j < length - band_cells; ++j) {
        run = wallAt(along_x ? Cell{j, i} : Cell{i, j}, side) ? run + 1 : 0;
        longest = std::max(longest, run);
      }
  }
  return longest;
}

struct Island {
  int cells = 0, x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
  int shortSide() const { return std::min(x1 - x0, y1 - y0) + 1; }
  int longSide() const { return std::max(x1 - x0, y1 - y0) + 1; }
};

// Obstacles standing free of every wall: occupied regions (8-connected) not joined to the
// outer wall.
std::vector<Island> freeStandingObstacles(const OccupancyGrid& grid) {
  const GridGeometry& g = grid.geometry();
  std::vector<int> mark(g.cellCount(), 0);
  auto occupied = [&](Cell, Cell c) { return grid.at(c) == kOccupied; };
  floodCells(g, {Cell{0, 0}}, mark, 1, occupied, [](Cell) { return true; });
  std::vector<Island> islands;
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x) {
      if (grid.at({x, y}) != kOccupied || mark[g.index({x, y})]) continue;
      Island island;
      floodCells(g, {Cell{x, y}}, mark, 2, occupied, [&](Cell c) {
        ++island.cells;
        island.x0 = std::min(island.x0, c.x), island.x1 = std::max(island.x1, c.x);
        island.y0 = std::min(island.y0, c.y), island.y1 = std::max(island.y1, c.y);
        return true;
      });
      islands.push_back(island);
    }
  return islands;
}

// Corridor bands: runs of whole rows (or columns) free from one outer wall to the other.
std::vector<std::pair<int, int>> wholeFreeBands(const OccupancyGrid& grid, bool columns,
                                                int wall_cells) {
  const int lines = columns ? grid.width() : grid.height();
  const int length = columns ? grid.height() : grid.width();
  std::vector<std::pair<int, int>> bands;  // [first, last + 1)
  for (int i = 0; i < lines; ++i) {
    bool free = true;
    for (int j = wall_cells; j < length - wall_cells && free; ++j)
      free = grid.at(columns ? Cell{i, j} : Cell{j, i}) == kFree;
    if (!free) continue;
    if (!bands.empty() && bands.back().second == i)
      ++bands.back().second;
    else
      bands.push_back({i, i + 1});
  }
  return bands;
}

TEST(FloorPlanStyles, SameOptionsAndSeedGiveTheSamePlan) {
  for (FloorPlanStyle style : kNewStyles) {
    const FloorPlanOptions o = optionsFor(style, 24, 18);
    const FloorPlan a = generateFloorPlan(o, 3), b = generateFloorPlan(o, 3);
    EXPECT_EQ(a.grid, b.grid) << floorPlanStyleName(style);
    EXPECT_EQ(a.start.x, b.start.x);
    EXPECT_EQ(a.start.yaw, b.start.yaw);
    EXPECT_NE(a.grid, generateFloorPlan(o, 4).grid) << floorPlanStyleName(style);
  }
}

TEST(FloorPlanStyles, EveryFreeCellIsReachedFromAStartWithClearance) {
  const double sizes_m[][2] = {{12, 10}, {24, 18}, {40, 25}, {18, 33}};
  for (FloorPlanStyle style : kNewStyles)
    for (std::uint64_t seed = 1; seed <= 12; ++seed) {
      FloorPlanOptions o = optionsFor(style, sizes_m[seed % 4][0], sizes_m[seed % 4][1]);
      o.clutter_per_100m2 = 6.0;  // the soak's most: boxes that close pockets off
      const FloorPlan plan = generateFloorPlan(o, seed);
      const OccupancyGrid& grid = plan.grid;
      EXPECT_EQ(grid.width(), int(std::lround(o.width_m / o.resolution_m)));
      for (int x = 0; x < grid.width(); ++x)
        EXPECT_TRUE(grid.at({x, 0}) == kOccupied && grid.at({x, grid.height() - 1}) == kOccupied);
      for (int y = 0; y < grid.height(); ++y)
        EXPECT_TRUE(grid.at({0, y}) == kOccupied && grid.at({grid.width() - 1, y}) == kOccupied);
      // A good part of the plan is open, and all of it is one region around the start.
      EXPECT_GT(double(freeCells(grid)), 0.2 * double(grid.geometry().cellCount()))
          << floorPlanStyleName(style) << " seed " << seed;
      EXPECT_EQ(freeCellsReachedFromStart(plan), freeCells(grid))
          << floorPlanStyleName(style) << " seed " << seed;
      EXPECT_FALSE(World(grid).discCollides(plan.start.position(), 0.45))
          << floorPlanStyleName(style) << " seed " << seed;
    }
}

TEST(FloorPlanStyles, CaveWallsAreIrregularWhereRoomWallsRunStraight) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    FloorPlanOptions o = optionsFor(FloorPlanStyle::kCave, 30, 20);
    const FloorPlan cave = generateFloorPlan(o, seed);
    // No straight stretch of cave wall as long as 2 m (away from the outer wall) ...
    EXPECT_LT(longestStraightWallCells(cave.grid, 5), 20) << "seed " << seed;
    // ... where a building's walls run straight for metres: the measure can tell.
    o.style = FloorPlanStyle::kRooms;
    EXPECT_GE(longestStraightWallCells(generateFloorPlan(o, seed).grid, 5), 30);
  }
}

TEST(FloorPlanStyles, CavePassagesIncludeNarrowOnesNearTheRobotsLimit) {
  FloorPlanOptions o = optionsFor(FloorPlanStyle::kCave, 40, 30);
  o.narrow_share = 0.5;
  const FloorPlan plan = generateFloorPlan(o, 2);
  EXPECT_GE(plan.narrow_doors, 1);
  EXPECT_LT(plan.narrow_doors, plan.doors) << "most passages are wider";
}

TEST(FloorPlanStyles, LabRoomsHaveRowsOfBenchesWithAislesBetween) {
  FloorPlanOptions o = optionsFor(FloorPlanStyle::kLab, 30, 20);
  o.clutter_per_100m2 = 0.0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const std::vector<Island> islands = freeStandingObstacles(generateFloorPlan(o, seed).grid);
    // Benches: bars 0.6 to 1.2 m deep and at least 1.4 m long (row pieces are 2 to 4 m; the
    // last piece of a row may be shorter).
    const auto bars = std::count_if(islands.begin(), islands.end(), [](const Island& i) {
      return i.shortSide() >= 6 && i.shortSide() <= 12 && i.longSide() >= 14;
    });
    EXPECT_GE(bars, 8) << "seed " << seed;
    EXPECT_GE(double(bars), 0.7 * double(islands.size())) << "seed " << seed;
  }
  // A hall's pillars and wall pieces stand free too, but none is bench-shaped: the count can fail.
  o.style = FloorPlanStyle::kHall;
  const std::vector<Island> hall = freeStandingObstacles(generateFloorPlan(o, 1).grid);
  EXPECT_FALSE(hall.empty());
  EXPECT_EQ(std::count_if(hall.begin(), hall.end(),
                          [](const Island& i) {
                            return i.shortSide() >= 6 && i.shortSide() <= 12 && i.longSide() >= 14;
                          }),
            0);
}

TEST(FloorPlanStyles, GridCorridorsCrossAtARegularPitchBothWays) {
  FloorPlanOptions o = optionsFor(FloorPlanStyle::kGrid, 40, 30);
  o.clutter_per_100m2 = 0.0;
  for (double pitch_m : {8.0, 6.0}) {
    o.grid_pitch_m = pitch_m;
    const FloorPlan plan = generateFloorPlan(o, 1);
    const int wall = 2;  // 0.15 m outer wall
    for (bool columns : {true, false}) {
      const auto bands = wholeFreeBands(plan.grid, columns, wall);
      ASSERT_GE(bands.size(), 3u) << "pitch " << pitch_m;
      for (std::size_t i = 0; i < bands.size(); ++i) {
        EXPECT_EQ(bands[i].second - bands[i].first, 20) << "2 m corridors";
        if (i > 0) {
          EXPECT_EQ(bands[i].first - bands[i - 1].first, int(pitch_m * 10));
        }
      }
      // Centred: the outer blocks on opposite sides are alike (to a cell).
      const int side = columns ? plan.grid.width() : plan.grid.height();
      EXPECT_NEAR(bands.front().first, side - bands.back().second, 1);
    }
    EXPECT_GE(plan.doors, 4) << "some blocks are rooms with doors";
  }
}

TEST(FloorPlanStyles, RejectsTheirOptionsOutOfRange) {
  FloorPlanOptions o = optionsFor(FloorPlanStyle::kGrid, 20, 20);
  o.grid_pitch_m = 0.0;
  EXPECT_THROW(generateFloorPlan(o, 1), InputError);
  o = optionsFor(FloorPlanStyle::kLab, 20, 20);
  o.lab_room_min_m = 8.0;
  o.lab_room_max_m = 5.0;
  EXPECT_THROW(generateFloorPlan(o, 1), InputError);
  o = optionsFor(FloorPlanStyle::kCave, 20, 20);
  o.cave_cell_m = 0.0;
  EXPECT_THROW(generateFloorPlan(o, 1), InputError);
}

}  // namespace
}  // namespace gvdx
