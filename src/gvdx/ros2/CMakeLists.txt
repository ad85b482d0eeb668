target_sources(gvdx_ros2 PRIVATE cdr.cpp frames.cpp goal_tracker.cpp map_gate.cpp mcap_writer.cpp
                                 messages.cpp names.cpp ros2_config.cpp run_recorder.cpp)
