target_sources(gvdx_viz PRIVATE image.cpp png.cpp svg.cpp chart.cpp run_picture.cpp)
