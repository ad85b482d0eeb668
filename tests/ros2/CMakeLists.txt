gvdx_add_test(ros2_tests frames_test.cpp goal_tracker_test.cpp map_gate_test.cpp names_test.cpp
              recording_test.cpp ros2_config_test.cpp LIBS gvdx_ros2)
