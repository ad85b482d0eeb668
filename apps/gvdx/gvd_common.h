#pragma once
// Shared by `gvdx gvd` and `gvdx plan`: loading a map for the GVD tools, medians, and pictures.

#include <algorithm>
#include <string>
#include <vector>

#include "gvdx/gvd/graph.h"
#include "gvdx/io/map_io.h"
#include "gvdx/viz/image.h"

namespace gvdx::cli {

inline double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// Picture scale so that the image is at least ~800 pixels wide, at most 8 pixels a cell.
inline int pictureScale(const GridGeometry& g) {
  const int side = std::max(1, std::max(g.width(), g.height()));
  return std::clamp(800 / side, 1, 8);
}

/// Draws the diagram cells and graph nodes over the canvas.
inline void drawGvd(MapCanvas& canvas, const GridGeometry& g, const std::vector<std::uint8_t>& gvd,
                    const GvdGraph& graph) {
  for (std::size_t i = 0; i < gvd.size(); ++i)
    if (gvd[i]) canvas.fillCell(g.cellAt(i), colors::kBlue);
  for (const GvdNode& n : graph.nodes()) {
    const Rgb c = n.kind == GvdNodeKind::kJunction   ? colors::kRed
                  : n.kind == GvdNodeKind::kEndpoint ? colors::kOrange
                                                     : colors::kCyan;
    canvas.marker(n.position, n.kind == GvdNodeKind::kSampled ? 1.0 : 2.5, c);
  }
}

}  // namespace gvdx::cli
