target_sources(gvdx_io PRIVATE exploration_run.cpp soak.cpp)
find_package(Threads REQUIRED)
target_link_libraries(gvdx_io PUBLIC Threads::Threads)
