# The gvdx command line (build/bin/gvdx). Every cmd_*.cpp here is one subcommand.
file(GLOB gvdx_cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(gvdx ${gvdx_cli_sources})
target_link_libraries(gvdx PRIVATE gvdx_core gvdx_io CLI11::CLI11 gvdx_warnings)
target_compile_definitions(gvdx PRIVATE GVDX_VERSION="${PROJECT_VERSION}"
                                        GVDX_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")
# OMPL (Debian libompl-dev) for `gvdx plan --planner informed-rrt`; optional.
find_package(ompl QUIET)
if(OMPL_FOUND)
  target_include_directories(gvdx SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(gvdx PRIVATE ${OMPL_LIBRARIES})
  target_compile_definitions(gvdx PRIVATE GVDX_HAVE_OMPL=1)
endif()
