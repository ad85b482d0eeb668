gvdx_add_test(sim_tests simulation_test.cpp components_test.cpp)
