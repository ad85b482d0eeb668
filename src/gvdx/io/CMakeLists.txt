target_sources(gvdx_io PRIVATE cli_parse.cpp config.cpp environments.cpp map_io.cpp run_record.cpp)
# Where defaultMapsDirectory() finds the built-in environments (overridable by $GVDX_MAPS_DIR).
target_compile_definitions(gvdx_io PRIVATE GVDX_DEFAULT_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")
