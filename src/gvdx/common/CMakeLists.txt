target_sources(gvdx_common PRIVATE profiler.cpp)
