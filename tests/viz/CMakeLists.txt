gvdx_add_test(viz_tests viz_test.cpp LIBS PNG::PNG)
