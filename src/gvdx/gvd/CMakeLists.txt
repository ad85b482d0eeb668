target_sources(gvdx_gvd PRIVATE distance_transform.cpp gvd.cpp graph.cpp planner.cpp pooling.cpp thinning.cpp
                                 synthetic.cpp)
