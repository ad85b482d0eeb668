# One test executable per module; gvdx_add_test(NAME sources... [LIBS libs...]).
function(gvdx_add_test name)
  cmake_parse_arguments(T "" "" "LIBS" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE gvdx_bench ${T_LIBS} GTest::gtest GTest::gtest_main gvdx_warnings)
  target_compile_definitions(${name} PRIVATE GVDX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

foreach(module grid io gvd frontier tour explore sim viz bench cli reliability ros2)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
# The layers point one way (src/gvdx/CMakeLists.txt); the checker itself can fail.
add_test(NAME layers.includes_point_down
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/layers_test.py ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR}/layers.txt)
add_test(NAME layers.checker_names_an_upward_include
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layers_selftest.sh
                 ${CMAKE_CURRENT_SOURCE_DIR}/layers_test.py)
if(GVDX_INSTALL)
  add_subdirectory(install)
endif()
