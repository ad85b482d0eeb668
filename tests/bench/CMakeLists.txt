gvdx_add_test(bench_tests bench_test.cpp reference_tour_test.cpp statistics_test.cpp LIBS gvdx_ompl)
# The command line's exit codes and messages for bad bench input (runs the built gvdx).
if(TARGET gvdx)
  add_test(NAME bench_cli_bad_input
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_cli_test.sh $<TARGET_FILE:gvdx>)
endif()
# A sharded bench merged equals the unsharded one; missing and broken shards are named.
if(TARGET gvdx)
  add_test(NAME bench_shard_merge
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/shard_merge_test.sh $<TARGET_FILE:gvdx>)
endif()
# runs.db in OMPL's benchmark schema, read back with the sqlite3 command-line tool.
if(TARGET gvdx)
  add_test(NAME bench_runs_db
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/runs_db_test.sh $<TARGET_FILE:gvdx>)
endif()
# scripts/lead_table.py's ratios to the best baseline (docs/method.md, "Against the best baseline").
add_test(NAME bench_lead_table COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lead_table_test.sh)
