#pragma once
// Log-odds occupancy mapping with an inverse sensor model, standing in for SLAM with perfect
// localisation. Each scan updates each cell at most once, so that the dense beams near the
// robot do not count one observation many times. A cell no beam of the scan ended in counts a
// miss. A cell some beams ended in counts as the scan's beams vote: a hit when hits x hit_logodds
// + misses x miss_logodds >= 0 over the beams that ended in it or passed through it, else a miss.
// That is the rule the log-odds apply over many scans of one beam each (a cell ends occupied
// when more than |miss| / (hit + |miss|) = 32 % of its observations are hits), now applied
// inside one scan too. Under range noise half the beams that reach a wall end in front of it; a
// hit wherever any beam ended ("walls win") turned the noise's tail into wall, and walls grew
// towards the robot by about twice the noise (0.1 m noise closed the doors of env-6; see
// docs/simulator.md, "Mapping under noise").
//
// Log-odds are kept as integers in units of 0.01 so that updates are exact and deterministic;
// the published map holds 100 (occupied), 0 (free) or -1 (unknown) by the two thresholds, with
// hysteresis: a cell between them keeps the class it last had. Under range noise the first free
// cell in front of a wall is hit by about half the beams that reach it, so its log-odds wander
// inside the band; without hysteresis it kept dropping back to unknown, and every explorer saw a
// frontier beside every wall.
//
// Readings below the scan's range_min (or at most 0) are invalid and skipped, unless
// MapperOptions::short_reading_is_no_return reads them as slam_gmapping does; readings at or
// beyond range_max (+infinity) are beams with no return: free along the whole range, no hit.

#include <cstdint>
#include <vector>

#include "gvdx/config/sim_options.h"
#include "gvdx/grid/occupancy_grid.h"
#include "gvdx/sim/laser.h"

namespace gvdx {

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

  /// A SLAM loop closure: this map becomes `optimised`, a mapper of the same geometry and
  /// options that integrated every scan at its corrected pose (SimulatedTeam). The update lists
  /// every cell whose published value changed, with its value before.
  const MapUpdate& adopt(const LogOddsMapper& optimised);

  const OccupancyGrid& map() const { return map_; }
  /// Sum over cells of the binary entropy of the occupancy probability [bits].
  double entropyBits() const { return double(entropy_millibits_) / 1000.0; }
  /// Occupancy probability of a cell.
  double probability(Cell c) const;

 private:
  void update(std::size_t index, int delta);
  /// scan as the mapper reads it: with short_reading_is_no_return, a copy whose readings below
  /// range_min are beams with no return (+infinity).
  const LaserScan& readAsNoReturns(const LaserScan& scan);
  /// A beam's walk as the laser recorded it (ScanTrace), how many of its cells the miss pass
  /// visited, and its index steps along x and y (signed, so the directions of the steps).
  struct TracedWalk {
    const std::uint8_t* along_x = nullptr;  // nullptr: not recorded
    std::size_t steps = 0;
    std::size_t visited = 0;
    long step_x = 0, step_y = 0;
  };
  /// Counts the misses of one beam, which ended in cell own_hit (none: -1); lost_return: it has
  /// no return and stops at the first occupied cell; traced: its recorded walk, previous: the
  /// previous beam's, whose cells in common with this one need no second visit. Returns traced
  /// with `visited` set.
  TracedWalk integrateMisses(Point2 origin, Point2 dir, double length, long own_hit,
                             bool lost_return, TracedWalk traced, const TracedWalk& previous);
  /// How far beam b of scan clears [m]: 0 for an invalid reading; a lost return's neighbours'
  /// range (MapperOptions::no_return_neighbours); else the reading.
  double clearedRange_m(const LaserScan& scan, std::size_t b) const;
  /// Counts this beam's miss again in the hit cells the previous beam passed in their first
  /// shared_steps common steps (which this beam skips).
  void recountSharedCrossings(std::size_t shared_steps, long own_hit);
  /// The hits of one scan, each in the cell its beam ended in (-1 for a beam with none).
  void integrateHits(Point2 origin, const LaserScan& scan, const std::vector<Point2>& dirs);

  MapperOptions options_;
  OccupancyGrid map_;
  // Log-odds (units of 0.01) and the scan that last updated the cell, side by side so that the
  // ray walks touch one cache line per cell.
  struct CellState {
    std::int16_t logodds = 0;
    std::uint16_t stamp = 0;
    // Beams of scan `stamp` that ended here, and beams that passed through while some ended here
    // (valid while the cell is touched; misses are counted only where hits > 0). Eight-bit
    // counts, keeping the cell at 6 bytes, measured no faster.
    std::uint16_t hits = 0, misses = 0;
  };
  static constexpr std::uint16_t kMaxCount = 0xffff;  // the counts saturate
  void touch(std::size_t index);

  std::vector<CellState> cells_;
  std::vector<std::size_t> touched_;  // cells the current scan updates: the first touched_count_
  std::size_t touched_count_ = 0;
  std::vector<long> hit_cell_;  // per beam of the scan, the cell it ended in (-1: none)
  // The hit cells (of other beams) that the previous and the current beam passed, by step: a
  // beam that skips the steps it shares with the previous one counts those cells' misses from
  // the previous beam's list.
  struct CrossedHit {
    std::size_t step, index;
  };
  std::vector<CrossedHit> crossed_previous_, crossed_;
  std::uint16_t scan_id_ = 0;
  int hit_, miss_, lo_, hi_, occ_thresh_, free_thresh_;
  std::vector<std::int64_t> entropy_table_;  // millibits by log-odds - lo_
  std::int64_t entropy_millibits_ = 0;
  MapUpdate update_;
  LaserScan read_scan_;  // scratch of readAsNoReturns()
  BeamDirections directions_;
};

}  // namespace gvdx
