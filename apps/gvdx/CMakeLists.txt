# The gvdx command line (build/bin/gvdx). Every cmd_*.cpp here is one subcommand.
file(GLOB gvdx_cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(gvdx ${gvdx_cli_sources})
target_link_libraries(gvdx PRIVATE gvdx_core gvdx_io gvdx_ompl CLI11::CLI11 gvdx_warnings)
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
