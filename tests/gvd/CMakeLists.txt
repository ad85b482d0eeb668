gvdx_add_test(gvd_tests chain_graph_test.cpp connectivity_test.cpp feature_transform_test.cpp gvd_test.cpp incremental_test.cpp
              planner_test.cpp pooling_test.cpp)
