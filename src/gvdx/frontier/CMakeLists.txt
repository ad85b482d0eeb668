target_sources(gvdx_core PRIVATE wavefront.cpp goal_blacklist.cpp)
