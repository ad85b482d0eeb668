#include "gvdx/grid/geometry.h"

#include <algorithm>
#include <numbers>
#include <stdexcept>

namespace gvdx {

double wrapAngle(double angle_rad) {
  double a = std::remainder(angle_rad, 2.0 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

GridGeometry::GridGeometry(int width_cells, int height_cells, double resolution_m, Point2 origin_m)
    : width_(width_cells), height_(height_cells), resolution_m_(resolution_m), origin_m_(origin_m) {
  if (width_cells < 0 || height_cells < 0) throw std::invalid_argument("negative grid size");
  if (!std::isfinite(resolution_m) || resolution_m <= 0.0)
    throw std::invalid_argument("resolution must be finite and > 0");
  if (!std::isfinite(origin_m.x) || !std::isfinite(origin_m.y))
    throw std::invalid_argument("origin must be finite");
}

void CellBox::extend(Cell c) {
  if (empty()) {
    *this = {c.x, c.y, c.x + 1, c.y + 1};
    return;
  }
  x0 = std::min(x0, c.x);
  y0 = std::min(y0, c.y);
  x1 = std::max(x1, c.x + 1);
  y1 = std::max(y1, c.y + 1);
}

void CellBox::unite(const CellBox& other) {
  if (other.empty()) return;
  if (empty()) {
    *this = other;
    return;
  }
  x0 = std::min(x0, other.x0);
  y0 = std::min(y0, other.y0);
  x1 = std::max(x1, other.x1);
  y1 = std::max(y1, other.y1);
}

CellBox CellBox::grown(int margin_cells) const {
  if (empty()) return *this;
  return {x0 - margin_cells, y0 - margin_cells, x1 + margin_cells, y1 + margin_cells};
}

CellBox CellBox::clippedTo(const GridGeometry& g) const {
  CellBox b{std::max(x0, 0), std::max(y0, 0), std::min(x1, g.width()), std::min(y1, g.height())};
  return b.empty() ? CellBox{} : b;
}

}  // namespace gvdx
