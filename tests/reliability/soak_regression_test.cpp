// Bugs the soak (gvdx soak) found, replayed as plain tests.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "gvdx/sim/mapper.h"

namespace gvdx {
namespace {

// Found by the short soak with laser noise: a noisy range carries the miss walk through the
// outer wall to the map edge, and the clipped walk (which has no bounds checks) took one step
// past the edge when the accumulated crossing time rounded below the clip time: a write into
// the next row, or before/after the arrays (heap corruption, "free(): invalid size").
TEST(SoakRegression, MissWalkThatLeavesTheMapNeverWritesOutsideIt) {
  const GridGeometry g(23, 17, 0.1);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> ux(0.0, g.widthMetres()), uy(0.0, g.heightMetres()),
      ua(-std::numbers::pi, std::numbers::pi);
  for (int k = 0; k < 20000; ++k) {
    LogOddsMapper mapper(g, MapperOptions{});
    LaserScan scan;
    scan.angle_min = ua(rng);
    scan.angle_increment = 0.0;
    scan.range_max = 10.0;
    scan.ranges = {9.0f};  // beyond every edge: the walk is clipped by the map
    const Pose2 pose{ux(rng), uy(rng), 0.0};
    const MapUpdate& u = mapper.integrate(pose, scan);
    const Point2 o = g.toGrid(pose.position());
    const Point2 d{std::cos(scan.angle_min), std::sin(scan.angle_min)};
    for (std::size_t i : u.changed) {
      ASSERT_LT(i, g.cellCount());
      // Every changed cell lies on the ray (a wrapped write lands on the far side).
      const Point2 c = g.toGrid(g.centerOf(g.cellAt(i)));
      const double along = (c.x - o.x) * d.x + (c.y - o.y) * d.y;
      const double across = std::abs((c.x - o.x) * d.y - (c.y - o.y) * d.x);
      ASSERT_GE(along, -1.0) << "pose " << pose.x << ", " << pose.y << " angle " << scan.angle_min;
      ASSERT_LE(across, 1.0) << "pose " << pose.x << ", " << pose.y << " angle " << scan.angle_min;
    }
  }
}

}  // namespace
}  // namespace gvdx
