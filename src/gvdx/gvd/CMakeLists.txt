target_sources(gvdx_gvd PRIVATE chain_graph.cpp gvd.cpp graph.cpp planner.cpp pooling.cpp thinning.cpp
                                 synthetic.cpp coverage.cpp)
