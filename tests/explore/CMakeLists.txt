gvdx_add_test(explore_tests all_methods_test.cpp decision_loop_test.cpp explorer_parts_test.cpp gvd_explorer_test.cpp
              gvd_pipeline_test.cpp)
