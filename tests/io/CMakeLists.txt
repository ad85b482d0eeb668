gvdx_add_test(io_tests config_test.cpp)
gvdx_add_test(environments_tests environments_test.cpp)
