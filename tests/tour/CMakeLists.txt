gvdx_add_test(tour_tests tour_test.cpp)
