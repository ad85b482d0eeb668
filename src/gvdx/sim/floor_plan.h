#pragma once
// Seeded random floor plans for soak tests: buildings of rooms (binary space partition with
// doors), offices and hospitals (rooms off corridors), mazes, open halls with pillars, caves
// (organic chambers and winding passages), laboratories (long narrow rooms with rows of benches)
// and grids of corridors, with clutter, extra doors that make loops, and narrow passages close to
// the robot's width. The same options and seed always give the same plan.

#include <cstdint>
#include <random>
#include <string>

#include "gvdx/grid/geometry.h"
#include "gvdx/grid/occupancy_grid.h"

namespace gvdx {

enum class FloorPlanStyle { kRooms, kOffice, kMaze, kHall, kCave, kLab, kGrid };

/// Every style, in the enum's order.
inline constexpr FloorPlanStyle kFloorPlanStyles[] = {
    FloorPlanStyle::kRooms, FloorPlanStyle::kOffice, FloorPlanStyle::kMaze, FloorPlanStyle::kHall,
    FloorPlanStyle::kCave,  FloorPlanStyle::kLab,    FloorPlanStyle::kGrid};

/// "rooms", "office", "maze", "hall", "cave", "lab" or "grid".
const char* floorPlanStyleName(FloorPlanStyle style);

struct FloorPlanOptions {
  FloorPlanStyle style = FloorPlanStyle::kRooms;
  double width_m = 20.0, height_m = 20.0;
  double resolution_m = 0.1;
  double wall_m = 0.15;                       ///< interior wall thickness (rounded up to cells)
  double min_room_m = 3.0;                    ///< rooms are not split below this side
  double door_min_m = 0.9, door_max_m = 1.2;  ///< ordinary doors
  /// Share of doors made narrow passages, and their width range: around the robot's diameter
  /// (0.36 m) and the planner's limit (twice the inflation radius, 0.56 m, plus rounding), so
  /// that some are passable and some only let the laser through.
  double narrow_share = 0.15;
  double narrow_min_m = 0.4, narrow_max_m = 0.8;
  double extra_door_share = 0.3;   ///< walls that get a second door (loops)
  double clutter_per_100m2 = 3.0;  ///< boxes of 0.2 to 0.8 m, kept clear of doors
  double corridor_m = 2.0;         ///< office, lab and grid corridor width
  double maze_cell_m = 1.4;        ///< maze pitch (passage + wall)
  /// Cave: the cellular automaton that shapes the chambers runs on cells this size, so chambers
  /// come out a few metres across; the seeded noise starts with this share of rock.
  double cave_cell_m = 0.6, cave_rock_share = 0.5;
  /// Lab: room widths along the corridor (rooms run the depth from the corridor to the outer
  /// wall) and the aisles between bench rows.
  double lab_room_min_m = 4.0, lab_room_max_m = 7.0;
  double aisle_min_m = 0.8, aisle_max_m = 1.5;
  /// Grid: corridors (corridor_m wide) every grid_pitch_m both ways; this share of the blocks
  /// between them are rooms with doors onto the corridors, the rest solid.
  double grid_pitch_m = 8.0, grid_room_share = 0.6;
};

struct FloorPlan {
  OccupancyGrid grid;  ///< ground truth: free or occupied, outer wall closed
  Pose2 start;         ///< a free pose with at least 0.45 m clearance, random yaw
  FloorPlanOptions options;
  /// Doors (in a cave, the passages that join its chambers), the narrow ones among them, and
  /// clutter boxes.
  int doors = 0, narrow_doors = 0, clutter = 0;
};

/// Generates a plan. In the cave, lab and grid styles every free cell is 4-connected to the
/// start (cells that clutter or the cave's noise cut off are made occupied). Throws InputError for
/// a plan smaller than 4 x 4 m or options out of range.
FloorPlan generateFloorPlan(const FloorPlanOptions& options, std::uint64_t seed);

/// Random options for a soak: a style (rooms, office, maze or hall, so that soaks and their seeds
/// keep the plans they had before the other styles), a size with each side in [min_side_m,
/// max_side_m] (log-uniform area, so small plans are commoner than big ones), random door, clutter
/// and narrow-passage settings.
FloorPlanOptions randomFloorPlanOptions(std::mt19937_64& rng, double min_side_m, double max_side_m);

/// A hospital-like plan: a long central corridor with wards on both sides and cross corridors,
/// width x height metres (the resource test uses 140 x 60 m).
FloorPlanOptions hospitalFloorPlanOptions(double width_m, double height_m);

}  // namespace gvdx
