// The full-knowledge reference tour.

#include "gvdx/bench/reference_tour.h"

#include <gtest/gtest.h>

#include "../sim/test_maps.h"
#include "gvdx/common/error.h"

namespace gvdx {
namespace {

TEST(ReferenceTour, OneOpenRoomNeedsNoDriving) {
  const OccupancyGrid room = testing::boxWorld(60, 60);
  const ReferenceTour t = referenceTour(room, {3.0, 3.0, 0.0}, RunConfig{});
  EXPECT_EQ(t.viewpoints.size(), 1u);
  EXPECT_DOUBLE_EQ(t.length_m, 0.0);
  EXPECT_GE(t.covered, 0.99);
}

TEST(ReferenceTour, ARoomBehindADoorIsVisitedThroughTheDoor) {
  // Two rooms 5 m x 10 m joined by a 1 m door in the middle of the dividing wall; the laser
  // reaches only 3 m, so the tour must drive through the door.
  RunConfig config;
  config.laser.range_max_m = 3.0;
  const OccupancyGrid map = testing::twoRooms();
  const Pose2 start{1.0, 1.0, 0.0};
  const ReferenceTour t = referenceTour(map, start, config);
  EXPECT_GE(t.covered, 0.99);
  EXPECT_GT(t.viewpoints.size(), 2u);
  EXPECT_GT(t.length_m, 5.0);
  ASSERT_FALSE(t.path.empty());
  EXPECT_LT(distance(t.path.front(), start.position()), 0.1);
  // The path never leaves free space and crosses the wall only at the door (y 4.5 .. 5.5 m).
  for (Point2 p : t.path) {
    const Cell c = map.geometry().cellOf(p);
    EXPECT_TRUE(map.isFree(c));
    if (c.x >= 49 && c.x <= 50) {
      EXPECT_TRUE(p.y > 4.5 && p.y < 5.5) << p.x << "," << p.y;
    }
  }
  // Deterministic.
  EXPECT_EQ(referenceTour(map, start, config).length_m, t.length_m);
}

TEST(ReferenceTour, ABlockedStartIsAnInputError) {
  const OccupancyGrid room = testing::boxWorld(20, 20);
  EXPECT_THROW(referenceTour(room, {0.05, 0.05, 0.0}, RunConfig{}), InputError);
  EXPECT_THROW(referenceTour(room, {50.0, 0.5, 0.0}, RunConfig{}), InputError);
}

}  // namespace
}  // namespace gvdx
