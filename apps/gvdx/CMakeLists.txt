# The gvdx command line (build/bin/gvdx). Every cmd_*.cpp here is one subcommand.
file(GLOB gvdx_cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(gvdx ${gvdx_cli_sources})
target_link_libraries(gvdx PRIVATE gvdx_bench gvdx_ros2 CLI11::CLI11 gvdx_warnings)
# The git revision of every build, for the bench's log header (cmake/git_revision.cmake).
set(gvdx_revision_header ${CMAKE_CURRENT_BINARY_DIR}/generated/gvdx_git_revision.h)
add_custom_target(gvdx_git_revision
                  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${gvdx_revision_header}
                          -P ${PROJECT_SOURCE_DIR}/cmake/git_revision.cmake
                  BYPRODUCTS ${gvdx_revision_header}
                  COMMENT "git revision" VERBATIM)
add_dependencies(gvdx gvdx_git_revision)
target_include_directories(gvdx PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
# An installed gvdx looks for its maps at this path relative to its own directory (main.cpp),
# bin/ -> share/gvdx/maps under GNUInstallDirs; without it, gvdx_io's default: the source tree's
# maps/ (src/gvdx/io/CMakeLists.txt).
file(RELATIVE_PATH gvdx_installed_maps_relpath /${CMAKE_INSTALL_BINDIR}
     /${CMAKE_INSTALL_DATADIR}/gvdx/maps)
target_compile_definitions(gvdx PRIVATE GVDX_VERSION="${PROJECT_VERSION}"
                                        GVDX_INSTALLED_MAPS_RELPATH="${gvdx_installed_maps_relpath}")
