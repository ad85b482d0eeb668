target_sources(gvdx_explore PRIVATE classic_frontier_explorer.cpp decision_loop.cpp registry.cpp rrt_explorer.cpp
                                 heuristic_frontiers.cpp disc_count_cache.cpp)
target_sources(gvdx_explore PRIVATE
  gvd/candidate.cpp gvd/candidate_sets.cpp gvd/classic_frontiers.cpp gvd/frontier_memory.cpp
  gvd/gvd_explorer.cpp gvd/options.cpp gvd/path_costs.cpp gvd/presets.cpp gvd/strategies.cpp
  gvd/policies/approach.cpp gvd/policies/enclosed_pockets.cpp gvd/policies/fallback.cpp gvd/policies/finish.cpp
  gvd/policies/goal_keeping.cpp gvd/policies/last_look.cpp gvd/policies/pockets.cpp
  gvd/policies/team_partition.cpp gvd/policies/view_poses.cpp)
