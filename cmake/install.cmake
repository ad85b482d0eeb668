# `cmake --install build --prefix P` and `cpack -G DEB` (docs/install.md): the gvdx command in
# bin/, the static libraries in lib/, the headers in include/gvdx/, the CMake package (gvdxConfig)
# in lib/cmake/gvdx and the built-in maps and example configurations in share/gvdx/.
include(CMakePackageConfigHelpers)

set(gvdx_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/gvdx)
get_property(gvdx_layer_targets GLOBAL PROPERTY GVDX_LAYER_TARGETS)
install(TARGETS ${gvdx_layer_targets} gvdx_core EXPORT gvdxTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS gvdx RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/gvdx/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/gvdx
        FILES_MATCHING PATTERN "*.h")
install(EXPORT gvdxTargets NAMESPACE gvdx:: DESTINATION ${gvdx_cmake_dir})

if(TARGET gvdx_ompl_libraries)
  set(gvdx_have_ompl TRUE)
else()
  set(gvdx_have_ompl FALSE)
endif()
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/gvdxConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/gvdxConfig.cmake
                              INSTALL_DESTINATION ${gvdx_cmake_dir})
# 0.x: only the same minor version is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/gvdxConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/gvdxConfig.cmake ${PROJECT_BINARY_DIR}/gvdxConfigVersion.cmake
        DESTINATION ${gvdx_cmake_dir})

# share/gvdx/maps is where an installed gvdx looks for its environments (apps/gvdx/main.cpp).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/maps/ DESTINATION ${CMAKE_INSTALL_DATADIR}/gvdx/maps
        FILES_MATCHING PATTERN "*.yaml" PATTERN "*.pgm" PATTERN "previews" EXCLUDE
        PATTERN "real" EXCLUDE)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/maps/real DESTINATION ${CMAKE_INSTALL_DATADIR}/gvdx/maps)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/config/ DESTINATION ${CMAKE_INSTALL_DATADIR}/gvdx/config
        FILES_MATCHING PATTERN "*.yaml")

# One Debian package, -dev style: the command, the libraries, the headers and the CMake package.
# Depends: what bin/gvdx loads (Debian 12's libyaml-cpp0.7, libpng16-16, libompl16 with the Boost
# 1.74 and ODE libraries OMPL links,
# as ldd bin/gvdx lists them); Recommends: the -dev packages find_package(gvdx) needs to link a
# consumer against the static libraries (their private dependencies, see gvdxConfig.cmake.in).
set(CPACK_PACKAGE_NAME gvdx)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "gvdx")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "GVD-based autonomous robot exploration: library, simulator and command line")
set(CPACK_PACKAGE_CONTACT "gvdx maintainers <gvdx@localhost>")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "gvdx maintainers <gvdx@localhost>")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(gvdx_deb_depends "libc6, libstdc++6, libgcc-s1, libyaml-cpp0.7, libpng16-16, librsvg2-2, libcairo2")
if(gvdx_have_ompl)
  string(APPEND gvdx_deb_depends ", libompl16, libboost-serialization1.74.0,"
                                 " libboost-filesystem1.74.0, libode8")
endif()
set(CPACK_DEBIAN_PACKAGE_DEPENDS "${gvdx_deb_depends}")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS
    "cmake, pkg-config, libyaml-cpp-dev, libpng-dev, librsvg2-dev, nlohmann-json3-dev, libompl-dev, libboost-serialization-dev, libboost-filesystem-dev, libboost-system-dev")
include(CPack)
