#include "gvdx/ros2/names.h"

#include <gtest/gtest.h>

#include "gvdx/common/error.h"

namespace gvdx {
namespace {

TEST(Ros2Names, TopicsGetTheRtPrefix) {
  EXPECT_EQ(ddsTopicName("/map"), "rt/map");
  EXPECT_EQ(ddsTopicName("map"), "rt/map");
  EXPECT_EQ(ddsTopicName("/navigate_to_pose/_action/status"), "rt/navigate_to_pose/_action/status");
}

TEST(Ros2Names, BadTopicNamesAreInputErrors) {
  for (const char* bad :
       {"", "/", "//map", "/map/", "/1map", "/ma p", "~/map", "/{ns}/map", "/map//x"}) {
    EXPECT_THROW(ddsTopicName(bad), InputError) << bad;
  }
}

TEST(Ros2Names, TypesAreMangledAsRosidlDoes) {
  EXPECT_EQ(ddsTypeName("nav_msgs/msg/OccupancyGrid"), "nav_msgs::msg::dds_::OccupancyGrid_");
  EXPECT_EQ(ddsTypeName("action_msgs/msg/GoalStatusArray"),
            "action_msgs::msg::dds_::GoalStatusArray_");
  for (const char* bad :
       {"nav_msgs/OccupancyGrid", "nav_msgs/srv/GetMap", "/msg/X", "a/msg/", "a/msg/B/c"}) {
    EXPECT_THROW(ddsTypeName(bad), InputError) << bad;
  }
}

}  // namespace
}  // namespace gvdx
