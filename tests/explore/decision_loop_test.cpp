// The decision loop's rules (gvdx/explore/decision_loop.h), one scripted explorer per test, and
// the simulator driving its explorer through them.

#include "gvdx/explore/decision_loop.h"

#include <gtest/gtest.h>

#include "../sim/test_maps.h"
#include "gvdx/sim/simulation.h"
#include "scripted_explorer.h"

namespace gvdx {
namespace {

using testing::DecideInput;
using testing::ScriptedExplorer;

const Point2 kGoalA{1.0, 1.0}, kGoalB{2.0, 1.0};

struct LoopFixture {
  explicit LoopFixture(std::vector<Decision> script, std::set<int> ask = {})
      : explorer(std::move(script), std::move(ask)), loop(explorer, DecisionLoopOptions{}) {}
  std::optional<Decision> poll(double t) {
    const auto p = loop.poll(map, {0.5, 0.5, 0.0}, t, nullptr);
    return p ? std::optional<Decision>(p->decision) : std::nullopt;
  }
  const std::vector<DecideInput>& decides() const { return explorer.recording()->decides; }

  OccupancyGrid map{GridGeometry(20, 20, 0.1)};
  ScriptedExplorer explorer;
  DecisionLoop loop;
};

TEST(DecisionLoop, DecidesNothingBeforeTheWarmUpThenStarts) {
  LoopFixture f({Decision::goTo(kGoalA, {})});
  EXPECT_FALSE(f.poll(0.0));  // not started
  f.loop.start(0.0);
  EXPECT_TRUE(f.loop.warmingUp(0.4));
  EXPECT_FALSE(f.poll(0.4));
  const auto d = f.poll(0.5);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->kind, Decision::Kind::kGoal);
  ASSERT_EQ(f.decides().size(), 1u);
  EXPECT_EQ(f.decides()[0].reason, DecisionReason::kStart);
  EXPECT_FALSE(f.decides()[0].previous_goal);
  EXPECT_EQ(f.loop.goal(), kGoalA);
  EXPECT_FALSE(f.poll(0.6));  // driving: nothing is due
}

TEST(DecisionLoop, TheEndedGoalIsThePreviousGoalWithItsOutcome) {
  LoopFixture f({Decision::goTo(kGoalA, {}), Decision::goTo(kGoalB, {}), Decision::goTo(kGoalA, {}),
                 Decision::finished()});
  f.loop.start(0.0);
  f.poll(0.5);
  f.loop.goalEnded(GoalOutcome::kReached);
  f.poll(1.0);
  f.loop.goalEnded(GoalOutcome::kFailed);
  f.poll(2.0);
  f.loop.goalEnded(GoalOutcome::kPreempted);
  f.poll(3.0);
  ASSERT_EQ(f.decides().size(), 4u);
  EXPECT_EQ(f.decides()[1].reason, DecisionReason::kGoalReached);
  EXPECT_EQ(f.decides()[1].previous_goal, kGoalA);
  EXPECT_EQ(f.decides()[2].reason, DecisionReason::kGoalFailed);
  EXPECT_EQ(f.decides()[2].previous_goal, kGoalB);
  EXPECT_EQ(f.decides()[3].reason, DecisionReason::kRequested);  // pre-empted: no blame
  EXPECT_EQ(f.decides()[3].previous_goal, kGoalA);
  EXPECT_TRUE(f.loop.finished());
  f.loop.goalEnded(GoalOutcome::kReached);  // nothing active: ignored
  EXPECT_FALSE(f.poll(9.0));
}

TEST(DecisionLoop, AnExplorerThatAsksIsAskedWithTheActiveGoal) {
  LoopFixture f({Decision::goTo(kGoalA, {}), Decision::keepGoal()}, {1});
  f.loop.start(0.0);
  f.poll(0.5);
  OccupancyGrid& m = f.map;
  m.at({1, 1}) = kFree;
  f.loop.observe(m, {CellBox::of(m.geometry())}, {}, 0.6, nullptr);  // observe 0: no request
  EXPECT_FALSE(f.poll(0.6));
  m.at({2, 1}) = kFree;
  f.loop.observe(m, {CellBox::of(m.geometry())}, {}, 0.7, nullptr);  // observe 1 asks
  ASSERT_TRUE(f.poll(0.7));
  EXPECT_EQ(f.decides()[1].reason, DecisionReason::kRequested);
  EXPECT_EQ(f.decides()[1].previous_goal, kGoalA);
  EXPECT_EQ(f.loop.goal(), kGoalA);  // kept: still driving to it
  EXPECT_FALSE(f.poll(5.0));         // no idle retry while a goal is active
}

TEST(DecisionLoop, AWaitingExplorerIsAskedAgainAfterTheIdleRetry) {
  LoopFixture f({Decision::keepGoal(), Decision::goTo(kGoalA, {})});
  f.loop.start(0.0);
  f.poll(0.5);
  EXPECT_FALSE(f.loop.goal());
  EXPECT_FALSE(f.poll(0.9));
  ASSERT_TRUE(f.poll(1.0));  // 0.5 + idle_retry_s
  EXPECT_EQ(f.decides()[1].reason, DecisionReason::kRequested);
  EXPECT_FALSE(f.decides()[1].previous_goal);
}

TEST(DecisionLoop, AGoalOutcomeWinsOverARequestInTheSamePoll) {
  LoopFixture f({Decision::goTo(kGoalA, {}), Decision::goTo(kGoalB, {})}, {0});
  f.loop.start(0.0);
  f.poll(0.5);
  f.map.at({1, 1}) = kFree;
  f.loop.observe(f.map, {CellBox::of(f.map.geometry())}, {}, 0.6, nullptr);
  f.loop.goalEnded(GoalOutcome::kFailed);
  f.poll(0.6);
  EXPECT_EQ(f.decides()[1].reason, DecisionReason::kGoalFailed);
  f.loop.goalEnded(GoalOutcome::kReached);
  EXPECT_EQ(f.poll(0.7)->kind, Decision::Kind::kFinished);
  EXPECT_EQ(f.decides()[2].reason, DecisionReason::kGoalReached);  // the request was used up
}

TEST(DecisionLoop, StartAgainForgetsTheGoalAndFinish) {
  LoopFixture f({Decision::goTo(kGoalA, {}), Decision::finished(), Decision::goTo(kGoalB, {})});
  f.loop.start(0.0);
  f.poll(0.5);
  f.loop.goalEnded(GoalOutcome::kReached);
  f.poll(1.0);
  ASSERT_TRUE(f.loop.finished());
  f.loop.start(10.0);
  EXPECT_FALSE(f.loop.finished());
  EXPECT_FALSE(f.poll(10.2));
  ASSERT_TRUE(f.poll(10.5));
  EXPECT_EQ(f.decides()[2].reason, DecisionReason::kStart);
  EXPECT_FALSE(f.decides()[2].previous_goal);
}

TEST(GoalProgressWatch, StallsOnlyAfterTheTimeoutWithoutComingCloser) {
  GoalProgressWatch watch(10.0, 0.1);
  watch.start({10.0, 0.0}, {0.0, 0.0}, 0.0);
  EXPECT_FALSE(watch.stalled({0.05, 0.0}, 9.0));  // 5 cm is not progress, but 9 s < 10 s
  EXPECT_FALSE(watch.stalled({1.0, 0.0}, 9.5));   // progress: the clock restarts
  EXPECT_FALSE(watch.stalled({1.0, 0.0}, 19.0));
  EXPECT_TRUE(watch.stalled({1.0, 0.0}, 19.6));
  watch.restartClock(20.0);  // a pose outage does not count
  EXPECT_FALSE(watch.stalled({1.0, 0.0}, 29.0));
}

// The simulator's explorer sees the loop's rules: an idle retry with no previous goal, a goal
// that fails (in a wall: no path) with itself as previous goal, a reached goal likewise.
TEST(DecisionLoop, TheSimulatorDrivesItsExplorerThroughTheLoop) {
  const OccupancyGrid truth = testing::roomsWithDoors();
  const Pose2 start{1.5, 1.5, 0.0};
  const Point2 reachable{2.0, 1.5}, in_wall{0.0, 0.0};
  auto explorer = std::make_unique<ScriptedExplorer>(std::vector<Decision>{
      Decision::keepGoal(), Decision::goTo(in_wall, {}), Decision::goTo(reachable, {})});
  const auto recording = explorer->recording();
  RunConfig config;
  Simulation sim(truth, config, {"scripted", start, 1, true, {}}, std::move(explorer));
  const RunResult result = sim.run();
  const auto& d = recording->decides;
  ASSERT_EQ(d.size(), 4u);
  EXPECT_EQ(d[0].reason, DecisionReason::kStart);
  EXPECT_NEAR(d[0].time_s, config.loop.warmup_s, config.sim.dt_s);
  EXPECT_EQ(d[1].reason, DecisionReason::kRequested);
  EXPECT_FALSE(d[1].previous_goal);
  EXPECT_NEAR(d[1].time_s - d[0].time_s, config.loop.idle_retry_s, config.sim.dt_s);
  EXPECT_EQ(d[2].reason, DecisionReason::kGoalFailed);
  EXPECT_EQ(d[2].previous_goal, in_wall);
  EXPECT_EQ(d[3].reason, DecisionReason::kGoalReached);
  EXPECT_EQ(d[3].previous_goal, reachable);
  EXPECT_EQ(result.decisions, 4);
  EXPECT_EQ(result.goals_failed, 1);
  EXPECT_EQ(result.goals_reached, 1);
}

}  // namespace
}  // namespace gvdx
