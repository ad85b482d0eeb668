#include "gvdx/explore/gvd/presets.h"

namespace gvdx {

GvdExplorerOptions gvdDefaultPreset() {
  return {};
}

GvdExplorerOptions gvdPaperPreset() {
  GvdExplorerOptions o;
  o.frontiers.delta = 3;
  o.sets.realtime = "new";
  o.sets.min_gain_cells = 0;
  o.cost.units = "cells";
  o.cost.gamma = 2.0;
  o.global.frontier_reward = true;
  o.observed_goal.enabled = false;
  o.standability.enabled = false;
  o.approach.enabled = false;
  o.blacklist.enabled = false;
  o.path_limits.enabled = false;
  o.pockets.enabled = false;
  o.passing_pockets.enabled = false;
  o.departure_pockets.enabled = false;
  o.goal_keeping.enabled = false;
  o.global_pockets.enabled = false;
  o.fallback.enabled = false;
  o.view_poses.enabled = false;
  o.last_look.enabled = false;
  o.finish.enabled = false;
  o.team.enabled = false;
  return o;
}

}  // namespace gvdx
