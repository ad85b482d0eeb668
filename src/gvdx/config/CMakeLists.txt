target_sources(gvdx_config PRIVATE sim_options.cpp run_config.cpp)
