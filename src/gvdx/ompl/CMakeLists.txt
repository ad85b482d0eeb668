# gvdx_ompl: OMPL's Informed RRT* on gvdx maps, shared by `gvdx plan` and `gvdx bench` (the paper's
# Fig. 6 baseline). Its own library so that OMPL stays out of gvdx_core. OMPL (Debian libompl-dev)
# is optional: without it the library still builds and haveOmpl() says false.
add_library(gvdx_ompl STATIC informed_rrt.cpp)
target_include_directories(gvdx_ompl PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(gvdx_ompl PUBLIC gvdx_core PRIVATE gvdx_warnings)
set_target_properties(gvdx_ompl PROPERTIES POSITION_INDEPENDENT_CODE ON)
find_package(ompl QUIET)
if(OMPL_FOUND)
  target_include_directories(gvdx_ompl SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(gvdx_ompl PRIVATE ${OMPL_LIBRARIES})
  target_compile_definitions(gvdx_ompl PRIVATE GVDX_HAVE_OMPL=1)
endif()
