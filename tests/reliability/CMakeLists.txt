gvdx_add_test(reliability_tests failure_modes_test.cpp soak_test.cpp fuzz_regression_test.cpp
              soak_regression_test.cpp)
