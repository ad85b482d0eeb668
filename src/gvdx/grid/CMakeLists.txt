target_sources(gvdx_grid PRIVATE geometry.cpp distance_transform.cpp feature_transform.cpp shortest_paths.cpp)
