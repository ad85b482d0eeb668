find_package(Threads REQUIRED)
target_sources(gvdx_io PRIVATE exploration_run.cpp soak.cpp benchmark.cpp bench_report.cpp planning.cpp
                               shard.cpp bench_shard.cpp bench_merge.cpp soak_shard.cpp
                               reference_tour.cpp)
target_link_libraries(gvdx_io PUBLIC Threads::Threads)
