cmake_minimum_required(VERSION 3.16)
project(gvdx_ros LANGUAGES CXX)

# Built by ros/build.sh in a catkin workspace under build-ros/ (never by the plain CMake build of
# the repository, which must keep working on machines without ROS).
# C++17 for everything that includes ROS headers: ROS 1's generated messages use
# std::allocator<void>::rebind, removed in C++20. The core and the bridge to it are C++20 and
# include no ROS headers (include/gvdx_ros/bridge.h is the only shared header, plain C++17).
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

set(_ros_deps roscpp std_msgs std_srvs geometry_msgs sensor_msgs nav_msgs map_msgs
    visualization_msgs actionlib actionlib_msgs move_base_msgs rosgraph_msgs tf2 tf2_ros
    tf2_geometry_msgs)
find_package(catkin REQUIRED COMPONENTS ${_ros_deps} message_generation)

add_message_files(FILES ExplorerStatus.msg SimStatus.msg)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)

catkin_package(CATKIN_DEPENDS ${_ros_deps} message_runtime)

# The ROS-free core, from the repository this package lives in (ros/gvdx_ros -> ../..). The
# workspace links this package in through a symlink, so resolve it first. EXCLUDE_FROM_ALL: only
# the libraries the nodes link are built (no CLI, tests or benchmarks).
get_filename_component(_pkg_real "${CMAKE_CURRENT_SOURCE_DIR}" REALPATH)
get_filename_component(_repo_root "${_pkg_real}/../.." ABSOLUTE)
set(GVDX_ROOT "${_repo_root}" CACHE PATH "Root of the gvdx repository (holds src/gvdx)")
if(NOT EXISTS "${GVDX_ROOT}/src/gvdx/CMakeLists.txt")
  message(FATAL_ERROR "gvdx_ros: no gvdx core at GVDX_ROOT=${GVDX_ROOT}")
endif()
set(GVDX_BUILD_TESTS OFF CACHE BOOL "" FORCE)
set(GVDX_BUILD_BENCH OFF CACHE BOOL "" FORCE)
add_subdirectory("${GVDX_ROOT}" gvdx EXCLUDE_FROM_ALL)

set(_warn -Wall -Wextra -Wpedantic)
if(GVDX_WERROR)  # the core's option, also honoured here (ros/build.sh turns it on)
  list(APPEND _warn -Werror)
endif()

# The bridge: C++20 over the core, no ROS. The explorer's side reads the configuration tree and
# runs an explorer, below the simulator; the sim node's side adds the simulator (never the bench:
# tests/layers_test.py checks both).
add_library(gvdx_ros_bridge STATIC src/bridge/explorer_core.cpp src/bridge/config.cpp)
target_link_libraries(gvdx_ros_bridge PRIVATE gvdx_config gvdx_io)
add_library(gvdx_ros_sim_bridge STATIC src/bridge/sim_core.cpp)
target_link_libraries(gvdx_ros_sim_bridge PUBLIC gvdx_ros_bridge PRIVATE gvdx_sim gvdx_io)
foreach(bridge gvdx_ros_bridge gvdx_ros_sim_bridge)
  set_target_properties(${bridge} PROPERTIES CXX_STANDARD 20)
  target_include_directories(${bridge} PUBLIC include)
  target_compile_options(${bridge} PRIVATE ${_warn})
endforeach()

# Conversions between bridge types and ROS messages, parameters: shared by both nodes (C++17).
add_library(gvdx_ros_common STATIC src/conversions.cpp src/params.cpp)
target_include_directories(gvdx_ros_common PUBLIC include)
target_include_directories(gvdx_ros_common SYSTEM PUBLIC ${catkin_INCLUDE_DIRS})
target_link_libraries(gvdx_ros_common PUBLIC gvdx_ros_bridge ${catkin_LIBRARIES})
target_compile_options(gvdx_ros_common PRIVATE ${_warn})
add_dependencies(gvdx_ros_common ${PROJECT_NAME}_generate_messages_cpp ${catkin_EXPORTED_TARGETS})

foreach(node sim explorer)
  add_executable(${node}_node src/${node}_node.cpp)
  set_target_properties(${node}_node PROPERTIES OUTPUT_NAME ${node})
  target_link_libraries(${node}_node PRIVATE gvdx_ros_common)
  target_compile_options(${node}_node PRIVATE ${_warn})
endforeach()
target_link_libraries(sim_node PRIVATE gvdx_ros_sim_bridge)

install(TARGETS sim_node explorer_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY launch rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # Unit tests of the conversions (no master needed).
  catkin_add_gtest(gvdx_ros_conversions_test test/conversions_test.cpp)
  if(TARGET gvdx_ros_conversions_test)
    target_link_libraries(gvdx_ros_conversions_test gvdx_ros_common)
    target_compile_options(gvdx_ros_conversions_test PRIVATE ${_warn})
  endif()
  # The bridge to the core: simulator and explorer without ROS (C++20: it uses the core too).
  catkin_add_gtest(gvdx_ros_bridge_test test/bridge_test.cpp)
  if(TARGET gvdx_ros_bridge_test)
    set_target_properties(gvdx_ros_bridge_test PROPERTIES CXX_STANDARD 20)
    target_include_directories(gvdx_ros_bridge_test PRIVATE src/bridge ${GVDX_ROOT}/tests)
    target_link_libraries(gvdx_ros_bridge_test gvdx_ros_sim_bridge gvdx_bench)
    target_compile_options(gvdx_ros_bridge_test PRIVATE ${_warn})
  endif()
  # Integration tests under a real master (rostest starts one on a free port).
  add_rostest(test/topics.test)
  add_rostest(test/closed_loop.test)
  add_rostest(test/robustness.test)
  add_rostest(test/blacklist.test)
  add_rostest(test/probability_map.test)
  add_rostest(test/params.test)
  add_rostest(test/team_closed_loop.test)
endif()
