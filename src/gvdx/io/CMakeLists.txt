target_sources(gvdx_io PRIVATE cli_parse.cpp config.cpp environments.cpp map_io.cpp text_file.cpp)
# Where defaultMapsDirectory() finds the built-in environments (overridable by $GVDX_MAPS_DIR).
target_compile_definitions(gvdx_io PRIVATE GVDX_DEFAULT_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")
# The sensor profiles (config/sensors/*.yaml), built in as strings; written at configure time,
# which a change to any of the files reruns.
file(GLOB sensor_profile_files CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/config/sensors/*.yaml")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${sensor_profile_files})
list(JOIN sensor_profile_files "," SOURCES)
set(OUT "${CMAKE_CURRENT_BINARY_DIR}/sensor_profiles_data.cpp")
include("${PROJECT_SOURCE_DIR}/cmake/embed_sensor_profiles.cmake")
target_sources(gvdx_io PRIVATE sensor_profiles.cpp "${OUT}")
