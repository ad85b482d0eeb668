# The gvdx command line (build/bin/gvdx). Every cmd_*.cpp here is one subcommand.
file(GLOB gvdx_cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(gvdx ${gvdx_cli_sources})
target_link_libraries(gvdx PRIVATE gvdx_core gvdx_io CLI11::CLI11 gvdx_warnings)
target_compile_definitions(gvdx PRIVATE GVDX_VERSION="${PROJECT_VERSION}"
                                        GVDX_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")
