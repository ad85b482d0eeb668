target_sources(gvdx_core PRIVATE classic_frontier_explorer.cpp registry.cpp rrt_explorer.cpp
                                 heuristic_frontiers.cpp gvd_explorer.cpp)
