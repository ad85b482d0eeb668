#pragma once
// Information gain, the one definition every method uses: the unknown cells inside a disc.
//
// Boundary rule: a cell counts when its centre lies at a Euclidean distance <= radius from the
// disc's centre (the query point itself, not the centre of the cell holding it); cells outside
// the grid count as nothing. This is rrt_exploration's informationGain rule, measured from cell
// centres (the original measures from cell corners).

#include "gvdx/grid/occupancy_grid.h"

namespace gvdx {

/// The information radius every method uses unless configured otherwise [m]: rrt_exploration's
/// info_radius (1.0 m).
inline constexpr double kDefaultInformationRadiusM = 1.0;

/// Unknown cells whose centre lies within radius_m of centre.
int unknownCellsInDisc(const OccupancyGrid& map, Point2 centre, double radius_m);

/// Unknown cells whose centre lies within radius_m of both a and b (the overlap of two discs).
int unknownCellsInBothDiscs(const OccupancyGrid& map, Point2 a, Point2 b, double radius_m);

/// All cells whose centre lies within radius_m of centre (inside the grid or not): the most
/// unknownCellsInDisc can return for a disc entirely inside the grid.
int cellsInDisc(const GridGeometry& g, Point2 centre, double radius_m);

/// The unknown area within radius_m of centre [m^2] (unknown cells x resolution^2), the unit
/// rrt_exploration's filter and assigner use.
inline double unknownAreaInDisc(const OccupancyGrid& map, Point2 centre, double radius_m) {
  const double r = map.geometry().resolution();
  return double(unknownCellsInDisc(map, centre, radius_m)) * r * r;
}

}  // namespace gvdx
