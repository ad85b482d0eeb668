gvdx_add_test(grid_tests geometry_test.cpp)
