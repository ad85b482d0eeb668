#include "gvdx/ros2/ros2_config.h"

#include <gtest/gtest.h>

#include "gvdx/common/error.h"
#include "gvdx/io/config.h"

namespace gvdx {
namespace {

TEST(Ros2Config, ReadsTheRos2SectionBesideTheRunSections) {
  Ros2Config c;
  applyConfigYaml(
      c, "ros2:\n  base_frame: base_footprint\n  domain_id: 7\nloop:\n  warmup_s: 2.0\n", "test");
  EXPECT_EQ(c.ros2.base_frame, "base_footprint");
  EXPECT_EQ(c.ros2.domain_id, 7);
  EXPECT_EQ(c.run.loop.warmup_s, 2.0);
  EXPECT_EQ(c.ros2.map_topic, "/map");  // the default
}

TEST(Ros2Config, UnknownKeysAndOutOfRangeValuesAreInputErrors) {
  Ros2Config c;
  EXPECT_THROW(applyConfigYaml(c, "ros2:\n  base_fram: x\n", "test"), InputError);
  EXPECT_THROW(applyConfigSetting(c, "ros2.domain_id=233"), InputError);
  EXPECT_THROW(applyConfigSetting(c, "ros2.rate_hz=0"), InputError);
}

TEST(Ros2Config, BadTopicAndFrameNamesAreInputErrors) {
  EXPECT_THROW(loadRos2Config("", {"ros2.map_topic=/1map"}), InputError);
  EXPECT_THROW(loadRos2Config("", {"ros2.goal_topic=goal//pose"}), InputError);
  EXPECT_THROW(loadRos2Config("", {"ros2.base_frame="}), InputError);
  EXPECT_EQ(loadRos2Config("", {"ros2.map_topic=slam/map"}).ros2.map_topic, "slam/map");
}

}  // namespace
}  // namespace gvdx
