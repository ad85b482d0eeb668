// Conversions between gvdx grids/poses and ROS messages (no master needed).
#include "gvdx_ros/conversions.h"

#include <gtest/gtest.h>

#include <cmath>

namespace gvdx_ros {
namespace {

nav_msgs::OccupancyGrid makeMsg() {
  nav_msgs::OccupancyGrid m;
  m.info.width = 3;
  m.info.height = 2;
  m.info.resolution = 0.5f;
  m.info.origin.position.x = -1.0;
  m.info.origin.position.y = 2.0;
  m.info.origin.orientation.w = 1.0;
  m.data = {-1, 0, 100, 50, 0, -1};
  return m;
}

TEST(Conversions, MapRoundTripKeepsCellsAndGeometry) {
  const auto grid = fromMsg(makeMsg());
  EXPECT_EQ(grid.width, 3);
  EXPECT_EQ(grid.height, 2);
  EXPECT_DOUBLE_EQ(grid.resolution, 0.5);
  EXPECT_DOUBLE_EQ(grid.origin_x, -1.0);
  EXPECT_DOUBLE_EQ(grid.origin_y, 2.0);
  EXPECT_EQ(grid.data[2], 100);
  EXPECT_EQ(grid.data[3], 50);  // probabilities stay probabilities
  const auto back = toMsg(grid, "map", ros::Time(3.0));
  EXPECT_EQ(back.data, makeMsg().data);
  EXPECT_EQ(back.header.frame_id, "map");
  EXPECT_EQ(back.info.width, 3u);
  EXPECT_DOUBLE_EQ(back.info.origin.position.y, 2.0);
}

TEST(Conversions, InconsistentMapsAreInputErrors) {
  auto m = makeMsg();
  m.data.pop_back();
  EXPECT_THROW(fromMsg(m), BridgeInputError);
  m = makeMsg();
  m.info.resolution = 0.0f;
  EXPECT_THROW(fromMsg(m), BridgeInputError);
  m = makeMsg();
  m.info.origin.orientation = quaternionOfYaw(0.5);
  EXPECT_THROW(fromMsg(m), BridgeInputError);
}

TEST(Conversions, UpdatesAreClippedAndRoundTrip) {
  auto grid = fromMsg(makeMsg());
  map_msgs::OccupancyGridUpdate u;
  u.x = 2;
  u.y = 1;
  u.width = 2;  // one column falls outside the grid
  u.height = 1;
  u.data = {7, 9};
  const auto box = applyUpdate(u, grid);
  EXPECT_EQ(box.x0, 2);
  EXPECT_EQ(box.y0, 1);
  EXPECT_EQ(box.x1, 3);
  EXPECT_EQ(box.y1, 2);
  EXPECT_EQ(grid.data[5], 7);
  const auto msg = toUpdateMsg(grid, {0, 0, 2, 2}, "map", ros::Time(1.0));
  EXPECT_EQ(msg.width, 2u);
  EXPECT_EQ(msg.height, 2u);
  EXPECT_EQ(msg.data, (std::vector<std::int8_t>{-1, 0, 50, 0}));
  u.data.pop_back();
  EXPECT_THROW(applyUpdate(u, grid), BridgeInputError);
}

TEST(Conversions, PosesRoundTrip) {
  for (double yaw : {-3.0, -1.0, 0.0, 0.7, 3.1}) {
    const Pose p{1.5, -2.0, yaw};
    const auto q = toPose(toPoseMsg(p));
    EXPECT_NEAR(q.x, 1.5, 1e-12);
    EXPECT_NEAR(q.y, -2.0, 1e-12);
    EXPECT_NEAR(q.yaw, yaw, 1e-12);
    EXPECT_NEAR(toPose(toTransformMsg(p)).yaw, yaw, 1e-12);
  }
}

}  // namespace
}  // namespace gvdx_ros

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
