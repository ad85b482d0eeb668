# libFuzzer targets (clang only): configure with -DGVDX_FUZZ=ON, see fuzz/build.sh.
# The whole build is instrumented with -fsanitize=fuzzer-no-link,address,undefined (set at the
# top level); each target links libFuzzer's main.
foreach(target fuzz_map fuzz_config fuzz_set fuzz_start)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE gvdx_bench gvdx_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
