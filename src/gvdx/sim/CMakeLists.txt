target_sources(gvdx_sim PRIVATE world.cpp laser.cpp mapper.cpp robot.cpp navigation.cpp simulation.cpp simulated_team.cpp team_starts.cpp finish_check.cpp localization.cpp
                                 floor_plan.cpp coverage_bound.cpp)
