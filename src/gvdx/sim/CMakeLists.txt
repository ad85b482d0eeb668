target_sources(gvdx_core PRIVATE world.cpp laser.cpp mapper.cpp robot.cpp navigation.cpp simulation.cpp run_config.cpp simulated_robot.cpp finish_check.cpp localization.cpp
                                 floor_plan.cpp coverage_bound.cpp)
