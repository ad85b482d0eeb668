target_sources(gvdx_core PRIVATE profiler.cpp)
