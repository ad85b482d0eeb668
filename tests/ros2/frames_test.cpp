#include "gvdx/ros2/frames.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace gvdx {
namespace {

FrameTransform yawed(std::string parent, std::string child, double x, double y, double yaw,
                     double stamp_s = 0.0) {
  return {std::move(parent), std::move(child), stamp_s, x, y, 0.0, 0.0, 0.0,
          std::sin(yaw / 2), std::cos(yaw / 2)};
}

TEST(FrameTree, ComposesAChainIntoThePoseOfTheBaseInTheMap) {
  FrameTree tree;
  ASSERT_FALSE(tree.set(yawed("map", "odom", 1.0, 0.0, M_PI / 2), true));
  ASSERT_FALSE(tree.set(yawed("odom", "base_link", 2.0, 0.0, 0.0, 5.0), false));
  const auto found = tree.lookup("map", "base_link");
  ASSERT_TRUE(std::holds_alternative<FrameTree::Lookup>(found));
  const auto& l = std::get<FrameTree::Lookup>(found);
  // odom is turned a quarter: 2 m along odom's x is 2 m along the map's y.
  EXPECT_NEAR(l.pose.x, 1.0, 1e-12);
  EXPECT_NEAR(l.pose.y, 2.0, 1e-12);
  EXPECT_NEAR(l.pose.yaw, M_PI / 2, 1e-12);
  EXPECT_EQ(l.oldest_stamp_s, 5.0);  // the static map -> odom never ages
}

TEST(FrameTree, LooksUpBetweenBranchesAndBackwards) {
  FrameTree tree;
  ASSERT_FALSE(tree.set(yawed("map", "a", 1.0, 0.0, 0.0), true));
  ASSERT_FALSE(tree.set(yawed("map", "b", 0.0, 3.0, 0.0), true));
  const auto found = tree.lookup("a", "b");
  const auto& l = std::get<FrameTree::Lookup>(found);
  EXPECT_NEAR(l.pose.x, -1.0, 1e-12);
  EXPECT_NEAR(l.pose.y, 3.0, 1e-12);
  EXPECT_FALSE(l.oldest_stamp_s.has_value());
}

TEST(FrameTree, RejectsBadTransformsWithAReason) {
  FrameTree tree;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(tree.set(yawed("map", "base", nan, 0.0, 0.0), false));
  EXPECT_TRUE(tree.set(yawed("", "base", 0.0, 0.0, 0.0), false));
  EXPECT_TRUE(tree.set(yawed("base", "base", 0.0, 0.0, 0.0), false));
  FrameTransform zero = yawed("map", "base", 0.0, 0.0, 0.0);
  zero.qw = 0.0;
  const auto why = tree.set(zero, false);
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("not a unit quaternion"), std::string::npos) << *why;
  ASSERT_FALSE(tree.set(yawed("map", "odom", 0.0, 0.0, 0.0), false));
  ASSERT_FALSE(tree.set(yawed("odom", "base", 0.0, 0.0, 0.0), false));
  EXPECT_TRUE(tree.set(yawed("base", "map", 0.0, 0.0, 0.0), false));    // a loop
  EXPECT_TRUE(tree.set(yawed("other", "base", 0.0, 0.0, 0.0), false));  // a second parent
  EXPECT_TRUE(std::holds_alternative<FrameTree::Lookup>(tree.lookup("map", "base")));
}

TEST(FrameTree, UnknownAndUnconnectedFramesAreNamed) {
  FrameTree tree;
  ASSERT_FALSE(tree.set(yawed("map", "odom", 0.0, 0.0, 0.0), false));
  ASSERT_FALSE(tree.set(yawed("world", "base_link", 0.0, 0.0, 0.0), false));
  const auto unknown = tree.lookup("map", "base_footprint");
  ASSERT_TRUE(std::holds_alternative<std::string>(unknown));
  EXPECT_NE(std::get<std::string>(unknown).find("unknown frame 'base_footprint'"),
            std::string::npos);
  const auto apart = tree.lookup("map", "base_link");
  ASSERT_TRUE(std::holds_alternative<std::string>(apart));
  EXPECT_NE(std::get<std::string>(apart).find("not connected"), std::string::npos);
}

}  // namespace
}  // namespace gvdx
