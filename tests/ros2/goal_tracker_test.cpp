#include "gvdx/ros2/goal_tracker.h"

#include <gtest/gtest.h>

namespace gvdx {
namespace {

GoalStatusEntry goal(std::uint8_t id, double stamp_s, GoalStatusCode status) {
  GoalStatusEntry e;
  e.id.fill(id);
  e.stamp_s = stamp_s;
  e.status = std::int8_t(status);
  return e;
}

using End = NavGoalTracker::End;

TEST(NavGoalTracker, FollowsTheFirstNewGoalAfterSending) {
  NavGoalTracker t;
  // A goal from before gvdx sent one is not gvdx's.
  EXPECT_FALSE(t.update({goal(1, 1.0, GoalStatusCode::kSucceeded)}));
  t.sent();
  EXPECT_FALSE(t.accepted());
  EXPECT_FALSE(t.update(
      {goal(1, 1.0, GoalStatusCode::kSucceeded), goal(2, 5.0, GoalStatusCode::kExecuting)}));
  EXPECT_TRUE(t.accepted());
  EXPECT_EQ(t.update({goal(1, 1.0, GoalStatusCode::kSucceeded),
                      goal(2, 5.0, GoalStatusCode::kSucceeded)}),
            End::kSucceeded);
  // Told once: the same message again says nothing.
  EXPECT_FALSE(t.update({goal(2, 5.0, GoalStatusCode::kSucceeded)}));
}

TEST(NavGoalTracker, AbortedAndCanceledGoalsEndSo) {
  NavGoalTracker t;
  t.sent();
  EXPECT_EQ(t.update({goal(3, 1.0, GoalStatusCode::kAborted)}), End::kAborted);
  t.sent();
  EXPECT_FALSE(t.update({goal(4, 2.0, GoalStatusCode::kAccepted)}));
  EXPECT_EQ(t.update({goal(4, 2.0, GoalStatusCode::kCanceled)}), End::kCanceled);
}

TEST(NavGoalTracker, ANewerGoalOfSomeoneElsePreemptsGvdxsGoal) {
  NavGoalTracker t;
  t.sent();
  EXPECT_FALSE(t.update({goal(5, 1.0, GoalStatusCode::kExecuting)}));
  EXPECT_EQ(t.update({goal(5, 1.0, GoalStatusCode::kExecuting),
                      goal(6, 2.0, GoalStatusCode::kExecuting)}),
            End::kPreempted);
}

TEST(NavGoalTracker, ClearForgetsTheGoal) {
  NavGoalTracker t;
  t.sent();
  t.clear();
  EXPECT_FALSE(t.update({goal(7, 1.0, GoalStatusCode::kAborted)}));
  EXPECT_FALSE(t.accepted());
}

}  // namespace
}  // namespace gvdx
