target_sources(gvdx_ros2 PRIVATE frames.cpp goal_tracker.cpp map_gate.cpp names.cpp ros2_config.cpp)
