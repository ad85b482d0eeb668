target_sources(gvdx_core PRIVATE classic_frontier_explorer.cpp registry.cpp rrt_explorer.cpp)
