#pragma once
// The full-knowledge reference tour of a map: a set of viewpoints whose laser views cover the
// reachable free space, ordered by the TSP solver (src/gvdx/tour/) into an open path from the
// start. Its length is a path no exploring method should expect to beat: the tour knows the
// map in advance, sees 360 degrees from each viewpoint and stops at the coverage target.
//
//  1. Targets: ground-truth free cells 8-connected to the start (what coverage counts).
//  2. Where the robot may stand: cells whose clearance is at least the robot's radius plus half
//     a cell, 8-connected to the start cell through such cells.
//  3. Candidate viewpoints: those cells on a lattice of `spacing_m` (widened so that there are at
//     most `max_candidates`), plus the start.
//  4. Views: `rays` rays over 360 degrees out to the laser range, stopping at the first blocked
//     cell; a target is seen when a ray passes through it.
//  5. Greedy set cover from the start's view until `coverage_target` of the seeable targets (those
//     any candidate sees) are seen.
//  6. Path costs between viewpoints: 8-connected shortest paths (octile metric, no corner
//     cutting) through the cells of 2.; the tour solver (Held-Karp up to 12 viewpoints, else the
//     ant colony) orders them as an open path from the start.
//  7. Pruning: the tour also sees on its way (views from its path every metre). Viewpoints are
//     dropped, largest detour first, while the reordered tour still sees the target and gets no
//     longer.

#include <string>
#include <vector>

#include "gvdx/grid/geometry.h"
#include "gvdx/grid/occupancy_grid.h"
#include "gvdx/sim/simulation.h"

namespace gvdx {

struct ReferenceTourOptions {
  double spacing_m = 0.5;
  double coverage_target = 0.99;
  int max_candidates = 3000;
  int rays = 0;  ///< 0: enough that neighbouring rays are at most a cell apart at full range
};

struct ReferenceTour {
  double length_m = 0.0;
  std::vector<Point2> viewpoints;  ///< in tour order, the start first
  std::vector<Point2> path;        ///< the cell centres the tour drives through, in order
  double covered = 0.0;  ///< fraction of the targets the tour sees (viewpoints and on the way)
  double seeable = 0.0;  ///< fraction of the targets visible from anywhere the robot fits
  double wall_s = 0.0;
};

/// Throws InputError when the start is outside the map or not free.
ReferenceTour referenceTour(const OccupancyGrid& truth, Pose2 start, const RunConfig& config,
                            const ReferenceTourOptions& options = {});

}  // namespace gvdx
