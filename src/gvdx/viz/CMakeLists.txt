target_sources(gvdx_viz PRIVATE image.cpp png.cpp svg.cpp svg_render.cpp chart.cpp run_picture.cpp)
