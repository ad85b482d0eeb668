#pragma once
// Exact grid ray traversal (Amanatides and Woo 1987): visits every cell a ray segment passes
// through, in order, in grid coordinates (cell c spans [c.x, c.x + 1) x [c.y, c.y + 1)).

#include <cmath>
#include <cstdint>
#include <limits>

#include "gvdx/grid/geometry.h"

namespace gvdx {

/// Walks the cells pierced by the segment from `start` along unit direction `dir` for `length`
/// (all in cells). visit(Cell, double t_enter) returns false to stop. Returns the parameter t at
/// which the walk stopped: the entry distance of the cell where visit returned false, or length.
template <class Visit>
double traverseRay(Point2 start, Point2 dir, double length, Visit&& visit) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Cell c{int(std::floor(start.x)), int(std::floor(start.y))};
  const int step_x = dir.x > 0 ? 1 : -1;
  const int step_y = dir.y > 0 ? 1 : -1;
  const double delta_x = dir.x != 0.0 ? std::abs(1.0 / dir.x) : kInf;
  const double delta_y = dir.y != 0.0 ? std::abs(1.0 / dir.y) : kInf;
  double next_x =
      dir.x != 0.0 ? (dir.x > 0 ? (c.x + 1 - start.x) : (start.x - c.x)) * delta_x : kInf;
  double next_y =
      dir.y != 0.0 ? (dir.y > 0 ? (c.y + 1 - start.y) : (start.y - c.y)) * delta_y : kInf;
  double t = 0.0;
  while (t <= length) {
    if (!visit(c, t)) return t;
    if (next_x < next_y) {
      t = next_x;
      next_x += delta_x;
      c.x += step_x;
    } else {
      t = next_y;
      next_y += delta_y;
      c.y += step_y;
    }
  }
  return length;
}

}  // namespace gvdx

namespace gvdx {

/// The same walk over linear cell indices, branch-free, for the hot loops of the laser and the
/// mapper: index moves by 1 along x and by y_stride along y. The caller bounds the walk with
/// cellsCrossed(), so the loop needs no distance test.
class RayWalk {
 public:
  RayWalk(Point2 start, Point2 dir, long y_stride) {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    const double fx = std::floor(start.x), fy = std::floor(start.y);
    step_x_ = dir.x > 0 ? 1 : -1;
    step_y_ = dir.y > 0 ? y_stride : -y_stride;
    delta_x_ = dir.x != 0.0 ? std::abs(1.0 / dir.x) : kInf;
    delta_y_ = dir.y != 0.0 ? std::abs(1.0 / dir.y) : kInf;
    next_x_ = dir.x != 0.0 ? (dir.x > 0 ? fx + 1.0 - start.x : start.x - fx) * delta_x_ : kInf;
    next_y_ = dir.y != 0.0 ? (dir.y > 0 ? fy + 1.0 - start.y : start.y - fy) * delta_y_ : kInf;
  }
  /// The walk's state, for code that advances several walks at once (the laser's beam pairs)
  /// with the same arithmetic as advance().
  struct State {
    double next_x, next_y, delta_x, delta_y;
    long step_x, step_y;
  };
  State state() const { return {next_x_, next_y_, delta_x_, delta_y_, step_x_, step_y_}; }
  /// Steps into the next cell: updates index and returns the distance at which it is entered.
  double advance(long& index) {
    std::uint8_t along_x;
    return advance(index, along_x);
  }
  /// As advance(index), and sets along_x to 1 if the step crossed into the next cell along x, to
  /// 0 if along y: the sequence of these is all a replay of the walk needs (replayStep()).
  double advance(long& index, std::uint8_t& along_x) {
    const bool x = next_x_ < next_y_;
    const double t = x ? next_x_ : next_y_;
    next_x_ += x ? delta_x_ : 0.0;
    next_y_ += x ? 0.0 : delta_y_;
    index += x ? step_x_ : step_y_;
    along_x = std::uint8_t(x);
    return t;
  }

 private:
  double next_x_, next_y_, delta_x_, delta_y_;
  long step_x_, step_y_;
};

/// One step of a recorded walk (RayWalk::advance's along_x) replayed on a grid of any row stride:
/// index moves by step_x (+-1, the sign of dir.x) or step_y (+-stride, the sign of dir.y), as
/// RayWalk moves it. Branch-free, since the axes of a slanted ray alternate unpredictably.
inline long replayStep(long index, std::uint8_t along_x, long step_x, long step_y) {
  return index + step_y + long(along_x) * (step_x - step_y);
}

/// How many cell boundaries the segment from a to b crosses: the steps a RayWalk takes.
inline long cellsCrossed(Point2 a, Point2 b) {
  return long(std::abs(std::floor(b.x) - std::floor(a.x)) +
              std::abs(std::floor(b.y) - std::floor(a.y)));
}

}  // namespace gvdx
