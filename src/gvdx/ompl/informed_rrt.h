#pragma once
// OMPL's Informed RRT* on a 2D grid map: the baseline of the paper's Fig. 6, for
// `gvdx plan --planner informed-rrt` and the bench's planning experiment (docs/bench.md). A state
// is valid where the GVD planner's traversable() holds (free, with clearance >= the robot
// radius); motions are checked every half cell; the objective is path length; the result is
// OMPL's raw solution path, extended from where it entered the goal tolerance (half a cell) to
// the goal itself.
//
// Reproducible: each query reseeds OMPL's process-wide seed generator with its own seed and runs
// under a process-wide lock, so that the samplers it creates draw the same numbers whichever
// thread runs it and whatever ran before (OMPL 1.5 has no per-planner seed). Queries from several
// threads are therefore serialised; the time a query reports excludes the wait.

#include <cstdint>
#include <vector>

#include "gvdx/gvd/planner.h"

namespace gvdx {

struct RrtResult {
  bool success = false;  ///< an exact solution within `samples` iterations
  std::vector<Point2> points;
  double length_m = 0.0;
  double time_ms = 0.0;  ///< wall clock of the query itself (setup and solve), not the lock wait
};

/// Runs exactly `samples` iterations (>= 1) from start to goal, seeded with `seed` (OMPL rejects
/// seed 0: 0 is taken as 1). Throws InputError when gvdx was built without OMPL.
RrtResult planInformedRrt(const GvdPlanner& planner, const GridGeometry& geometry, Point2 start,
                          Point2 goal, int samples, std::uint64_t seed);

/// Whether gvdx was built with OMPL (libompl-dev).
bool haveOmpl();

}  // namespace gvdx
