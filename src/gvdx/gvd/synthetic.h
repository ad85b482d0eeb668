#pragma once
// Seeded synthetic inputs for tests and benchmarks: building-like room maps, and a replay of an
// exploration (a robot walking through the map, revealing it in disc-shaped laser scans).
// Deterministic for a given seed on every platform (own generator, no std distributions).

#include <cstdint>
#include <vector>

#include "gvdx/grid/occupancy_grid.h"

namespace gvdx {

/// SplitMix64: small, fast, portable.
class SeededRng {
 public:
  explicit SeededRng(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next();
  /// Uniform integer in [lo, hi] (hi >= lo).
  int uniform(int lo, int hi);
  double uniform01();

 private:
  std::uint64_t state_;
};

/// Rooms by recursive division (walls 2 cells thick, doors 8..14 cells wide, outer wall on the
/// border), with pillars and furniture blocks inside the rooms. Free 0, occupied 100.
OccupancyGrid makeRoomMap(int width, int height, std::uint64_t seed, double resolution_m = 0.1);

/// Reveals `truth` progressively along a path, as a robot with a 360 degree laser would.
class ExplorationReplay {
 public:
  /// The path starts at the free cell of largest clearance and visits a lattice of free cells
  /// (spacing lattice_cells) depth first, advancing step_cells per scan.
  ExplorationReplay(const OccupancyGrid& truth, int scan_radius_cells = 60, int step_cells = 3,
                    int lattice_cells = 12);
  /// A snake (boustrophedon) instead: rows row_spacing_cells apart, a step every step_cells along
  /// them, each revealing the disc of disc_radius_cells around it, walls or not (what a mapper
  /// integrating long scans does over open floor). Covers the whole map.
  static ExplorationReplay snake(const OccupancyGrid& truth, int disc_radius_cells = 50,
                                 int step_cells = 10, int row_spacing_cells = 80);
  /// The map as known so far (starts all unknown).
  const OccupancyGrid& known() const { return known_; }
  /// Fraction of the map's cells known so far.
  double knownFraction() const;
  /// Performs the next scan; returns false when the path is done. `changed` gets the cells whose
  /// value changed.
  bool step(CellBox* changed);
  std::size_t scanCount() const { return path_.size(); }
  std::size_t position() const { return next_; }
  const std::vector<Cell>& path() const { return path_; }

 private:
  ExplorationReplay(const OccupancyGrid& truth, int radius_cells, std::vector<Cell> path);
  void scan(Cell at, CellBox* changed);
  void reveal(Cell at, CellBox* changed);
  const OccupancyGrid& truth_;
  OccupancyGrid known_;
  int radius_;
  std::vector<Cell> path_;
  std::size_t next_ = 0;
  bool discs_ = false;  // snake(): discs, not rays
};

}  // namespace gvdx
