target_sources(
    gvdx_tour PRIVATE tour.cpp local_search.cpp held_karp.cpp nearest_neighbour.cpp ant_colony.cpp)
