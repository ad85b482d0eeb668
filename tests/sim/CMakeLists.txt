gvdx_add_test(sim_tests simulation_test.cpp simulated_robot_test.cpp components_test.cpp
              sensor_models_test.cpp team_test.cpp floor_plan_test.cpp)
