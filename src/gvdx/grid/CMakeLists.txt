target_sources(gvdx_core PRIVATE geometry.cpp distance_transform.cpp shortest_paths.cpp)
