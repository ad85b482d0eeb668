# The gvdx command line (build/bin/gvdx). Every cmd_*.cpp here is one subcommand.
file(GLOB gvdx_cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(gvdx ${gvdx_cli_sources})
target_link_libraries(gvdx PRIVATE gvdx_core gvdx_io CLI11::CLI11 gvdx_warnings)
# The git revision at configure time, for the bench's log header.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE GVDX_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET RESULT_VARIABLE gvdx_git_result)
if(NOT gvdx_git_result EQUAL 0 OR GVDX_GIT_REVISION STREQUAL "")
  set(GVDX_GIT_REVISION "unknown")
endif()
target_compile_definitions(gvdx PRIVATE GVDX_VERSION="${PROJECT_VERSION}"
                                        GVDX_GIT_REVISION="${GVDX_GIT_REVISION}"
                                        GVDX_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")
# OMPL (Debian libompl-dev) for `gvdx plan --planner informed-rrt`; optional.
find_package(ompl QUIET)
if(OMPL_FOUND)
  target_include_directories(gvdx SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(gvdx PRIVATE ${OMPL_LIBRARIES})
  target_compile_definitions(gvdx PRIVATE GVDX_HAVE_OMPL=1)
endif()
