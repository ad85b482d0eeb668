gvdx_add_test(io_tests cli_parse_test.cpp config_test.cpp map_io_test.cpp LIBS PNG::PNG)
gvdx_add_test(environments_tests environments_test.cpp)
