# One static library per layer, gvdx_<module> (gvdx::<module> once installed), each linking only
# the layers below it, so that the dependencies point one way (docs/architecture.md):
#
#   common <- grid <- gvd, frontier, tour <- explore <- config <- sim <- bench <- apps, ros
#   io and viz (files, pictures) stand on grid alone; ompl on gvd; bench uses all of them;
#   ros2 (gvdx-ros2's ROS-free side, MCAP recordings) on sim and io; bench records with it.
#
# The headers are found in src/ here and in include/ once installed. tests/layers_test.sh checks
# every #include against this graph (written to layers.txt below): an include of a layer that is
# not below is a test failure, a call into one a link failure. gvdx::core is everything up to sim
# (no I/O, silent); gvdx::bench everything.

set(gvdx_layer_graph "")
# gvdx_layer(MODULE [DEPENDS layers...] [PUBLIC libs...] [PRIVATE libs...])
function(gvdx_layer module)
  cmake_parse_arguments(L "" "" "DEPENDS;PUBLIC;PRIVATE" ${ARGN})
  set(target gvdx_${module})
  add_library(${target} STATIC)
  add_library(gvdx::${module} ALIAS ${target})
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  list(TRANSFORM L_DEPENDS PREPEND gvdx_ OUTPUT_VARIABLE layer_targets)
  # gvdx_warnings is a build-only link: a static library's private links would otherwise drag it
  # into the export.
  target_link_libraries(${target} PUBLIC ${layer_targets} ${L_PUBLIC}
                                  PRIVATE $<BUILD_INTERFACE:gvdx_warnings> ${L_PRIVATE})
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME ${module})
  list(JOIN L_DEPENDS " " deps)
  set(gvdx_layer_graph "${gvdx_layer_graph}${module}: ${deps}\n" PARENT_SCOPE)
  set_property(GLOBAL APPEND PROPERTY GVDX_LAYER_TARGETS ${target})
  add_subdirectory(${module})
endfunction()

find_package(Threads REQUIRED)
gvdx_layer(common PUBLIC Threads::Threads)
gvdx_layer(grid DEPENDS common)
gvdx_layer(gvd DEPENDS grid)
gvdx_layer(frontier DEPENDS grid)
gvdx_layer(tour DEPENDS grid)
gvdx_layer(explore DEPENDS gvd frontier tour)
gvdx_layer(config DEPENDS explore)
gvdx_layer(sim DEPENDS config)
# yaml-cpp, PNG::PNG and librsvg are private, but a static library's consumers link them: the
# package config finds them again (find_dependency, pkg_check_modules).
gvdx_layer(io DEPENDS grid PUBLIC nlohmann_json::nlohmann_json PRIVATE yaml-cpp PNG::PNG)
gvdx_layer(viz DEPENDS grid PRIVATE PNG::PNG PkgConfig::RSVG)
# ROS 2 without ROS: gvdx-ros2's checks and config, and ROS 2 recordings (MCAP) of runs.
gvdx_layer(ros2 DEPENDS sim io)
gvdx_layer(ompl DEPENDS gvd)
gvdx_layer(bench DEPENDS sim io viz ompl ros2 PUBLIC Threads::Threads)
file(WRITE ${PROJECT_BINARY_DIR}/layers.txt "${gvdx_layer_graph}")

add_library(gvdx_core INTERFACE)
add_library(gvdx::core ALIAS gvdx_core)
target_link_libraries(gvdx_core INTERFACE gvdx_sim)
set_target_properties(gvdx_core PROPERTIES EXPORT_NAME core)
