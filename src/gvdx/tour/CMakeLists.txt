target_sources(
    gvdx_core PRIVATE tour.cpp local_search.cpp held_karp.cpp nearest_neighbour.cpp ant_colony.cpp)
