target_sources(gvdx_io PRIVATE image.cpp png.cpp svg.cpp chart.cpp run_picture.cpp)
