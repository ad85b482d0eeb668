target_sources(gvdx_core PRIVATE world.cpp laser.cpp mapper.cpp robot.cpp navigation.cpp simulation.cpp
                                 floor_plan.cpp coverage_bound.cpp)
