# gvdx-ros2: the DDS-level ROS 2 topic interface (docs/ros2.md), over Debian's Eclipse Cyclone DDS
# (cyclonedds-dev, idlc from cyclonedds-tools). Added by the top-level CMakeLists.txt only when
# find_package(CycloneDDS) succeeds: the rest of gvdx builds and tests without it.
enable_language(C)

# The ROS 2 message types, written from their .msg definitions (idl/*.idl): final
# extensibility, no XTypes type information (what rmw_cyclonedds and rmw_fastrtps expect).
idlc_generate(TARGET gvdx_ros2_idl
              FILES idl/builtin_interfaces.idl idl/std_msgs.idl idl/geometry_msgs.idl
                    idl/nav_msgs.idl idl/tf2_msgs.idl idl/action_msgs.idl idl/sensor_msgs.idl
                    idl/visualization_msgs.idl idl/rosgraph_msgs.idl
              INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}/idl
              DEFAULT_EXTENSIBILITY final NO_TYPE_INFO)
# The generated C, as a library of its own (no gvdx warnings: the generator's code).
add_library(gvdx_ros2_msgs STATIC)
target_link_libraries(gvdx_ros2_msgs PUBLIC gvdx_ros2_idl CycloneDDS::ddsc)
set_target_properties(gvdx_ros2_msgs PROPERTIES LINKER_LANGUAGE C)

# The ROS-free bridge to the core, shared with the ROS 1 nodes (ros/gvdx_ros/src/bridge).
set(gvdx_bridge_dir ${PROJECT_SOURCE_DIR}/ros/gvdx_ros/src/bridge)
add_library(gvdx_ros2_bridge STATIC ${gvdx_bridge_dir}/explorer_core.cpp
                                    ${gvdx_bridge_dir}/config.cpp ${gvdx_bridge_dir}/sim_core.cpp)
target_include_directories(gvdx_ros2_bridge PUBLIC ${PROJECT_SOURCE_DIR}/ros/gvdx_ros/include
                                                   ${gvdx_bridge_dir})
target_link_libraries(gvdx_ros2_bridge PUBLIC gvdx_sim gvdx_io PRIVATE gvdx_warnings)

add_executable(gvdx-ros2 src/main.cpp src/dds.cpp src/explorer.cpp src/log.cpp src/messages.cpp
                         src/sim.cpp src/wire.cpp src/wire_json.cpp
                         src/inject.cpp)
target_link_libraries(gvdx-ros2 PRIVATE gvdx_ros2 gvdx_ros2_bridge gvdx_ros2_msgs CLI11::CLI11
                                        gvdx_warnings)

# Bad input that gvdx-ros2 rejects before it starts DDS (exit code 2): no network is used. The
# loopback configuration stands guard should a regression let one through to DDS.
if(GVDX_BUILD_TESTS)
  add_test(NAME ros2.cli_bad_input
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_bad_input_test.sh $<TARGET_FILE:gvdx-ros2>)
  set_tests_properties(ros2.cli_bad_input PROPERTIES ENVIRONMENT
                       "CYCLONEDDS_URI=file://${CMAKE_CURRENT_SOURCE_DIR}/cyclonedds-loopback.xml")
endif()
