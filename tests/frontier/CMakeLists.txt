gvdx_add_test(frontier_tests frontier_test.cpp standing_test.cpp view_pose_test.cpp)
