#pragma once
// Log-odds occupancy mapping with an inverse sensor model, standing in for SLAM with perfect
// localisation. Each scan updates each cell at most once, so that the dense beams near the
// robot do not count one observation many times: as a hit if any beam of the scan ended in it
// (hits before misses, as Cartographer does), else as a miss.
//
// Log-odds are kept as integers in units of 0.01 so that updates are exact and deterministic;
// the published map holds 100 (occupied), 0 (free) or -1 (unknown) by the two thresholds, with
// hysteresis: a cell between them keeps the class it last had. Under range noise the first free
// cell in front of a wall is hit by about half the beams that reach it, so its log-odds wander
// inside the band; without hysteresis it kept dropping back to unknown, and every explorer saw a
// frontier beside every wall (nearest on Env-6 with 0.02 m noise made 4908 decisions and reached
// 11 goals in an hour).

#include <cstdint>
#include <vector>

#include "gvdx/common/options.h"
#include "gvdx/grid/occupancy_grid.h"
#include "gvdx/sim/laser.h"

namespace gvdx {

struct MapperOptions {
  double hit_logodds = 0.85;   // p = 0.7 per hit, as OctoMap
  double miss_logodds = -0.4;  // p = 0.4 per miss, as OctoMap
  double min_logodds = -2.0;   // clamp, so cells can change their mind
  double max_logodds = 3.5;
  double occupied_prob = 0.65;  // published occupied at or above (map_server's default)
  double free_prob = 0.35;      // published free at or below: two misses, a cell seen twice
  bool hysteresis = true;       // between the thresholds keep the last class (false: unknown)
  void visit(OptionVisitor& v);
};

/// What one scan changed in the published map.
struct MapUpdate {
  CellBox box;                              ///< bounding box of published changes
  std::vector<std::size_t> changed;         ///< cells whose published value changed
  std::vector<std::int8_t> previous;        ///< their values before this scan
  std::vector<std::size_t> newly_occupied;  ///< the subset that became occupied
};

class LogOddsMapper {
 public:
  LogOddsMapper(const GridGeometry& geometry, MapperOptions options);

  /// Integrates a scan taken at sensor_pose; returns what changed. trace, the laser's record of
  /// this scan's walks (Laser::scan), spares walking the same cells again; the result is the same
  /// with or without it, and a trace of another scan or pose is ignored.
  const MapUpdate& integrate(Pose2 sensor_pose, const LaserScan& scan,
                             const ScanTrace* trace = nullptr);

  const OccupancyGrid& map() const { return map_; }
  /// Sum over cells of the binary entropy of the occupancy probability [bits].
  double entropyBits() const { return double(entropy_millibits_) / 1000.0; }
  /// Occupancy probability of a cell.
  double probability(Cell c) const;

 private:
  void update(std::size_t index, int delta);
  /// A beam's walk as the laser recorded it (ScanTrace), how many of its cells the miss pass
  /// visited, and its index steps along x and y (signed, so the directions of the steps).
  struct TracedWalk {
    const std::uint8_t* along_x = nullptr;  // nullptr: not recorded
    std::size_t steps = 0;
    std::size_t visited = 0;
    long step_x = 0, step_y = 0;
  };
  /// Counts the misses of one beam; traced: its recorded walk, previous: the previous beam's, whose
  /// cells in common with this one need no second visit. Returns traced with `visited` set.
  TracedWalk integrateMisses(Point2 origin, Point2 dir, double length, TracedWalk traced,
                             const TracedWalk& previous);

  MapperOptions options_;
  OccupancyGrid map_;
  // Log-odds (units of 0.01) and the scan that last updated the cell, side by side so that the
  // ray walks touch one cache line per cell.
  struct CellState {
    std::int16_t logodds = 0;
    std::uint16_t stamp = 0;
    std::uint8_t hit = 0;  // a beam of scan `stamp` ended here (valid while the cell is touched)
  };
  void touch(std::size_t index);

  std::vector<CellState> cells_;
  std::vector<std::size_t> touched_;  // cells the current scan updates: the first touched_count_
  std::size_t touched_count_ = 0;
  std::uint16_t scan_id_ = 0;
  int hit_, miss_, lo_, hi_, occ_thresh_, free_thresh_;
  std::vector<std::int64_t> entropy_table_;  // millibits by log-odds - lo_
  std::int64_t entropy_millibits_ = 0;
  MapUpdate update_;
  BeamDirections directions_;
};

}  // namespace gvdx
