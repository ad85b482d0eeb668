add_test(NAME cli.bad_input COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_test.sh $<TARGET_FILE:gvdx>)
add_test(NAME cli.gvd_plan COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gvd_plan_test.sh $<TARGET_FILE:gvdx>)
add_test(NAME cli.soak_rerun COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/soak_rerun_test.sh $<TARGET_FILE:gvdx>)
add_test(NAME cli.example_configs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/example_configs_test.sh $<TARGET_FILE:gvdx>
                 ${PROJECT_SOURCE_DIR}/config)
add_test(NAME cli.presets COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/presets_test.sh $<TARGET_FILE:gvdx>)
add_test(NAME cli.sensors COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sensors_test.sh $<TARGET_FILE:gvdx>)
add_test(NAME cli.soak_shard COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/soak_shard_test.sh $<TARGET_FILE:gvdx>)
add_test(NAME cli.floorplan COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/floorplan_test.sh $<TARGET_FILE:gvdx>)
add_test(NAME cli.team COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/team_test.sh $<TARGET_FILE:gvdx>)
add_test(NAME cli.report_html COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report_html_test.sh $<TARGET_FILE:gvdx>)
