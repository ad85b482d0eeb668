#include "gvdx/explore/gvd/options.h"

namespace gvdx {

void GvdFrontierStageOptions::visit(OptionVisitor& v) {
  v.field("source", source,
          "heuristic frontiers on GVD nodes (gvd, the paper) or classic frontiers (wavefront, "
          "ablation)",
          {"gvd", "wavefront"});
  v.field("delta", delta,
          "Algorithm 1: a GVD node is a frontier with more than delta unknown "
          "cells",
          {0, 1e6});
  v.field("disc_margin_cells", disc_margin_cells,
          "unknown cells (bordering free space) within node radius + this margin count [cells]",
          {0.0, 100.0});
  v.field("window_m", window_m, "M: side of the local window centred on the robot [m]", kPositive);
  v.field("match_radius_m", match_radius_m,
          "a local frontier this close to a remembered one is the same frontier [m]", kPositive);
  v.field("observe_period_s", observe_period_s,
          "local extraction after scans at most this often (simulated time) [s]", kNonNegative);
}

void GvdSetsOptions::visit(OptionVisitor& v) {
  v.field("realtime", realtime,
          "V_current: the whole current local extraction (window) or only the frontiers first "
          "extracted since the previous decision (new, the paper's timestamps)",
          {"window", "new"});
  v.field("min_gain_cells", min_gain_cells,
          "frontiers with at most this many unknown cells in the gain radius have no gain "
          "(the paper: 0)",
          {0, 1e9});
  v.field("local_strategies", local_strategies, "ablation: false runs the global strategy only");
}

void GvdCostOptions::visit(OptionVisitor& v) {
  v.field("path", path, "G: GVD path distance (gvd, the paper) or straight line (euclidean)",
          {"gvd", "euclidean"});
  v.field("units", units,
          "units of C = G - t I: metres (G in m, I in m^2) or cells (G in cells, I in unknown "
          "cells, the paper's grid)",
          {"metres", "cells"});
  v.field("gamma", gamma, "weight of the information gain I in C = G - t I (per unit of I)",
          kNonNegative);
  v.field("lambda_realtime_m", lambda_realtime_m,
          "real-time local strategy: gain ignored while G < lambda (paper: large) [m]",
          kNonNegative);
  v.field("lambda_local_m", lambda_local_m,
          "local strategy: gain ignored while G < lambda (paper: 0) [m]", kNonNegative);
  v.field("lambda_global_m", lambda_global_m,
          "greedy global order (ablation): gain ignored while G < lambda [m]", kNonNegative);
}

void GvdGlobalOptions::visit(OptionVisitor& v) {
  v.field("order", order,
          "order of global clusters: ant-colony open tour (tsp) or the "
          "lowest cost (greedy, ablation)",
          {"tsp", "greedy"});
  v.field("cluster_radius_m", cluster_radius_m,
          "global frontiers within this of a seed form a cluster [m]", kNonNegative);
  v.field("max_clusters", max_clusters,
          "at most this many clusters (largest gain first) in the tour", {1, 1000});
  v.field("frontier_reward", frontier_reward,
          "arcs into a cluster cost its path less gamma times its gain (the paper's reward)");
  v.field("matrix_threads", matrix_threads,
          "threads the path lengths between clusters are searched on (the same tour on any "
          "number)",
          {1, 64});
  v.section("ant_colony", ant_colony, "the ant colony that orders global clusters");
}

void GvdPreemptOptions::visit(OptionVisitor& v) {
  v.field("enabled", enabled, "new real-time local frontiers preempt local and global goals");
}

void ObservedGoalPolicy::visit(OptionVisitor& v) {
  v.field("enabled", enabled, "choose a new goal as soon as the goal's frontier was observed");
  v.field("margin_m", margin_m,
          "observed: the goal's disc grown by this holds <= delta unknown boundary cells [m]",
          kNonNegative);
}

void StandabilityPolicy::visit(OptionVisitor& v) {
  v.field("enabled", enabled,
          "a GVD frontier is a goal only when its radius is at least the inflation radius");
}

void ApproachPolicy::visit(OptionVisitor& v) {
  v.field("enabled", enabled, "move the goal from the node towards its unknown cells");
  v.field("max_m", max_m, "by up to this, through standable known free cells [m]", kNonNegative);
}

void BlacklistPolicy::visit(OptionVisitor& v) {
  v.field("enabled", enabled,
          "a failed goal, or one reached whose frontier stays, is not chosen again until the map "
          "around it changes");
  v.field("radius_m", radius_m, "a blacklisted goal blocks goals this close [m]", kPositive);
  v.field("strikes", strikes, "failures at one place before it is given up for good", {1, 1000});
}

void PathLimitsPolicy::visit(OptionVisitor& v) {
  v.field("enabled", enabled, "limit the GVD path of real-time and local frontiers");
  v.field("realtime_max_path_m", realtime_max_path_m,
          "a window frontier with a longer GVD path is reserved, not real-time local [m]",
          kNonNegative);
  v.field("local_max_path_m", local_max_path_m,
          "a reserved frontier with a longer GVD path is left to the global strategy [m]",
          kNonNegative);
}

void PocketsPolicy::visit(OptionVisitor& v) {
  v.field("enabled", enabled,
          "with no real-time local frontier, visit the classic frontiers the GVD does not show "
          "around the robot before the local and global strategies");
  v.field("window_m", window_m, "the square around the robot searched for pockets [m]", kPositive);
}

void PassingPocketsPolicy::visit(OptionVisitor& v) {
  v.field("enabled", enabled,
          "the nearest pocket within radius_m of free-space path joins the real-time local "
          "frontiers");
  v.field("radius_m", radius_m, "free-space path from the robot to a passing pocket [m]",
          kPositive);
}

void DeparturePocketsPolicy::visit(OptionVisitor& v) {
  v.field("enabled", enabled, "clear a pocket before a goal leave_m from it takes the robot away");
  v.field("leave_m", leave_m, "a goal this far from a pocket leaves it behind [m]", kNonNegative);
  v.field("radius_m", radius_m, "pockets within this free-space path of the robot [m]", kPositive);
}

void GoalKeepingPolicy::visit(OptionVisitor& v) {
  v.field("enabled", enabled, "asked again on the way, keep the frontier the robot heads for");
  v.field("switch_margin_m", switch_margin_m,
          "another real-time or local frontier takes over only when it costs this much less [m]",
          kNonNegative);
  v.field("keep_global_goal", keep_global_goal,
          "keep a global goal while its frontier is a global candidate instead of solving the "
          "tour again");
}

void GlobalPocketsPolicy::visit(OptionVisitor& v) {
  v.field("enabled", enabled,
          "the global strategy also orders the classic frontiers no GVD frontier shows");
}

void FallbackPolicy::visit(OptionVisitor& v) {
  v.field("enabled", enabled,
          "with all three sets empty, go to classic frontiers (then retries) before finishing");
  v.field("order", order,
          "order of the fallback's frontiers: nearest by free-space steps, or an ant-colony open "
          "tour (tsp)",
          {"nearest", "tsp"});
}

void ViewPosesPolicy::visit(OptionVisitor& v) {
  v.field("enabled", enabled,
          "in the fallback, look at frontiers whose goal could not see them, or with nowhere to "
          "stand, from the standing cell that sees most of them");
  v.field("min_distance_m", min_distance_m,
          "a view pose nearer the robot than this is no goal (the navigator's goal tolerance) [m]",
          kNonNegative);
  v.section("search", search, "the view-pose search");
}

void LastLookPolicy::visit(OptionVisitor& v) {
  v.field("enabled", enabled,
          "before finishing, visit the classic frontiers shorter than classic.min_size_m that "
          "open onto unknown space");
  v.field("min_size_m", min_size_m, "the last look's shortest frontier [m]", kNonNegative);
  v.field("depth_m", depth_m,
          "a frontier opens onto unknown space when a ray from its goal through it runs this far "
          "through unknown cells [m]",
          kPositive);
  v.field("min_new_cells", min_new_cells, "a look that maps no more cells counts as idle",
          {0, 1000000});
}

void FinishPolicy::visit(OptionVisitor& v) {
  v.field("enabled", enabled, "end the fallback's series of goals by the rules below");
  v.field("idle_goals", idle_goals,
          "finish after this many fallback goals in a row that mapped no cell (0: never)",
          {0, 1000000});
  v.field("min_new_cells", min_new_cells,
          "a classic fallback goal that maps no more cells than this counts as idle", {0, 1000000});
  v.field("on_return", on_return,
          "finish rather than send the robot back where it was before its last fallback goal "
          "while the map gained no cell");
}

void TeamPartitionPolicy::visit(OptionVisitor& v) {
  v.field("enabled", enabled,
          "teams: each robot explores the frontiers it reaches first along the GVD, and takes "
          "others' only when it has none");
  v.field("goal_radius_m", goal_radius_m,
          "teams: a frontier this close to another robot's goal is that robot's [m]", kNonNegative);
}

void GvdExplorerOptions::visit(OptionVisitor& v) {
  v.section("frontiers", frontiers, "the paper: heuristic frontiers (Algorithm 1) and memory");
  v.section("sets", sets, "the paper: V_current, V_local, V_global");
  v.section("cost", cost, "the paper: C = G - t I (Eq. 1, 2)");
  v.section("global", global, "the paper: global strategy (clusters, ant-colony open tour)");
  v.section("preempt", preempt, "the paper: real-time local frontiers preempt goals");
  v.section("observed_goal", observed_goal, "addition: give up a goal whose frontier was seen");
  v.section("standability", standability, "addition: goals where the robot can stand");
  v.section("approach", approach, "addition: goals moved towards the frontier");
  v.section("blacklist", blacklist, "addition: failed goals are not chosen again");
  v.section("path_limits", path_limits, "addition: local strategies limited by GVD path");
  v.section("pockets", pockets, "addition: classic frontiers around the robot");
  v.section("passing_pockets", passing_pockets, "addition: pockets the robot drives past");
  v.section("departure_pockets", departure_pockets,
            "addition: pockets cleared before a goal takes the robot away");
  v.section("goal_keeping", goal_keeping, "addition: hysteresis when asked again on the way");
  v.section("global_pockets", global_pockets, "addition: classic frontiers in the global tour");
  v.section("fallback", fallback, "addition: classic frontiers when the GVD shows none");
  v.section("view_poses", view_poses, "addition: looks at frontiers with nowhere to stand");
  v.section("last_look", last_look, "addition: short openings before finishing");
  v.section("finish", finish, "addition: when the fallback's series ends");
  v.section("team", team, "addition: robots of a team divide the GVD (docs/multi-robot.md)");
  v.section("gvd", gvd, "the incremental GVD");
  v.section("classic", classic, "classic frontiers (pockets, fallback, wavefront source)");
}

}  // namespace gvdx
