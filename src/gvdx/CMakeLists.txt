# gvdx_core: the ROS-free, I/O-free, silent library. gvdx_io: files, pictures and reports.
add_library(gvdx_core STATIC)
target_include_directories(gvdx_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(gvdx_core PRIVATE gvdx_warnings)
set_target_properties(gvdx_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(gvdx_io STATIC)
target_include_directories(gvdx_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(gvdx_io PUBLIC gvdx_core nlohmann_json::nlohmann_json
                              PRIVATE gvdx_warnings yaml-cpp PNG::PNG)
set_target_properties(gvdx_io PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Each module adds its sources to one of the two libraries; ompl/ is its own library, gvdx_ompl,
# that the bench (in gvdx_io) and `gvdx plan` call.
add_subdirectory(ompl)
target_link_libraries(gvdx_io PRIVATE gvdx_ompl)
foreach(module grid common gvd frontier tour explore sim io viz bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
