target_sources(gvdx_io PRIVATE exploration_run.cpp)
