#pragma once
// Follows the goal gvdx sent on /goal_pose through the NavigateToPose action's status topic
// (action_msgs/GoalStatusArray). Nav2's bt_navigator turns each PoseStamped on /goal_pose into
// a NavigateToPose goal with an id of its own, so gvdx's goal is the first goal id that appears
// after the goal was sent; a newer one after it is someone else's goal, which pre-empted it.

#include <array>
#include <cstdint>
#include <optional>
#include <set>
#include <vector>

namespace gvdx {

/// action_msgs/GoalStatus values.
enum class GoalStatusCode : std::int8_t {
  kUnknown = 0,
  kAccepted = 1,
  kExecuting = 2,
  kCanceling = 3,
  kSucceeded = 4,
  kCanceled = 5,
  kAborted = 6,
};

struct GoalStatusEntry {
  std::array<std::uint8_t, 16> id{};
  double stamp_s = 0.0;  ///< when the action server accepted the goal
  std::int8_t status = 0;
};

class NavGoalTracker {
 public:
  /// How the goal gvdx sent ended, as the status topic tells it.
  enum class End { kSucceeded, kAborted, kCanceled, kPreempted };

  /// A goal was sent: the next new goal id is its.
  void sent();
  /// Forgets the goal (gvdx gave it up itself).
  void clear() {
    waiting_ = false;
    ours_.reset();
  }
  /// One status message; the end of gvdx's goal when this message ends it.
  std::optional<End> update(const std::vector<GoalStatusEntry>& list);
  /// The navigation took the goal (its id appeared).
  bool accepted() const { return ours_.has_value(); }

 private:
  std::set<std::array<std::uint8_t, 16>> seen_;
  bool waiting_ = false;  // sent, id not seen yet
  std::optional<std::array<std::uint8_t, 16>> ours_;
};

}  // namespace gvdx
