gvdx_add_test(bench_tests bench_test.cpp reference_tour_test.cpp LIBS gvdx_ompl)
# The command line's exit codes and messages for bad bench input (runs the built gvdx).
if(TARGET gvdx)
  add_test(NAME bench_cli_bad_input
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_cli_test.sh $<TARGET_FILE:gvdx>)
endif()
