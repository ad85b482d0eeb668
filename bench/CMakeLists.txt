# Google Benchmark microbenchmarks; gvdx_add_bench(NAME sources...).
function(gvdx_add_bench name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE gvdx_bench benchmark::benchmark benchmark::benchmark_main gvdx_warnings)
  target_compile_definitions(${name} PRIVATE GVDX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  gvdx_add_bench(${name} ${src})
endforeach()
