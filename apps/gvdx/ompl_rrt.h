#pragma once
// OMPL's Informed RRT* on a 2D grid map, for `gvdx plan --planner informed-rrt` (the baseline of
// the paper's Fig. 6). A state is valid where the GVD planner's traversable() holds (free, with
// clearance >= the robot radius); motions are checked every half cell.

#include <cstdint>
#include <vector>

#include "gvdx/gvd/planner.h"

namespace gvdx::cli {

struct RrtResult {
  bool success = false;
  std::vector<Point2> points;
  double length_m = 0.0;
};

/// Runs exactly `samples` iterations. Throws InputError when OMPL is not available.
RrtResult planInformedRrt(const GvdPlanner& planner, const GridGeometry& geometry, Point2 start,
                          Point2 goal, int samples, std::uint64_t seed);

bool haveOmpl();

}  // namespace gvdx::cli
