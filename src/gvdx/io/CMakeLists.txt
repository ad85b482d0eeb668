target_sources(gvdx_io PRIVATE config.cpp map_io.cpp)
