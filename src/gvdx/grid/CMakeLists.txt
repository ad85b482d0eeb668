target_sources(gvdx_core PRIVATE geometry.cpp)
