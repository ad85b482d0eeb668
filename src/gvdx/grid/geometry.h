#pragma once
// Map geometry: the one value type that owns resolution, origin and size, and converts between
// world coordinates (metres, ROS map frame) and cells. Cell (0, 0) is the cell whose lower-left
// corner is the origin; x grows along columns, y along rows, row-major with y = 0 first, exactly
// as nav_msgs/OccupancyGrid stores its data.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

namespace gvdx {

struct Point2 {
  double x = 0.0;
  double y = 0.0;
  friend bool operator==(const Point2&, const Point2&) = default;
};

inline Point2 operator+(Point2 a, Point2 b) {
  return {a.x + b.x, a.y + b.y};
}
inline Point2 operator-(Point2 a, Point2 b) {
  return {a.x - b.x, a.y - b.y};
}
inline Point2 operator*(double s, Point2 a) {
  return {s * a.x, s * a.y};
}
inline double norm(Point2 a) {
  return std::hypot(a.x, a.y);
}
inline double distance(Point2 a, Point2 b) {
  return norm(a - b);
}
/// distance(a, b) <= radius_m, the answer distance() gives, with a box test first: a distance
/// is at least either coordinate's difference, so far points need no hypot (the searches that
/// ask this of every pair of frontiers, or every blacklist entry, spent up to 13 % of a run's
/// CPU in hypot).
inline bool withinDistance(Point2 a, Point2 b, double radius_m) {
  return std::abs(a.x - b.x) <= radius_m && std::abs(a.y - b.y) <= radius_m &&
         distance(a, b) <= radius_m;
}

/// A planar pose: position in metres, yaw in radians (counter-clockwise from +x).
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
  Point2 position() const { return {x, y}; }
  friend bool operator==(const Pose2&, const Pose2&) = default;
};

/// Wraps an angle to (-pi, pi].
double wrapAngle(double angle_rad);

struct Cell {
  int x = 0;
  int y = 0;
  friend bool operator==(const Cell&, const Cell&) = default;
};

inline Cell operator+(Cell a, Cell b) {
  return {a.x + b.x, a.y + b.y};
}
inline Cell operator-(Cell a, Cell b) {
  return {a.x - b.x, a.y - b.y};
}
inline int squaredNorm(Cell c) {
  return c.x * c.x + c.y * c.y;
}

class GridGeometry {
 public:
  GridGeometry() = default;
  /// Throws std::invalid_argument unless width, height >= 0 and resolution is finite and > 0.
  GridGeometry(int width_cells, int height_cells, double resolution_m, Point2 origin_m = {});

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_m_; }
  Point2 origin() const { return origin_m_; }
  std::size_t cellCount() const { return std::size_t(width_) * std::size_t(height_); }
  double widthMetres() const { return width_ * resolution_m_; }
  double heightMetres() const { return height_ * resolution_m_; }

  bool contains(Cell c) const { return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_; }
  bool contains(Point2 p) const { return contains(cellOf(p)); }
  std::size_t index(Cell c) const {
    return std::size_t(c.y) * std::size_t(width_) + std::size_t(c.x);
  }
  Cell cellAt(std::size_t index) const {
    return {int(index % std::size_t(width_)), int(index / std::size_t(width_))};
  }
  /// The cell holding world point p (may lie outside the grid: check contains()).
  Cell cellOf(Point2 p) const {
    return {int(std::floor((p.x - origin_m_.x) / resolution_m_)),
            int(std::floor((p.y - origin_m_.y) / resolution_m_))};
  }
  Point2 centerOf(Cell c) const {
    return {origin_m_.x + (c.x + 0.5) * resolution_m_, origin_m_.y + (c.y + 0.5) * resolution_m_};
  }
  /// Grid coordinates in cells (continuous): cell c spans [c.x, c.x + 1) x [c.y, c.y + 1).
  Point2 toGrid(Point2 p) const {
    return {(p.x - origin_m_.x) / resolution_m_, (p.y - origin_m_.y) / resolution_m_};
  }
  Point2 toWorld(Point2 grid) const {
    return {origin_m_.x + grid.x * resolution_m_, origin_m_.y + grid.y * resolution_m_};
  }
  /// Metres to a cell count, rounded up.
  int cellsCeil(double metres) const { return int(std::ceil(metres / resolution_m_ - 1e-9)); }

  friend bool operator==(const GridGeometry&, const GridGeometry&) = default;

 private:
  int width_ = 0;
  int height_ = 0;
  double resolution_m_ = 1.0;
  Point2 origin_m_{};
};

/// A half-open box of cells [x0, x1) x [y0, y1). Empty when x0 >= x1 or y0 >= y1.
struct CellBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;

  static CellBox of(const GridGeometry& g) { return {0, 0, g.width(), g.height()}; }
  bool empty() const { return x0 >= x1 || y0 >= y1; }
  int width() const { return empty() ? 0 : x1 - x0; }
  int height() const { return empty() ? 0 : y1 - y0; }
  std::size_t area() const { return std::size_t(width()) * std::size_t(height()); }
  bool contains(Cell c) const { return c.x >= x0 && c.y >= y0 && c.x < x1 && c.y < y1; }
  void extend(Cell c);
  void unite(const CellBox& other);
  CellBox grown(int margin_cells) const;
  CellBox clippedTo(const GridGeometry& g) const;
  friend bool operator==(const CellBox&, const CellBox&) = default;
};

}  // namespace gvdx
