cmake_minimum_required(VERSION 3.25)
project(gvdx VERSION 0.1.0 LANGUAGES CXX)
include(GNUInstallDirs)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GVDX_WERROR "Treat warnings as errors" OFF)
option(GVDX_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GVDX_BUILD_TESTS "Build the GoogleTest suite" ON)
option(GVDX_BUILD_BENCH "Build the Google Benchmark microbenchmarks" ON)
option(GVDX_FUZZ "Build the libFuzzer targets in fuzz/ (clang; instruments everything)" OFF)
# Off where gvdx is a subproject (ros/gvdx_ros adds it EXCLUDE_FROM_ALL): its install rules and
# CPack settings would land in the parent's install and package.
option(GVDX_INSTALL "Install rules, the CMake package and cpack -G DEB" ${PROJECT_IS_TOP_LEVEL})

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# Deterministic runs are bit-for-bit identical on every build: no fused multiply-adds, even
# where -march=native offers them (the laser's paired ray walk must step exactly as RayWalk).
add_compile_options(-ffp-contract=off)

add_library(gvdx_warnings INTERFACE)
target_compile_options(gvdx_warnings INTERFACE -Wall -Wextra -Wpedantic $<$<BOOL:${GVDX_WERROR}>:-Werror>)
if(GVDX_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(GVDX_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "GVDX_FUZZ needs clang (libFuzzer): see fuzz/build.sh")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined -g)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(PNG REQUIRED)
# librsvg (with cairo) renders the charts' SVG to PNG, in gvdx_viz only (docs/dependencies.md).
pkg_check_modules(RSVG REQUIRED IMPORTED_TARGET librsvg-2.0 cairo)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)

add_subdirectory(src/gvdx)
add_subdirectory(apps/gvdx)
if(GVDX_INSTALL)
  include(cmake/install.cmake)  # cmake --install, find_package(gvdx CONFIG), cpack -G DEB
endif()
if(GVDX_FUZZ)
  add_subdirectory(fuzz)
endif()

if(GVDX_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(GVDX_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
# gvdx-ros2, the ROS 2 topic interface: only where Cyclone DDS is installed (docs/ros2.md).
# After enable_testing(): ros2/ registers a test of its own.
find_package(CycloneDDS QUIET)
if(CycloneDDS_FOUND)
  add_subdirectory(ros2)
else()
  message(STATUS "Cyclone DDS not found: gvdx-ros2 is not built (apt-get install cyclonedds-dev cyclonedds-tools)")
endif()

# The sanitizer build: LeakSanitizer's suppressions (third-party caches only,
# cmake/lsan_suppressions.cpp) compiled into every executable of the build.
function(gvdx_add_lsan_suppressions dir)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(t ${targets})
    get_target_property(type ${t} TYPE)
    if(type STREQUAL "EXECUTABLE")
      target_sources(${t} PRIVATE ${PROJECT_SOURCE_DIR}/cmake/lsan_suppressions.cpp)
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(d ${subdirs})
    gvdx_add_lsan_suppressions(${d})
  endforeach()
endfunction()
if(GVDX_SANITIZE)
  gvdx_add_lsan_suppressions(${PROJECT_SOURCE_DIR})
endif()
