gvdx_add_test(io_tests config_test.cpp)
