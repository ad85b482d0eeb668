#include "gvdx/ros2/goal_tracker.h"

#include <algorithm>

namespace gvdx {
namespace {

std::optional<NavGoalTracker::End> endOf(std::int8_t status) {
  switch (GoalStatusCode(status)) {
    case GoalStatusCode::kSucceeded:
      return NavGoalTracker::End::kSucceeded;
    case GoalStatusCode::kAborted:
      return NavGoalTracker::End::kAborted;
    case GoalStatusCode::kCanceled:
      return NavGoalTracker::End::kCanceled;
    default:
      return std::nullopt;
  }
}

}  // namespace

void NavGoalTracker::sent() {
  waiting_ = true;
  ours_.reset();
}

std::optional<NavGoalTracker::End> NavGoalTracker::update(
    const std::vector<GoalStatusEntry>& list) {
  // The goals this message shows for the first time, newest last.
  std::vector<const GoalStatusEntry*> fresh;
  for (const auto& e : list) {
    if (seen_.insert(e.id).second) fresh.push_back(&e);
  }
  std::stable_sort(fresh.begin(), fresh.end(),
                   [](const auto* a, const auto* b) { return a->stamp_s < b->stamp_s; });
  if (waiting_ && !fresh.empty()) {
    ours_ = fresh.front()->id;
    waiting_ = false;
    fresh.erase(fresh.begin());
  }
  if (!ours_) return std::nullopt;
  const auto mine =
      std::find_if(list.begin(), list.end(), [&](const auto& e) { return e.id == *ours_; });
  std::optional<End> end = mine != list.end() ? endOf(mine->status) : std::nullopt;
  if (!end && !fresh.empty()) end = End::kPreempted;  // a newer goal took over
  if (end) ours_.reset();
  return end;
}

}  // namespace gvdx
